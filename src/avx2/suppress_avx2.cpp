// The default NMS rule (threshold score, strict NMS) with AVX2, 32 pixels per step: the
// hot path of keypoint output, shared by every kernel on a CPU with AVX2 (chosen once in
// dispatch/registry.cpp; src/core/suppress.cpp holds the 16-pixel baseline and every other
// rule). Keep iff the pixel's score is greater than the largest neighbour's score; scores
// are strength - offset, saturating at 0, which is monotone, so the largest neighbour
// score comes from the largest neighbour strength.
#include <immintrin.h>

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx2 {
namespace {

inline __m256i load(const std::uint8_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

// Survivors among [x, x + 32): bit i for x + i. score > subs(r, offset) for the largest
// neighbour strength r holds iff strength > max(r, offset) (both sides saturate at offset),
// so the scores themselves are never formed.
inline unsigned keep_32(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down,
                        int x, __m256i offset) {
  const __m256i above = _mm256_max_epu8(_mm256_max_epu8(load(up + x - 1), load(up + x)), load(up + x + 1));
  const __m256i below =
      _mm256_max_epu8(_mm256_max_epu8(load(down + x - 1), load(down + x)), load(down + x + 1));
  const __m256i beside = _mm256_max_epu8(_mm256_max_epu8(load(cur + x - 1), load(cur + x + 1)), offset);
  const __m256i rival = _mm256_max_epu8(_mm256_max_epu8(above, below), beside);
  // strength > rival iff strength - rival (saturating) is non-zero
  const __m256i not_greater =
      _mm256_cmpeq_epi8(_mm256_subs_epu8(load(cur + x), rival), _mm256_setzero_si256());
  return ~static_cast<unsigned>(_mm256_movemask_epi8(not_greater));
}

#include "../common/append_kept.inl"

}  // namespace

int suppress_strict_threshold(const std::uint8_t* up, const std::uint8_t* cur,
                              const std::uint8_t* down, int offset, int x_begin, int x_end,
                              std::int32_t* xs, std::int32_t* scores) {
  const __m256i offset_v = _mm256_set1_epi8(static_cast<char>(offset));
  int n = 0, x = x_begin;
  for (; x + 256 <= x_end; x += 256) {  // most of the map is zero: skip it 256 bytes at a time
    __m256i v[8];
    for (int h = 0; h < 8; ++h) v[h] = load(cur + x + 32 * h);
    const __m256i any =
        _mm256_or_si256(_mm256_or_si256(_mm256_or_si256(v[0], v[1]), _mm256_or_si256(v[2], v[3])),
                        _mm256_or_si256(_mm256_or_si256(v[4], v[5]), _mm256_or_si256(v[6], v[7])));
    if (_mm256_testz_si256(any, any)) continue;
    // Then only the non-zero 32-byte steps (a zero strength never survives), listed without
    // a branch per step: at 1920x1080 this took a quarter off the NMS time.
    int at[8], steps = 0;
    for (int h = 0; h < 8; ++h) {
      at[steps] = x + 32 * h;
      steps += !_mm256_testz_si256(v[h], v[h]);
    }
    for (int i = 0; i < steps; ++i)
      n = append_kept(keep_32(up, cur, down, at[i], offset_v), cur, at[i], offset, xs, scores, n);
  }
  for (; x + 64 <= x_end; x += 64) {
    const __m256i a = load(cur + x), b = load(cur + x + 32);
    const __m256i any = _mm256_or_si256(a, b);
    if (_mm256_testz_si256(any, any)) continue;  // most of the map is zero
    n = append_kept(keep_32(up, cur, down, x, offset_v), cur, x, offset, xs, scores, n);
    n = append_kept(keep_32(up, cur, down, x + 32, offset_v), cur, x + 32, offset, xs, scores, n);
  }
  for (; x < x_end; x += 32) {  // x_end - x is a multiple of 8; the bits past x_end are dropped
    const unsigned keep = keep_32(up, cur, down, x, offset_v);
    const int valid = x_end - x;
    n = append_kept(valid >= 32 ? keep : keep & ((1u << valid) - 1u), cur, x, offset, xs, scores, n);
  }
  _mm256_zeroupper();
  return n;
}

}  // namespace avx2
}  // namespace fastcorner
