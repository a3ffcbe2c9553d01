// The AVX2 kernel: 32 pixels per step, every pattern (src/x86/segment_test_blocks.inl
// holds the algorithm; this file supplies the AVX2 operations it is built from).
//
// "Any lane non-zero" is one vptest; "keep lanes where m != 0" a compare with zero and an
// andnot (AVX2 has no unsigned byte compare and no mask registers).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx2 {
namespace {

struct O {
  using V = __m256i;
  enum { kLanes = 32 };
  static V load(const std::uint8_t* p) { return _mm256_loadu_si256(reinterpret_cast<const V*>(p)); }
  static void store(std::uint8_t* p, V v) { _mm256_storeu_si256(reinterpret_cast<V*>(p), v); }
  static V zero() { return _mm256_setzero_si256(); }
  static V set1(int v) { return _mm256_set1_epi8(static_cast<char>(v)); }
  static V adds(V a, V b) { return _mm256_adds_epu8(a, b); }
  static V subs(V a, V b) { return _mm256_subs_epu8(a, b); }
  static V min(V a, V b) { return _mm256_min_epu8(a, b); }
  static V max(V a, V b) { return _mm256_max_epu8(a, b); }
  static V bit_or(V a, V b) { return _mm256_or_si256(a, b); }
  static bool any(V v) { return !_mm256_testz_si256(v, v); }
  static V keep_nonzero(V m, V v) {
    return _mm256_andnot_si256(_mm256_cmpeq_epi8(m, _mm256_setzero_si256()), v);
  }
};

#include "../x86/segment_test_blocks.inl"

}  // namespace

void classify_band(const detail::BandJob& job) { classify_band_impl(job); }

}  // namespace avx2
}  // namespace fastcorner
