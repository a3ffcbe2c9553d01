// The floor's baseline reader (SSE2 on x86-64, plain C++ elsewhere) and the run-time choice
// of the AVX2 one (memory_floor_avx2.cpp).
#include "memory_floor.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fastcorner_bench {

alignas(64) const std::uint8_t kKeepLast[128] = {
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};

namespace {

std::uint64_t sum_pixels_baseline(const std::uint8_t* data, int width, int height,
                                  std::ptrdiff_t stride) {
  std::uint64_t total = 0;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  __m128i acc = _mm_setzero_si128();
#endif
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = data + y * stride;
    int x = 0;
#if defined(__SSE2__)
    for (; x + 16 <= width; x += 16)
      acc = _mm_add_epi64(acc, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x)), zero));
    // the last width % 16 bytes from one load that ends at the row's end, the bytes already
    // counted masked out (as in the AVX2 reader)
    if (width - x > 0 && width >= 16) {
      const __m128i last = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + width - 16));
      const __m128i keep = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kKeepLast + 48 + (width - x)));
      acc = _mm_add_epi64(acc, _mm_sad_epu8(_mm_and_si128(last, keep), zero));
      x = width;
    }
#endif
    for (; x < width; ++x) total += row[x];
  }
#if defined(__SSE2__)
  alignas(16) std::uint64_t lanes[2];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), acc);
  total += lanes[0] + lanes[1];
#endif
  return total;
}

bool use_avx2() {
#if defined(FASTCORNER_BENCH_AVX2_FLOOR)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace

std::uint64_t sum_pixels(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride) {
#if defined(FASTCORNER_BENCH_AVX2_FLOOR)
  if (use_avx2()) return avx2::sum_pixels(data, width, height, stride);
#endif
  return sum_pixels_baseline(data, width, height, stride);
}

const char* floor_reader_name() {
  if (use_avx2()) return "avx2";
#if defined(__SSE2__)
  return "sse2";
#else
  return "scalar";
#endif
}

}  // namespace fastcorner_bench
