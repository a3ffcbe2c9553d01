// The implementations of the default NMS rule (threshold score, strict NMS) and of the marks
// it runs on (the 64-pixel steps of the map that hold a strength) against both written out
// pixel by pixel: the SSE2/portable baseline, where the CPU has one the ISA version (AVX2)
// the detector picks, and the 512-bit kernels' own (AVX-512). Every kernel's output goes
// through one of them, and on a given machine the kernel tests never run some of them, so
// this test runs each. Then the marks the hand-written x86 kernels make themselves, which
// must be exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dispatch/kernels.hpp"
#include "dispatch/registry.hpp"
#include "src/core/patterns.hpp"
#include "src/core/suppress.hpp"
#include "support/test_images.hpp"

namespace {

using fastcorner::StrictNms;

struct Map {  // three rows of a strength map, zero-padded like the detector's
  enum { kPad = 64 };
  int width;  // a multiple of 64, as the detector's map rows
  std::vector<std::uint8_t> bytes;
  Map(int w) : width(w), bytes(3 * (w + 2 * kPad)) {}
  std::uint8_t* row(int r) { return bytes.data() + r * stride() + kPad; }
  std::ptrdiff_t stride() const { return width + 2 * kPad; }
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

// The marks of a row written out: bit b % 64 of word b / 64 iff step b holds a non-zero
// byte; a word more than the steps need, as the detector keeps.
std::vector<std::uint64_t> marks_of(const std::uint8_t* row, int width) {
  std::vector<std::uint64_t> words(width / 64 / 64 + 1, 0);
  for (int x = 0; x < width; ++x)
    if (row[x] != 0) words[x / 4096] |= std::uint64_t{1} << (x / 64 % 64);
  return words;
}

void check(StrictNms nms, const char* name) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 3000; ++round) {
    // whole steps of 64, up to three words of marks one time in eight
    const int most = round % 8 == 0 ? 3 * 4096 : 2048;
    const int width = 64 * static_cast<int>(1 + rng() % (most / 64));
    Map m(width);
    const int density = static_cast<int>(rng() % 100);  // percent of non-zero cells
    const bool sparse = rng() % 2 != 0;                  // or per ten thousand
    const int top = 1 + static_cast<int>(rng() % 255);  // largest strength
    for (int r = 0; r < 3; ++r)
      for (int x = 0; x < width; ++x)
        if (static_cast<int>(rng() % (sparse ? 10000 : 100)) < density)
          m.row(r)[x] = static_cast<std::uint8_t>(1 + rng() % top);
    const int offset = static_cast<int>(rng() % 2);  // 1 strict, 0 inclusive
    std::vector<int> want_x, want_s;
    oracle(m, offset, 0, width, want_x, want_s);
    const std::vector<std::uint64_t> want_marks = marks_of(m.row(1), width);
    std::vector<std::uint64_t> marks(want_marks.size(), 0);
    nms.mark(m.row(1), width / 64, marks.data());
    ASSERT_EQ(marks, want_marks) << name << " marks, width " << width << " round " << round;
    // the rule on the marked steps in batches, as the detector runs it: the batches of a
    // three-row map hold one row's steps, so a short batch size makes several per row
    std::vector<int> got_x, got_s;
    fastcorner::detail::StepBatch batch;
    std::vector<fastcorner::Keypoint> kps(fastcorner::detail::StepBatch::kMostSurvivors);
    const int batch_size = 1 + static_cast<int>(rng() % fastcorner::detail::StepBatch::kSteps);
    auto flush = [&] {
      nms.keep(batch.at, batch.count, m.stride(), offset, batch.keep);
      const int n = fastcorner::detail::list_survivors(batch, offset, kps.data());
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(kps[i].y, 1) << name;
        got_x.push_back(kps[i].x);
        got_s.push_back(kps[i].score);
      }
      batch.count = 0;
    };
    for (std::size_t i = 0; i < marks.size(); ++i)
      for (std::uint64_t steps = marks[i]; steps != 0; steps &= steps - 1) {
        if (batch.count == batch_size) flush();
        const int x = static_cast<int>(64 * (64 * i + __builtin_ctzll(steps)));
        batch.at[batch.count] = m.row(1) + x;
        batch.x[batch.count] = x;
        batch.y[batch.count] = 1;
        ++batch.count;
      }
    flush();
    ASSERT_EQ(got_x, want_x) << name << " width " << width << " round " << round;
    ASSERT_EQ(got_s, want_s) << name << " width " << width << " round " << round;
  }
}

TEST(SuppressStrict, BaselineEqualsTheRule) {
  check(StrictNms{&fastcorner::detail::keep_strict_steps_baseline,
                  &fastcorner::detail::mark_nonzero_steps_baseline},
        "baseline");
}

TEST(SuppressStrict, TheChosenIsaVersionEqualsTheRule) {
  const StrictNms chosen = fastcorner::detail::strict_nms();
  if (chosen.keep == nullptr) GTEST_SKIP() << "no ISA version for this CPU and build: the baseline runs";
  check(chosen, "ISA version");
}

TEST(SuppressStrict, TheKernelsOwnVersionsEqualTheRule) {
  std::vector<fastcorner::KeepStepsFn> checked;  // several kernels share one
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const fastcorner::detail::KernelEntry& k = fastcorner::detail::registry_entry(i);
    if (k.suppress.keep == nullptr || !fastcorner::detail::usable(k)) continue;
    if (std::find(checked.begin(), checked.end(), k.suppress.keep) != checked.end()) continue;
    check(k.suppress, k.name);
    checked.push_back(k.suppress.keep);
  }
  if (checked.empty()) GTEST_SKIP() << "no usable kernel with its own NMS in this build and CPU";
}

// Forcing a plain C++ kernel keeps a process off AVX: its frames take the baseline NMS, not
// the CPU's AVX2 one.
TEST(SuppressStrict, ThePlainKernelsTakeTheBaseline) {
  int found = 0;
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const fastcorner::detail::KernelEntry& k = fastcorner::detail::registry_entry(i);
    const std::string name = k.name;
    if (name != "scalar" && name != "tree" && name != "reference") continue;
    ++found;
    EXPECT_EQ(k.suppress.keep, &fastcorner::detail::keep_strict_steps_baseline) << name;
    EXPECT_EQ(k.suppress.mark, &fastcorner::detail::mark_nonzero_steps_baseline) << name;
  }
  EXPECT_EQ(found, 3);
}

// The kernels that mark the steps of their strength rows themselves (KernelEntry::marks_steps)
// mark exactly those that hold a strength: random images of every content model, every
// pattern, widths from narrower than a block to three words of marks (and either side of
// one word's 4096 pixels), odd strides and base offsets. The words past the band start set
// and must stay so: a kernel writes its own rows' marks only.
// Classifies all of `img` with kernel k and checks its marks row by row against the map it
// wrote; the words past the band start set and must stay so.
void expect_exact_marks(const fastcorner::detail::KernelEntry& k, const fctest::OwnedImage& img,
                        int pattern, int t_strict, const std::string& what) {
  fastcorner::detail::BandJob job;
  fastcorner::detail::set_job_geometry(static_cast<fastcorner::Pattern>(pattern), img.stride, job);
  const int w = img.width, h = img.height;
  if (h < 2 * job.radius + 1 || w < 2 * job.radius + 1) return;
  job.image = img.data();
  job.stride = img.stride;
  job.width = w;
  job.height = h;
  job.t_strict = t_strict;
  job.y_begin = job.radius;
  job.y_end = h - job.radius;
  const int rows = job.y_end - job.y_begin;
  const std::ptrdiff_t map_stride = (w + 63) & ~63, words = map_stride / 64 / 64 + 1;
  std::vector<std::uint8_t> map(rows * map_stride, 0);
  std::vector<std::uint64_t> marks((rows + 2) * words, ~std::uint64_t{0});
  std::fill(marks.begin(), marks.begin() + rows * words, 0);  // the band's, cleared
  job.strength = map.data();
  job.strength_stride = map_stride;
  job.nonzero_steps = marks.data();
  job.steps_stride = words;
  k.classify(job);
  for (int y = 0; y < rows; ++y) {
    const std::vector<std::uint64_t> want = marks_of(map.data() + y * map_stride, static_cast<int>(map_stride));
    const std::vector<std::uint64_t> got(marks.begin() + y * words, marks.begin() + (y + 1) * words);
    ASSERT_EQ(got, want) << k.name << " " << what << ", " << w << "x" << h << ", pattern " << pattern
                         << ", row " << y;
  }
  for (std::size_t j = rows * words; j < marks.size(); ++j)
    ASSERT_EQ(marks[j], ~std::uint64_t{0}) << k.name << " wrote marks past its band, " << what;
}

TEST(SuppressStrict, TheKernelsOwnMarksAreExact) {
  int kernels = 0;
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const fastcorner::detail::KernelEntry& k = fastcorner::detail::registry_entry(i);
    if (!k.marks_steps || !fastcorner::detail::usable(k)) continue;
    ++kernels;
    std::mt19937 rng(777);
    for (int round = 0; round < 300; ++round) {
      const int pattern = round % 6;
      // widths around 4096 too: up to 64 steps a row's marks are one word (MarkWriter keeps
      // it in a register), one pixel more and they are two
      const int w = round % 10 == 0   ? 8000 + static_cast<int>(rng() % 1000)
                    : round % 10 == 5 ? 4096 - 40 + static_cast<int>(rng() % 80)
                                      : 1 + static_cast<int>(rng() % 700);
      const int h = 3 + static_cast<int>(rng() % 14);
      fctest::OwnedImage img = fctest::make_image(w, h, w + static_cast<int>(rng() % 3), rng() % 64);
      fctest::fill(img, static_cast<fctest::Content>(rng() % static_cast<int>(fctest::Content::count)), rng);
      const int t = static_cast<int>(rng() % 60);
      expect_exact_marks(k, img, pattern, t, "round " + std::to_string(round));
      if (HasFatalFailure()) return;
    }
    // One corner, at the last tested pixel of rows about a 64-pixel step wide: the only
    // strength of its step, in the scratch the narrow rows are classified in (random
    // content almost never isolates it; a mark that missed it passed the rounds above).
    for (const int pattern : {0, 5}) {
      const int r = pattern == 5 ? 1 : 3;
      for (int w = 60; w <= 140; ++w) {
        fctest::OwnedImage img = fctest::make_image(w, 2 * r + 3, w, 0);
        for (int y = 0; y < img.height; ++y)
          for (int x = 0; x < w; ++x) img.data()[y * img.stride + x] = 200;
        img.data()[(r + 1) * img.stride + (w - r - 1)] = 0;
        expect_exact_marks(k, img, pattern, 20, "one corner at x = width - r - 1");
        if (HasFatalFailure()) return;
      }
    }
  }
  if (kernels == 0) GTEST_SKIP() << "no usable kernel that marks in this build and CPU";
}

}  // namespace
