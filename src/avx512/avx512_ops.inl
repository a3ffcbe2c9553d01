// The AVX-512BW operations the block algorithm (src/x86/segment_test_blocks.inl) is built
// from, shared by the avx512 and avx512-vbmi2 kernels. Textually included by each of them
// INSIDE its own `namespace fastcorner::<isa> { namespace {`, so each gets its own copy,
// compiled with its own flags and with internal linkage (docs/STYLE.md, pitfall 1).
//
// Mask registers make "any lane non-zero" one vptestmb and "keep lanes where m != 0" one
// zero-masked move.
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
  static bool any(V v) { return _mm512_test_epi8_mask(v, v) != 0; }
  static V keep_nonzero(V m, V v) { return _mm512_maskz_mov_epi8(_mm512_test_epi8_mask(m, m), v); }
};
