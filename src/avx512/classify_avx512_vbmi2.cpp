// The AVX-512 VBMI2 kernel: 64 pixels per step with lane compaction, every pattern
// (src/x86/segment_test_blocks.inl holds the algorithm, classify_row_compacted the part
// that needs VBMI2's byte compress and expand; this file supplies the operations).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"

#define FASTCORNER_X86_COMPACT_LANES 1

namespace fastcorner {
namespace avx512_vbmi2 {
namespace {

struct O {
  using V = __m512i;
  enum { kLanes = 64 };
  static V load(const std::uint8_t* p) { return _mm512_loadu_si512(p); }
  static void store(std::uint8_t* p, V v) { _mm512_storeu_si512(p, v); }
  static V zero() { return _mm512_setzero_si512(); }
  static V set1(int v) { return _mm512_set1_epi8(static_cast<char>(v)); }
  static V adds(V a, V b) { return _mm512_adds_epu8(a, b); }
  static V subs(V a, V b) { return _mm512_subs_epu8(a, b); }
  static V min(V a, V b) { return _mm512_min_epu8(a, b); }
  static V max(V a, V b) { return _mm512_max_epu8(a, b); }
  static bool any(V v) { return _mm512_test_epi8_mask(v, v) != 0; }
  static V keep_nonzero(V m, V v) { return _mm512_maskz_mov_epi8(_mm512_test_epi8_mask(m, m), v); }
  // Lane compaction: a bit per lane, the selected lanes packed to the bottom and back.
  static std::uint64_t nonzero_lanes(V v) { return _mm512_test_epi8_mask(v, v); }
  static V compress(std::uint64_t lanes, V v) { return _mm512_maskz_compress_epi8(lanes, v); }
  static V expand(std::uint64_t lanes, V v) { return _mm512_maskz_expand_epi8(lanes, v); }
  static int count(std::uint64_t lanes) { return static_cast<int>(_mm_popcnt_u64(lanes)); }
};

#include "../x86/segment_test_blocks.inl"

}  // namespace

void classify_band(const detail::BandJob& job) { classify_band_impl(job); }

}  // namespace avx512_vbmi2
}  // namespace fastcorner
