// Entry points of the kernels and of the wide NMS rules, one namespace per instruction set.
// Only declarations: the definitions live in the ISA object libraries (strict_nms, which
// picks among the rules, in dispatch/registry.cpp).
#ifndef FASTCORNER_DISPATCH_KERNELS_HPP
#define FASTCORNER_DISPATCH_KERNELS_HPP

#include "../src/core/kernel.hpp"

namespace fastcorner {
namespace reference { void classify_band(const detail::BandJob& job); }
namespace scalar { void classify_band(const detail::BandJob& job); }
namespace tree { void classify_band(const detail::BandJob& job); }
namespace sse2 { void classify_band(const detail::BandJob& job); }
namespace avx2 { void classify_band(const detail::BandJob& job); }
namespace avx512 { void classify_band(const detail::BandJob& job); }
namespace avx512_vbmi2 { void classify_band(const detail::BandJob& job); }
namespace neon { void classify_band(const detail::BandJob& job); }
namespace xsimd_sse2 { void classify_band(const detail::BandJob& job); }
namespace xsimd_avx2 { void classify_band(const detail::BandJob& job); }
namespace xsimd_avx512 { void classify_band(const detail::BandJob& job); }
namespace xsimd_neon { void classify_band(const detail::BandJob& job); }
namespace hwy_sse4 { void classify_band(const detail::BandJob& job); }
namespace hwy_avx2 { void classify_band(const detail::BandJob& job); }
namespace hwy_avx3 { void classify_band(const detail::BandJob& job); }
namespace hwy_neon { void classify_band(const detail::BandJob& job); }

// The default NMS rule (threshold score, strict NMS) on a list of 64-pixel steps of the
// strength map: bit j of keep[i] is set iff the pixel at[i] + j survives (its strength is
// non-zero and its score, strength - offset saturating at 0, is greater than each of its
// eight neighbours'). The rows above and below a step are at at[i] - stride and
// at[i] + stride; each of the three is readable over [at[i] - 1, at[i] + 64]. The detector
// lists only the steps its marks hold (a kernel's BandJob::nonzero_steps or `mark`): the
// others hold only zeroes, and a zero strength never survives, so the map is read only where
// there is something to find. One call per batch of steps, over several rows, so that the
// only branches are the loop's (the survivors are listed apart: list_survivors,
// src/core/suppress.hpp).
using KeepStepsFn = void (*)(const std::uint8_t* const* at, int count, std::ptrdiff_t stride,
                             int offset, std::uint64_t* keep);
// ORs into words[b / 64] bit b % 64 for each 64-pixel step b < count of a strength row that
// holds a non-zero strength: the marks for the kernels that do not make their own.
using MarkStepsFn = void (*)(const std::uint8_t* row, int count, std::uint64_t* words);
struct StrictNms {
  KeepStepsFn keep;
  MarkStepsFn mark;
};
namespace avx2 {
void keep_strict_steps(const std::uint8_t* const* at, int count, std::ptrdiff_t stride, int offset,
                       std::uint64_t* keep);
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words);
}
namespace avx512 {
void keep_strict_steps(const std::uint8_t* const* at, int count, std::ptrdiff_t stride, int offset,
                       std::uint64_t* keep);
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words);
}
namespace detail {
// The fastest compiled-in implementation of the rule and the marks this CPU runs, or
// nullptrs for the baseline in suppress.cpp. Chosen once.
StrictNms strict_nms() noexcept;
}  // namespace detail
}  // namespace fastcorner

#endif
