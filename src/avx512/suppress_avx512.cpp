// The default NMS rule (threshold score, strict NMS) with AVX-512BW, 64 pixels per step: the
// rule the 512-bit kernels' frames are suppressed with (dispatch/registry.cpp; the avx2
// version in src/avx2/suppress_avx2.cpp is the same algorithm 32 pixels per step). Keep iff
// the pixel's score is greater than the largest neighbour's score; scores are strength -
// offset, saturating at 0, which is monotone, so the largest neighbour score comes from the
// largest neighbour strength, and strength > max(rival, offset) is the test.
#include <immintrin.h>

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx512 {
namespace {

// The bytes of `lanes` at p (a zero-masked load never touches the bytes it leaves out).
inline __m512i load(const std::uint8_t* p, __mmask64 lanes) { return _mm512_maskz_loadu_epi8(lanes, p); }
inline __m512i load(const std::uint8_t* p) { return _mm512_loadu_si512(p); }

// Survivors among the `lanes` of [x, x + 64): bit i for x + i.
inline std::uint64_t keep_64(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                             int x, __m512i offset, __mmask64 lanes) {
  const __m512i above =
      _mm512_max_epu8(_mm512_max_epu8(load(up + x - 1, lanes), load(up + x, lanes)), load(up + x + 1, lanes));
  const __m512i below = _mm512_max_epu8(_mm512_max_epu8(load(down + x - 1, lanes), load(down + x, lanes)),
                                        load(down + x + 1, lanes));
  const __m512i beside =
      _mm512_max_epu8(_mm512_max_epu8(load(cur + x - 1, lanes), load(cur + x + 1, lanes)), offset);
  const __m512i rival = _mm512_max_epu8(_mm512_max_epu8(above, below), beside);
  return _mm512_mask_cmpgt_epu8_mask(lanes, load(cur + x, lanes), rival);
}

#include "../common/append_kept.inl"

}  // namespace

int suppress_strict_threshold(const std::uint8_t* up, const std::uint8_t* cur,
                              const std::uint8_t* down, int offset, int x_begin, int x_end,
                              std::int32_t* xs, std::int32_t* scores) {
  const __m512i offset_v = _mm512_set1_epi8(static_cast<char>(offset));
  constexpr __mmask64 kAll = ~__mmask64{0};
  int n = 0, x = x_begin;
  for (; x + 256 <= x_end; x += 256) {  // most of the map is zero: skip it 256 bytes at a time
    __m512i v[4];
    for (int h = 0; h < 4; ++h) v[h] = load(cur + x + 64 * h);
    const __m512i any = _mm512_or_si512(_mm512_or_si512(v[0], v[1]), _mm512_or_si512(v[2], v[3]));
    if (_mm512_test_epi8_mask(any, any) == 0) continue;
    int at[4], steps = 0;  // then only the non-zero 64-byte steps, listed without a branch
    for (int h = 0; h < 4; ++h) {
      at[steps] = x + 64 * h;
      steps += _mm512_test_epi8_mask(v[h], v[h]) != 0;
    }
    for (int i = 0; i < steps; ++i)
      n = append_kept(keep_64(up, cur, down, at[i], offset_v, kAll), cur, at[i], offset, xs, scores, n);
  }
  for (; x < x_end; x += 64) {  // the rest, with loads masked to the span: no read past it
    const int valid = x_end - x;
    const __mmask64 lanes = valid >= 64 ? kAll : (__mmask64{1} << valid) - 1;
    n = append_kept(keep_64(up, cur, down, x, offset_v, lanes), cur, x, offset, xs, scores, n);
  }
  return n;
}

}  // namespace avx512
}  // namespace fastcorner
