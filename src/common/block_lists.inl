// The row driver of the NEON, xsimd and Highway kernels: the three stages of a row over
// branch-free lists of blocks. (The hand-written x86 kernels have their own, with an aligned
// grid for stage 1 and pieces for stages 2 and 3: src/x86/segment_test_blocks.inl.)
//
// Textually included by each kernel INSIDE its own namespace (an anonymous one, or Highway's
// per-target HWY_NAMESPACE), after it has defined, for its own vectors,
//   cardinal_test<N, n>(w, x, t) -> bool                 stage 1
//   opposite_pairs_test<N, n>(w, x, t, bright, dark)     stage 2, per polarity
//   polarity_block<N, n, bright>(w, x, t, out + x)       stage 3: stores (bright) or keeps
//                                                        the larger (dark) exact strength
// so every copy is compiled with that kernel's flags and has internal linkage (docs/STYLE.md,
// pitfall 1). No include guard: Highway compiles its file once per target.
//
// The row is processed in chunks of blocks, so that no branch depends on the pixels: each
// stage writes every block's index to the next stage's list and advances the count by its
// result. On photographs 20 to 80% of blocks pass stage 1, in no pattern a branch predictor
// could follow, and a mispredicted branch per block cost as much as the test itself.
//
// Blocks are at x_begin, x_begin + lanes, ..., and the last one at `last` = x_end - lanes,
// shifted back to end exactly at x_end (it recomputes a few pixels and never reads outside
// the view). The caller has zeroed [x_begin, x_end) of the row: blocks no stage-3 list
// holds stay 0. Overlapping blocks write identical values, so the order of their stores
// does not matter: after the bright list every pixel holds its bright strength (0 where no
// lane of its block passed), after the dark list the larger of the two.
enum { kChunkBlocks = 128 };

template <int N, int n, class Window, class Threshold>
inline __attribute__((always_inline)) void run_block_lists(const Window& w, int x_begin,
                                                           int last, int lanes,
                                                           const Threshold& t,
                                                           std::uint8_t* out) {
  int candidate_at[kChunkBlocks + 1], bright_at[kChunkBlocks + 1], dark_at[kChunkBlocks + 1];
  for (int chunk = x_begin;; chunk += kChunkBlocks * lanes) {
    // Stage 1 over the chunk's whole blocks, then the shifted last block in the final chunk.
    const bool final_chunk = last - chunk <= kChunkBlocks * lanes;
    const int chunk_end = final_chunk ? last : chunk + kChunkBlocks * lanes;
    int candidates = 0;
    for (int x = chunk; x < chunk_end; x += lanes) {
      const bool pass = cardinal_test<N, n>(w, x, t);
      candidate_at[candidates] = x;
      candidates += pass;
    }
    if (final_chunk) {
      const bool pass = cardinal_test<N, n>(w, last, t);
      candidate_at[candidates] = last;
      candidates += pass;
    }
    int brights = 0, darks = 0;
    for (int i = 0; i < candidates; ++i) {
      const int at = candidate_at[i];
      bool bright, dark;
      opposite_pairs_test<N, n>(w, at, t, bright, dark);
      bright_at[brights] = at;
      dark_at[darks] = at;
      brights += bright;
      darks += dark;
    }
    for (int i = 0; i < brights; ++i)
      polarity_block<N, n, true>(w, bright_at[i], t, out + bright_at[i]);
    for (int i = 0; i < darks; ++i)
      polarity_block<N, n, false>(w, dark_at[i], t, out + dark_at[i]);
    if (final_chunk) break;
  }
}
