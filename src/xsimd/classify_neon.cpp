// The xsimd kernel instantiated for ARM NEON: xsimd's neon64 on AArch64, neon on ARMv7
// (this file alone is built with -mfpu=neon there).
#include "../../dispatch/kernels.hpp"  // the entry point this file defines
#include "classify_xsimd.hpp"

namespace fastcorner {
namespace xsimd_neon {

void classify_band(const detail::BandJob& job) {
#if defined(__aarch64__)
  xsimd_kernel::classify_band<xsimd::neon64>(job);
#else
  xsimd_kernel::classify_band<xsimd::neon>(job);
#endif
}

}  // namespace xsimd_neon
}  // namespace fastcorner
