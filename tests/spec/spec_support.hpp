// Helpers for the hand-built SPEC tests (tests/test_spec_*.cpp, test_guard_page.cpp):
// the list of every registered kernel (so each suite is parameterised by kernel name and
// skips, visibly, the ones not compiled in or not supported here), a small canvas to draw
// test images on, and the circles of docs/SPEC.md section 2 copied from the SPEC text, not
// from src/core, so that a wrong offset table in the library is caught too.
#ifndef FASTCORNER_TESTS_SPEC_SPEC_SUPPORT_HPP
#define FASTCORNER_TESTS_SPEC_SPEC_SUPPORT_HPP

#include <gtest/gtest.h>

#include <cstring>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace spec {

using fastcorner::Comparison;
using fastcorner::Keypoint;
using fastcorner::Nms;
using fastcorner::Options;
using fastcorner::Pattern;
using fastcorner::Result;
using fastcorner::Score;
using fastcorner::Status;

// ---- kernels -------------------------------------------------------------------------

// Every kernel of the registry, usable or not: unusable ones become visible skips.
inline std::vector<std::string> all_kernel_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i)
    names.push_back(fastcorner::kernel_info(i).name);
  return names;
}

inline bool find_kernel_info(const std::string& name, fastcorner::KernelInfo* info) {
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (name == k.name) {
      *info = k;
      return true;
    }
  }
  return false;
}

inline bool kernel_usable(const std::string& name) {
  fastcorner::KernelInfo k{};
  return find_kernel_info(name, &k) && k.compiled && k.supported;
}

// The first thing every kernel-parameterised test does.
#define SPEC_REQUIRE_KERNEL(name)                                                       \
  do {                                                                                  \
    fastcorner::KernelInfo info_{};                                                     \
    ASSERT_TRUE(spec::find_kernel_info(name, &info_)) << name;                          \
    if (!info_.compiled) GTEST_SKIP() << (name) << " is not compiled into this build";  \
    if (!info_.supported) GTEST_SKIP() << "this CPU cannot run " << (name);             \
  } while (0)

class KernelTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SPEC_REQUIRE_KERNEL(GetParam()); }
  const char* kernel() const { return GetParam().c_str(); }
};

// GoogleTest names allow only letters, digits and '_': "xsimd-avx512" -> "xsimd_avx512".
inline std::string kernel_param_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string name = p.param;
  for (char& ch : name)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9'))) ch = '_';
  return name;
}

#define SPEC_INSTANTIATE_FOR_ALL_KERNELS(suite)                                      \
  INSTANTIATE_TEST_SUITE_P(Kernels, suite, ::testing::ValuesIn(spec::all_kernel_names()), \
                           spec::kernel_param_name)

// FASTCORNER_TEST_SCALE in (0, 1] (default 1; the ARM CI under qemu sets 0.1): the
// heaviest of these suites (guard pages, golden files) then test fewer sizes/thresholds.
inline bool reduced_scale() {
  const char* env = std::getenv("FASTCORNER_TEST_SCALE");
  const double scale = env != nullptr ? std::atof(env) : 1.0;
  return scale > 0.0 && scale < 1.0;
}

// ---- patterns ------------------------------------------------------------------------

struct Circle {
  Pattern pattern;
  const char* name;
  int ring;    // N
  int arc;     // n
  int radius;  // r
  const int (*offsets)[2];
};

// docs/SPEC.md section 2, (dx, dy), y downwards.
inline const int kRing16[16][2] = {{0, 3},  {1, 3},   {2, 2},   {3, 1},   {3, 0},  {3, -1},
                                   {2, -2}, {1, -3},  {0, -3},  {-1, -3}, {-2, -2}, {-3, -1},
                                   {-3, 0}, {-3, 1},  {-2, 2},  {-1, 3}};
inline const int kRing12[12][2] = {{0, 2},  {1, 2},   {2, 1},   {2, 0},  {2, -1}, {1, -2},
                                   {0, -2}, {-1, -2}, {-2, -1}, {-2, 0}, {-2, 1}, {-1, 2}};
inline const int kRing8[8][2] = {{0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}};

inline const Circle kCircles[6] = {
    {Pattern::p9_16, "9_16", 16, 9, 3, kRing16},   {Pattern::p10_16, "10_16", 16, 10, 3, kRing16},
    {Pattern::p11_16, "11_16", 16, 11, 3, kRing16}, {Pattern::p12_16, "12_16", 16, 12, 3, kRing16},
    {Pattern::p7_12, "7_12", 12, 7, 2, kRing12},   {Pattern::p5_8, "5_8", 8, 5, 1, kRing8},
};

// ---- images --------------------------------------------------------------------------

// A tight image (stride == width) filled with one value, drawn on pixel by pixel.
struct Canvas {
  int width, height;
  std::vector<std::uint8_t> pixels;
  Canvas(int w, int h, int fill) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, static_cast<std::uint8_t>(fill)) {}
  std::uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  void set(int x, int y, int v) { at(x, y) = static_cast<std::uint8_t>(v); }
  // Ring pixel k of the circle around (cx, cy).
  void set_ring(const Circle& c, int cx, int cy, int k, int v) {
    k = ((k % c.ring) + c.ring) % c.ring;
    set(cx + c.offsets[k][0], cy + c.offsets[k][1], v);
  }
  fastcorner::ImageView view() const { return {pixels.data(), width, height, width}; }
};

inline Options options(Pattern pattern, int threshold, Comparison cmp = Comparison::strict,
                       Score score = Score::threshold, Nms nms = Nms::none) {
  Options o;
  o.pattern = pattern;
  o.threshold = threshold;
  o.comparison = cmp;
  o.score = score;
  o.nms = nms;
  return o;
}

// Whether `ran` (Result::kernel) is what a call naming kernel `name` runs: that kernel, or
// for "hwy" the Highway target it stands for ("hwy-avx3", ...), which the result names.
inline bool runs_as(const char* ran, const char* name) {
  return std::strcmp(ran, name) == 0 || (std::strcmp(name, "hwy") == 0 && std::strncmp(ran, "hwy-", 4) == 0);
}

// Detects with the given kernel; a non-ok status fails the test and returns nothing.
inline std::vector<Keypoint> detect(const fastcorner::ImageView& view, Options o, const char* kernel) {
  o.kernel = kernel;
  fastcorner::Detector detector;
  std::vector<Keypoint> out;
  const Result r = detector.detect(view, o, out);
  EXPECT_EQ(r.status, Status::ok) << r.message;
  if (r.status == Status::ok) {
    EXPECT_TRUE(runs_as(r.kernel, kernel)) << r.kernel << " ran for " << kernel;
  }
  return out;
}

inline std::string to_string(const std::vector<Keypoint>& kps) {
  std::string s = "{";
  for (const Keypoint& k : kps)
    s += " (" + std::to_string(k.x) + "," + std::to_string(k.y) + "," + std::to_string(k.score) + ")";
  return s + " }";
}

inline bool same(const std::vector<Keypoint>& a, const std::vector<Keypoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].score != b[i].score) return false;
  return true;
}

#define SPEC_EXPECT_KEYPOINTS(got, ...)                                           \
  do {                                                                            \
    const std::vector<fastcorner::Keypoint> want_ = __VA_ARGS__;                  \
    const std::vector<fastcorner::Keypoint> got_ = (got);                         \
    EXPECT_TRUE(spec::same(got_, want_)) << "got " << spec::to_string(got_) << "\nwant "    \
                               << spec::to_string(want_);                         \
  } while (0)

}  // namespace spec

#endif
