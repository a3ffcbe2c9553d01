// The default NMS rule (threshold score, strict NMS) with AVX2, 32 pixels per vector, on a
// list of the 64-pixel steps that hold a non-zero strength, and the marks of those steps for
// the kernels that do not make them: the hot path of keypoint output, shared by every kernel
// on a CPU with AVX2 but the 128- and 512-bit ones (chosen once in dispatch/registry.cpp;
// src/core/suppress.cpp holds the 16-pixel baseline, the survivors' listing and every other
// rule). Keep iff the pixel's score is greater than the largest neighbour's score; scores
// are strength - offset, saturating at 0, which is monotone, so the largest neighbour score
// comes from the largest neighbour strength.
#include <immintrin.h>

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx2 {
namespace {

inline __m256i load(const std::uint8_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

// Survivors among [at, at + 32): bit i for at + i. score > subs(r, offset) for the largest
// neighbour strength r holds iff strength > max(r, offset) (both sides saturate at offset),
// so the scores themselves are never formed.
inline unsigned keep_32(const std::uint8_t* at, std::ptrdiff_t stride, __m256i offset) {
  const std::uint8_t* up = at - stride;
  const std::uint8_t* down = at + stride;
  const __m256i above = _mm256_max_epu8(_mm256_max_epu8(load(up - 1), load(up)), load(up + 1));
  const __m256i below = _mm256_max_epu8(_mm256_max_epu8(load(down - 1), load(down)), load(down + 1));
  const __m256i beside = _mm256_max_epu8(_mm256_max_epu8(load(at - 1), load(at + 1)), offset);
  const __m256i rival = _mm256_max_epu8(_mm256_max_epu8(above, below), beside);
  // strength > rival iff strength - rival (saturating) is non-zero
  const __m256i not_greater =
      _mm256_cmpeq_epi8(_mm256_subs_epu8(load(at), rival), _mm256_setzero_si256());
  return ~static_cast<unsigned>(_mm256_movemask_epi8(not_greater));
}

}  // namespace

void keep_strict_steps(const std::uint8_t* const* at, int count, std::ptrdiff_t stride, int offset,
                       std::uint64_t* keep) {
  const __m256i offset_v = _mm256_set1_epi8(static_cast<char>(offset));
  for (int i = 0; i < count; ++i)
    keep[i] = keep_32(at[i], stride, offset_v) |
              std::uint64_t{keep_32(at[i] + 32, stride, offset_v)} << 32;
  _mm256_zeroupper();
}

// Each word's bits gather in a register (src/avx512/suppress_avx512.cpp says why).
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words) {
  for (int w = 0; 64 * w < count; ++w) {
    const int steps = count - 64 * w < 64 ? count - 64 * w : 64;
    const std::uint8_t* at = row + 4096 * w;
    std::uint64_t bits = 0;
    for (int b = 0; b < steps; ++b) {
      const __m256i any = _mm256_or_si256(load(at + 64 * b), load(at + 64 * b + 32));
      bits |= std::uint64_t{!_mm256_testz_si256(any, any)} << b;
    }
    words[w] |= bits;
  }
  _mm256_zeroupper();
}

}  // namespace avx2
}  // namespace fastcorner
