// The "tree" kernel: the segment test as the decision tree learned by tools/train_tree
// (Rosten and Drummond 2006), one generated tree per pattern. The tree reads ring pixels
// one at a time in the order the training photographs made cheapest, so most pixels are
// rejected after two or three reads. Only for corners does it read the whole ring, to
// compute the strength (max over the passing arcs of the min difference).
#include "../../dispatch/kernels.hpp"
#include "../core/ring_strength.hpp"
#include "tree_ring.hpp"

namespace fastcorner {
namespace tree {
namespace {

// The strength of a pixel the tree called a corner, out of the loop: inlined into each
// pattern's loop it made the tree kernel 7% slower (10 to 15% at 1920x1080; the loop is
// mostly the tree's branches, and corners are rare).
__attribute__((noinline)) int corner_strength(const std::uint8_t* c, const detail::BandJob& job,
                                              int hi, int lo) {
  return detail::ring_strength(c, job, hi, lo);
}

template <int (*Tree)(const PixelRing&)>
void classify_rows(const detail::BandJob& job) {
  std::ptrdiff_t offset[detail::kMaxRing];
  for (int k = 0; k < detail::kMaxRing; ++k) offset[k] = job.ring_offset[k];
  for (int y = job.y_begin; y < job.y_end; ++y) {
    const std::uint8_t* row = job.image + y * job.stride;
    std::uint8_t* out = job.strength + (y - job.y_begin) * job.strength_stride;
    for (int x = job.radius; x < job.width - job.radius; ++x) {
      const std::uint8_t* c = row + x;
      const int hi = c[0] + job.t_strict, lo = c[0] - job.t_strict;
      const PixelRing ring{c, offset, hi, lo};
      out[x] = (Tree(ring) & 1) ? static_cast<std::uint8_t>(corner_strength(c, job, hi, lo)) : 0;
    }
  }
}

}  // namespace

void classify_band(const detail::BandJob& job) {
  switch (job.pattern) {
    case 0: return classify_rows<tree_9_16<PixelRing>>(job);
    case 1: return classify_rows<tree_10_16<PixelRing>>(job);
    case 2: return classify_rows<tree_11_16<PixelRing>>(job);
    case 3: return classify_rows<tree_12_16<PixelRing>>(job);
    case 4: return classify_rows<tree_7_12<PixelRing>>(job);
    case 5: return classify_rows<tree_5_8<PixelRing>>(job);
    default: return reference::classify_band(job);  // no tree: the exact oracle
  }
}

}  // namespace tree
}  // namespace fastcorner
