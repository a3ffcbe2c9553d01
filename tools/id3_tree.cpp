// ID3 (three-way splits by information gain, recursion until every leaf is pure), with a
// purity test that is exact for all 3^N configurations rather than for the samples.
//
// A node is the set of ring pixels asked so far and their answers (a Partial). It is a
// leaf only when every completion of those answers has the same segment-test label
// (corner_certain or !corner_possible, a few mask operations), so the tree equals the
// segment test by construction. The training samples only choose the questions: the one
// with the largest information gain over the samples that reach the node. Where the
// samples cannot choose (none reach the node, or they all have one label although the
// node is not yet decided), the question is the one whose answers decide the most sample
// weight at once (without samples, the most of the three answers), then the one that
// leaves the fewest arcs open.
#include "id3_tree.hpp"

#include <cmath>

namespace fctools {
namespace {

double entropy(double corners, double others) {
  const double total = corners + others;
  double h = 0.0;
  if (corners > 0) h -= corners * std::log2(corners / total);
  if (others > 0) h -= others * std::log2(others / total);
  return h;  // total bits, not per sample: gains compare without dividing
}

int state_of(const Sample& s, int k) {
  if ((s.bright >> k) & 1u) return kBrighter;
  if ((s.dark >> k) & 1u) return kDarker;
  return kSimilar;
}

class Builder {
 public:
  Builder(std::vector<Sample>& samples, int ring, int arc) : s_(samples), ring_(ring), arc_(arc) {
    tree_.ring = ring;
    tree_.arc = arc;
    scratch_.resize(samples.size());
  }

  Tree run() {
    build(0, s_.size(), Partial{});
    return std::move(tree_);
  }

 private:
  int build(std::size_t begin, std::size_t end, const Partial& p) {
    const int id = static_cast<int>(tree_.nodes.size());
    tree_.nodes.emplace_back();
    bool seen[2] = {false, false};
    for (std::size_t i = begin; i < end; ++i) seen[s_[i].corner] = true;
    tree_.nodes[id].data_pure = !(seen[0] && seen[1]);
    if (corner_certain(p, ring_, arc_) || !corner_possible(p, ring_, arc_)) {
      tree_.nodes[id].corner = corner_certain(p, ring_, arc_);
      return id;
    }
    const int k = choose_question(begin, end, p);
    tree_.nodes[id].question = k;

    // Three-way stable partition of [begin, end) by the answer at k.
    std::size_t bounds[4];
    std::size_t out = begin;
    for (int state = 0; state < 3; ++state) {
      bounds[state] = out;
      for (std::size_t i = begin; i < end; ++i)
        if (state_of(s_[i], k) == state) scratch_[out++] = s_[i];
    }
    bounds[3] = end;
    for (std::size_t i = begin; i < end; ++i) s_[i] = scratch_[i];

    for (int state = 0; state < 3; ++state) {
      const int child = build(bounds[state], bounds[state + 1], with_answer(p, k, state));
      tree_.nodes[id].child[state] = child;
    }
    return id;
  }

  int choose_question(std::size_t begin, std::size_t end, const Partial& p) {
    double w[kMaxRingTools][3][2] = {};
    double corners = 0, others = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const Sample& s = s_[i];
      (s.corner ? corners : others) += s.weight;
      for (int k = 0; k < ring_; ++k)
        if (!((p.known >> k) & 1u)) w[k][state_of(s, k)][s.corner ? 1 : 0] += s.weight;
    }
    const double parent = entropy(corners, others);
    int best = -1;
    double best_gain = 1e-9 * (corners + others);
    if (corners > 0 && others > 0) {
      for (int k = 0; k < ring_; ++k) {
        if ((p.known >> k) & 1u) continue;
        double children = 0;
        for (int state = 0; state < 3; ++state) children += entropy(w[k][state][1], w[k][state][0]);
        const double gain = parent - children;
        if (gain > best_gain) {
          best_gain = gain;
          best = k;
        }
      }
    }
    if (best >= 0) {
      ++tree_.data_splits;
      return best;
    }
    ++tree_.completion_splits;
    const bool have_data = corners + others > 0;
    // Lexicographic: first the weight whose answer still leaves the node undecided, then
    // the weighted number of arcs still open.
    double best_undecided = 1e300, best_open = 1e300;
    for (int k = 0; k < ring_; ++k) {
      if ((p.known >> k) & 1u) continue;
      double undecided = 0, open = 0;
      for (int state = 0; state < 3; ++state) {
        const double weight = have_data ? w[k][state][0] + w[k][state][1] : 1.0;
        const Partial child = with_answer(p, k, state);
        const int arcs = open_arcs(child, ring_, arc_);
        open += weight * arcs;
        if (!corner_certain(child, ring_, arc_) && corner_possible(child, ring_, arc_))
          undecided += weight;
      }
      if (undecided < best_undecided || (undecided == best_undecided && open < best_open)) {
        best_undecided = undecided;
        best_open = open;
        best = k;
      }
    }
    return best;
  }

  static constexpr int kMaxRingTools = 16;
  std::vector<Sample>& s_;
  std::vector<Sample> scratch_;
  int ring_, arc_;
  Tree tree_;
};

}  // namespace

Tree train_id3(std::vector<Sample>& samples, int ring, int arc) {
  return Builder(samples, ring, arc).run();
}

bool tree_classify(const Tree& tree, unsigned bright, unsigned dark, int* questions,
                   int* until_data_pure) {
  int node = 0, asked = 0, pure_at = -1;
  while (tree.nodes[node].question >= 0) {
    if (pure_at < 0 && tree.nodes[node].data_pure) pure_at = asked;
    const int k = tree.nodes[node].question;
    const int state = ((bright >> k) & 1u) ? kBrighter : ((dark >> k) & 1u) ? kDarker : kSimilar;
    node = tree.nodes[node].child[state];
    ++asked;
  }
  if (questions) *questions = asked;
  if (until_data_pure) *until_data_pure = pure_at < 0 ? asked : pure_at;
  return tree.nodes[node].corner;
}

}  // namespace fctools
