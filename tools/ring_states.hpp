// Ring configurations as bitmasks, shared by the trainer and the ring-count program
// (tools only; the library's kernels never include this).
//
// A configuration of an N-point ring gives every ring pixel one of three states. Packed as
// two masks, `bright` and `dark` (disjoint), a question "is there an arc of n?" is a few
// shifts and ANDs, and a partial configuration (some pixels not yet asked) is exact with a
// third mask `known`: a corner is still possible iff bright|unknown or dark|unknown holds an
// arc, and already certain iff bright or dark does.
#ifndef FASTCORNER_TOOLS_RING_STATES_HPP
#define FASTCORNER_TOOLS_RING_STATES_HPP

#include <cstdint>

#include "src/core/ring_strength.hpp"  // arc_starts, as the plain C++ kernels use it

namespace fctools {

enum RingState : int { kSimilar = 0, kBrighter = 1, kDarker = 2 };

using fastcorner::detail::arc_starts;
inline bool has_arc(unsigned mask, int ring, int arc) { return arc_starts(mask, ring, arc) != 0; }

// A (partial) configuration.
struct Partial {
  unsigned known = 0, bright = 0, dark = 0;
};

inline bool corner_certain(const Partial& p, int ring, int arc) {
  return has_arc(p.bright, ring, arc) || has_arc(p.dark, ring, arc);
}
inline bool corner_possible(const Partial& p, int ring, int arc) {
  const unsigned unknown = ~p.known & ((1u << ring) - 1u);
  return has_arc(p.bright | unknown, ring, arc) || has_arc(p.dark | unknown, ring, arc);
}
// How many arcs (over both polarities) could still be all brighter or all darker.
inline int open_arcs(const Partial& p, int ring, int arc) {
  const unsigned unknown = ~p.known & ((1u << ring) - 1u);
  return __builtin_popcount(arc_starts(p.bright | unknown, ring, arc)) +
         __builtin_popcount(arc_starts(p.dark | unknown, ring, arc));
}
inline Partial with_answer(Partial p, int k, int state) {
  p.known |= 1u << k;
  if (state == kBrighter) p.bright |= 1u << k;
  if (state == kDarker) p.dark |= 1u << k;
  return p;
}

}  // namespace fctools

#endif
