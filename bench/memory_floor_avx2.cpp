// The floor's AVX2 reader (compiled with -mavx2 alone; called only when the CPU has AVX2).
// Trick: _mm256_sad_epu8 against zero adds 32 bytes into four 64-bit lanes in one
// instruction, so the loop is one load and one add per 32 pixels: bound by the memory.
#include <immintrin.h>

#include "memory_floor.hpp"

namespace fastcorner_bench {
namespace avx2 {

namespace {
__m256i load(const std::uint8_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
}  // namespace

// A row's last width % 64 bytes come from one more pair of loads that ends at the row's end,
// the bytes already counted masked out (byte by byte, they made an 800-pixel row slower to
// read than an 832-pixel one: a review session, twenty-fifth session).
std::uint64_t sum_pixels(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride) {
  const __m256i zero = _mm256_setzero_si256();
  __m256i acc0 = _mm256_setzero_si256(), acc1 = _mm256_setzero_si256();
  std::uint64_t tail = 0;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = data + y * stride;
    int x = 0;
    for (; x + 64 <= width; x += 64) {
      acc0 = _mm256_add_epi64(acc0, _mm256_sad_epu8(load(row + x), zero));
      acc1 = _mm256_add_epi64(acc1, _mm256_sad_epu8(load(row + x + 32), zero));
    }
    const int left = width - x;
    if (left > 0 && width >= 64) {
      const __m256i a = _mm256_and_si256(load(row + width - 64), load(kKeepLast + left));
      const __m256i b = _mm256_and_si256(load(row + width - 32), load(kKeepLast + left + 32));
      acc0 = _mm256_add_epi64(acc0, _mm256_sad_epu8(a, zero));
      acc1 = _mm256_add_epi64(acc1, _mm256_sad_epu8(b, zero));
    } else {
      for (; x < width; ++x) tail += row[x];
    }
  }
  alignas(32) std::uint64_t lanes[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), _mm256_add_epi64(acc0, acc1));
  return lanes[0] + lanes[1] + lanes[2] + lanes[3] + tail;
}

}  // namespace avx2
}  // namespace fastcorner_bench
