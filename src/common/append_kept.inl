// The survivors' listing of the default NMS rule: the pixels of `keep` (bit i for x + i,
// a 16-, 32- or 64-pixel step) appended with their threshold scores, in ascending x.
//
// Textually included INSIDE the anonymous namespace of each implementation of the rule
// (src/core/suppress.cpp, src/avx2/suppress_avx2.cpp, src/avx512/suppress_avx512.cpp), so
// every copy is compiled with that file's flags and has internal linkage (docs/STYLE.md,
// pitfall 1).
template <class Mask>
inline int append_kept(Mask keep, const std::uint8_t* cur, int x, int offset, std::int32_t* xs,
                       std::int32_t* scores, int n) {
  while (keep != 0) {
    const int c = x + __builtin_ctzll(keep);
    keep &= keep - 1;
    xs[n] = c;
    scores[n] = cur[c] - offset;
    ++n;
  }
  return n;
}
