// The implementations of the default NMS rule (threshold score, strict NMS) against the
// rule written out pixel by pixel: the SSE2/portable baseline, where the CPU has one the ISA
// version (AVX2) that suppress_span picks, and the 512-bit kernels' own (AVX-512). Every
// kernel's output goes through one of them, and on a given machine the kernel tests never
// run some of them, so this test runs each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "dispatch/kernels.hpp"
#include "dispatch/registry.hpp"
#include "src/core/suppress.hpp"

namespace {

using fastcorner::SuppressStrictFn;

struct Map {  // three rows of a strength map, zero-padded like the detector's
  enum { kPad = 64 };
  int width;
  std::vector<std::uint8_t> bytes;
  Map(int w) : width(w), bytes(3 * (w + 2 * kPad)) {}
  std::uint8_t* row(int r) { return bytes.data() + r * (width + 2 * kPad) + kPad; }
};

// keep iff max(0, s - offset) > max(0, max of the 8 neighbours - offset), s non-zero.
int oracle(Map& m, int offset, int x_begin, int x_end, std::vector<int>& xs, std::vector<int>& scores) {
  for (int x = x_begin; x < x_end; ++x) {
    const int s = m.row(1)[x];
    if (s == 0) continue;
    int largest = 0;
    for (int r = 0; r < 3; ++r)
      for (int dx = -1; dx <= 1; ++dx)
        if (r != 1 || dx != 0) largest = std::max<int>(largest, m.row(r)[x + dx]);
    const int score = std::max(0, s - offset), rival = std::max(0, largest - offset);
    if (score > rival) {
      xs.push_back(x);
      scores.push_back(score);
    }
  }
  return static_cast<int>(xs.size());
}

void check(SuppressStrictFn fn, const char* name) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 3000; ++round) {
    // whole words, up to a span
    const int width = 8 * static_cast<int>(1 + rng() % (fastcorner::detail::kSuppressSpan / 8));
    Map m(width);
    const int density = static_cast<int>(rng() % 100);    // percent of non-zero cells
    const int top = 1 + static_cast<int>(rng() % 255);    // largest strength
    for (int r = 0; r < 3; ++r)
      for (int x = 0; x < width; ++x)
        if (static_cast<int>(rng() % 100) < density) m.row(r)[x] = static_cast<std::uint8_t>(1 + rng() % top);
    const int offset = static_cast<int>(rng() % 2);  // 1 strict, 0 inclusive
    std::vector<int> want_x, want_s;
    const int want = oracle(m, offset, 0, width, want_x, want_s);
    std::vector<std::int32_t> xs(width), scores(width);
    const int got = fn(m.row(0), m.row(1), m.row(2), offset, 0, width, xs.data(), scores.data());
    ASSERT_EQ(got, want) << name << " width " << width << " round " << round;
    for (int i = 0; i < got; ++i) {
      ASSERT_EQ(xs[i], want_x[i]) << name << " round " << round;
      ASSERT_EQ(scores[i], want_s[i]) << name << " round " << round;
    }
  }
}

int baseline(const std::uint8_t* up, const std::uint8_t* cur, const std::uint8_t* down, int offset,
             int x_begin, int x_end, std::int32_t* xs, std::int32_t* scores) {
  return fastcorner::detail::suppress_strict_threshold_baseline(up, cur, down, offset, x_begin,
                                                                x_end, xs, scores);
}

TEST(SuppressStrict, BaselineEqualsTheRule) { check(&baseline, "baseline"); }

TEST(SuppressStrict, TheChosenIsaVersionEqualsTheRule) {
  const SuppressStrictFn chosen = fastcorner::detail::strict_suppressor();
  if (chosen == nullptr) GTEST_SKIP() << "no ISA version for this CPU and build: the baseline runs";
  check(chosen, "ISA version");
}

TEST(SuppressStrict, TheKernelsOwnVersionsEqualTheRule) {
  std::vector<SuppressStrictFn> checked;  // several kernels share one
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const fastcorner::detail::KernelEntry& k = fastcorner::detail::registry_entry(i);
    if (k.suppress == nullptr || !fastcorner::detail::usable(k)) continue;
    if (std::find(checked.begin(), checked.end(), k.suppress) != checked.end()) continue;
    check(k.suppress, k.name);
    checked.push_back(k.suppress);
  }
  if (checked.empty()) GTEST_SKIP() << "no usable kernel with its own NMS in this build and CPU";
}

}  // namespace
