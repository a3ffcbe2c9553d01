// The xsimd kernel, written once on xsimd::batch<uint8_t, Arch>; each classify_<arch>.cpp
// includes this header and instantiates it for one architecture.
//
// The algorithm is the hand-written x86 kernels' (src/x86/segment_test_blocks.inl), so the
// two compare like for like:
// - Saturating subtraction is monotone, so the arc reductions run on the raw ring bytes and
//   the threshold comes after: sat_sub(max over arcs of the arc's min, sat_add(p, t)) is
//   max(0, M_bright - t), non-zero exactly for bright corners; dark is the dual (min over
//   arcs of the max, then sat_sub(sat_sub(p, t), that)). The strength is m + t.
// - Arc reductions share work: runs of even length L at the N/2 even ring indices (pairs,
//   fours, eights), each extended by its neighbours to the arcs of length n around it.
// - Three stages over lists of blocks, with no branch per block: a test on the cardinal
//   pixels 0, N/4, N/2, 3N/4 (an arc of n > N/2 holds one of each opposite pair; 12_16 three
//   of the four), then one on the N/2 opposite pairs (a candidate of either polarity, and
//   each lane's polarity), then the exact strength, each lane in its own polarity.
// - Ring pixels are addressed as row pointer + x + dx with compile-time dx: seven row
//   pointers fit in registers, sixteen run-time offsets do not.
//
// Everything here sits in an anonymous namespace on purpose: each per-arch object gets its
// own internal copy, so no inline symbol compiled with one ISA's flags can be picked by the
// linker for another (docs/STYLE.md, pitfall 1). Rows narrower than a block are classified
// in a scratch one block wide (src/core/narrow_band.hpp), and the last block of a row is
// shifted back to end exactly at width - radius, so every read stays inside the view.
#ifndef FASTCORNER_SRC_XSIMD_CLASSIFY_XSIMD_HPP
#define FASTCORNER_SRC_XSIMD_CLASSIFY_XSIMD_HPP

#include <xsimd/xsimd.hpp>

#include <cstddef>
#include <cstdint>

#include "../common/arc_walk.hpp"
#include "../core/kernel.hpp"
#include "../core/narrow_band.hpp"

#define FASTCORNER_XSIMD_INLINE inline __attribute__((always_inline))

namespace fastcorner {
namespace xsimd_kernel {
namespace {

// The circles (src/core/circles.hpp): ring pixel k is (x + dx[k], y + dy[k]).
using detail::Circle;

// The rows y - R .. y + R around the centre row y.
template <int N>
struct RowWindow {
  const std::uint8_t* row[2 * Circle<N>::kRadius + 1];
  const std::uint8_t* ahead;  // prefetched by stage 1 (block_lists.inl)
  FASTCORNER_XSIMD_INLINE const std::uint8_t* ring(int k, int x) const {
    return row[Circle<N>::dy[k] + Circle<N>::kRadius] + x + Circle<N>::dx[k];
  }
};

// Unsigned byte min and max. xsimd 8.1 maps them to pminub/pmaxub from SSE4.1 up, AVX2,
// AVX-512BW and NEON, but for SSE2 it emulates them with a biased signed compare and an
// and/andnot/or select (about six instructions), though SSE2 has both instructions: there,
// and only there, the native register is used.
template <class Arch>
struct u8_min_max {
  using B = xsimd::batch<std::uint8_t, Arch>;
  static FASTCORNER_XSIMD_INLINE B min(const B& a, const B& b) { return xsimd::min(a, b); }
  static FASTCORNER_XSIMD_INLINE B max(const B& a, const B& b) { return xsimd::max(a, b); }
};
#if XSIMD_WITH_SSE2
template <>
struct u8_min_max<xsimd::sse2> {
  using B = xsimd::batch<std::uint8_t, xsimd::sse2>;
  static FASTCORNER_XSIMD_INLINE B min(const B& a, const B& b) { return _mm_min_epu8(a, b); }
  static FASTCORNER_XSIMD_INLINE B max(const B& a, const B& b) { return _mm_max_epu8(a, b); }
};
#endif

// The non-zero lanes of v, bit i for lane i (the NMS's marks): xsimd 8.1 has no bit mask of
// a batch_bool, so each architecture's own instruction on the native register.
template <class Arch>
struct u8_nonzero_lanes;
#if XSIMD_WITH_SSE2
template <>
struct u8_nonzero_lanes<xsimd::sse2> {
  static FASTCORNER_XSIMD_INLINE std::uint64_t of(const xsimd::batch<std::uint8_t, xsimd::sse2>& v) {
    return ~static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128()))) & 0xffffu;
  }
};
#endif
#if XSIMD_WITH_AVX2
template <>
struct u8_nonzero_lanes<xsimd::avx2> {
  static FASTCORNER_XSIMD_INLINE std::uint64_t of(const xsimd::batch<std::uint8_t, xsimd::avx2>& v) {
    return ~static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, _mm256_setzero_si256())));
  }
};
#endif
#if XSIMD_WITH_AVX512BW
template <>
struct u8_nonzero_lanes<xsimd::avx512bw> {
  static FASTCORNER_XSIMD_INLINE std::uint64_t of(const xsimd::batch<std::uint8_t, xsimd::avx512bw>& v) {
    return _mm512_test_epi8_mask(v, v);
  }
};
#endif
#if XSIMD_WITH_NEON
// A bit per lane, then pairwise adds fold 16 bytes into two (no movemask on NEON; vpadd is
// in both A32 and A64).
FASTCORNER_XSIMD_INLINE std::uint64_t neon_nonzero_lanes(uint8x16_t v) {
  const uint8x16_t weights = {1, 2, 4, 8, 16, 32, 64, 128, 1, 2, 4, 8, 16, 32, 64, 128};
  const uint8x16_t bits = vandq_u8(vtstq_u8(v, v), weights);
  uint8x8_t folded = vpadd_u8(vget_low_u8(bits), vget_high_u8(bits));
  folded = vpadd_u8(folded, folded);
  folded = vpadd_u8(folded, folded);
  return vget_lane_u8(folded, 0) | static_cast<std::uint64_t>(vget_lane_u8(folded, 1)) << 8;
}
template <>
struct u8_nonzero_lanes<xsimd::neon> {
  static FASTCORNER_XSIMD_INLINE std::uint64_t of(const xsimd::batch<std::uint8_t, xsimd::neon>& v) {
    return neon_nonzero_lanes(v);
  }
};
#endif
#if XSIMD_WITH_NEON64
template <>
struct u8_nonzero_lanes<xsimd::neon64> {
  static FASTCORNER_XSIMD_INLINE std::uint64_t of(const xsimd::batch<std::uint8_t, xsimd::neon64>& v) {
    return neon_nonzero_lanes(v);
  }
};
#endif

template <class B>
FASTCORNER_XSIMD_INLINE B vmin(const B& a, const B& b) {
  return u8_min_max<typename B::arch_type>::min(a, b);
}
template <class B>
FASTCORNER_XSIMD_INLINE B vmax(const B& a, const B& b) {
  return u8_min_max<typename B::arch_type>::max(a, b);
}

// "Some lane is non-zero": one compare and one test (xsimd has no test of a plain batch).
template <class B>
FASTCORNER_XSIMD_INLINE bool any_nonzero(const B& v) {
  return !xsimd::all(v == B(static_cast<std::uint8_t>(0)));
}

// v, from here on held in a register. Where a loaded batch has two uses (a max and a
// min), GCC folds the load into both: stage 2 loaded 25 vectors per block instead of 17 (as in
// src/x86/segment_test_blocks.inl). The empty asm names the vector registers of x86 ("v")
// and ARM ("w"); elsewhere v is returned as it is.
template <class B>
FASTCORNER_XSIMD_INLINE B in_register(const B& v) {
  auto r = static_cast<typename B::register_type>(v);
#if defined(__x86_64__) || defined(__i386__)
  __asm__("" : "+v"(r));
#elif defined(__aarch64__) || defined(__arm__)
  __asm__("" : "+w"(r));
#endif
  return B(r);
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
template <int N, int n, class B, class X>
FASTCORNER_XSIMD_INLINE B best_dark_arc(X x) {
  constexpr int half = N / 2;
  constexpr int L = n % 2 != 0 ? n - 1 : n - 2;
  static_assert(L >= 4 && L <= 10 && L % 2 == 0, "pattern outside 5_8 .. 12_16");
  constexpr detail::ArcWalk<N, L> walk;
  // Phase 1: pair[j] = max(x[2j], x[2j+1]); ends[i] joins the pixels before and after run i,
  // x[2i-1] and x[2i+L] (their min for odd n, their max for even n).
  B pair[half], ends[half];
  B cur = x(0), first = cur;
#pragma GCC unroll 8
  for (int s = 0; s < half; ++s) {
    const int k = walk.even[s];
    if (walk.opens[s] && s != 0) first = cur = x(k);
    const B odd = in_register(x(k + 1));
    pair[k / 2] = vmax(cur, odd);
    const B next = walk.closes[s] ? first : in_register(x((k + 2 + L) % N));
    ends[(k / 2 + 1) % half] = n % 2 != 0 ? vmin(odd, next) : vmax(odd, next);
    cur = next;
  }
  // Phase 2, arc by arc: run i is the max of pair[i .. i + L/2 - 1], each four made just
  // before the first arc that needs it.
  B four[half];
  auto make_four = [&](int j) __attribute__((always_inline)) {
    four[j] = vmax(pair[j], pair[(j + 1) % half]);
  };
  make_four(0);
  if (L >= 8) make_four(1);
  B best(static_cast<std::uint8_t>(0));
#pragma GCC unroll 8
  for (int i = 0; i < half; ++i) {
    if (L >= 8 && i + 2 < half) make_four(i + 2);
    else if (L < 8 && i + 1 < half) make_four(i + 1);
    B run;
    if (L == 4) run = four[i];
    else if (L == 6) run = vmax(four[i], pair[(i + 2) % half]);
    else if (L == 8) run = vmax(four[i], four[(i + 2) % half]);
    else run = vmax(vmax(four[i], four[(i + 2) % half]), pair[(i + 4) % half]);
    // odd n: arcs 2i-1 .. 2i+L-1 and 2i .. 2i+L; even n: arcs 2i .. 2i+L+1 (the next pair)
    // and 2i-1 .. 2i+L (both neighbours)
    const B ext = n % 2 != 0 ? ends[i] : vmin(pair[(i + L / 2) % half], ends[i]);
    const B arc = vmax(run, ext);
    best = i == 0 ? arc : vmin(best, arc);
  }
  return best;
}

// Loads ring pixels 0 .. N-1 of the B::size centres starting at x (k folds to a constant).
template <int N, class B>
FASTCORNER_XSIMD_INLINE void load_ring(const RowWindow<N>& w, int x, B* ring) {
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) ring[k] = B::load_unaligned(w.ring(k, x));
}

// Stage 1, the cardinal pre-test of the block at x: a necessary condition on ring pixels 0,
// N/4, N/2, 3N/4, thresholded after the min/max reductions (saturation is monotone). True
// when any lane may be a corner of either polarity.
template <int N, int n, class B>
FASTCORNER_XSIMD_INLINE bool cardinal_test(const RowWindow<N>& w, int x, const B& t) {
  constexpr int q = N / 4;
  const B p = B::load_unaligned(w.row[Circle<N>::kRadius] + x);
  // (each of the four has two uses, a max and a min: loaded once)
  const B a = in_register(B::load_unaligned(w.ring(0, x)));
  const B b = in_register(B::load_unaligned(w.ring(q, x)));
  const B c = in_register(B::load_unaligned(w.ring(2 * q, x)));
  const B d = in_register(B::load_unaligned(w.ring(3 * q, x)));
  // A lane passes iff bright_key > p + t (dark_key < p - t).
  B bright_key, dark_key;
  if (n >= 3 * q) {  // three of the four: both of one opposite pair, one of the other
    bright_key = vmax(vmin(vmin(a, c), vmax(b, d)), vmin(vmin(b, d), vmax(a, c)));
    dark_key = vmin(vmax(vmax(a, c), vmin(b, d)), vmax(vmax(b, d), vmin(a, c)));
  } else {  // one of each opposite pair
    bright_key = vmin(vmax(a, c), vmax(b, d));
    dark_key = vmax(vmin(a, c), vmin(b, d));
  }
  return any_nonzero(
      vmax(xsimd::ssub(bright_key, xsimd::sadd(p, t)), xsimd::ssub(xsimd::ssub(p, t), dark_key)));
}

// Stage 2 on the blocks stage 1 let through: N/2 contiguous ring pixels hold one of each
// opposite pair (k, k + N/2), and an arc of n > N/2 both ends of one pair. So a bright corner
// needs min over k of max(x_k, x_k+N/2) > p + t and max over k of their min > p + t; dark is
// the dual. A third of the exact test's cost. The two exclude each other; not_dark gets the
// lanes that are not dark candidates (0xff).
template <int N, int n, class B>
FASTCORNER_XSIMD_INLINE bool opposite_pairs_test(const RowWindow<N>& w, int x, const B& t,
                                                 std::uint8_t* not_dark) {
  constexpr int half = N / 2;
  const B zero(static_cast<std::uint8_t>(0));
  const B p = B::load_unaligned(w.row[Circle<N>::kRadius] + x);
  B ring[N];
  load_ring<N>(w, x, ring);
  B min_p, max_q;
  for (int k = 0; k < half; ++k) {
    const B near = in_register(ring[k]), far = in_register(ring[k + half]);
    min_p = k == 0 ? vmax(near, far) : vmin(min_p, vmax(near, far));
    max_q = k == 0 ? vmin(near, far) : vmax(max_q, vmin(near, far));
  }
  const B bright = xsimd::ssub(vmin(min_p, max_q), xsimd::sadd(p, t));
  const B dark = xsimd::ssub(xsimd::ssub(p, t), vmax(min_p, max_q));
  xsimd::select(dark == zero, B(static_cast<std::uint8_t>(0xff)), zero).store_unaligned(not_dark);
  return any_nonzero(bright | dark);
}

// Stage 3, the exact strength of the block at x, each lane in the polarity stage 2 left it:
// lanes that are not dark candidates are inverted (x -> 255 - x mirrors the strict test and
// the score exactly in saturating arithmetic), so the dark computation gives their bright
// strength. m = max(0, M - t) is non-zero exactly for corners, whose strength is m + t.
// Returns the lanes it stored non-zero, bit i for lane i (the NMS's marks, block_lists.inl).
template <int N, int n, class B>
FASTCORNER_XSIMD_INLINE std::uint64_t lane_polarity_block(const RowWindow<N>& w, int x, const B& t,
                                                          const std::uint8_t* not_dark,
                                                          std::uint8_t* out) {
  const B zero(static_cast<std::uint8_t>(0));
  const B flip = B::load_unaligned(not_dark);
  const B p = B::load_unaligned(w.row[Circle<N>::kRadius] + x) ^ flip;
  B ring[N];
  load_ring<N>(w, x, ring);
  const B best = best_dark_arc<N, n, B>([&](int k) __attribute__((always_inline)) {
    return ring[k] ^ flip;  // made where the walk needs it (best_dark_arc)
  });
  const B m = xsimd::ssub(xsimd::ssub(p, t), best);
  xsimd::select(m == zero, zero, xsimd::sadd(m, t)).store_unaligned(out);
  return u8_nonzero_lanes<typename B::arch_type>::of(m);
}

#include "../common/block_lists.inl"

// One row: zeroed, then the three stages over lists of blocks (block_lists.inl).
template <int N, int n, class B>
FASTCORNER_XSIMD_INLINE void classify_row(const RowWindow<N>& w, int x_begin, int x_end,
                                          const B& t, std::uint8_t* out, std::uint64_t* marks) {
  constexpr int lanes = static_cast<int>(B::size);
  const B zero(static_cast<std::uint8_t>(0));
  const int last = x_end - lanes;  // x_end - x_begin >= lanes
  for (int x = x_begin; x < last; x += lanes) zero.store_unaligned(out + x);
  zero.store_unaligned(out + last);
  run_block_lists<N, n, lanes>(w, x_begin, last, lanes, t, out, marks);
}

// Rows at least one block wide (classify_band).
template <class Arch, int N, int n>
void classify_rows(const detail::BandJob& job) {
  using B = xsimd::batch<std::uint8_t, Arch>;
  constexpr int R = Circle<N>::kRadius;
  const B t(static_cast<std::uint8_t>(job.t_strict));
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

// Rows narrower than one block go through a scratch one block wide, and so back through
// this entry (src/core/narrow_band.hpp).
template <class Arch>
void classify_band(const detail::BandJob& job) {
  constexpr int lanes = static_cast<int>(xsimd::batch<std::uint8_t, Arch>::size);
  if (job.width - 2 * job.radius < lanes) {
    detail::classify_narrow_band(job, lanes, &classify_band<Arch>);
    return;
  }
  switch (job.ring_size * 100 + job.arc) {
    case 1609: classify_rows<Arch, 16, 9>(job); break;
    case 1610: classify_rows<Arch, 16, 10>(job); break;
    case 1611: classify_rows<Arch, 16, 11>(job); break;
    case 1612: classify_rows<Arch, 16, 12>(job); break;
    case 1207: classify_rows<Arch, 12, 7>(job); break;
    case 805: classify_rows<Arch, 8, 5>(job); break;
    default: break;  // the driver validates the pattern; nothing else reaches a kernel
  }
}

}  // namespace
}  // namespace xsimd_kernel
}  // namespace fastcorner

#undef FASTCORNER_XSIMD_INLINE

#endif
