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
// Before that, two cheaper necessary conditions sort the blocks: the four cardinal pixels
// 0, N/4, N/2, 3N/4, then all N/2 opposite pairs; the exact strength runs only on the
// blocks that pass. The row drivers that order the stages without a branch per block
// follow in their own files: stage_lists.inl (sse2, avx2, avx512) and compact_lanes.inl
// (avx512-vbmi2, which compacts the candidate lanes instead), then band_entry.inl.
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
// put the centres on an aligned grid (block_grid), and an aligned load never splits a cache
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
// doubling from one to eight measured faster (docs/kernels-x86-log.md). The 512-bit kernels'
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
