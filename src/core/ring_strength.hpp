// The strength of one pixel known to pass the cheap tests, from its ring bitmasks: the
// plain C++ kernels' (scalar, tree) last step. Those kernels are built with the baseline
// flags only, so sharing these inline functions mixes no instruction sets (docs/STYLE.md,
// pitfall 1); the SIMD kernels have their own reductions.
#ifndef FASTCORNER_SRC_CORE_RING_STRENGTH_HPP
#define FASTCORNER_SRC_CORE_RING_STRENGTH_HPP

#include <cstdint>

#include "kernel.hpp"

namespace fastcorner {
namespace detail {

// Bit k of the result: ring pixels k .. k+arc-1 (circularly) are all set in `mask`.
inline unsigned arc_starts(unsigned mask, int n_ring, int arc) {
  const unsigned doubled = mask | (mask << n_ring);
  unsigned run = doubled;
  for (int i = 1; i < arc; ++i) run &= doubled >> i;
  return run & ((1u << n_ring) - 1u);
}

// Max over the arcs starting at the set bits of `starts` of the min of diff[] along the arc.
inline int best_arc_min(const int* diff, unsigned starts, int n_ring, int arc) {
  int best = 0;
  for (int k = 0; k < n_ring; ++k) {
    if (!((starts >> k) & 1u)) continue;
    int smallest = 255;
    for (int j = 0; j < arc; ++j) {
      int idx = k + j;
      if (idx >= n_ring) idx -= n_ring;
      if (diff[idx] < smallest) smallest = diff[idx];
    }
    if (smallest > best) best = smallest;
  }
  return best;
}

// The strength M of the pixel at c (hi = p + t, lo = p - t), or 0 if it is no corner. Only
// the arcs that pass at t can have their min above t, so the max over all one-sided arcs is
// the max over these.
inline int ring_strength(const std::uint8_t* c, const BandJob& job, int hi, int lo) {
  const int n = job.ring_size, p = c[0];
  unsigned bright = 0, dark = 0;
  int up[kMaxRing], down[kMaxRing];
  for (int k = 0; k < n; ++k) {
    const int v = c[job.ring_offset[k]];
    bright |= static_cast<unsigned>(v > hi) << k;
    dark |= static_cast<unsigned>(v < lo) << k;
    up[k] = v - p;
    down[k] = p - v;
  }
  int m = 0;
  const unsigned bright_starts = arc_starts(bright, n, job.arc);
  const unsigned dark_starts = arc_starts(dark, n, job.arc);
  if (bright_starts) m = best_arc_min(up, bright_starts, n, job.arc);
  if (dark_starts) {
    const int md = best_arc_min(down, dark_starts, n, job.arc);
    if (md > m) m = md;
  }
  return m;
}

}  // namespace detail
}  // namespace fastcorner

#endif
