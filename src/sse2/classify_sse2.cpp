// The SSE2 kernel: 16 pixels per step, every pattern (src/x86/segment_test_blocks.inl
// holds the algorithm; this file supplies the SSE2 operations it is built from).
//
// SSE2 has no unsigned byte compare, so "any lane non-zero" is a compare with zero and a
// movemask, and "keep lanes where m != 0" an andnot with that compare.
#include <emmintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"
#include "../common/arc_walk.hpp"
#include "../core/narrow_band.hpp"

namespace fastcorner {
namespace sse2 {
namespace {

struct O {
  using V = __m128i;
  enum { kLanes = 16 };
  enum { kMaskCompares = 0 };        // no mask registers
  // SSE2 has no byte-wise alignr: stage 1 loads x - 3 and x + 3 (shifted is never called).
  enum { kShiftedRows = 0, kRollingStraddle = 0, kPolarityAtCandidate = 0 };
  enum { kThresholdLast = 0 };  // stage 1 against p + t and p - t (cardinal_keys)
  template <int dx>
  static V shifted(V, V at, V) { return at; }
  static V load(const std::uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const V*>(p)); }
  static void store(std::uint8_t* p, V v) { _mm_storeu_si128(reinterpret_cast<V*>(p), v); }
  static V zero() { return _mm_setzero_si128(); }
  static V set1(int v) { return _mm_set1_epi8(static_cast<char>(v)); }
  static V adds(V a, V b) { return _mm_adds_epu8(a, b); }
  static V sub(V a, V b) { return _mm_sub_epi8(a, b); }  // wrapping
  static V subs(V a, V b) { return _mm_subs_epu8(a, b); }
  static V min(V a, V b) { return _mm_min_epu8(a, b); }
  static V max(V a, V b) { return _mm_max_epu8(a, b); }
  static V bit_or(V a, V b) { return _mm_or_si128(a, b); }
  static V bit_xor(V a, V b) { return _mm_xor_si128(a, b); }
  static V zero_lanes(V v) { return _mm_cmpeq_epi8(v, _mm_setzero_si128()); }  // 0xff where 0
  static bool any(V v) { return _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128())) != 0xffff; }
  static V keep_nonzero(V m, V v) { return _mm_andnot_si128(_mm_cmpeq_epi8(m, _mm_setzero_si128()), v); }
  static long count_nonzero(long count, V v, V) { return count + (any(v) ? 1 : 0); }  // stage 1
  static std::uint64_t nonzero_lanes(V v) {  // bit i: lane i is non-zero
    return ~static_cast<unsigned>(_mm_movemask_epi8(zero_lanes(v))) & 0xffffu;
  }
};

#define FASTCORNER_X86_INTERIOR_UNROLL 8  // segment_test_blocks.inl, for_each_cardinal_block
#include "../x86/segment_test_blocks.inl"
#include "../x86/stage_lists.inl"
#include "../x86/band_entry.inl"

}  // namespace

void classify_band(const detail::BandJob& job) { classify_band_impl(job); }

}  // namespace sse2
}  // namespace fastcorner
