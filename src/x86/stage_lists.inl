// The row driver of the sse2, avx2 and avx512 kernels: each row of the band in chunks of
// blocks through the three stages of src/x86/segment_test_blocks.inl over branch-free lists,
// and classify_rows, the band. (avx512-vbmi2 compacts lanes instead: compact_lanes.inl.)
// Textually included by an ISA file INSIDE its own `namespace fastcorner::<isa> { namespace
// { ... } }`, after src/x86/segment_test_blocks.inl (docs/STYLE.md, pitfall 1).

// The row driver: the three stages over branch-free lists, a chunk of blocks at a time.
// Each stage writes every entry's x to the next stage's list and advances the count by its
// result, so no branch depends on the pixels: on photographs 20 to 80% of blocks pass
// stage 1, in no pattern a predictor could follow, and a mispredicted branch per block cost
// as much as the test itself (src/common/block_lists.inl is the same driver for the kernels
// without an aligned grid).
//
// Every stage runs on whole blocks of W pixels: stage 1 on the grid from block_grid, a first
// block at x_begin when the grid starts later, and the last block shifted back to end
// exactly at x_end (it recomputes a few pixels and never reads outside the view; where it
// overlaps another block it writes identical values, a pixel's polarity being its own).
// Stages 2 and 3 on the blocks listed. (Half-vector pieces from two places of a row, for
// blocks that pass by a few lanes of one half, were slower: docs/kernels-x86.md.)
//
// Stage 1 zeroes each block of the output as it tests it (in the same loop, where the
// store costs no ALU port; a separate pass was a memset call per row, 6% of the avx2
// kernel's time), except in SSE2, whose 16-byte stores are four per 64 bytes of memset
// (1.5% slower in the loop; classify_row zeroes the row first there): blocks no stage-3
// list holds stay 0.
// A chunk is 64 blocks (a 1920-pixel row of AVX2 blocks in one chunk; as fast as 128, and
// half the stack: the lanes' polarities of stage 2 take W bytes per block). Chunks shared by
// several rows were no faster.
enum { kChunkBlocks = 64 };
constexpr bool kZeroInStage1 = O::kLanes >= 32;

// O::count_nonzero (count + (keys != 0): stage 1's count in the kernels without mask
// registers), through a dependent name, so that the kernels with masks, which count their
// mask's bit instead and have no such operation, still compile the branch they discard.
template <class Ops = O>
__attribute__((always_inline)) inline long count_nonzero(long count, typename Ops::V keys,
                                                         typename Ops::V zero) {
  return Ops::count_nonzero(count, keys, zero);
}

template <int N, int n>
__attribute__((always_inline)) inline void run_stage_lists(const RowWindow<N>& w, int x_begin,
                                                           int last, typename O::V tv,
                                                           std::uint8_t* out, std::uint64_t* marks) {
  using V = typename O::V;
  constexpr int W = O::kLanes;
  // the grid's blocks, the first and the last, and one past them (a block not listed still
  // writes its entry there)
  constexpr int kCap = kChunkBlocks + 3;
  int candidate_at[kCap], strong_at[kCap];
  alignas(64) std::uint8_t not_dark[kCap * W];
  const int grid = block_grid<N>(w, x_begin, last);
  for (int chunk = grid;; chunk += kChunkBlocks * W) {
    const bool final_chunk = last - chunk <= kChunkBlocks * W;
    const int chunk_end = final_chunk ? last : chunk + kChunkBlocks * W;
    // Stage 1 lists the blocks that hold a candidate, in a 64-bit count that indexes the
    // list without a sign extension. Without mask registers the count is
    // O::count_nonzero (two instructions in AVX2), and the entry's store is tied to the test
    // through the count (after_test), so that GCC needs no copy of x.
    long listed = 0;
    // one zero register for the stores and the count (GCC made the constant again with a
    // vpxor at each use)
    const V zero = in_register(O::zero());
    auto list_block = [&](int x, V p, V a, V b, V c, V d) __attribute__((always_inline)) {
      if constexpr (kZeroInStage1) O::store(out + x, zero);  // before stage 3 writes here
      if constexpr (!O::kMaskCompares) {
        const V keys = cardinal_keys<N, n>(p, a, b, c, d, tv);
        listed = after_test(listed, keys);
        candidate_at[listed] = x;
        listed = count_nonzero(listed, keys, zero);
      } else {
        candidate_at[listed] = x;
        listed = count_beyond<N, n>(listed, p, a, b, c, d, tv);
      }
    };
    auto list_block_at = [&](int x) __attribute__((always_inline)) {
      V p, a, b, c, d;
      cardinal_inputs<N>(w, x, p, a, b, c, d);
      list_block(x, p, a, b, c, d);
    };
    if (chunk == grid && grid != x_begin) list_block_at(x_begin);  // the pixels before the grid
    for_each_cardinal_block<N>(w, chunk, chunk_end, list_block);
    if (final_chunk) list_block_at(last);
    const int candidates = static_cast<int>(listed);
    // Stage 2 lists the blocks with a candidate of either polarity, each with its lanes'
    // polarity (not_dark, stored where its entry is, before the count moves past it). Without
    // mask registers the entry is tied to the test as in stage 1: GCC otherwise issued its
    // store first in the block, and avx2 took 1.13 of the time; with masks the tie cost more
    // than it saved. With O::kPolarityAtCandidate (avx2 only: faster there, slower in the
    // others) the polarity goes where the candidate's own entry is, an address known before
    // the test, and the stage-2 entry is the candidate's index.
    int strong = 0;
    for (int i = 0; i < candidates; ++i) {
      const int x = candidate_at[i];
      V polarity;
      const unsigned either = opposite_pairs_candidates<N, n>(w, x, tv, polarity);
      const int entry = O::kPolarityAtCandidate ? i : x;
      if constexpr (O::kMaskCompares)
        strong_at[strong] = entry;
      else
        strong_at[strong] = after_test(entry, either);
      O::store(not_dark + W * (O::kPolarityAtCandidate ? i : strong), polarity);
      strong += either;
    }
    MarkWriter marker;
    for (int i = 0; i < strong; ++i) {
      const int at = O::kPolarityAtCandidate ? strong_at[i] : i;
      const int x = O::kPolarityAtCandidate ? candidate_at[at] : strong_at[i];
      const V strength = lane_polarity_strength<N, n>(w, x, tv, O::load(not_dark + W * at));
      O::store(out + x, strength);
      if (marks != nullptr) marker.add(marks, x, O::nonzero_lanes(strength));
    }
    marker.flush();
    if (final_chunk) break;
  }
}

// One row: zeroed (unless stage 1 does it), then the three stages over lists.
template <int N, int n>
__attribute__((always_inline)) inline void classify_row(const RowWindow<N>& w, int x_begin,
                                                        int x_end, typename O::V tv,
                                                        std::uint8_t* out, std::uint64_t* marks) {
  constexpr int W = O::kLanes;
  const int last = x_end - W;  // x_end - x_begin >= W
  if constexpr (!kZeroInStage1) {
    for (int x = x_begin; x < last; x += W) O::store(out + x, O::zero());
    O::store(out + last, O::zero());
  }
  run_stage_lists<N, n>(w, x_begin, last, tv, out, marks);
}

// Rows [y_begin, y_end) of the band. Full blocks from the left; the last block of a row is
// shifted back to end exactly at width - radius (it recomputes a few pixels, and never
// reads outside the view). Rows are at least one block wide (classify_band_impl).
template <int N, int n>
void classify_rows(const detail::BandJob& job) {
  constexpr int W = O::kLanes;
  constexpr int R = Circle<N>::kRadius;
  const int t = job.t_strict;
  const typename O::V tv = O::set1(t);
  const std::uint8_t* const image = job.image;
  const std::ptrdiff_t stride = job.stride, out_stride = job.strength_stride;
  std::uint8_t* const strength = job.strength;
  const int x_begin = job.radius, x_end = job.width - job.radius;
  const int y_begin = job.y_begin, y_end = job.y_end;
  for (int y = y_begin; y < y_end; ++y) {
    RowWindow<N> w;
    for (int dy = -R; dy <= R; ++dy) w.row[dy + R] = image + (y + dy) * stride;
    w.shifted_end = job.width - 2 * W;
    w.ahead = prefetch_row(job, y);
    std::uint8_t* out = strength + (y - y_begin) * out_stride;
    classify_row<N, n>(w, x_begin, x_end, tv, out, row_marks(job, y));
  }
}
