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

// Survivors among [at, at + 64): bit i for at + i.
inline std::uint64_t keep_64(const std::uint8_t* at, std::ptrdiff_t stride, __m512i offset) {
  const std::uint8_t* up = at - stride;
  const std::uint8_t* down = at + stride;
  const __m512i above = _mm512_max_epu8(_mm512_max_epu8(load(up - 1), load(up)), load(up + 1));
  const __m512i below = _mm512_max_epu8(_mm512_max_epu8(load(down - 1), load(down)), load(down + 1));
  const __m512i beside = _mm512_max_epu8(_mm512_max_epu8(load(at - 1), load(at + 1)), offset);
  const __m512i rival = _mm512_max_epu8(_mm512_max_epu8(above, below), beside);
  return _mm512_cmpgt_epu8_mask(load(at), rival);
}

}  // namespace

void keep_strict_steps(const std::uint8_t* const* at, int count, std::ptrdiff_t stride, int offset,
                       std::uint64_t* keep) {
  const __m512i offset_v = _mm512_set1_epi8(static_cast<char>(offset));
  for (int i = 0; i < count; ++i) keep[i] = keep_64(at[i], stride, offset_v);
  _mm256_zeroupper();
}

// A word's bits gather in a register and go to memory once: an OR into memory per step
// (words may alias row, as far as the compiler knows) chained each step to the one before
// through store forwarding, about 5 cycles a step (docs/kernels-x86-log.md).
void mark_nonzero_steps(const std::uint8_t* row, int count, std::uint64_t* words) {
  for (int w = 0; 64 * w < count; ++w) {
    const int steps = count - 64 * w < 64 ? count - 64 * w : 64;
    const std::uint8_t* at = row + 4096 * w;
    std::uint64_t bits = 0;
    for (int b = 0; b < steps; ++b) {
      const __m512i v = load(at + 64 * b);
      bits |= std::uint64_t{_mm512_test_epi8_mask(v, v) != 0} << b;
    }
    words[w] |= bits;
  }
  _mm256_zeroupper();
}

}  // namespace avx512
}  // namespace fastcorner
