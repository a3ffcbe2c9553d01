// The AVX-512BW kernel: 64 pixels per step, every pattern (src/x86/segment_test_blocks.inl
// holds the algorithm; avx512_ops.inl the AVX-512BW operations it is built from).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"
#include "../common/arc_walk.hpp"
#include "../core/narrow_band.hpp"

namespace fastcorner {
namespace avx512 {
namespace {

#include "avx512_ops.inl"

struct O : Avx512Ops {};

#define FASTCORNER_X86_INTERIOR_UNROLL 8  // segment_test_blocks.inl, for_each_cardinal_block
#include "../x86/segment_test_blocks.inl"
#include "../x86/stage_lists.inl"
#include "../x86/band_entry.inl"

}  // namespace

// With clean upper halves on the way out, as every wide kernel (src/avx2/classify_avx2.cpp).
void classify_band(const detail::BandJob& job) {
  classify_band_impl(job);
  _mm256_zeroupper();
}

}  // namespace avx512
}  // namespace fastcorner
