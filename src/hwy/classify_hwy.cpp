// The Highway kernel. This one source is compiled once per Highway target (SSE4, AVX2, AVX3,
// NEON), each time as its own object with that target's -m flags and HWY_COMPILE_ONLY_STATIC,
// so Highway's static dispatch picks exactly that target and its ops land in Highway's
// per-target namespace (hwy::N_AVX2, ...). fastcorner's registry does the runtime dispatch:
// no libhwy symbol is needed (Debian ships only a shared libhwy), and the static library
// stays free of dependencies. CMake passes the exported namespace (FASTCORNER_HWY_ENTRY, e.g.
// hwy_avx2) and the target it must have produced (FASTCORNER_HWY_EXPECTED_TARGET).
//
// The algorithm is the hand-written x86 kernels' and the xsimd kernel's
// (src/x86/segment_test_blocks.inl, src/xsimd/classify_xsimd.hpp), so they compare like for
// like: arc reductions on the raw ring bytes with the threshold applied after them
// (saturating subtraction is monotone), runs of even length at even ring indices extended
// by their neighbours, three stages over branch-free lists of blocks (cardinal pre-test,
// opposite pairs, exact strength with each lane in its own polarity), ring pixels addressed from seven
// row pointers with compile-time dx. Rows narrower than a block are classified in a scratch
// one block wide (src/core/narrow_band.hpp); the last block of a row is shifted back to end
// at width - radius, so every read stays inside the view.
#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "../common/arc_walk.hpp"
#include "../core/kernel.hpp"
#include "../core/narrow_band.hpp"
#include "../../dispatch/kernels.hpp"  // the entry point this file defines

#if !defined(FASTCORNER_HWY_ENTRY) || !defined(FASTCORNER_HWY_EXPECTED_TARGET)
#error "built by src/hwy/CMakeLists.txt, which names the target"
#endif
static_assert(HWY_TARGET == FASTCORNER_HWY_EXPECTED_TARGET,
              "the -m flags of this object did not give Highway the intended static target");

HWY_BEFORE_NAMESPACE();
namespace fastcorner {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<std::uint8_t>;
using V = decltype(hn::Zero(D()));

// The circles (src/core/circles.hpp): ring pixel k is (x + dx[k], y + dy[k]).
using detail::Circle;

// The rows y - R .. y + R around the centre row y.
template <int N>
struct RowWindow {
  const std::uint8_t* row[2 * Circle<N>::kRadius + 1];
  const std::uint8_t* ahead;  // prefetched by stage 1 (block_lists.inl)
  HWY_INLINE const std::uint8_t* ring(int k, int x) const {
    return row[Circle<N>::dy[k] + Circle<N>::kRadius] + x + Circle<N>::dx[k];
  }
};

HWY_INLINE bool any_nonzero(V v) {
  const D du8;
  return !hn::AllTrue(du8, hn::Eq(v, hn::Zero(du8)));
}

// v, from here on held in a register. Where a loaded vector has two uses (a max and a
// min), GCC folds the load into both: stage 2 loaded 25 vectors per block instead of 17 (as in
// src/x86/segment_test_blocks.inl). The empty asm names the vector registers of the x86
// targets ("v") and NEON ("w"); on any other target (EMU128 and SCALAR hold arrays) v is
// returned as it is.
HWY_INLINE V in_register(V v) {
#if HWY_ARCH_X86 && HWY_TARGET != HWY_EMU128 && HWY_TARGET != HWY_SCALAR
  __asm__("" : "+v"(v.raw));
#elif HWY_ARCH_ARM && HWY_TARGET == HWY_NEON
  __asm__("" : "+w"(v.raw));
#endif
  return v;
}

// The best dark arc of n contiguous ring pixels (circularly): the min over arcs of the
// arc's max (the one reduction: bright lanes come to it inverted), x(k) giving ring value k.
// An arc of odd length L + 1 is a run of even length L at an even index plus one neighbour;
// an arc of even length L + 2 is such a run plus the next pair, or plus both neighbours.
//
// The order is the x86 kernels' (src/x86/segment_test_blocks.inl), chosen for AVX2's sixteen
// registers: phase 1 walks the ring along each value's two uses (detail::ArcWalk,
// src/common/arc_walk.hpp), so a value is made just before its first use and is dead after
// its second; phase 2 forms the runs arc by arc. With all N values made first, about a
// dozen vectors per block were spilled.
template <int N, int n, class X>
HWY_INLINE V best_dark_arc(X x) {
  constexpr int half = N / 2;
  constexpr int L = n % 2 != 0 ? n - 1 : n - 2;
  static_assert(L >= 4 && L <= 10 && L % 2 == 0, "pattern outside 5_8 .. 12_16");
  constexpr detail::ArcWalk<N, L> walk;
  // Phase 1: pair[j] = max(x[2j], x[2j+1]); ends[i] joins the pixels before and after run i,
  // x[2i-1] and x[2i+L] (their min for odd n, their max for even n).
  V pair[half], ends[half];
  V cur = x(0), first = cur;
#pragma GCC unroll 8
  for (int s = 0; s < half; ++s) {
    const int k = walk.even[s];
    if (walk.opens[s] && s != 0) first = cur = x(k);
    const V odd = in_register(x(k + 1));
    pair[k / 2] = hn::Max(cur, odd);
    const V next = walk.closes[s] ? first : in_register(x((k + 2 + L) % N));
    ends[(k / 2 + 1) % half] = n % 2 != 0 ? hn::Min(odd, next) : hn::Max(odd, next);
    cur = next;
  }
  // Phase 2, arc by arc: run i is the max of pair[i .. i + L/2 - 1], each four made just
  // before the first arc that needs it.
  V four[half];
  auto make_four = [&](int j) HWY_ATTR __attribute__((always_inline)) {
    four[j] = hn::Max(pair[j], pair[(j + 1) % half]);
  };
  make_four(0);
  if (L >= 8) make_four(1);
  V best = hn::Zero(D());
#pragma GCC unroll 8
  for (int i = 0; i < half; ++i) {
    if (L >= 8 && i + 2 < half) make_four(i + 2);
    else if (L < 8 && i + 1 < half) make_four(i + 1);
    V run;
    if (L == 4) run = four[i];
    else if (L == 6) run = hn::Max(four[i], pair[(i + 2) % half]);
    else if (L == 8) run = hn::Max(four[i], four[(i + 2) % half]);
    else run = hn::Max(hn::Max(four[i], four[(i + 2) % half]), pair[(i + 4) % half]);
    // odd n: arcs 2i-1 .. 2i+L-1 and 2i .. 2i+L; even n: arcs 2i .. 2i+L+1 (the next pair)
    // and 2i-1 .. 2i+L (both neighbours)
    const V ext = n % 2 != 0 ? ends[i] : hn::Min(pair[(i + L / 2) % half], ends[i]);
    const V arc = hn::Max(run, ext);
    best = i == 0 ? arc : hn::Min(best, arc);
  }
  return best;
}

// Loads ring pixels 0 .. N-1 of the Lanes(D) centres starting at x (k folds to a constant).
template <int N>
HWY_INLINE void load_ring(const RowWindow<N>& w, int x, V* ring) {
  const D du8;
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) ring[k] = hn::LoadU(du8, w.ring(k, x));
}

// Stage 1, the cardinal pre-test of the block at x: a necessary condition on ring pixels 0,
// N/4, N/2, 3N/4, thresholded after the min/max reductions (saturation is monotone). True
// when any lane may be a corner of either polarity.
template <int N, int n>
HWY_INLINE bool cardinal_test(const RowWindow<N>& w, int x, V t) {
  constexpr int q = N / 4;
  const D du8;
  const V p = hn::LoadU(du8, w.row[Circle<N>::kRadius] + x);
  // (each of the four has two uses, a max and a min: loaded once)
  const V a = in_register(hn::LoadU(du8, w.ring(0, x)));
  const V b = in_register(hn::LoadU(du8, w.ring(q, x)));
  const V c = in_register(hn::LoadU(du8, w.ring(2 * q, x)));
  const V d = in_register(hn::LoadU(du8, w.ring(3 * q, x)));
  // A lane passes iff bright_key > p + t (dark_key < p - t).
  V bright_key, dark_key;
  if (n >= 3 * q) {  // three of the four: both of one opposite pair, one of the other
    bright_key = hn::Max(hn::Min(hn::Min(a, c), hn::Max(b, d)), hn::Min(hn::Min(b, d), hn::Max(a, c)));
    dark_key = hn::Min(hn::Max(hn::Max(a, c), hn::Min(b, d)), hn::Max(hn::Max(b, d), hn::Min(a, c)));
  } else {  // one of each opposite pair
    bright_key = hn::Min(hn::Max(a, c), hn::Max(b, d));
    dark_key = hn::Max(hn::Min(a, c), hn::Min(b, d));
  }
  return any_nonzero(hn::Max(hn::SaturatedSub(bright_key, hn::SaturatedAdd(p, t)),
                             hn::SaturatedSub(hn::SaturatedSub(p, t), dark_key)));
}

// Stage 2 on the blocks stage 1 let through: N/2 contiguous ring pixels hold one of each
// opposite pair (k, k + N/2), and an arc of n > N/2 both ends of one pair. So a bright corner
// needs min over k of max(x_k, x_k+N/2) > p + t and max over k of their min > p + t; dark is
// the dual. A third of the exact test's cost. The two exclude each other; not_dark gets the
// lanes that are not dark candidates (0xff).
template <int N, int n>
HWY_INLINE bool opposite_pairs_test(const RowWindow<N>& w, int x, V t, std::uint8_t* not_dark) {
  constexpr int half = N / 2;
  const D du8;
  const V p = hn::LoadU(du8, w.row[Circle<N>::kRadius] + x);
  V ring[N];
  load_ring<N>(w, x, ring);
  V min_p, max_q;
  for (int k = 0; k < half; ++k) {
    const V near = in_register(ring[k]), far = in_register(ring[k + half]);
    min_p = k == 0 ? hn::Max(near, far) : hn::Min(min_p, hn::Max(near, far));
    max_q = k == 0 ? hn::Min(near, far) : hn::Max(max_q, hn::Min(near, far));
  }
  const V bright = hn::SaturatedSub(hn::Min(min_p, max_q), hn::SaturatedAdd(p, t));
  const V dark = hn::SaturatedSub(hn::SaturatedSub(p, t), hn::Max(min_p, max_q));
  hn::StoreU(hn::VecFromMask(du8, hn::Eq(dark, hn::Zero(du8))), du8, not_dark);
  return any_nonzero(hn::Or(bright, dark));
}

// Stage 3, the exact strength of the block at x, each lane in the polarity stage 2 left it:
// lanes that are not dark candidates are inverted (x -> 255 - x mirrors the strict test and
// the score exactly in saturating arithmetic), so the dark computation gives their bright
// strength. m = max(0, M - t) is non-zero exactly for corners, whose strength is m + t.
// Returns the lanes it stored non-zero, bit i for lane i (the NMS's marks, block_lists.inl).
template <int N, int n>
HWY_INLINE std::uint64_t lane_polarity_block(const RowWindow<N>& w, int x, V t,
                                             const std::uint8_t* not_dark, std::uint8_t* out) {
  const D du8;
  const V flip = hn::LoadU(du8, not_dark);
  const V p = hn::Xor(hn::LoadU(du8, w.row[Circle<N>::kRadius] + x), flip);
  V ring[N];
  load_ring<N>(w, x, ring);
  const V best = best_dark_arc<N, n>([&](int k) HWY_ATTR __attribute__((always_inline)) {
    return hn::Xor(ring[k], flip);  // made where the walk needs it (best_dark_arc)
  });
  const V m = hn::SaturatedSub(hn::SaturatedSub(p, t), best);
  const auto zero_lanes = hn::Eq(m, hn::Zero(du8));
  hn::StoreU(hn::IfThenZeroElse(zero_lanes, hn::SaturatedAdd(m, t)), du8, out);
  std::uint8_t bytes[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // at most 64 lanes: a bit each
  hn::StoreMaskBits(du8, hn::Not(zero_lanes), bytes);
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= std::uint64_t{bytes[i]} << (8 * i);
  return bits;
}

#include "../common/block_lists.inl"

// One row: zeroed, then the three stages over lists of blocks (block_lists.inl).
template <int N, int n>
HWY_INLINE void classify_row(const RowWindow<N>& w, int x_begin, int x_end, V t,
                             std::uint8_t* out, std::uint64_t* marks) {
  const D du8;
  const int lanes = static_cast<int>(hn::Lanes(du8));
  const V zero = hn::Zero(du8);
  const int last = x_end - lanes;  // x_end - x_begin >= lanes
  for (int x = x_begin; x < last; x += lanes) hn::StoreU(zero, du8, out + x);
  hn::StoreU(zero, du8, out + last);
  run_block_lists<N, n, HWY_MAX_BYTES>(w, x_begin, last, lanes, t, out, marks);
}

// Rows at least one block wide (classify_band).
template <int N, int n>
void classify_rows(const detail::BandJob& job) {
  const D du8;
  constexpr int R = Circle<N>::kRadius;
  const V t = hn::Set(du8, static_cast<std::uint8_t>(job.t_strict));
  // Locals: the byte stores could alias the job, whose fields would then be reloaded.
  const std::uint8_t* const image = job.image;
  const std::ptrdiff_t stride = job.stride, out_stride = job.strength_stride;
  std::uint8_t* const strength = job.strength;
  const int y_begin = job.y_begin, y_end = job.y_end;
  const int x_begin = R, x_end = job.width - R;
  for (int y = y_begin; y < y_end; ++y) {
    RowWindow<N> w;
    for (int dy = -R; dy <= R; ++dy) w.row[dy + R] = image + (y + dy) * stride;
    w.ahead = prefetch_row(job, y);
    std::uint8_t* out = strength + (y - y_begin) * out_stride;
    classify_row<N, n>(w, x_begin, x_end, t, out, row_marks(job, y));
  }
}

}  // namespace

// Rows narrower than one block go through a scratch one block wide, and so back through
// this entry (src/core/narrow_band.hpp).
void classify_band(const detail::BandJob& job) {
  const int lanes = static_cast<int>(hn::Lanes(D()));
  if (job.width - 2 * job.radius < lanes) {
    detail::classify_narrow_band(job, lanes, &classify_band);
    return;
  }
  switch (job.ring_size * 100 + job.arc) {
    case 1609: classify_rows<16, 9>(job); break;
    case 1610: classify_rows<16, 10>(job); break;
    case 1611: classify_rows<16, 11>(job); break;
    case 1612: classify_rows<16, 12>(job); break;
    case 1207: classify_rows<12, 7>(job); break;
    case 805: classify_rows<8, 5>(job); break;
    default: break;  // the driver validates the pattern; nothing else reaches a kernel
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace fastcorner
HWY_AFTER_NAMESPACE();

// The registry's name for this target's kernel (declared in dispatch/kernels.hpp).
namespace fastcorner {
namespace FASTCORNER_HWY_ENTRY {
// The AVX2 and AVX3 targets leave with clean upper halves, as every wide kernel
// (src/avx2/classify_avx2.cpp).
void classify_band(const detail::BandJob& job) {
  HWY_NAMESPACE::classify_band(job);
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  _mm256_zeroupper();
#endif
}
}  // namespace FASTCORNER_HWY_ENTRY
}  // namespace fastcorner
