// The ARM NEON kernel (aarch64, and armv7 built with -mfpu=neon): 16 centre pixels per
// register, every pattern.
//
// The structure is the hand-written x86 kernels' (src/x86/segment_test_blocks.inl): three
// stages over lists of blocks, with no branch per block on the pixels. Per chunk of blocks
// of a row:
//   1. the cardinal pre-test on ring pixels 0, N/4, N/2, 3N/4: an arc of n > N/2 contiguous
//      pixels holds one pixel of each opposite pair, and for 12_16 three of the four; every
//      block's index is written to the candidate list, the count advanced by the result;
//   2. on the candidates, the opposite-pairs test: N/2 contiguous ring pixels hold one of
//      each pair (k, k + N/2), and an arc of n > N/2 both ends of one pair; one list of the
//      blocks with a candidate of either polarity, with each lane's polarity;
//   3. each listed block's exact strength, each lane in its own polarity; the row was
//      zeroed first, so a block no list holds stays 0.
// Stages 1 and 2 threshold after min/max reductions of the raw ring bytes (saturating
// arithmetic is monotone): "key > p + t" is vqsubq_u8(key, vqaddq_u8(p, t)) != 0.
//
// Stage 3 is this kernel's own arc reduction: the saturating differences d[k] (bright:
// ring - p, dark: p - ring), which are 0 for a ring pixel on the wrong side and so zero
// every arc through it; the minimum over every arc by doubling (runs of 2, 4, 8, then two
// overlapping runs cover n, since a min does not mind overlap); the maximum over the arcs;
// and the strength kept where it is > t. Saturating arithmetic makes every comparison exact
// in 8 bits.
//
// Ring pixels are addressed as row pointer + x + dx with compile-time (dx, dy): the seven
// (five, three) row pointers stay in registers, and armv7's NEON loads take no immediate
// offset, so sixteen run-time offsets would not.
//
// Reads stay inside the view: a block's ring reaches `radius` pixels either side, the last
// block of a row is shifted back to end exactly at width - radius, and rows with fewer than
// 16 tested pixels are classified in a scratch one block wide (src/core/narrow_band.hpp).
#include <arm_neon.h>

#include <cstddef>
#include <cstdint>

#include "../../dispatch/kernels.hpp"
#include "../core/narrow_band.hpp"

#define FASTCORNER_NEON_INLINE inline __attribute__((always_inline))

namespace fastcorner {
namespace neon {
namespace {

constexpr int kLanes = 16;

// Is any lane non-zero? (vmaxvq_u8 exists only in A64.)
FASTCORNER_NEON_INLINE bool any_lane(uint8x16_t v) {
#if defined(__aarch64__)
  return vmaxvq_u8(v) != 0;
#else
  const uint8x8_t folded = vorr_u8(vget_low_u8(v), vget_high_u8(v));
  return vget_lane_u64(vreinterpret_u64_u8(folded), 0) != 0;
#endif
}

// The circles (src/core/circles.hpp): ring pixel k is (x + dx[k], y + dy[k]).
using detail::Circle;

// Pointers to the rows y - R .. y + R of the image around the centre row y.
template <int N>
struct RowWindow {
  const std::uint8_t* row[2 * Circle<N>::kRadius + 1];
  const std::uint8_t* ahead;  // prefetched by stage 1 (block_lists.inl)
  FASTCORNER_NEON_INLINE uint8x16_t centre(int x) const {
    return vld1q_u8(row[Circle<N>::kRadius] + x);
  }
  // Ring pixel k of the 16 centres starting at x (k folds to a constant).
  FASTCORNER_NEON_INLINE uint8x16_t ring(int k, int x) const {
    return vld1q_u8(row[Circle<N>::dy[k] + Circle<N>::kRadius] + x + Circle<N>::dx[k]);
  }
};

// Stage 1, the cardinal pre-test of the block at x: "one of each opposite pair brighter" is
// min(max(x0, x2), max(x1, x3)) > p + t; for 12_16, "three of four" is the second smallest
// of the four > p + t; dark is the dual. True when any lane may be a corner of either
// polarity.
template <int N, int kArc>
FASTCORNER_NEON_INLINE bool cardinal_test(const RowWindow<N>& w, int x, uint8x16_t t) {
  constexpr int q = N / 4;
  const uint8x16_t p = w.centre(x);
  const uint8x16_t a = w.ring(0, x), b = w.ring(q, x);
  const uint8x16_t c = w.ring(2 * q, x), d = w.ring(3 * q, x);
  uint8x16_t bright_key, dark_key;  // a lane passes iff key > p + t (key < p - t)
  if (kArc >= 3 * q) {  // both of one opposite pair and one of the other
    bright_key = vmaxq_u8(vminq_u8(vminq_u8(a, c), vmaxq_u8(b, d)),
                          vminq_u8(vminq_u8(b, d), vmaxq_u8(a, c)));
    dark_key = vminq_u8(vmaxq_u8(vmaxq_u8(a, c), vminq_u8(b, d)),
                        vmaxq_u8(vmaxq_u8(b, d), vminq_u8(a, c)));
  } else {  // one of each opposite pair
    bright_key = vminq_u8(vmaxq_u8(a, c), vmaxq_u8(b, d));
    dark_key = vmaxq_u8(vminq_u8(a, c), vminq_u8(b, d));
  }
  return any_lane(vmaxq_u8(vqsubq_u8(bright_key, vqaddq_u8(p, t)),
                           vqsubq_u8(vqsubq_u8(p, t), dark_key)));
}

// Stage 2, on the blocks stage 1 let through: a bright corner needs min over k of
// max(x_k, x_k+N/2) > p + t (each opposite pair has a bright pixel) and max over k of
// min(x_k, x_k+N/2) > p + t (some pair is all bright); dark is the dual. The two exclude each
// other; not_dark gets the lanes that are not dark candidates (0xff).
template <int N, int kArc>
FASTCORNER_NEON_INLINE bool opposite_pairs_test(const RowWindow<N>& w, int x, uint8x16_t t,
                                                std::uint8_t* not_dark) {
  constexpr int H = N / 2;
  const uint8x16_t p = w.centre(x);
  uint8x16_t lo = w.ring(0, x), hi = w.ring(H, x);
  uint8x16_t min_p = vmaxq_u8(lo, hi), max_q = vminq_u8(lo, hi);
#pragma GCC unroll 8
  for (int k = 1; k < H; ++k) {
    lo = w.ring(k, x);
    hi = w.ring(k + H, x);
    min_p = vminq_u8(min_p, vmaxq_u8(lo, hi));
    max_q = vmaxq_u8(max_q, vminq_u8(lo, hi));
  }
  const uint8x16_t bright = vqsubq_u8(vminq_u8(min_p, max_q), vqaddq_u8(p, t));
  const uint8x16_t dark = vqsubq_u8(vqsubq_u8(p, t), vmaxq_u8(min_p, max_q));
  vst1q_u8(not_dark, vceqq_u8(dark, vdupq_n_u8(0)));
  return any_lane(vorrq_u8(bright, dark));
}

// Max over the N arcs of kArc contiguous ring pixels of the min of diff[] along the arc.
template <int N, int kArc>
FASTCORNER_NEON_INLINE uint8x16_t best_arc_min(const uint8x16_t* diff) {
  static_assert(kArc > 4 && kArc <= 16, "runs of 4 or 8 cover the arc in two halves");
  uint8x16_t run2[N], run4[N];
  for (int k = 0; k < N; ++k) run2[k] = vminq_u8(diff[k], diff[(k + 1) % N]);
  for (int k = 0; k < N; ++k) run4[k] = vminq_u8(run2[k], run2[(k + 2) % N]);
  uint8x16_t best = vdupq_n_u8(0);
  if (kArc <= 8) {
    for (int k = 0; k < N; ++k)
      best = vmaxq_u8(best, vminq_u8(run4[k], run4[(k + kArc - 4) % N]));
    return best;
  }
  uint8x16_t run8[N];
  for (int k = 0; k < N; ++k) run8[k] = vminq_u8(run4[k], run4[(k + 4) % N]);
  for (int k = 0; k < N; ++k)
    best = vmaxq_u8(best, vminq_u8(run8[k], run8[(k + kArc - 8) % N]));
  return best;
}

// The non-zero lanes of v, bit i for lane i (the NMS's marks): a bit per lane, then pairwise
// adds fold the 16 bytes into two (NEON has no movemask; vpadd is in both A32 and A64).
FASTCORNER_NEON_INLINE std::uint64_t nonzero_lanes(uint8x16_t v) {
  const uint8x16_t weights = {1, 2, 4, 8, 16, 32, 64, 128, 1, 2, 4, 8, 16, 32, 64, 128};
  const uint8x16_t bits = vandq_u8(vtstq_u8(v, v), weights);
  uint8x8_t folded = vpadd_u8(vget_low_u8(bits), vget_high_u8(bits));
  folded = vpadd_u8(folded, folded);
  folded = vpadd_u8(folded, folded);
  return vget_lane_u8(folded, 0) | static_cast<std::uint64_t>(vget_lane_u8(folded, 1)) << 8;
}

// Stage 3, the exact strength of the block at x, each lane in the polarity stage 2 left it,
// kept where it is > t: the differences are p - x_k, with p and x_k inverted (255 - v) in the
// lanes that are not dark candidates, where that is x_k - p. Returns the lanes it stored
// non-zero (block_lists.inl).
template <int N, int kArc>
FASTCORNER_NEON_INLINE std::uint64_t lane_polarity_block(const RowWindow<N>& w, int x, uint8x16_t t,
                                                         const std::uint8_t* not_dark,
                                                         std::uint8_t* out) {
  const uint8x16_t flip = vld1q_u8(not_dark);
  const uint8x16_t p = veorq_u8(w.centre(x), flip);
  uint8x16_t diff[N];
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) diff[k] = vqsubq_u8(p, veorq_u8(w.ring(k, x), flip));
  const uint8x16_t best = best_arc_min<N, kArc>(diff);
  const uint8x16_t strength = vandq_u8(best, vcgtq_u8(best, t));
  vst1q_u8(out, strength);
  return nonzero_lanes(strength);
}

#include "../common/block_lists.inl"

// One row: zeroed, then the three stages over lists of blocks (block_lists.inl).
template <int N, int kArc>
FASTCORNER_NEON_INLINE void classify_row(const RowWindow<N>& w, int x_begin, int x_end,
                                         uint8x16_t t, std::uint8_t* out, std::uint64_t* marks) {
  const int last = x_end - kLanes;  // x_end - x_begin >= kLanes
  const uint8x16_t zero = vdupq_n_u8(0);
  for (int x = x_begin; x < last; x += kLanes) vst1q_u8(out + x, zero);
  vst1q_u8(out + last, zero);
  run_block_lists<N, kArc, kLanes>(w, x_begin, last, kLanes, t, out, marks);
}

// Rows at least one block wide (classify_band).
template <int N, int kArc>
void classify_rows(const detail::BandJob& job) {
  constexpr int R = Circle<N>::kRadius;
  const int x_begin = R, x_end = job.width - R;
  const uint8x16_t t = vdupq_n_u8(static_cast<std::uint8_t>(job.t_strict));
  // Locals: the byte stores could alias the job, whose fields would then be reloaded.
  const std::uint8_t* const image = job.image;
  const std::ptrdiff_t stride = job.stride, out_stride = job.strength_stride;
  std::uint8_t* const strength = job.strength;
  const int y_begin = job.y_begin, y_end = job.y_end;
  for (int y = y_begin; y < y_end; ++y) {
    RowWindow<N> w;
    for (int dy = -R; dy <= R; ++dy) w.row[dy + R] = image + (y + dy) * stride;
    w.ahead = prefetch_row(job, y);
    classify_row<N, kArc>(w, x_begin, x_end, t, strength + (y - y_begin) * out_stride,
                          row_marks(job, y));
  }
}

}  // namespace

// Rows narrower than one block go through a scratch one block wide, and so back through
// this entry (src/core/narrow_band.hpp).
void classify_band(const detail::BandJob& job) {
  if (job.width - 2 * job.radius < kLanes) {
    detail::classify_narrow_band(job, kLanes, &classify_band);
    return;
  }
  switch (job.ring_size * 100 + job.arc) {
    case 1609: classify_rows<16, 9>(job); break;
    case 1610: classify_rows<16, 10>(job); break;
    case 1611: classify_rows<16, 11>(job); break;
    case 1612: classify_rows<16, 12>(job); break;
    case 1207: classify_rows<12, 7>(job); break;
    case 805: classify_rows<8, 5>(job); break;
    default: break;  // the driver validates the pattern; nothing else reaches a kernel
  }
}

}  // namespace neon
}  // namespace fastcorner

#undef FASTCORNER_NEON_INLINE
