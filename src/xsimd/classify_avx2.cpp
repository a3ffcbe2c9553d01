// The xsimd kernel instantiated for x86 AVX2 (this file alone is built with its flags).
#include "../../dispatch/kernels.hpp"  // the entry point this file defines
#include "classify_xsimd.hpp"

namespace fastcorner {
namespace xsimd_avx2 {

// With clean upper halves on the way out, as every wide kernel (src/avx2/classify_avx2.cpp).
void classify_band(const detail::BandJob& job) {
  xsimd_kernel::classify_band<xsimd::avx2>(job);
  _mm256_zeroupper();
}

}  // namespace xsimd_avx2
}  // namespace fastcorner
