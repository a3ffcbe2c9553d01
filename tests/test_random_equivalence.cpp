// Every compiled kernel against the reference oracle, bit for bit, on random images of
// several content models, every option combination, random sizes, strides and offsets.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "src/core/circles.hpp"
#include "support/test_images.hpp"

namespace {

using fastcorner::Keypoint;

std::vector<std::string> usable_kernels() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (std::string(k.name) != "reference") names.push_back(k.name);
  }
  return names;
}

// FASTCORNER_TEST_SCALE, a number in (0, 1] (default 1), scales the 10,000 images per
// pattern. Only the ARM CI under qemu sets it (docs/cross.md): emulation makes the full
// count too slow for the CI budget there. Anything else means 1.
int images_per_pattern() {
  const char* env = std::getenv("FASTCORNER_TEST_SCALE");
  double scale = env != nullptr ? std::atof(env) : 1.0;
  if (!(scale > 0.0) || scale > 1.0) scale = 1.0;
  const int n = static_cast<int>(10000 * scale + 0.5);
  return n < 1 ? 1 : n;
}

// FASTCORNER_TEST_SHARD=k/n runs only the random images i with i % n == k, so that n
// processes side by side cover the whole count (the ARM CI runs the NEON kernel's 10,000
// per pattern under qemu as two). Unset or malformed: every image.
struct Shard {
  int index = 0, count = 1;
};
Shard test_shard() {
  Shard s;
  const char* env = std::getenv("FASTCORNER_TEST_SHARD");
  int k = 0, n = 0;
  if (env != nullptr && std::sscanf(env, "%d/%d", &k, &n) == 2 && n >= 1 && k >= 0 && k < n) s = Shard{k, n};
  return s;
}

// FASTCORNER_TEST_ALSO=k1,k2,...: kernels that MatchesReferenceOnRandomImages holds against
// the same reference keypoints as its own, image by image. Under qemu the reference is
// nearly all of the time (88% natively, perf), so the ARM CI runs the three NEON kernels'
// 10,000 images per pattern as one run of neon with the other two here (docs/cross.md).
std::vector<std::string> also_kernels() {
  std::vector<std::string> names;
  const char* env = std::getenv("FASTCORNER_TEST_ALSO");
  std::stringstream list(env != nullptr ? env : "");
  for (std::string name; std::getline(list, name, ',');)
    if (!name.empty()) names.push_back(name);
  return names;
}

class KernelEquivalence : public ::testing::TestWithParam<std::string> {};

bool same(const std::vector<Keypoint>& a, const std::vector<Keypoint>& b, std::string* why) {
  if (a.size() != b.size()) {
    *why = "count " + std::to_string(a.size()) + " vs reference " + std::to_string(b.size());
  }
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].score != b[i].score) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "first difference at #%zu: (%d,%d,%d) vs reference (%d,%d,%d)",
                    i, a[i].x, a[i].y, a[i].score, b[i].x, b[i].y, b[i].score);
      *why += (why->empty() ? "" : "; ") + std::string(buf);
      return false;
    }
  }
  return a.size() == b.size();
}

// Why `kernel` cannot run here, or "" when it can.
std::string skip_reason(const std::string& kernel) {
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (kernel != k.name) continue;
    if (!k.compiled) return kernel + " is not compiled into this build";
    if (!k.supported) return "this CPU cannot run " + kernel;
    return "";
  }
  return "no kernel is named " + kernel;
}

// Detects with the reference and with each of `kernels` (options o otherwise) and compares.
::testing::AssertionResult matches_reference(fastcorner::Detector& det_kernel,
                                             fastcorner::Detector& det_ref,
                                             const fctest::OwnedImage& img, fastcorner::Options o,
                                             const std::vector<std::string>& kernels) {
  std::vector<Keypoint> got, want;
  o.kernel = "reference";
  const fastcorner::Result rr = det_ref.detect(img.view(), o, want);
  if (!rr.ok()) return ::testing::AssertionFailure() << "reference: " << rr.message;
  for (const std::string& kernel : kernels) {
    o.kernel = kernel.c_str();
    const fastcorner::Result rk = det_kernel.detect(img.view(), o, got);
    if (!rk.ok()) return ::testing::AssertionFailure() << kernel << ": " << rk.message;
    std::string why;
    if (!same(got, want, &why))
      return ::testing::AssertionFailure() << kernel << " differs from reference: " << why;
  }
  return ::testing::AssertionSuccess();
}
::testing::AssertionResult matches_reference(fastcorner::Detector& det_kernel,
                                             fastcorner::Detector& det_ref,
                                             const fctest::OwnedImage& img, fastcorner::Options o,
                                             const std::string& kernel) {
  return matches_reference(det_kernel, det_ref, img, o, std::vector<std::string>{kernel});
}

TEST_P(KernelEquivalence, MatchesReferenceOnRandomImages) {
  const std::string kernel = GetParam();
  const std::string skip = skip_reason(kernel);
  if (!skip.empty()) GTEST_SKIP() << skip;

  std::vector<std::string> kernels{kernel};
  for (const std::string& also : also_kernels()) {
    const std::string why = skip_reason(also);
    ASSERT_TRUE(why.empty()) << "FASTCORNER_TEST_ALSO names " << also << ": " << why;
    std::printf("FASTCORNER_TEST_ALSO: %s too, against the same reference keypoints\n", also.c_str());
    kernels.push_back(also);
  }
  const int kImagesPerPattern = images_per_pattern();
  if (kImagesPerPattern != 10000)
    std::printf("FASTCORNER_TEST_SCALE: %d images per pattern instead of 10000\n", kImagesPerPattern);
  const Shard shard = test_shard();
  if (shard.count != 1)
    std::printf("FASTCORNER_TEST_SHARD: the images i with i %% %d == %d\n", shard.count, shard.index);
  const int thresholds[] = {0, 1, 2, 5, 10, 20, 40, 80, 128, 200, 254, 255};
  fastcorner::Detector det_kernel, det_ref;
  for (int pattern = 0; pattern < 6; ++pattern) {
    for (int i = shard.index; i < kImagesPerPattern; i += shard.count) {
      const unsigned seed = 1000003u * pattern + i;
      std::mt19937 rng(seed);
      std::uniform_int_distribution<int> u(0, 1 << 30);
      // Widths up to 262 one time in four, so that every tail length after one, two and three
      // full blocks of a 64-lane kernel occurs: 6 + 3 * 64 + 63 = 261 for the radius-3 circle
      // (issue 3 asks for 7 .. 3 * 32 + 7; until the thirty-first session the widths stopped at
      // 200, and a kernel wrong only on tails of 59 to 63 pixels after three blocks passed here).
      const int w = u(rng) % 4 == 0 ? 1 + u(rng) % 262 : 1 + u(rng) % 110;
      const int h = u(rng) % 8 == 0 ? 1 + u(rng) % 200 : 1 + u(rng) % 24;
      const std::ptrdiff_t stride = w + (u(rng) % 3 == 0 ? u(rng) % 70 : 0);
      const std::size_t offset = u(rng) % 64;
      fctest::OwnedImage img = fctest::make_image(w, h, stride, offset);
      const auto content = static_cast<fctest::Content>(u(rng) % static_cast<int>(fctest::Content::count));
      fctest::fill(img, content, rng);
      if (u(rng) % 32 == 0) {  // flat images too: one value, often 0 or 255
        const int pick = u(rng) % 4;
        const int v = pick == 0 ? 0 : pick == 1 ? 255 : u(rng) % 256;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) img.at(x, y) = static_cast<std::uint8_t>(v);
      }
      const auto combos = fctest::all_option_combinations(thresholds[u(rng) % 12]);
      fastcorner::Options o = combos[u(rng) % combos.size()];
      o.pattern = static_cast<fastcorner::Pattern>(pattern);
      if (o.comparison == fastcorner::Comparison::inclusive && o.threshold == 0) o.threshold = 1;
      ASSERT_TRUE(matches_reference(det_kernel, det_ref, img, o, kernels))
          << "seed=" << seed << " " << w << "x" << h << " stride=" << stride
          << " offset=" << offset << " content=" << fctest::content_name(content) << " "
          << fctest::describe(o);
    }
  }
}

// Rows much wider than the random images: chunk boundaries of every row driver (64 blocks
// of 16 to 64 pixels in the x86 kernels, 128 in the NEON and portable ones, 64 blocks of 64
// with lane compaction) and their first and last blocks
// at every alignment. In the "all candidates" rows every pixel passes the cardinal pre-test:
// pixels alternate between 0 and 255 so that the four cardinal ring pixels (1, 2 or 3 away)
// always hold the other value; the compacting kernel then stages the most lanes a chunk can.
TEST_P(KernelEquivalence, MatchesReferenceOnWideRows) {
  const std::string kernel = GetParam();
  const std::string skip = skip_reason(kernel);
  if (!skip.empty()) GTEST_SKIP() << skip;
  fastcorner::Detector det_kernel, det_ref;
  std::mt19937 rng(12345);
  for (int pattern = 0; pattern < 6; ++pattern) {
    const int radius = pattern <= 3 ? 3 : pattern == 4 ? 2 : 1;  // 9..12_16, 7_12, 5_8
    for (const int w : {1151, 8400}) {
      for (const std::size_t offset : {std::size_t{0}, std::size_t{37}}) {
        for (const bool all_candidates : {true, false}) {
          const int h = 9;
          fctest::OwnedImage img = fctest::make_image(w, h, w, offset);
          if (all_candidates) {
            const int step = radius == 2 ? 2 : 1;  // x + y changes parity at distance `radius`
            for (int y = 0; y < h; ++y)
              for (int x = 0; x < w; ++x)
                img.at(x, y) = ((x + y) / step) % 2 != 0 ? 255 : 0;
          } else {
            fctest::fill(img, fctest::Content::uniform_noise, rng);
          }
          fastcorner::Options o;
          o.pattern = static_cast<fastcorner::Pattern>(pattern);
          o.threshold = all_candidates ? 0 : 20;
          ASSERT_TRUE(matches_reference(det_kernel, det_ref, img, o, kernel))
              << w << "x" << h << " offset=" << offset
              << (all_candidates ? " all candidates " : " noise ") << fctest::describe(o);
        }
      }
    }
  }
}

// Rings of one arc of n pixels of one polarity and the other N - n of the other: the arc
// holds both pixels of n - N/2 opposite pairs, and every other pair holds one pixel of each
// polarity. So where neither cardinal pair is one of the arc's, the cardinal pre-test passes
// for both polarities (never for 12_16, which asks three of the four), and only the second
// stage (all opposite pairs) tells which one the pixel can be a corner of. The kernels test each lane in that one polarity
// (src/x86/segment_test_blocks.inl, lane_polarity_strength); here bright and dark corners,
// and rings with one pixel too few (no corner), share blocks at every start of the arc and
// every lane position.
struct RingCentre {
  int x, y;
  bool corner;  // an arc of n: a corner (of the arc's polarity); of n - 1: none
};

template <int N>
std::vector<RingCentre> fill_one_arc_rings(fctest::OwnedImage& img, int n, int phase, std::mt19937& rng) {
  using fastcorner::detail::Circle;
  constexpr int r = Circle<N>::kRadius, step = 2 * r + 1;  // the rings do not overlap
  std::uniform_int_distribution<int> contrast(25, 110);    // t = 20 below
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) img.at(x, y) = 128;
  std::vector<RingCentre> centres;
  for (int cy = r; cy + r < img.height; cy += step) {
    for (int cx = r + phase; cx + r < img.width; cx += step) {
      const int config = static_cast<int>(centres.size());
      const int start = config % N;
      const int kind = (config / N) % 4;  // bright arc, dark arc, each with n or n - 1 pixels
      const int length = kind < 2 ? n : n - 1;
      const int sign = kind % 2 == 0 ? 1 : -1;
      const int up = contrast(rng), down = contrast(rng);
      for (int k = 0; k < N; ++k) {
        const bool in_arc = (k - start + N) % N < length;
        const int v = 128 + (in_arc ? sign * up : -sign * down);
        img.at(cx + Circle<N>::dx[k], cy + Circle<N>::dy[k]) = static_cast<std::uint8_t>(v);
      }
      centres.push_back({cx, cy, kind < 2});
    }
  }
  return centres;
}

TEST_P(KernelEquivalence, MatchesReferenceWhereThePretestPassesBothPolarities) {
  const std::string kernel = GetParam();
  const std::string skip = skip_reason(kernel);
  if (!skip.empty()) GTEST_SKIP() << skip;
  fastcorner::Detector det_kernel, det_ref;
  std::mt19937 rng(271828);
  const int arcs[] = {9, 10, 11, 12, 7, 5};
  for (int pattern = 0; pattern < 6; ++pattern) {
    for (const int phase : {0, 1, 4}) {  // with the offsets, the rings' columns at many lanes
      for (const std::size_t offset : {std::size_t{0}, std::size_t{29}}) {
        fctest::OwnedImage img = fctest::make_image(411, 60, 411, offset);
        const std::vector<RingCentre> centres =
            pattern <= 3   ? fill_one_arc_rings<16>(img, arcs[pattern], phase, rng)
            : pattern == 4 ? fill_one_arc_rings<12>(img, arcs[pattern], phase, rng)
                           : fill_one_arc_rings<8>(img, arcs[pattern], phase, rng);
        fastcorner::Options o;
        o.pattern = static_cast<fastcorner::Pattern>(pattern);
        o.threshold = 20;
        for (const fastcorner::Nms nms : {fastcorner::Nms::strict, fastcorner::Nms::asymmetric,
                                          fastcorner::Nms::none}) {
          o.nms = nms;
          ASSERT_TRUE(matches_reference(det_kernel, det_ref, img, o, kernel))
              << "phase=" << phase << " offset=" << offset << " " << fctest::describe(o);
        }
        // The construction does what it says: a corner at each centre with an arc of n, none
        // with n - 1 (the kernel's keypoints equal these, as checked above).
        std::vector<Keypoint> corners;
        o.kernel = kernel.c_str();
        o.nms = fastcorner::Nms::none;
        ASSERT_TRUE(det_kernel.detect(img.view(), o, corners).ok());
        std::vector<bool> is_corner(static_cast<std::size_t>(img.width) * img.height, false);
        for (const Keypoint& c : corners) is_corner[static_cast<std::size_t>(c.y) * img.width + c.x] = true;
        for (const RingCentre& c : centres)
          ASSERT_EQ(is_corner[static_cast<std::size_t>(c.y) * img.width + c.x], c.corner)
              << "centre (" << c.x << ", " << c.y << ") " << fctest::describe(o);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelEquivalence, ::testing::ValuesIn(usable_kernels()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           // gtest names allow only [A-Za-z0-9_]: "xsimd-avx2" -> "xsimd_avx2"
                           std::string name = p.param;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
