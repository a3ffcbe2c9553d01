// The block algorithm of the hand-written x86 kernels (SSE2, AVX2, AVX-512, AVX-512 VBMI2):
// strength of W = O::kLanes pixels of a row at once, in unsigned 8-bit lanes.
//
// Textually included by each ISA file INSIDE its own `namespace fastcorner::<isa> {
// namespace { ... } }` after it has defined `struct O` (the few intrinsics it needs), so
// every instantiation has internal linkage, lives in that ISA's namespace and is compiled
// with that ISA's flags only (docs/STYLE.md, pitfall 1). It calls nothing from the STL.
//
// The trick: saturating subtraction is monotone, so min and max commute with it. The best
// bright arc (max over arcs of the min along the arc) is therefore reduced from the raw ring
// bytes, and only then compared: subs(best, sat_add(p, t)) is max(0, M_bright - t), non-zero
// exactly for corners (SPEC section 3); dark is the dual (min over arcs of the max, then
// subs(sat_sub(p, t), best)). One dense computation, no per-pixel differences, no bit masks,
// no per-lane branches, gives both the corner test and the strength M = m + t.
//
// Arc reductions share work: every arc of odd length L + 1 contains an arc of even length
// L that starts at an even ring index, so only N/2 runs of each even length are formed
// (pairs, then fours, then eights, ...), and each is extended by its two neighbours.
//
// Before that, two cheaper necessary conditions sort the blocks, without a branch per block
// (classify_row): the four cardinal pixels 0, N/4, N/2, 3N/4, then all N/2 opposite pairs
// per polarity; the exact strength runs only on the blocks and polarities that pass. With
// VBMI2 (FASTCORNER_X86_COMPACT_LANES) the candidate lanes are compacted instead.
//
// Tails: the last block of a row is shifted back to end exactly at width - radius, so no
// load leaves the view; rows narrower than one block are classified in a scratch one block
// wide (src/core/narrow_band.hpp).

// The circles (src/core/circles.hpp): ring pixel k is (x + dx[k], y + dy[k]).
using detail::Circle;

#include "../common/prefetch_row.inl"

// Pointers to the rows y - R .. y + R of the image around the centre row y. Blocks at x
// from W to shifted_end have the centre row's vectors before and after them inside the row.
template <int N>
struct RowWindow {
  const std::uint8_t* row[2 * Circle<N>::kRadius + 1];
  const std::uint8_t* ahead;  // prefetched by stage 1, once per block (prefetch_row)
  int shifted_end;
  template <int k>
  const std::uint8_t* at(int x) const {
    return row[Circle<N>::dy[k] + Circle<N>::kRadius] + x + Circle<N>::dx[k];
  }
};

// v, from here on held in a register. Where a loaded vector has two uses (a max and a min),
// GCC folds the load into both: stage 2, which loads bound, loaded 25 vectors per block
// instead of 17.
template <class V>
__attribute__((always_inline)) inline V in_register(V v) {
  __asm__("" : "+v"(v));
  return v;
}

// x, as a value that depends on `test`: a list entry, or the count it is stored at, tied to
// the test that decides whether the list keeps it. The entry's store has the count for its
// address, and the count waits for the previous block's test; issued before this block's
// loads in program order (as GCC placed it in stage 1), it held them back. Tied to the test,
// it goes after it.
template <class T, class Test>
__attribute__((always_inline)) inline T after_test(T x, const Test& test) {
  __asm__("" : "+r"(x) : "v"(test));
  return x;
}
template <class T>
__attribute__((always_inline)) inline T after_test(T x, unsigned test) {
  __asm__("" : "+r"(x) : "r"(test));
  return x;
}

// The best dark arc: min over the N arcs of n contiguous ring pixels of the max of x along
// the arc (the one reduction: bright lanes come to it inverted, strength_in_own_polarity).
// Every arc of odd length L + 1 contains an arc of even length L that starts at an even
// index; even arcs of length L + 2 are that plus the next pair, or that plus both
// neighbours. So only N/2 runs of each even length are formed.
//
// The order is chosen for AVX2's sixteen registers. Phase 1 walks the ring along each
// value's two uses (detail::ArcWalk, src/common/arc_walk.hpp), so that a value is loaded
// just before its first use and dead after its second; phase 2 forms the runs in arc order,
// each m4 just before the first arc that needs it. Done all at once (sixteen values, then
// every pair, then every four), stage 3 spilled a dozen vectors per block. x(k) gives ring
// value k (loaded, and inverted where the lane is bright).
template <int N, int n, class X>
__attribute__((always_inline)) inline typename O::V best_dark_arc(X x) {
  using V = typename O::V;
  constexpr int H = N / 2;
  constexpr int L = (n % 2 != 0) ? n - 1 : n - 2;  // even run length at even starts
  static_assert(L >= 4 && L <= 10 && L % 2 == 0, "pattern outside 5_8 .. 12_16");
  constexpr detail::ArcWalk<N, L> walk;
  // Phase 1: m2[j] = max(x[2j], x[2j+1]); e[i] pairs the ends that extend run i, x[2i-1]
  // before it and x[2i+L] after it (their min for odd n; for even n their max, then the
  // next pair).
  V m2[H], e[H];
  V cur = x(0), first = cur;
#pragma GCC unroll 8
  for (int s = 0; s < H; ++s) {
    const int k = walk.even[s];
    if (walk.opens[s] && s != 0) first = cur = x(k);
    const V odd = in_register(x(k + 1));
    m2[k / 2] = O::max(cur, odd);
    const V next = walk.closes[s] ? first : in_register(x((k + 2 + L) % N));
    e[(k / 2 + 1) % H] = n % 2 != 0 ? O::min(odd, next) : O::max(odd, next);
    cur = next;
  }
  // Phase 2, arc by arc: run i is max(m2[i .. i + L/2 - 1]).
  V m4[H];
  auto four = [&](int j) __attribute__((always_inline)) { m4[j] = O::max(m2[j], m2[(j + 1) % H]); };
  four(0);
  if (L >= 8) four(1);
  V best = O::zero();
#pragma GCC unroll 8
  for (int i = 0; i < H; ++i) {
    if (L >= 8 && i + 2 < H) four(i + 2);
    else if (L < 8 && i + 1 < H) four(i + 1);
    V run;
    if (L == 4) run = m4[i];
    else if (L == 6) run = O::max(m4[i], m2[(i + 2) % H]);
    else if (L == 8) run = O::max(m4[i], m4[(i + 2) % H]);
    else run = O::max(O::max(m4[i], m4[(i + 2) % H]), m2[(i + 4) % H]);
    // odd n: arcs 2i-1 .. 2i+L-1 and 2i .. 2i+L; even n: arcs 2i .. 2i+L+1 (the next pair)
    // and 2i-1 .. 2i+L (both neighbours)
    const V ext = n % 2 != 0 ? e[i] : O::min(m2[(i + L / 2) % H], e[i]);
    const V arc = O::max(run, ext);
    best = i == 0 ? arc : O::min(best, arc);
  }
  return best;
}

#include "../common/mark_steps.inl"

// Loads ring pixel k (a compile-time index), or the centre, of the block at x.
template <int N, int k>
__attribute__((always_inline)) inline typename O::V load_ring(const RowWindow<N>& w, int x) {
  return O::load(w.template at<k>(x));
}
template <int N>
__attribute__((always_inline)) inline typename O::V load_centre(const RowWindow<N>& w, int x) {
  return O::load(w.row[Circle<N>::kRadius] + x);
}
template <int N, int... k>
__attribute__((always_inline)) inline void load_ring_all(const RowWindow<N>& w, int x,
                                                         typename O::V* ring,
                                                         std::integer_sequence<int, k...>) {
  ((ring[k] = load_ring<N, k>(w, x)), ...);
}

// The centre p and the cardinal ring pixels a, b, c, d (0, N/4, N/2, 3N/4) of the block at x.
// With O::kShiftedRows, b and d (beside the centre, on its row) are shifted out of the
// centre row's vectors before, at and after x where those are inside the row: the kernels
// put the centres on an aligned grid (classify_row), and an aligned load never splits a cache
// line, where the loads at x - 3 and x + 3 would split one in every 2 (AVX2) or every time
// (AVX-512), which bounded this test.
template <int N>
__attribute__((always_inline)) inline void cardinal_inputs(const RowWindow<N>& w, int x,
                                                           typename O::V& p, typename O::V& a,
                                                           typename O::V& b, typename O::V& c,
                                                           typename O::V& d) {
  using V = typename O::V;
  constexpr int W = O::kLanes, q = N / 4;
  static_assert(Circle<N>::dx[0] == 0 && Circle<N>::dy[q] == 0 && Circle<N>::dy[3 * q] == 0,
                "ring pixels 0 and N/2 above and below the centre, N/4 and 3N/4 beside it");
  a = load_ring<N, 0>(w, x);
  c = load_ring<N, 2 * q>(w, x);
  if constexpr (O::kShiftedRows) {
    if (x >= W && x <= w.shifted_end) {
      const std::uint8_t* centre = w.row[Circle<N>::kRadius] + x;
      const V before = O::load(centre - W), after = O::load(centre + W);
      p = O::load(centre);
      b = O::template shifted<Circle<N>::dx[q]>(before, p, after);
      d = O::template shifted<Circle<N>::dx[3 * q]>(before, p, after);
      return;
    }
  }
  p = load_centre<N>(w, x);
  b = load_ring<N, q>(w, x);
  d = load_ring<N, 3 * q>(w, x);
}

// The same inputs for the grid blocks x = from, from + W, ... below `to`, each handed to
// f(x, p, a, b, c, d). Where the centre row's vectors before and after a block are inside
// the row (W <= x <= shifted_end), they roll from one block to the next: a block loads one
// new centre vector, and tests nothing about where it is. The loop is unrolled
// (FASTCORNER_X86_INTERIOR_UNROLL, eight in the wide kernels): it runs near the front end's
// and the vector side's limits together, so the instructions around the test count; each
// doubling from one to eight measured faster (docs/kernels-x86.md). The 512-bit kernels'
// loop takes three blocks a step, so eight becomes six.
#define FASTCORNER_X86_PRAGMA(x) _Pragma(#x)
#define FASTCORNER_X86_UNROLL(n) FASTCORNER_X86_PRAGMA(GCC unroll n)
#ifndef FASTCORNER_X86_INTERIOR_UNROLL
#define FASTCORNER_X86_INTERIOR_UNROLL 1
#endif
// (Ops is O, as a template parameter so that the kernels whose shifts do not roll need not
// spell straddle and shifted_by.)
template <int N, class F, class Ops = O>
__attribute__((always_inline)) inline void for_each_cardinal_block(const RowWindow<N>& w,
                                                                   int from, int to, F f) {
  using V = typename O::V;
  constexpr int W = O::kLanes, q = N / 4;
  int x = from;
  auto one_block = [&](int at) __attribute__((always_inline)) {
    __builtin_prefetch(w.ahead + at);
    V p, a, b, c, d;
    cardinal_inputs<N>(w, at, p, a, b, c, d);
    f(at, p, a, b, c, d);
  };
  if constexpr (O::kShiftedRows) {
    for (; x < to && x < W; x += W) one_block(x);
    const int interior_end = to <= w.shifted_end ? to : w.shifted_end + 1;
    if (x < interior_end) {
      const std::uint8_t* centre = w.row[Circle<N>::kRadius];
      V before = O::load(centre + x - W), at = O::load(centre + x);
      if constexpr (Ops::kRollingStraddle) {
        // the straddle before this block is the one after the block before
        V straddle_before = Ops::straddle(before, at);
        FASTCORNER_X86_UNROLL(FASTCORNER_X86_INTERIOR_UNROLL)
        for (; x < interior_end; x += W) {
          __builtin_prefetch(w.ahead + x);
          const V after = Ops::load(centre + x + W);
          const V straddle_after = Ops::straddle(at, after);
          f(x, at, load_ring<N, 0>(w, x),
            Ops::template shifted_by<Circle<N>::dx[q]>(straddle_before, at, straddle_after),
            load_ring<N, 2 * q>(w, x),
            Ops::template shifted_by<Circle<N>::dx[3 * q]>(straddle_before, at, straddle_after));
          straddle_before = straddle_after;
          at = after;
        }
      } else {
        // One block from the vectors before and at it; it loads the one after it.
        auto rolling_block = [&](int bx, V v_before, V v_at, V& v_after) __attribute__((always_inline)) {
          __builtin_prefetch(w.ahead + bx);
          v_after = O::load(centre + bx + W);
          f(bx, v_at, load_ring<N, 0>(w, bx),
            O::template shifted<Circle<N>::dx[q]>(v_before, v_at, v_after), load_ring<N, 2 * q>(w, bx),
            O::template shifted<Circle<N>::dx[3 * q]>(v_before, v_at, v_after));
        };
        // Three blocks per step, the vectors rotating through three variables, so that the
        // loop carries them with no register copy: with one block per step (before = at,
        // at = after) GCC left two vmovdqa64 per block, which cost 9% of a frame where
        // nothing passes stage 1.
        FASTCORNER_X86_UNROLL(FASTCORNER_X86_INTERIOR_UNROLL / 3)
        for (; x + 2 * W < interior_end; x += 3 * W) {
          V third;
          rolling_block(x, before, at, third);
          rolling_block(x + W, at, third, before);
          rolling_block(x + 2 * W, third, before, at);  // leaves before and at for x + 3W
        }
        for (; x < interior_end; x += W) {
          V after;
          rolling_block(x, before, at, after);
          before = at;
          at = after;
        }
      }
    }
  }
  if constexpr (!O::kShiftedRows) {
    // SSE2, whose every block loads its inputs: unrolled too (eight times: 3 to 6% faster)
    FASTCORNER_X86_UNROLL(FASTCORNER_X86_INTERIOR_UNROLL)
    for (; x < to; x += W) one_block(x);
  } else {
    for (; x < to; x += W) one_block(x);  // the blocks past shifted_end
  }
}

// Stage 1, the cardinal pre-test of the W pixels starting at x: a necessary condition on
// ring pixels 0, N/4, N/2, 3N/4. Saturating subtraction is monotone, so thresholds can be
// applied after min/max reductions instead of to each ring pixel: "one of each opposite pair
// brighter" is min(max(x0, x2), max(x1, x3)) > p + t; for 12_16, "three of four" is the
// second smallest of the four > p + t. Non-zero in the lanes that may be a corner of either
// polarity.
template <int N, int n>
__attribute__((always_inline)) inline void cardinal_key_pair(typename O::V a, typename O::V b,
                                                             typename O::V c, typename O::V d,
                                                             typename O::V& bright_key,
                                                             typename O::V& dark_key) {
  a = in_register(a);  // each has two uses, a max and a min: loaded once
  c = in_register(c);
  if (n >= 3 * (N / 4)) {
    bright_key = O::max(O::min(O::min(a, c), O::max(b, d)), O::min(O::min(b, d), O::max(a, c)));
    dark_key = O::min(O::max(O::max(a, c), O::min(b, d)), O::max(O::max(b, d), O::min(a, c)));
  } else {
    bright_key = O::min(O::max(a, c), O::max(b, d));
    dark_key = O::max(O::min(a, c), O::min(b, d));
  }
}
template <int N, int n>
__attribute__((always_inline)) inline typename O::V cardinal_keys(typename O::V p, typename O::V a,
                                                                  typename O::V b, typename O::V c,
                                                                  typename O::V d,
                                                                  typename O::V tv) {
  typename O::V bright_key, dark_key;  // the test passes for a lane iff key > p + t (key < p - t)
  cardinal_key_pair<N, n>(a, b, c, d, bright_key, dark_key);
  if constexpr (O::kThresholdLast) {
    // key - p > t or p - key > t: three saturating operations instead of four, on the one
    // pair of ports of the Zen 5 that has them (avx2 only: sse2, which loads the pixels
    // beside the centre instead of shifting them, was slower this way)
    return O::subs(O::max(O::subs(bright_key, p), O::subs(p, dark_key)), tv);
  } else {
    // An OR, not a max: only "non-zero" matters, and logic issues on more ports than max.
    return O::bit_or(O::subs(bright_key, O::adds(p, tv)), O::subs(O::subs(p, tv), dark_key));
  }
}
// Stage 1 as a mask of candidate lanes, in the kernels with mask registers
// (O::kMaskCompares): the keys' last test is a compare into a mask per polarity
// (O::lanes_beyond). (Ops is O, as a template parameter so that the kernels without masks
// need not spell those operations.)
template <int N, int n, class Ops = O>
__attribute__((always_inline)) inline std::uint64_t cardinal_lanes(typename O::V p, typename O::V a,
                                                                   typename O::V b, typename O::V c,
                                                                   typename O::V d,
                                                                   typename O::V tv) {
  typename O::V bright_key, dark_key;
  cardinal_key_pair<N, n>(a, b, c, d, bright_key, dark_key);
  return Ops::lanes_beyond(bright_key, dark_key, p, tv);
}
// Stage 1's count, advanced where some lane passes, in the kernels with masks
// (O::count_beyond: one kortestq on the two polarities' masks).
template <int N, int n, class Ops = O>
__attribute__((always_inline)) inline long count_beyond(long count, typename O::V p, typename O::V a,
                                                        typename O::V b, typename O::V c,
                                                        typename O::V d, typename O::V tv) {
  typename O::V bright_key, dark_key;
  cardinal_key_pair<N, n>(a, b, c, d, bright_key, dark_key);
  return Ops::count_beyond(count, bright_key, dark_key, p, tv);
}
// Stage 2, on the blocks stage 1 let through: a stronger necessary condition per polarity
// from all N ring pixels, at a third of the cost of the exact test. Any N/2 contiguous ring
// pixels hold exactly one of each opposite pair (k, k + N/2), and an arc of n > N/2 also holds
// both ends of the pair (s, s + N/2) it starts at, for n >= N/2 + 1. So a bright corner needs
// min over k of max(x_k, x_k+N/2) > p + t (each pair has a bright pixel) and max over k of
// min(x_k, x_k+N/2) > p + t (some pair is all bright); dark is the dual. The two reductions
// serve both polarities: bright needs min(minP, maxQ) > p + t, dark max(minP, maxQ) < p - t.
template <int N, int n, class Ops = O>
__attribute__((always_inline)) inline unsigned opposite_pairs_candidates(const RowWindow<N>& w,
                                                                         int x,
                                                                         typename O::V tv,
                                                                         typename O::V& not_dark) {
  using V = typename O::V;
  constexpr int H = N / 2;
  const V p = load_centre<N>(w, x);
  V ring[N];
  load_ring_all<N>(w, x, ring, std::make_integer_sequence<int, N>());
  V min_p, max_q;
  for (int k = 0; k < H; ++k) {
    const V near = in_register(ring[k]), far = in_register(ring[k + H]);
    min_p = k == 0 ? O::max(near, far) : O::min(min_p, O::max(near, far));
    max_q = k == 0 ? O::min(near, far) : O::max(max_q, O::min(near, far));
  }
  // may be bright: min(minP, maxQ) > p + t; may be dark: max(minP, maxQ) < p - t
  if constexpr (Ops::kMaskCompares) {
    return Ops::either_beyond(O::min(min_p, max_q), O::max(min_p, max_q), p, tv, not_dark);
  } else {
    const V bright = O::subs(O::min(min_p, max_q), O::adds(p, tv));
    const V dark = O::subs(O::subs(p, tv), O::max(min_p, max_q));
    not_dark = Ops::zero_lanes(dark);
    return Ops::any(O::bit_or(bright, dark)) ? 1u : 0u;
  }
}

// The exact strength of lanes each tested in one polarity, from the centre p and the ring
// bytes: `not_dark` is 0xff in the lanes that cannot be dark corners. Those lanes are
// inverted (x -> 255 - x, an exact mirror of the strict test and of the score in saturating
// arithmetic: 255 - sat_sub(p, t) = sat_add(255 - p, t)), so the one dark computation gives
// their bright strength. max(0, M - t) is subs(p - t, best dark arc), non-zero exactly for
// corners (SPEC section 3). Their strength m + t is p - best, exact in wrapping arithmetic
// there (p > best + t), so no saturating add forms it; with mask registers the corners are
// one compare, sat(p - t) > best, and the strengths a zero-masked subtract
// (Ops::corner_strength).
template <int N, int n, class Ops = O>
__attribute__((always_inline)) inline typename O::V strength_in_own_polarity(typename O::V p,
                                                                             const typename O::V* ring,
                                                                             typename O::V not_dark,
                                                                             typename O::V tv) {
  using V = typename O::V;
  const V own_p = O::bit_xor(p, not_dark);
  const V own = O::subs(own_p, tv);
  const V best = best_dark_arc<N, n>([&](int k) __attribute__((always_inline)) {
    return O::bit_xor(ring[k], not_dark);
  });
  if constexpr (Ops::kMaskCompares)
    return Ops::corner_strength(own, own_p, best);
  else
    return Ops::keep_nonzero(O::subs(own, best), Ops::sub(own_p, best));
}

// Stage 3, the exact strength of the W pixels starting at x, each lane in the one polarity
// stage 2 left it: stage 2's two conditions exclude each other (bright needs
// min(minP, maxQ) > p + t, dark max(minP, maxQ) < p - t, and p + t >= p - t), so no lane is
// a candidate of both, and `not_dark` (0xff where not a dark candidate) is stage 2's dark
// result compared with zero. Lanes that are candidates of neither come out 0. One pass per
// block instead of one per polarity and block.
template <int N, int n>
__attribute__((always_inline)) inline typename O::V lane_polarity_strength(const RowWindow<N>& w,
                                                                           int x,
                                                                           typename O::V tv,
                                                                           typename O::V not_dark) {
  typename O::V ring[N];
  load_ring_all<N>(w, x, ring, std::make_integer_sequence<int, N>());
  return strength_in_own_polarity<N, n>(load_centre<N>(w, x), ring, not_dark, tv);
}

// Where a row's grid of blocks starts: at the first x >= x_begin whose centre vector is
// aligned (with O::kShiftedRows and room for it), else at x_begin.
template <int N>
__attribute__((always_inline)) inline int block_grid(const RowWindow<N>& w, int x_begin, int last) {
  if (!O::kShiftedRows) return x_begin;
  constexpr int W = O::kLanes;
  const int misalign =
      static_cast<int>(reinterpret_cast<std::uintptr_t>(w.row[Circle<N>::kRadius] + x_begin) % W);
  const int aligned = x_begin + (W - misalign) % W;
  return aligned < last ? aligned : x_begin;
}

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

#if defined(FASTCORNER_X86_COMPACT_LANES)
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

#endif

// Rows [y_begin, y_end) of the band. Full blocks from the left; the last block of a row is
// shifted back to end exactly at width - radius (it recomputes a few pixels, and never
// reads outside the view). Rows are at least one block wide (classify_band_impl).
#if !defined(FASTCORNER_X86_COMPACT_LANES)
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
#endif

#if defined(FASTCORNER_X86_COMPACT_LANES)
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
#endif

// Rows narrower than one block go through a scratch one block wide, and so back through
// this kernel's entry (src/core/narrow_band.hpp): pixel by pixel, a 64x64 frame took
// `avx512` 0.17 ms.
void classify_band_impl(const detail::BandJob& job) {
  if (job.width - 2 * job.radius < O::kLanes) {
    detail::classify_narrow_band(job, O::kLanes, &classify_band);
    return;
  }
  switch (job.ring_size * 100 + job.arc) {
    case 1609: classify_rows<16, 9>(job); break;
    case 1610: classify_rows<16, 10>(job); break;
    case 1611: classify_rows<16, 11>(job); break;
    case 1612: classify_rows<16, 12>(job); break;
    case 1207: classify_rows<12, 7>(job); break;
    case 805: classify_rows<8, 5>(job); break;
    default: break;  // validated before: unreachable
  }
}
