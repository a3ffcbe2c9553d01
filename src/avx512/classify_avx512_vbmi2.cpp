// The AVX-512 VBMI2 kernel: 64 pixels per step with lane compaction, every pattern
// (src/x86/segment_test_blocks.inl holds the algorithm, src/x86/compact_lanes.inl the row
// driver that needs VBMI2's byte compress and expand and VBMI's byte permute; avx512_ops.inl
// and this file supply the operations).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"
#include "../common/arc_walk.hpp"
#include "../core/narrow_band.hpp"

namespace fastcorner {
namespace avx512_vbmi2 {
namespace {

#include "avx512_ops.inl"

// Lane compaction on top: a bit per lane; the selected lanes packed into lines by byte
// permutes (VBMI) on the lane numbers a byte compress (VBMI2) lists, and expanded back.
struct O : Avx512Ops {
  // The block lane of each candidate j at lane (fill + j) % 64: compressed, then rotated.
  static V rotated_index(std::uint64_t lanes, int fill) {
    const V identity = _mm512_set_epi8(63, 62, 61, 60, 59, 58, 57, 56, 55, 54, 53, 52, 51, 50, 49, 48,
                                       47, 46, 45, 44, 43, 42, 41, 40, 39, 38, 37, 36, 35, 34, 33, 32,
                                       31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17, 16,
                                       15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
    const V packed = _mm512_maskz_compress_epi8(lanes, identity);
    const V back = _mm512_sub_epi8(identity, _mm512_set1_epi8(static_cast<char>(fill)));
    return _mm512_maskz_permutexvar_epi8(~std::uint64_t{0}, back, packed);  // indices mod 64
  }
  static V merge_lanes(V into, std::uint64_t where, V from, V v) {
    return _mm512_mask_permutexvar_epi8(into, where, from, v);
  }
  // byte i of a two-table permute's index: i + dx of before:at:after (dx < 0) or of at:after
  struct alignas(64) ShiftIndex {
    std::uint8_t byte[64];
    static constexpr ShiftIndex of(int dx) {
      ShiftIndex index{};
      for (int i = 0; i < 64; ++i) index.byte[i] = static_cast<std::uint8_t>((dx > 0 ? 0 : 64) + i + dx);
      return index;
    }
  };
  // Stage 1's pixels beside the centre as one two-table byte permute (VBMI) each, instead of
  // Avx512Ops' valignq and vpalignr: byte i of the result is byte i + dx of before:at:after
  // (kernel-ab 0.974 on the Zen 5, 0.95 to 0.98 at 1920x1080; the same in `avx512`, were it
  // to require VBMI, 0.986).
  template <int dx>
  static V shifted(V before, V at, V after) {
    static_assert(dx != 0 && dx > -64 && dx < 64, "a shift inside the vectors beside");
    static constexpr ShiftIndex kIndex = ShiftIndex::of(dx);
    const V index = _mm512_load_si512(kIndex.byte);
    return dx > 0 ? _mm512_permutex2var_epi8(at, index, after) : _mm512_permutex2var_epi8(before, index, at);
  }
  static V expand(std::uint64_t lanes, V v) { return _mm512_maskz_expand_epi8(lanes, v); }
  static int count(std::uint64_t lanes) { return static_cast<int>(_mm_popcnt_u64(lanes)); }
  static void store_lanes(std::uint8_t* p, std::uint64_t lanes, V v) { _mm512_mask_storeu_epi8(p, lanes, v); }
};

#define FASTCORNER_X86_INTERIOR_UNROLL 8  // segment_test_blocks.inl, for_each_cardinal_block
#include "../x86/segment_test_blocks.inl"
#include "../x86/compact_lanes.inl"
#include "../x86/band_entry.inl"

}  // namespace

// With clean upper halves on the way out, as every wide kernel (src/avx2/classify_avx2.cpp).
void classify_band(const detail::BandJob& job) {
  classify_band_impl(job);
  _mm256_zeroupper();
}

}  // namespace avx512_vbmi2
}  // namespace fastcorner
