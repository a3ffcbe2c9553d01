// The one interface every kernel implements (reference, scalar, tree, SSE2, AVX2, AVX-512,
// NEON, xsimd, Highway).
//
// A kernel classifies a band of rows: for every tested pixel it writes the pixel's
// "strength" M, the largest, over both polarities and all arcs of n contiguous ring
// pixels, of the smallest saturating difference along the arc, if M > t_strict, and 0
// otherwise. Then p is a corner at t iff M > t, its strict threshold score is M - 1 and its
// inclusive score is M (docs/SPEC.md, sections 3 and 4). Everything else (validation, SAD
// scores, NMS, output, threads) is shared code outside the kernels.
//
// This header is plain data on purpose: ISA files include it without pulling in any
// inline function (docs/STYLE.md, pitfall 1).
#ifndef FASTCORNER_SRC_CORE_KERNEL_HPP
#define FASTCORNER_SRC_CORE_KERNEL_HPP

#include <cstddef>
#include <cstdint>

#include "circles.hpp"

namespace fastcorner {
namespace detail {

enum { kMaxRing = 16 };

struct BandJob {
  const std::uint8_t* image;  // pixel (0, 0) of the view
  std::ptrdiff_t stride;      // bytes between rows of the view
  int width;                  // of the view
  int height;                 // of the view
  int ring_size;              // N: 16, 12 or 8
  int arc;                    // n
  int radius;                 // 3, 2 or 1
  int pattern;                // fastcorner::Pattern as int
  // Byte offset of ring pixel k from the centre: dy * stride + dx, k = 0 .. ring_size-1,
  // in the order of docs/SPEC.md section 2.
  std::ptrdiff_t ring_offset[kMaxRing];
  signed char ring_dx[kMaxRing];
  signed char ring_dy[kMaxRing];
  int t_strict;  // 0 .. 255: brighter iff x > p + t_strict
  // Rows to classify, radius <= y_begin <= y_end <= height - radius.
  int y_begin;
  int y_end;
  // Output: strength of pixel (x, y) at strength[(y - y_begin) * strength_stride + x].
  // The kernel writes x in [radius, width - radius) of each row and nothing else.
  std::uint8_t* strength;
  std::ptrdiff_t strength_stride;
  // Where the NMS is to look, from a kernel that marks (KernelEntry::marks_steps; nullptr:
  // not asked, and the others ignore it): bit b of word i of row y,
  // nonzero_steps[(y - y_begin) * steps_stride + i], stands for the strengths
  // [64 (64 i + b), 64 (64 i + b) + 64) of the row. The kernel sets exactly the bits whose
  // 64 strengths hold a non-zero one, ORing into words the caller has cleared (one word past
  // a row's last step may be ORed with 0).
  std::uint64_t* nonzero_steps;
  std::ptrdiff_t steps_stride;
};

using ClassifyBandFn = void (*)(const BandJob& job);

}  // namespace detail
}  // namespace fastcorner

#endif
