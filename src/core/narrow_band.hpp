// Rows narrower than a kernel's block, classified by that kernel's own block path.
//
// A SIMD kernel classifies `lanes` pixels of a row per block, so it needs
// width - 2 radius >= lanes: 22 pixels for 16 lanes, 70 for 64. A narrower image (a 64x64
// patch, the top of a pyramid) once went pixel by pixel through the definition, about 125
// cycles a pixel, so that `avx512` took 0.17 ms on a 64x64 frame that `avx2`, with blocks
// narrow enough, did in 0.004 ms. Instead its rows are copied, a few at a time, into a
// scratch exactly one block wide (the columns past the image zero), the kernel classifies
// the scratch, and the strengths of the image's own pixels, and their marks, are copied
// back. No read leaves the view, and no byte of the map outside [radius, width - radius) is
// written.
//
// Declarations only, no inline function: the ISA files include it (docs/STYLE.md,
// pitfall 1). Defined in narrow_band.cpp with the baseline flags; it calls the kernel back
// through `blocks`, with a job that is never narrow.
#ifndef FASTCORNER_SRC_CORE_NARROW_BAND_HPP
#define FASTCORNER_SRC_CORE_NARROW_BAND_HPP

#include "kernel.hpp"

namespace fastcorner {
namespace detail {

// The widest block the scratch holds: the x86 and NEON blocks are 16 to 64 pixels, and so
// are Highway's (its kernel keeps a lane's bit in 64). A wider one would go through the
// reference kernel.
enum { kMaxNarrowLanes = 64 };

// Classifies `job`, whose rows are narrow (job.width - 2 job.radius < lanes), through
// `blocks` (the calling kernel's entry) on copies of its rows padded to lanes + 2 radius
// pixels.
void classify_narrow_band(const BandJob& job, int lanes, ClassifyBandFn blocks) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
