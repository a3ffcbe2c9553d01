// The row driver of the NEON, xsimd and Highway kernels: the three stages of a row over
// branch-free lists of blocks. (The hand-written x86 kernels have their own, with an aligned
// grid for stage 1: src/x86/segment_test_blocks.inl.)
//
// Textually included by each kernel INSIDE its own namespace (an anonymous one, or Highway's
// per-target HWY_NAMESPACE), after it has defined a row window (its `ahead`, set from
// prefetch_row(), is what stage 1 prefetches) and, for its own vectors,
//   cardinal_test<N, n>(w, x, t) -> bool                 stage 1
//   opposite_pairs_test<N, n>(w, x, t, not_dark) -> bool stage 2: a candidate of either
//                                                        polarity? not_dark gets the block's
//                                                        lanes, 0xff where not a dark one
//   lane_polarity_block<N, n>(w, x, t, not_dark, out + x) stage 3: stores the exact strength,
//                                                        each lane in its polarity, and
//                                                        returns the lanes it stored non-zero
//                                                        (bit i for lane i)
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
// does not matter.
//
// Stage 2's two conditions exclude each other (no lane is a candidate of both polarities),
// so stage 3 runs once per block that has a candidate of either, each lane in its own
// polarity (the x86 kernels' lane_polarity_strength, src/x86/segment_test_blocks.inl, says
// how), instead of once per polarity and block. Where the job asks for marks (`marks` not
// nullptr), stage 3 marks the steps its non-zero strengths fall in (mark_steps.inl).
#include "mark_steps.inl"
#include "prefetch_row.inl"

enum { kChunkBlocks = 128 };

template <int N, int n, int kMaxLanes, class Window, class Threshold>
inline __attribute__((always_inline)) void run_block_lists(const Window& w, int x_begin,
                                                           int last, int lanes,
                                                           const Threshold& t,
                                                           std::uint8_t* out,
                                                           std::uint64_t* marks) {
  int candidate_at[kChunkBlocks + 1], strong_at[kChunkBlocks + 1];
  alignas(64) std::uint8_t not_dark[(kChunkBlocks + 1) * kMaxLanes];
  for (int chunk = x_begin;; chunk += kChunkBlocks * lanes) {
    // Stage 1 over the chunk's whole blocks, then the shifted last block in the final chunk.
    const bool final_chunk = last - chunk <= kChunkBlocks * lanes;
    const int chunk_end = final_chunk ? last : chunk + kChunkBlocks * lanes;
    int candidates = 0;
    // unrolled eight times as in the hand-written x86 kernels (1 to 9% faster)
#pragma GCC unroll 8
    for (int x = chunk; x < chunk_end; x += lanes) {
      __builtin_prefetch(w.ahead + x);
      const bool pass = cardinal_test<N, n>(w, x, t);
      candidate_at[candidates] = x;
      candidates += pass;
    }
    if (final_chunk) {
      const bool pass = cardinal_test<N, n>(w, last, t);
      candidate_at[candidates] = last;
      candidates += pass;
    }
    int strong = 0;
    for (int i = 0; i < candidates; ++i) {
      const int at = candidate_at[i];
      const bool either = opposite_pairs_test<N, n>(w, at, t, not_dark + strong * lanes);
      strong_at[strong] = at;
      strong += either;
    }
    MarkWriter marker;
    for (int i = 0; i < strong; ++i) {
      const std::uint64_t nonzero =
          lane_polarity_block<N, n>(w, strong_at[i], t, not_dark + i * lanes, out + strong_at[i]);
      if (marks != nullptr) marker.add(marks, strong_at[i], nonzero);
    }
    marker.flush();
    if (final_chunk) break;
  }
}
