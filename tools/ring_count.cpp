// ring_count: how many ring pixels each segment-test strategy examines per tested pixel,
// on real photographs (the table of docs/tree.md), and a bit-exactness check of the tree
// kernel against the reference kernel on the same photographs.
//
//   ring_count [--thresholds 20,40] IMAGE...
//
// Strategies, per tested pixel, counting the distinct ring pixels whose comparison decides:
// - classic: the paper's fixed-order high-speed test, lazily: ring pixels 0 and N/2 (the
//   paper's 1 and 9), then N/4 and 3N/4 (5 and 13), stopping as soon as no polarity can
//   still pass "(0 or N/2) and (N/4 or 3N/4)" (three of the four for 12_16); survivors then
//   read the rest of the ring: N in all. "pre-test" counts the four-pixel test alone
//   (1 to 4 reads), without the survivors' ring.
// - scalar: what src/scalar/scalar.cpp reads: the four cardinal pixels always, then the
//   whole ring again for survivors (4 + N).
// - tree: the questions the generated tree asks (src/tree/, via tree_decide).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"
#include "gray_image.hpp"
#include "src/core/patterns.hpp"
#include "src/tree/tree_decide.hpp"
#include "int_list.hpp"

namespace {

// Reads of the lazy classic test: returns how many of the 4 were read, sets `survives`.
int classic_reads(const int* st, int n_ring, bool three_of_four, bool* survives) {
  const int q = n_ring / 4;
  const int order[4] = {0, 2 * q, q, 3 * q};
  int bright = 0, dark = 0;  // counts among those read
  for (int i = 0; i < 4; ++i) {
    const int s = st[order[i]];
    bright += s == 1;
    dark += s == 2;
    const int left = 3 - i;
    bool possible_b, possible_d;
    if (three_of_four) {
      possible_b = bright + left >= 3;
      possible_d = dark + left >= 3;
    } else if (i == 1) {  // after the first opposite pair: need one of it
      possible_b = bright > 0;
      possible_d = dark > 0;
    } else {
      possible_b = possible_d = true;  // decided only after a whole pair
      if (i == 3) {
        const bool b1 = st[order[0]] == 1 || st[order[1]] == 1, b2 = st[order[2]] == 1 || st[order[3]] == 1;
        const bool d1 = st[order[0]] == 2 || st[order[1]] == 2, d2 = st[order[2]] == 2 || st[order[3]] == 2;
        possible_b = b1 && b2;
        possible_d = d1 && d2;
      }
    }
    if (!possible_b && !possible_d) {
      *survives = false;
      return i + 1;
    }
  }
  *survives = true;
  return 4;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> thresholds = {20};
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--thresholds" && i + 1 < argc) thresholds = parse_list(argv[++i]);
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "usage: ring_count [--thresholds 20,40] IMAGE...\n");
      return 2;
    } else paths.push_back(a);
  }
  if (paths.empty()) {
    std::fprintf(stderr, "ring_count: no images\n");
    return 2;
  }
  std::vector<fctools::Gray> images(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::string error;
    if (!fctools::load_gray(paths[i], images[i], error)) {
      std::fprintf(stderr, "ring_count: %s: %s\n", paths[i].c_str(), error.c_str());
      return 1;
    }
  }

  int mismatches = 0;
  std::printf("| pattern | t | tested pixels | corners | classic pre-test alone | classic (lazy) + ring | scalar kernel (4 + N) | learned tree |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int pattern = 0; pattern < 6; ++pattern) {
    const fastcorner::detail::PatternShape& shape =
        fastcorner::detail::pattern_shape(static_cast<fastcorner::Pattern>(pattern));
    const int n_ring = shape.ring_size, r = shape.radius;
    const bool three_of_four = shape.arc >= 3 * (n_ring / 4);
    for (int t : thresholds) {
      double tested = 0, corners = 0, pretest = 0, classic = 0, scalar = 0, tree = 0;
      for (const fctools::Gray& g : images) {
        for (int y = r; y < g.height - r; ++y) {
          for (int x = r; x < g.width - r; ++x) {
            const int p = g.at(x, y);
            int st[16];
            for (int k = 0; k < n_ring; ++k) {
              const int v = g.at(x + shape.dx[k], y + shape.dy[k]);
              st[k] = v > p + t ? 1 : v < p - t ? 2 : 0;
            }
            bool survives = false;
            const int c = classic_reads(st, n_ring, three_of_four, &survives);
            pretest += c;
            classic += survives ? n_ring : c;
            scalar += survives ? 4 + n_ring : 4;
            int questions = 0;
            corners += fastcorner::tree::tree_decide(pattern, st, &questions);
            tree += questions;
            tested += 1;
          }
        }
        // The tree kernel against the oracle on this photograph, every keypoint and score.
        fastcorner::Options o;
        o.pattern = static_cast<fastcorner::Pattern>(pattern);
        o.threshold = t;
        o.nms = fastcorner::Nms::none;
        fastcorner::Detector det;
        std::vector<fastcorner::Keypoint> a, b;
        const fastcorner::ImageView view{g.pixels.data(), g.width, g.height, g.width};
        o.kernel = "tree";
        det.detect(view, o, a);
        o.kernel = "reference";
        det.detect(view, o, b);
        bool same = a.size() == b.size();
        for (std::size_t i = 0; same && i < a.size(); ++i)
          same = a[i].x == b[i].x && a[i].y == b[i].y && a[i].score == b[i].score;
        if (!same) ++mismatches;
      }
      std::printf("| %s | %d | %.0f | %.0f | %.3f | %.3f | %.3f | %.3f |\n",
                  fastcorner::pattern_name(static_cast<fastcorner::Pattern>(pattern)), t, tested,
                  corners, pretest / tested, classic / tested, scalar / tested, tree / tested);
    }
  }
  std::printf("\ntree kernel vs reference on these images: %s\n",
              mismatches == 0 ? "identical (every keypoint and score)" : "DIFFERENT");
  return mismatches == 0 ? 0 : 1;
}
