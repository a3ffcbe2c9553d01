// stage_rates: how often each of the x86 kernels' three tests lets a block through, per
// frame, and what some other pre-tests would let through (the tables of docs/kernels-x86-log.md,
// sixteenth session). A model in plain ints of the tests of src/x86/segment_test_blocks.inl
// for 9_16, on a grid of W-pixel blocks from x = 3 (the kernels' grid is aligned to the row's
// address instead, which moves the figures by a few thousandths), not a timing.
//
//   stage_rates [--threshold T] IMAGE...       each at its own size and at 1920x1080
//
// Per frame and block width (32: avx2; 64: avx512), the fraction of blocks that hold a pixel
// passing:
// - s1:   stage 1, the cardinal test: (x0 or x8) and (x4 or x12) all brighter, or darker;
// - s2:   stage 2, the opposite pairs: every pair (k, k + 8) holds a brighter pixel and one
//         pair is all brighter (or darker), which implies s1;
// - corner: a corner (9 contiguous ring pixels);
// and lanes/s2, the stage-2 pixels per stage-2 block; one-pol, the share of stage-2 blocks
// whose stage-2 pixels are all of one polarity. Other tests, as fractions of blocks:
// - vert: stage 1 from the vertical pair alone, (x0 or x8) brighter or darker: no pixel
//         beside the centre, so no shifts;
// - diag: stage 1 and pairs (2, 10) and (6, 14) too (a stage between 1 and 2);
// - tileR: the blocks of R-row tiles (R = 2, 3, 4) that a test per tile lets through: some
//         row's pixel could pass stage 1 given the column's largest and smallest centre
//         over the tile's rows and ring pixel over the rows above and below (x +- 3
//         beside). For R = 3 the rows above and below are the groups of three next to the
//         tile's own, so each group's extremes serve three tiles.
// The model's corners are checked against the detector's (Nms::none) on every frame: the
// tool fails if they differ.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/photographs.hpp"
#include "fastcorner/fastcorner.hpp"
#include "src/core/circles.hpp"

namespace {

using Ring = fastcorner::detail::Circle<16>;

struct Counts {
  long blocks = 0, s1 = 0, s2 = 0, corner = 0, s2_lanes = 0, one_polarity = 0, vert = 0, diag = 0;
  long corner_pixels = 0;  // checked against the detector's count (main)
  long tiles[5] = {}, tile_pass[5] = {};  // by the tile's rows R (2, 3, 4)
};

bool is_corner(const int* r, int p, int t) {
  for (int polarity = 0; polarity < 2; ++polarity)
    for (int s = 0; s < 16; ++s) {
      int j = 0;
      while (j < 9 && (polarity == 0 ? r[(s + j) % 16] > p + t : r[(s + j) % 16] < p - t)) ++j;
      if (j == 9) return true;
    }
  return false;
}

void count_blocks(const fastcorner_bench::Frame& f, int W, int t, Counts& c) {
  const int w = f.width, h = f.height;
  const std::uint8_t* img = f.pixels.data();
  auto at = [&](int x, int y) { return static_cast<int>(img[y * w + x]); };
  for (int y = 3; y < h - 3; ++y)
    for (int x0 = 3; x0 + W <= w - 3; x0 += W) {
      bool s1 = false, s2 = false, corner = false, vert = false, diag = false, bright = false,
           dark = false;
      int lanes = 0;
      for (int x = x0; x < x0 + W; ++x) {
        const int p = at(x, y);
        int r[16];
        for (int k = 0; k < 16; ++k) r[k] = at(x + Ring::dx[k], y + Ring::dy[k]);
        vert |= std::max(r[0], r[8]) > p + t || std::min(r[0], r[8]) < p - t;
        const int b1 = std::min(std::max(r[0], r[8]), std::max(r[4], r[12]));
        const int d1 = std::max(std::min(r[0], r[8]), std::min(r[4], r[12]));
        if (!(b1 > p + t || d1 < p - t)) continue;
        s1 = true;
        const int b8 = std::min({b1, std::max(r[2], r[10]), std::max(r[6], r[14])});
        const int d8 = std::max({d1, std::min(r[2], r[10]), std::min(r[6], r[14])});
        diag |= b8 > p + t || d8 < p - t;
        int min_p = 255, max_q = 0;
        for (int k = 0; k < 8; ++k) {
          min_p = std::min(min_p, std::max(r[k], r[k + 8]));
          max_q = std::max(max_q, std::min(r[k], r[k + 8]));
        }
        const bool b2 = std::min(min_p, max_q) > p + t, d2 = std::max(min_p, max_q) < p - t;
        if (!b2 && !d2) continue;
        s2 = true;
        ++lanes;
        bright |= b2;
        dark |= d2;
        const bool is = is_corner(r, p, t);
        corner |= is;
        c.corner_pixels += is;
      }
      ++c.blocks;
      c.s1 += s1;
      c.s2 += s2;
      c.corner += corner;
      c.s2_lanes += lanes;
      c.one_polarity += s2 && !(bright && dark);
      c.vert += vert;
      c.diag += diag;
    }
}

// The R-row tile test: per column, the centres' largest and smallest over rows y0 .. y0 + R - 1
// and the vertical ring pixels' over the rows 3 above and below them.
void count_tiles(const fastcorner_bench::Frame& f, int W, int t, int R, Counts& c) {
  const int w = f.width, h = f.height;
  const std::uint8_t* img = f.pixels.data();
  std::vector<int> p_max(w), p_min(w), v_max(w), v_min(w);
  for (int y0 = 3; y0 + R <= h - 3; y0 += R) {
    for (int x = 0; x < w; ++x) {
      p_max[x] = 0, p_min[x] = 255, v_max[x] = 0, v_min[x] = 255;
      for (int y = y0; y < y0 + R; ++y) {
        const int v = img[y * w + x];
        p_max[x] = std::max(p_max[x], v), p_min[x] = std::min(p_min[x], v);
        for (int ring_y : {y - 3, y + 3}) {
          const int u = img[ring_y * w + x];
          v_max[x] = std::max(v_max[x], u), v_min[x] = std::min(v_min[x], u);
        }
      }
    }
    for (int x0 = 3; x0 + W <= w - 3; x0 += W) {
      bool pass = false;
      for (int x = x0; x < x0 + W && !pass; ++x) {
        const int bright_key = std::min(v_max[x], std::max(p_max[x - 3], p_max[x + 3]));
        const int dark_key = std::max(v_min[x], std::min(p_min[x - 3], p_min[x + 3]));
        pass = bright_key > p_min[x] + t || dark_key < p_max[x] - t;
      }
      ++c.tiles[R];
      c.tile_pass[R] += pass;
    }
  }
}

double rate(const Counts& c, int R) {
  return c.tiles[R] != 0 ? static_cast<double>(c.tile_pass[R]) / c.tiles[R] : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  int t = 20;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threshold") == 0 && i + 1 < argc) t = std::atoi(argv[++i]);
    else paths.push_back(argv[i]);
  }
  if (paths.empty() || t < 0 || t > 255) {
    std::fprintf(stderr, "usage: stage_rates [--threshold T] IMAGE...\n");
    return 2;
  }
  std::vector<fastcorner_bench::Frame> frames;
  std::string error;
  if (!fastcorner_bench::load_ab_frames(paths, frames, error)) {
    std::fprintf(stderr, "stage_rates: %s\n", error.c_str());
    return 1;
  }
  std::printf("9_16, t = %d: fractions of W-pixel blocks (the columns: tools/stage_rates.cpp)\n\n", t);
  std::printf("| frame | W | s1 | s2 | corner | lanes/s2 | one-pol | vert | diag | tile2 | tile3 | tile4 |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  fastcorner::Detector detector;
  fastcorner::Options raw;  // every corner, to check the model against
  raw.threshold = t;
  raw.nms = fastcorner::Nms::none;
  std::vector<fastcorner::Keypoint> corners;
  for (int W : {32, 64})
    for (const fastcorner_bench::Frame& f : frames) {
      Counts c;
      count_blocks(f, W, t, c);
      for (int R : {2, 3, 4}) count_tiles(f, W, t, R, c);
      // The model's blocks stop short of the right edge; its corners there must be the
      // detector's.
      const fastcorner::Result r = detector.detect(f.view(), raw, corners);
      long in_blocks = 0;
      for (const fastcorner::Keypoint& k : corners) in_blocks += k.x < 3 + (f.width - 6) / W * W;
      if (!r.ok() || in_blocks != c.corner_pixels) {
        std::fprintf(stderr, "stage_rates: %s %s: the model finds %ld corners, the detector %ld\n",
                     f.photo.c_str(), f.size.c_str(), c.corner_pixels, in_blocks);
        return 1;
      }
      const double b = static_cast<double>(c.blocks);
      std::printf("| %s %s | %d | %.3f | %.3f | %.3f | %.1f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                  f.photo.c_str(), f.size.c_str(), W, c.s1 / b, c.s2 / b, c.corner / b,
                  c.s2 != 0 ? static_cast<double>(c.s2_lanes) / c.s2 : 0.0,
                  c.s2 != 0 ? static_cast<double>(c.one_polarity) / c.s2 : 0.0, c.vert / b,
                  c.diag / b, rate(c, 2), rate(c, 3), rate(c, 4));
    }
  return 0;
}
