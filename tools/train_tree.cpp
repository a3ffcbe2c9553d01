// train_tree: learns, with ID3, the order in which to question ring pixels (Rosten and
// Drummond 2006, section 2.2) and writes one C++ decision function per pattern into
// src/tree/. The photographs decide the questions; the exactness of every leaf does not
// depend on them (id3_tree.cpp).
//
//   train_tree --out DIR [--thresholds 10,20,40] [--pattern 9_16 ...] IMAGE...
//
// Every tested pixel of every image, at every threshold, gives one configuration (the
// brighter and darker masks of its ring); identical configurations are merged with their
// count as the weight. Deterministic: the same images give the same source, byte for byte.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "gray_image.hpp"
#include "id3_tree.hpp"
#include "src/core/patterns.hpp"
#include "tree_codegen.hpp"
#include "int_list.hpp"

namespace {

using fastcorner::Pattern;

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  std::vector<int> thresholds = {10, 20, 40};
  std::vector<std::string> patterns, images;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--thresholds" && i + 1 < argc) thresholds = parse_list(argv[++i]);
    else if (a == "--pattern" && i + 1 < argc) patterns.push_back(argv[++i]);
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "usage: train_tree --out DIR [--thresholds 10,20,40] [--pattern P]... IMAGE...\n");
      return 2;
    } else images.push_back(a);
  }
  if (out_dir.empty() || images.empty()) {
    std::fprintf(stderr, "train_tree: need --out DIR and at least one image\n");
    return 2;
  }
  if (patterns.empty()) patterns = {"9_16", "10_16", "11_16", "12_16", "7_12", "5_8"};

  std::vector<fctools::Gray> gray(images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    std::string error;
    if (!fctools::load_gray(images[i], gray[i], error)) {
      std::fprintf(stderr, "train_tree: %s: %s\n", images[i].c_str(), error.c_str());
      return 1;
    }
  }

  for (const std::string& name : patterns) {
    int index = -1;
    for (int p = 0; p < 6; ++p)
      if (name == fastcorner::pattern_name(static_cast<Pattern>(p))) index = p;
    if (index < 0) {
      std::fprintf(stderr, "train_tree: unknown pattern %s\n", name.c_str());
      return 2;
    }
    const fastcorner::detail::PatternShape& shape =
        fastcorner::detail::pattern_shape(static_cast<Pattern>(index));
    const int n_ring = shape.ring_size, arc = shape.arc, r = shape.radius;

    // Configurations, merged: key = bright | dark << 16.
    std::unordered_map<std::uint32_t, double> counts;
    double pixels = 0;
    for (const fctools::Gray& g : gray) {
      for (int t : thresholds) {
        for (int y = r; y < g.height - r; ++y) {
          for (int x = r; x < g.width - r; ++x) {
            const int p = g.at(x, y);
            unsigned bright = 0, dark = 0;
            for (int k = 0; k < n_ring; ++k) {
              const int v = g.at(x + shape.dx[k], y + shape.dy[k]);
              bright |= static_cast<unsigned>(v > p + t) << k;
              dark |= static_cast<unsigned>(v < p - t) << k;
            }
            counts[bright | dark << 16] += 1.0;
            pixels += 1;
          }
        }
      }
    }
    // Sorted by key so that the tree does not depend on the hash map's order.
    std::vector<fctools::Sample> samples;
    samples.reserve(counts.size());
    for (const auto& kv : counts) {
      const unsigned bright = kv.first & 0xffffu, dark = kv.first >> 16;
      samples.push_back({bright, dark, kv.second,
                         fctools::has_arc(bright, n_ring, arc) || fctools::has_arc(dark, n_ring, arc)});
    }
    std::sort(samples.begin(), samples.end(), [](const fctools::Sample& a, const fctools::Sample& b) {
      return a.bright != b.bright ? a.bright < b.bright : a.dark < b.dark;
    });
    const std::vector<fctools::Sample> training = samples;
    const fctools::Tree tree = fctools::train_id3(samples, n_ring, arc);

    double asked = 0, asked_until_pure = 0;
    for (const fctools::Sample& s : training) {
      int q = 0, qp = 0;
      fctools::tree_classify(tree, s.bright, s.dark, &q, &qp);
      asked += q * s.weight;
      asked_until_pure += qp * s.weight;
    }
    std::string provenance = "// Trained on";
    for (const std::string& im : images) provenance += " " + base_name(im);
    provenance += "\n// at thresholds";
    for (int t : thresholds) provenance += " " + std::to_string(t);
    char line[256];
    std::snprintf(line, sizeof line,
                  "; %.0f pixels, %zu distinct configurations.\n"
                  "// %zu nodes: %d questions chosen by information gain, %d by completion.\n"
                  "// Questions per pixel on the training data: %.3f (%.3f until the training\n"
                  "// samples at the node all have one label).\n\n",
                  pixels, training.size(), tree.nodes.size(), tree.data_splits,
                  tree.completion_splits, asked / pixels, asked_until_pure / pixels);
    provenance += line;

    const std::string path = out_dir + "/tree_" + name + ".hpp";
    std::ofstream f(path, std::ios::binary);
    f << fctools::tree_source(tree, name, provenance);
    if (!f) {
      std::fprintf(stderr, "train_tree: cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("%-6s %8zu nodes (%d by gain, %d by completion), questions/pixel on training data "
                "%.3f (%.3f until data-pure) -> %s\n",
                name.c_str(), tree.nodes.size(), tree.data_splits, tree.completion_splits,
                asked / pixels, asked_until_pure / pixels, path.c_str());
  }
  return 0;
}
