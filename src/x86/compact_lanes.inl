// The row driver of the avx512-vbmi2 kernel: stage 1 of src/x86/segment_test_blocks.inl,
// then the candidate lanes compacted 64 to a line and tested from registers, and
// classify_rows, the band. (The other x86 kernels: stage_lists.inl.)
// Textually included by an ISA file INSIDE its own `namespace fastcorner::<isa> { namespace
// { ... } }`, after src/x86/segment_test_blocks.inl (docs/STYLE.md, pitfall 1).

// Lane compaction (AVX-512 VBMI2: byte compress and expand). On photographs a 64-pixel
// block almost always holds some pixel that passes stage 1 (60 to 97% of blocks) while only
// 4 to 23% of the pixels do, so an exact test per block spends most of its work on lanes
// that cannot be corners. Here, per chunk of blocks:
//   A. stage 1 per block gives the mask of candidate lanes; blocks with any are listed;
//   B. the centre and ring pixels of the candidates are packed 64 to a line: one byte
//      compress per block packs the candidates' lane numbers, and one masked byte permute
//      (vpermb, one uop) per vector merges the candidates into the line being filled, held
//      in registers; the candidates that do not fit start the next line. (A compress per
//      vector costs two cycles, and a store at the candidate count splits a cache line:
//      kernel-ab 0.92 of that.)
//   C. a full line goes through the exact strength, each lane in its own polarity, from the
//      registers, and only its 64 strengths are stored; the last, partial line of the chunk
//      likewise. (Staging the lines in memory for a pass per chunk of 16 blocks, as before,
//      cost a partial step per kilobyte of row and 17 stores and loads per line: 0.82.)
//   D. each listed block's strengths are expanded back to its candidate lanes (the others
//      keep the zeroes of stage A).
// Lanes past the last candidate of the partial line hold stale bytes; their results are
// never expanded. The one branch that depends on the pixels is "the line is full", once per
// 64 candidates. Stage A zeroes each block it tests, before D expands into it.
//
// A chunk takes the blocks of as many rows of the band as fit in it (a 512-pixel row lists
// at most 10, a 1920-pixel row 32), so narrow rows share their lines: the partial line and
// the loops' exits are paid once per chunk, not once per row (skipping the partial line's
// test altogether took 13 to 20% off the kernel at the photographs' own size). The band's
// rows share one stride, so a block is an offset from the window of the chunk's first row.
//
// Stage 1 takes the centre row from aligned vectors where it can: an unaligned 64-byte load
// always splits a cache line, and split loads bound the cardinal test. So the blocks sit on
// a grid where the centre row is 64-byte aligned, and the pixels beside the centre are
// shifted out of the vectors before, at and after it (O::shifted). A first block at x_begin
// covers the pixels before the grid and the shifted-back last block those after it; each
// owns only the lanes no grid block covers (its region), so no pixel is tested twice.
enum { kCompactBlocks = 64 };  // blocks per chunk (a row wider than that is cut)
// The lines of a chunk hold fewer than kCompactBlocks * W candidates; a strength line store
// or a load for the expansion may reach W bytes past the last one.
enum { kStage = kCompactBlocks * O::kLanes + O::kLanes };

template <int N>
struct CompactChunk {
  RowWindow<N> base;  // the window of the chunk's first row
  int blocks;         // listed so far
  std::ptrdiff_t at[kCompactBlocks];  // a block's centres: base.row[kRadius] + at
  std::uint8_t* out[kCompactBlocks];  // its strengths
  std::uint64_t lanes[kCompactBlocks];  // its candidate lanes, among those it owns
};

// Vector k of the block at offset `at` from the window: ring pixel k for k < N, the centre
// for k = N.
template <int N, int k>
__attribute__((always_inline)) inline typename O::V staged_input(const RowWindow<N>& w, std::ptrdiff_t at) {
  constexpr int R = Circle<N>::kRadius;
  if constexpr (k == N) return O::load(w.row[R] + at);
  else return O::load(w.row[Circle<N>::dy[k] + R] + at + Circle<N>::dx[k]);
}
// Merges the block's candidates into the lines being filled (lanes from `fill` on), through
// the rotated index `from` (lane (fill + j) % W: the block lane of candidate j).
template <int N, int... k>
__attribute__((always_inline)) inline void merge_all(const RowWindow<N>& w, std::ptrdiff_t at,
                                                     typename O::V from, std::uint64_t from_fill,
                                                     typename O::V* line, std::integer_sequence<int, k...>) {
  ((line[k] = O::merge_lanes(line[k], from_fill, from, staged_input<N, k>(w, at))), ...);
}
// The candidates that did not fit: they start the next lines (lanes 0 .. fill - W), merged
// into every lane so that each line stays in its register on both paths. The block's
// vectors are loaded again, through laundered pointers, so that the compiler does not keep
// the 17 from the merge alive, spilled, for this rare path.
template <int N>
__attribute__((always_inline)) inline void overflow_all(const RowWindow<N>& w, std::ptrdiff_t at,
                                                        typename O::V from, typename O::V* line) {
  RowWindow<N> again = w;
  for (int r = 0; r < 2 * Circle<N>::kRadius + 1; ++r) __asm__("" : "+r"(again.row[r]));
  merge_all<N>(again, at, from, ~std::uint64_t{0}, line, std::make_integer_sequence<int, N + 1>());
}

// Stage 1 of one block (the first and the last of a row) as a mask of candidate lanes.
template <int N, int n>
__attribute__((always_inline)) inline std::uint64_t cardinal_lanes(const RowWindow<N>& w, int x,
                                                                   typename O::V tv) {
  typename O::V p, a, b, c, d;
  cardinal_inputs<N>(w, x, p, a, b, c, d);
  return cardinal_lanes<N, n>(p, a, b, c, d, tv);
}

// B, C and D over the chunk's listed blocks; the chunk is empty afterwards.
template <int N, int n>
__attribute__((noinline)) void test_chunk(CompactChunk<N>& c, typename O::V tv) {
  using V = typename O::V;
  constexpr int W = O::kLanes;
  alignas(64) std::uint8_t strength[kStage];
  // B and C. the candidates, W to a line, the lines being filled held in registers; a full
  // line goes through the exact test at once, and only its strengths are stored
  // (every loop over the lines unrolled: one that is not keeps them in memory)
  // Each lane is tested in one polarity only: a bright corner has a bright pixel in every
  // opposite pair and a dark one a pair of two dark pixels (stage 2 of run_stage_lists), so
  // where min over k of max(x_k, x_k+N/2) >= p - t a lane cannot be dark, and below it not
  // bright (strength_in_own_polarity): N - 1 min/max for the polarity instead of a second
  // arc reduction, on port 0, the only one for 512-bit min/max.
  auto line_strength = [&](const V* line) __attribute__((always_inline)) {
    constexpr int H = N / 2;
    const V p = line[N];
    V min_p = O::max(line[0], line[H]);
    for (int k = 1; k < H; ++k) min_p = O::min(min_p, O::max(line[k], line[k + H]));
    return strength_in_own_polarity<N, n>(p, line, O::at_least(min_p, O::subs(p, tv)), tv);
  };
  V line[N + 1];
#pragma GCC unroll 17
  for (int k = 0; k <= N; ++k) line[k] = O::zero();
  int full = 0, fill = 0;
  for (int i = 0; i < c.blocks; ++i) {
    const std::ptrdiff_t at = c.at[i];
    const std::uint64_t lanes = c.lanes[i];
    const V from = O::rotated_index(lanes, fill);
    merge_all<N>(c.base, at, from, ~std::uint64_t{0} << fill, line, std::make_integer_sequence<int, N + 1>());
    fill += O::count(lanes);
    if (fill >= W) {
      O::store(strength + full, line_strength(line));
      overflow_all<N>(c.base, at, from, line);
      full += W;
      fill -= W;
    }
    // The lines in registers at the end of each block: without this GCC kept three of them in
    // other registers on the path of a full line and copied six vectors per block back and
    // forth (vmovdqa64, not free on the Zen 5).
#pragma GCC unroll 17
    for (int k = 0; k <= N; ++k) line[k] = in_register(line[k]);
  }
  if (fill != 0) O::store(strength + full, line_strength(line));  // stale lanes past the last
  int from = 0;
  for (int i = 0; i < c.blocks; ++i) {
    O::store_lanes(c.out[i], c.lanes[i], O::expand(c.lanes[i], O::load(strength + from)));
    from += O::count(c.lanes[i]);
  }
  c.blocks = 0;
}

// A row's blocks are listed in parts of at most kPart grid blocks (one part unless the row
// is wider than 62 blocks), each with room for the first and the last block of the row.
constexpr int kPart = kCompactBlocks - 2;

// The grid of a row (x_begin .. x_end, at least W pixels) and where its part k begins.
template <int N>
struct RowParts {
  int last, grid;
  static RowParts of(const RowWindow<N>& w, int x_begin, int x_end) {
    return RowParts{x_end - O::kLanes, block_grid<N>(w, x_begin, x_end - O::kLanes)};
  }
  int begin(int k) const { return grid + k * kPart * O::kLanes; }
  bool final(int k) const { return last - begin(k) <= kPart * O::kLanes; }
  int end(int k) const { return final(k) ? last : begin(k) + kPart * O::kLanes; }
  // the most blocks part k lists: its grid blocks, the first and the last
  int most(int k) const { return (end(k) - begin(k) + O::kLanes - 1) / O::kLanes + 2; }
};

// Stage A of part k of a row into the chunk, which has room for it (out: the row's
// strengths).
template <int N, int n>
__attribute__((always_inline)) inline void list_part(CompactChunk<N>& c, const RowWindow<N>& w,
                                                     const RowParts<N>& parts, int k, int x_begin,
                                                     typename O::V tv, std::uint8_t* out) {
  using V = typename O::V;
  constexpr int W = O::kLanes;
  const int part = parts.begin(k), part_end = parts.end(k), last = parts.last, grid = parts.grid;
  if (c.blocks == 0) c.base = w;
  const std::ptrdiff_t row = w.row[Circle<N>::kRadius] - c.base.row[Circle<N>::kRadius];
  // (the count in a local: the stores of zeroes may alias the chunk's, which escapes)
  int blocks = c.blocks;
  auto list = [&](int x, std::uint64_t lanes, std::uint64_t region) __attribute__((always_inline)) {
    O::store(out + x, O::zero());  // the row's zeroes, before D expands into the block
    c.at[blocks] = row + x;
    c.out[blocks] = out + x;
    c.lanes[blocks] = lanes & region;
    blocks += (lanes & region) != 0;
  };
  if (k == 0 && grid != x_begin)  // a first block at x_begin, before the grid
    list(x_begin, cardinal_lanes<N, n>(w, x_begin, tv), (std::uint64_t{1} << (grid - x_begin)) - 1);
  for_each_cardinal_block<N>(
      w, part, part_end, [&](int x, V p, V a, V b, V cc, V d) __attribute__((always_inline)) {
        list(x, cardinal_lanes<N, n>(p, a, b, cc, d, tv), ~std::uint64_t{0});
      });
  if (parts.final(k)) {
    // the last block owns the lanes from the first grid block at or past it
    const int past_grid = part + (part_end - part + W - 1) / W * W;
    list(last, cardinal_lanes<N, n>(w, last, tv), ~std::uint64_t{0} << (past_grid - last));
  }
  c.blocks = blocks;
}

// Rows [y_begin, y_end) of the band. Full blocks from the left; the last block of a row is
// shifted back to end exactly at width - radius (it recomputes a few pixels, and never
// reads outside the view). Rows are at least one block wide (classify_band_impl).
// The band with lane compaction: rows' parts are listed into the chunk until the next one
// might not fit; then the chunk is tested. (test_chunk is a function of its own: inlined
// here, the kernel alone took 0.98 of the time of one chunk per row, instead of 0.90.)
template <int N, int n>
void classify_rows(const detail::BandJob& job) {
  constexpr int W = O::kLanes;
  constexpr int R = Circle<N>::kRadius;
  const int t = job.t_strict;
  const typename O::V tv = O::set1(t);
  const int x_begin = job.radius, x_end = job.width - job.radius;
  CompactChunk<N> chunk;
  chunk.blocks = 0;
  int y = job.y_begin, k = 0;  // the next part to list: part k of row y
  for (;;) {
    const bool more = y < job.y_end;
    RowWindow<N> w{};
    std::uint8_t* out = nullptr;
    RowParts<N> parts{};
    if (more) {
      for (int dy = -R; dy <= R; ++dy) w.row[dy + R] = job.image + (y + dy) * job.stride;
      w.ahead = prefetch_row(job, y);
      w.shifted_end = job.width - 2 * W;
      out = job.strength + (y - job.y_begin) * job.strength_stride;
      parts = RowParts<N>::of(w, x_begin, x_end);
    }
    if (!more || chunk.blocks + parts.most(k) > kCompactBlocks) {
      test_chunk<N, n>(chunk, tv);
      if (!more) break;
    }
    list_part<N, n>(chunk, w, parts, k, x_begin, tv, out);
    if (parts.final(k)) {
      ++y;
      k = 0;
    } else {
      ++k;
    }
  }
}
