// The memory floor: the time to read a frame once, as fast as this CPU can stream it. Every
// detector must at least read every pixel, so "x floor" says how far a detector is from the
// cheapest possible pass over the same bytes.
#ifndef FASTCORNER_BENCH_MEMORY_FLOOR_HPP
#define FASTCORNER_BENCH_MEMORY_FLOOR_HPP

#include <cstddef>
#include <cstdint>

namespace fastcorner_bench {

// Sum of every pixel of the view (a result the compiler cannot drop), read with the widest
// vector loads available (AVX2 when the CPU has it, else SSE2 or plain C++).
std::uint64_t sum_pixels(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride);
const char* floor_reader_name();

// 64 zero bytes, then 64 0xff: the n bytes from offset 64 - n + t are a mask that keeps the
// last t of n bytes (t <= n <= 64). The readers count a row's last width % n bytes with one
// load of n bytes that ends at the row's end, the bytes already counted masked out.
extern const std::uint8_t kKeepLast[128];

namespace avx2 {
std::uint64_t sum_pixels(const std::uint8_t* data, int width, int height, std::ptrdiff_t stride);
}

}  // namespace fastcorner_bench

#endif
