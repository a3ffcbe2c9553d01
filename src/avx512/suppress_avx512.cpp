// The default NMS rule (threshold score, strict NMS) with AVX-512BW, 64 pixels per step, and
// the marks of the steps that hold a non-zero strength: the rule the 512-bit kernels' frames
// are suppressed with (dispatch/registry.cpp; the avx2 version in src/avx2/suppress_avx2.cpp
// is the same algorithm 32 pixels per step). Keep iff the pixel's score is greater than the
// largest neighbour's score; scores are strength - offset, saturating at 0, which is
// monotone, so the largest neighbour score comes from the largest neighbour strength, and
// strength > max(rival, offset) is the test.
#include <immintrin.h>

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx512 {
namespace {

inline __m512i load(const std::uint8_t* p) { return _mm512_loadu_si512(p); }

// Survivors among [x, x + 64): bit i for x + i.
inline std::uint64_t keep_64(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                             int x, __m512i offset) {
  const __m512i above = _mm512_max_epu8(_mm512_max_epu8(load(up + x - 1), load(up + x)), load(up + x + 1));
  const __m512i below =
      _mm512_max_epu8(_mm512_max_epu8(load(down + x - 1), load(down + x)), load(down + x + 1));
  const __m512i beside = _mm512_max_epu8(_mm512_max_epu8(load(cur + x - 1), load(cur + x + 1)), offset);
  const __m512i rival = _mm512_max_epu8(_mm512_max_epu8(above, below), beside);
  return _mm512_cmpgt_epu8_mask(load(cur + x), rival);
}

#include "../common/append_kept.inl"

}  // namespace

int suppress_strict_steps(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                          int offset, int x0, std::uint64_t steps, std::int32_t* xs,
                          std::int32_t* scores) {
  const __m512i offset_v = _mm512_set1_epi8(static_cast<char>(offset));
  int n = 0;
  for (; steps != 0; steps &= steps - 1) {
    const int x = x0 + 64 * __builtin_ctzll(steps);
    n = append_kept(keep_64(up, cur, down, x, offset_v), cur, x, offset, xs, scores, n);
  }
  _mm256_zeroupper();
  return n;
}

void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words) {
  for (int b = 0; b < count; ++b) {
    const __m512i v = load(row + 64 * b);
    words[b / 64] |= std::uint64_t{_mm512_test_epi8_mask(v, v) != 0} << (b % 64);
  }
  _mm256_zeroupper();
}

}  // namespace avx512
}  // namespace fastcorner
