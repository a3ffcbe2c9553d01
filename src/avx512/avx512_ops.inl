// The AVX-512BW operations the block algorithm (src/x86/segment_test_blocks.inl) is built
// from, shared by the avx512 and avx512-vbmi2 kernels. Textually included by each of them
// INSIDE its own `namespace fastcorner::<isa> { namespace {`, so each gets its own copy,
// compiled with its own flags and with internal linkage (docs/STYLE.md, pitfall 1).
//
// Mask registers make each stage's last test a compare into a mask, and stage 3's
// strengths one zero-masked subtract (kMaskCompares: segment_test_blocks.inl takes these
// paths instead of the saturating subtracts and tests of the kernels without masks).
struct Avx512Ops {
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
  static V bit_or(V a, V b) { return _mm512_or_si512(a, b); }
  static V bit_xor(V a, V b) { return _mm512_xor_si512(a, b); }
  static V at_least(V a, V b) { return _mm512_movm_epi8(_mm512_cmpge_epu8_mask(a, b)); }  // 0xff where a >= b
  // stage 1 beside the centre from aligned vectors; the shifts by 16 bytes before and after
  // a vector differ at 512 bits, so they do not roll from block to block (as in avx2)
  enum { kShiftedRows = 1, kRollingStraddle = 0, kPolarityAtCandidate = 0 };
  // The pixels dx away on the same row as the vector `at`, from the vectors before, at and
  // after it (valignq + vpalignr, both on port 5, instead of a split load).
  template <int dx>
  static V shifted(V before, V at, V after) {
    static_assert(dx != 0 && dx > -16 && dx < 16, "a shift inside one 16-byte lane");
    // (the zero-masked valignq with every lane kept: GCC 12 warns about the plain one's
    // undefined pass-through operand)
    if (dx > 0) return _mm512_alignr_epi8(_mm512_maskz_alignr_epi64(0xff, after, at, 2), at, dx > 0 ? dx : 1);
    return _mm512_alignr_epi8(at, _mm512_maskz_alignr_epi64(0xff, at, before, 6), dx < 0 ? 16 + dx : 1);
  }
  enum { kMaskCompares = 1 };
  enum { kThresholdLast = 0 };  // (cardinal_keys: unused, stage 1 compares into masks)
  // The lanes whose bright key is above p + t, and those whose dark key is below p - t: one
  // compare into a mask each, the last step of stages 1 and 2.
  static __mmask64 bright_beyond(V bright_key, V p, V tv) { return _mm512_cmpgt_epu8_mask(bright_key, adds(p, tv)); }
  static __mmask64 dark_beyond(V dark_key, V p, V tv) { return _mm512_cmplt_epu8_mask(dark_key, subs(p, tv)); }
  // Stage 1's last step straight into masks, one compare per polarity (two per polarity,
  // the second masked by the first, suited the Xeon's one 512-bit min/max port, and were
  // 3% slower on the Zen 5). The lanes of either polarity:
  static std::uint64_t lanes_beyond(V bright_key, V dark_key, V p, V tv) {
    return bright_beyond(bright_key, p, tv) | dark_beyond(dark_key, p, tv);
  }
  // count + (some lane of either polarity), from kortestq on the two masks instead of their
  // OR, a move out and a compare
  static long count_beyond(long count, V bright_key, V dark_key, V p, V tv) {
    const __mmask64 bright = bright_beyond(bright_key, p, tv), dark = dark_beyond(dark_key, p, tv);
    bool any;
    __asm__("kortestq %2, %1" : "=@ccnz"(any) : "k"(bright), "k"(dark));
    return count + any;
  }
  // Stage 2's last step the same way: 1 iff some lane's bright key is above p + t or its
  // dark key below p - t; not_dark is 0xff in the lanes that are not dark candidates.
  static unsigned either_beyond(V bright_key, V dark_key, V p, V tv, V& not_dark) {
    const __mmask64 dark = dark_beyond(dark_key, p, tv);
    not_dark = _mm512_movm_epi8(_knot_mask64(dark));
    return (bright_beyond(bright_key, p, tv) | dark) != 0 ? 1u : 0u;
  }
  // Stage 3's strengths: p - best where sat(p - t) > best (the corners), else 0.
  static V corner_strength(V own, V p, V best) {
    return _mm512_maskz_sub_epi8(_mm512_cmpgt_epu8_mask(own, best), p, best);
  }
  static std::uint64_t nonzero_lanes(V v) { return _mm512_test_epi8_mask(v, v); }
};
