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

// The default NMS rule (threshold score, strict NMS) for one span of a row: the survivors'
// x and score, in ascending x; returns how many. The rows are readable over
// [x_begin - 1, x_end + 32]. src/core/suppress.cpp uses it when the CPU has the ISA, and
// the 512-bit kernels' registry entries name theirs (registry.hpp).
using SuppressStrictFn = int (*)(const std::uint8_t* up, const std::uint8_t* cur,
                                 const std::uint8_t* down, int offset, int x_begin, int x_end,
                                 std::int32_t* xs, std::int32_t* scores);
namespace avx2 {
int suppress_strict_threshold(const std::uint8_t* up, const std::uint8_t* cur,
                              const std::uint8_t* down, int offset, int x_begin, int x_end,
                              std::int32_t* xs, std::int32_t* scores);
}
namespace avx512 {
int suppress_strict_threshold(const std::uint8_t* up, const std::uint8_t* cur,
                              const std::uint8_t* down, int offset, int x_begin, int x_end,
                              std::int32_t* xs, std::int32_t* scores);
}
namespace detail {
// The fastest compiled-in implementation of the rule this CPU runs, or nullptr for the
// baseline in suppress.cpp. Chosen once.
SuppressStrictFn strict_suppressor() noexcept;
}  // namespace detail
}  // namespace fastcorner

#endif
