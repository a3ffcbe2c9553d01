// The xsimd kernel instantiated for x86 SSE2 (this file alone is built with its flags).
#include "../../dispatch/kernels.hpp"  // the entry point this file defines
#include "classify_xsimd.hpp"

namespace fastcorner {
namespace xsimd_sse2 {

void classify_band(const detail::BandJob& job) { xsimd_kernel::classify_band<xsimd::sse2>(job); }

}  // namespace xsimd_sse2
}  // namespace fastcorner
