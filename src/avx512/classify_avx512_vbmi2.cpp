// The AVX-512 VBMI2 kernel: 64 pixels per step with lane compaction, every pattern
// (src/x86/segment_test_blocks.inl holds the algorithm, classify_row_compacted the part
// that needs VBMI2's byte compress and expand; avx512_ops.inl and this file supply the
// operations).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"

#define FASTCORNER_X86_COMPACT_LANES 1

namespace fastcorner {
namespace avx512_vbmi2 {
namespace {

#include "avx512_ops.inl"

// Lane compaction on top: a bit per lane, the selected lanes packed to the bottom and back.
struct O : Avx512Ops {
  static V compress(std::uint64_t lanes, V v) { return _mm512_maskz_compress_epi8(lanes, v); }
  static V expand(std::uint64_t lanes, V v) { return _mm512_maskz_expand_epi8(lanes, v); }
  static int count(std::uint64_t lanes) { return static_cast<int>(_mm_popcnt_u64(lanes)); }
  static void store_lanes(std::uint8_t* p, std::uint64_t lanes, V v) { _mm512_mask_storeu_epi8(p, lanes, v); }
};

#include "../x86/segment_test_blocks.inl"

}  // namespace

void classify_band(const detail::BandJob& job) { classify_band_impl(job); }

}  // namespace avx512_vbmi2
}  // namespace fastcorner
