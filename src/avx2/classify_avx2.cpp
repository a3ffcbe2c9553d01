// The AVX2 kernel: 32 pixels per step, every pattern (src/x86/segment_test_blocks.inl
// holds the algorithm; this file supplies the AVX2 operations it is built from).
//
// "Any lane non-zero" is one vptest; "keep lanes where m != 0" a compare with zero and an
// andnot (AVX2 has no unsigned byte compare and no mask registers).
#define FASTCORNER_X86_INTERIOR_UNROLL 8  // segment_test_blocks.inl, for_each_cardinal_block
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"
#include "../common/arc_walk.hpp"
#include "../core/narrow_band.hpp"

namespace fastcorner {
namespace avx2 {
namespace {

struct O {
  using V = __m256i;
  enum { kLanes = 32, kMaskCompares = 0 };  // no mask registers
  enum { kThresholdLast = 1 };  // stage 1's threshold after the differences (cardinal_keys)
  static V load(const std::uint8_t* p) { return _mm256_loadu_si256(reinterpret_cast<const V*>(p)); }
  static void store(std::uint8_t* p, V v) { _mm256_storeu_si256(reinterpret_cast<V*>(p), v); }
  static V zero() { return _mm256_setzero_si256(); }
  static V set1(int v) { return _mm256_set1_epi8(static_cast<char>(v)); }
  static V adds(V a, V b) { return _mm256_adds_epu8(a, b); }
  static V sub(V a, V b) { return _mm256_sub_epi8(a, b); }  // wrapping
  static V subs(V a, V b) { return _mm256_subs_epu8(a, b); }
  static V min(V a, V b) { return _mm256_min_epu8(a, b); }
  static V max(V a, V b) { return _mm256_max_epu8(a, b); }
  static V bit_or(V a, V b) { return _mm256_or_si256(a, b); }
  static V bit_xor(V a, V b) { return _mm256_xor_si256(a, b); }
  static V zero_lanes(V v) { return _mm256_cmpeq_epi8(v, _mm256_setzero_si256()); }  // 0xff where 0
  static bool any(V v) { return !_mm256_testz_si256(v, v); }
  static V keep_nonzero(V m, V v) {
    return _mm256_andnot_si256(_mm256_cmpeq_epi8(m, _mm256_setzero_si256()), v);
  }
  // The pixels dx away on the same row as the vector `at`, from the vectors before, at and
  // after it (vperm2i128 + vpalignr, off ports 0 and 1, instead of a load that may split).
  // `straddle(a, b)` is the vector half a vector on from a (a's high lane, b's low one); a
  // shift right needs the one after `at`, a shift left the one before it, and in the
  // interior of a row that is the previous block's one after (kRollingStraddle: one
  // vperm2i128 a block instead of two; for_each_cardinal_block).
  enum { kShiftedRows = 1, kRollingStraddle = 1 };
  enum { kPolarityAtCandidate = 1 };  // stage 2's polarity at the candidate's index (run_stage_lists)
  static V straddle(V a, V b) { return _mm256_permute2x128_si256(a, b, 0x21); }
  template <int dx>
  static V shifted_by(V straddle_before, V at, V straddle_after) {
    static_assert(dx != 0 && dx > -16 && dx < 16, "a shift inside one 16-byte lane");
    if (dx > 0) return _mm256_alignr_epi8(straddle_after, at, dx > 0 ? dx : 1);
    return _mm256_alignr_epi8(at, straddle_before, dx < 0 ? 16 + dx : 1);
  }
  template <int dx>
  static V shifted(V before, V at, V after) {
    return dx > 0 ? shifted_by<dx>(at, at, straddle(at, after))
                  : shifted_by<dx>(straddle(before, at), at, at);
  }
  // count + (v != 0) in two instructions: vptest against zero (a register the caller keeps)
  // sets the carry iff v is zero, and sbb adds 1 - carry. (From the intrinsics GCC makes a
  // zeroing, a setne and an add; stage 1 runs one per block, in a loop of about 27
  // instructions.)
  static long count_nonzero(long count, V v, V zero) {
    __asm__("vptest %1, %2\n\tsbb $-1, %0" : "+r"(count) : "x"(v), "x"(zero) : "cc");
    return count;
  }
  static std::uint64_t nonzero_lanes(V v) {  // bit i: lane i is non-zero
    return ~static_cast<std::uint32_t>(_mm256_movemask_epi8(zero_lanes(v))) & 0xffffffffu;
  }
};

#include "../x86/segment_test_blocks.inl"
#include "../x86/stage_lists.inl"
#include "../x86/band_entry.inl"

}  // namespace

// Leaves with the upper halves of the vector registers clean whatever the compiler did
// inside, as every wide kernel does: GCC 12 once put no VZEROUPPER on the way out of
// avx512-vbmi2, and the detector's baseline (SSE) code after it ran slower
// (docs/kernels-x86-log.md, seventh session). scripts/check-disasm.sh checks every wide
// kernel's entry for it.
void classify_band(const detail::BandJob& job) {
  classify_band_impl(job);
  _mm256_zeroupper();
}

}  // namespace avx2
}  // namespace fastcorner
