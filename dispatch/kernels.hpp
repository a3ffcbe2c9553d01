// Entry points of the kernels, one per instruction set, each in its own namespace.
// Only declarations: the definitions live in the ISA object libraries.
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

// The default NMS rule (threshold score, strict NMS) over the 64-pixel steps of a strength
// row that `steps` lists (bit b: the pixels [x0 + 64 b, x0 + 64 b + 64), x0 a multiple of
// 4096): the survivors' x and score, in ascending x; returns how many, at most 2048 (no two
// neighbours both survive). The rows are readable over [x - 1, x + 64] for each listed step
// at x. A kernel's marks (BandJob::nonzero_steps) or `mark` say which steps to list: the
// others hold only zeroes, and a zero strength never survives, so the map is read only where
// there is something to find.
using SuppressStepsFn = int (*)(const std::uint8_t* up, const std::uint8_t* cur,
                                const std::uint8_t* down, int offset, int x0, std::uint64_t steps,
                                std::int32_t* xs, std::int32_t* scores);
// ORs into words[b / 64] bit b % 64 for each 64-pixel step b < count of a strength row that
// holds a non-zero strength: the marks for the kernels that do not make their own.
using MarkStepsFn = void (*)(const std::uint8_t* row, int count, std::uint64_t* words);
struct StrictNms {
  SuppressStepsFn suppress;
  MarkStepsFn mark;
};
namespace avx2 {
int suppress_strict_steps(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                          int offset, int x0, std::uint64_t steps, std::int32_t* xs,
                          std::int32_t* scores);
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words);
}
namespace avx512 {
int suppress_strict_steps(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                          int offset, int x0, std::uint64_t steps, std::int32_t* xs,
                          std::int32_t* scores);
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words);
}
namespace detail {
// The fastest compiled-in implementation of the rule and the marks this CPU runs, or
// nullptrs for the baseline in suppress.cpp. Chosen once.
StrictNms strict_nms() noexcept;
}  // namespace detail
}  // namespace fastcorner

#endif
