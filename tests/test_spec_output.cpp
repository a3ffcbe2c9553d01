// docs/SPEC.md section 6, for every kernel: raster order, truncation (the first keypoints in
// raster order, the total found, status truncated, nothing written past the capacity),
// strides wider than the width with garbage in the padding, base offsets, views into a
// larger image (same output as the copied tight image, coordinates relative to the view),
// row bands, and detector reuse across frame sizes.
#include <algorithm>
#include <cstring>
#include <random>

#include "spec/spec_oracle.hpp"
#include "spec/spec_support.hpp"

namespace {

using namespace spec;
using fastcorner::ImageView;

class OutputTest : public KernelTest {};

Canvas noise(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  Canvas img(w, h, 0);
  for (auto& px : img.pixels) px = static_cast<std::uint8_t>(rng() & 255);
  return img;
}

// All valid option combinations of one pattern at threshold t.
std::vector<Options> combinations(Pattern pattern, int t) {
  std::vector<Options> all;
  for (Comparison cmp : {Comparison::strict, Comparison::inclusive})
    for (Score score : {Score::threshold, Score::sad, Score::none})
      for (Nms nms : {Nms::none, Nms::strict, Nms::asymmetric}) {
        if (score == Score::none && nms != Nms::none) continue;
        all.push_back(options(pattern, cmp == Comparison::inclusive && t == 0 ? 1 : t, cmp, score, nms));
      }
  return all;
}

// Four combinations that between them use every comparison, score and NMS rule.
std::vector<Options> representative(Pattern pattern, int t) {
  return {options(pattern, t, Comparison::strict, Score::threshold, Nms::strict),
          options(pattern, t, Comparison::inclusive, Score::sad, Nms::asymmetric),
          options(pattern, t, Comparison::strict, Score::none, Nms::none),
          options(pattern, t, Comparison::inclusive, Score::threshold, Nms::none)};
}

TEST_P(OutputTest, RasterOrder) {
  const Canvas img = noise(70, 41, 1);
  for (const Circle& c : kCircles) {
    const std::vector<Keypoint> kps = detect(img.view(), options(c.pattern, 10), kernel());
    ASSERT_GT(kps.size(), 100u) << c.name;
    for (std::size_t i = 1; i < kps.size(); ++i) {
      const bool ascending = kps[i - 1].y < kps[i].y || (kps[i - 1].y == kps[i].y && kps[i - 1].x < kps[i].x);
      ASSERT_TRUE(ascending) << c.name << " #" << i;
    }
    SPEC_EXPECT_KEYPOINTS(kps, oracle_detect(img.view(), options(c.pattern, 10)));
  }
}

TEST_P(OutputTest, Truncation) {
  const Canvas img = noise(40, 30, 2);
  for (const Circle& c : kCircles) {
    SCOPED_TRACE(c.name);
    Options o = options(c.pattern, 20, Comparison::strict, Score::threshold, Nms::strict);
    o.kernel = kernel();
    const std::vector<Keypoint> all = detect(img.view(), o, kernel());
    ASSERT_GT(all.size(), 10u);
    fastcorner::Detector detector;
    for (std::size_t capacity : {std::size_t{0}, std::size_t{1}, std::size_t{7}, all.size() - 1, all.size(), all.size() + 1}) {
      SCOPED_TRACE("capacity " + std::to_string(capacity));
      std::vector<Keypoint> buffer(capacity + 3, Keypoint{-1, -2, -3});
      const Result r = detector.detect(img.view(), o, buffer.data(), capacity);
      EXPECT_EQ(r.found, all.size());
      EXPECT_EQ(r.written, std::min(capacity, all.size()));
      EXPECT_EQ(r.status, capacity < all.size() ? Status::truncated : Status::ok);
      EXPECT_TRUE(runs_as(r.kernel, kernel())) << r.kernel;
      if (capacity < all.size()) {
        EXPECT_NE(std::strstr(r.message, capacity == 0 ? "none written" : "the first ones"), nullptr) << r.message;
      }
      for (std::size_t i = 0; i < buffer.size(); ++i) {
        const Keypoint want = i < r.written ? all[i] : Keypoint{-1, -2, -3};
        EXPECT_TRUE(buffer[i].x == want.x && buffer[i].y == want.y && buffer[i].score == want.score) << "slot " << i;
      }
    }
  }
}

TEST_P(OutputTest, PaddingBeyondTheWidthNeverMatters) {
  std::mt19937 rng(3);
  for (const Circle& c : kCircles) {
    for (int w : {7, 17, 33, 64, 65, 100}) {
      const Canvas tight = noise(w, 19, 100 + w);
      for (int pad : {1, 61}) {
        const int stride = w + pad;
        // The same pixels, once with garbage padding, once with 0 and once with 255.
        for (int fill : {-1, pad == 1 ? 255 : 0}) {
          std::vector<std::uint8_t> padded(static_cast<std::size_t>(stride) * tight.height);
          for (auto& b : padded) b = static_cast<std::uint8_t>(fill < 0 ? rng() & 255 : fill);
          for (int y = 0; y < tight.height; ++y)
            for (int x = 0; x < w; ++x) padded[static_cast<std::size_t>(y) * stride + x] = tight.at(x, y);
          const ImageView v{padded.data(), w, tight.height, stride};
          for (const Options& o : representative(c.pattern, 15)) {
            SCOPED_TRACE(std::string(c.name) + " w=" + std::to_string(w) + " stride=" + std::to_string(stride));
            SPEC_EXPECT_KEYPOINTS(detect(v, o, kernel()), detect(tight.view(), o, kernel()));
          }
        }
      }
    }
  }
}

TEST_P(OutputTest, BaseOffsetsDoNotMatter) {
  const Canvas tight = noise(77, 23, 4);
  std::vector<std::uint8_t> storage(tight.pixels.size() + 64);
  for (const Circle& c : kCircles) {
    const std::vector<Keypoint> want = oracle_detect(tight.view(), options(c.pattern, 12, Comparison::strict, Score::threshold, Nms::strict));
    for (int offset = 0; offset < 64; ++offset) {
      std::copy(tight.pixels.begin(), tight.pixels.end(), storage.begin() + offset);
      const ImageView v{storage.data() + offset, tight.width, tight.height, tight.width};
      SCOPED_TRACE(std::string(c.name) + " offset " + std::to_string(offset));
      SPEC_EXPECT_KEYPOINTS(detect(v, options(c.pattern, 12, Comparison::strict, Score::threshold, Nms::strict), kernel()), want);
    }
  }
}

TEST_P(OutputTest, ViewIntoALargerImageEqualsTheCopiedImage) {
  const Canvas big = noise(120, 80, 5);
  struct Window {
    int x, y, w, h;
  };
  for (const Window win : {Window{0, 0, 120, 80}, Window{13, 7, 64, 40}, Window{37, 21, 83, 59},
                           Window{110, 0, 10, 80}}) {
    Canvas copy(win.w, win.h, 0);
    for (int y = 0; y < win.h; ++y)
      for (int x = 0; x < win.w; ++x) copy.set(x, y, big.at(win.x + x, win.y + y));
    const ImageView view{big.pixels.data() + win.y * big.width + win.x, win.w, win.h, big.width};
    for (const Circle& c : kCircles) {
      for (const Options& o : representative(c.pattern, 20)) {
        SCOPED_TRACE(std::string(c.name) + " window " + std::to_string(win.x) + "," + std::to_string(win.y));
        const std::vector<Keypoint> got = detect(view, o, kernel());
        SPEC_EXPECT_KEYPOINTS(got, detect(copy.view(), o, kernel()));
        for (const Keypoint& k : got) {  // relative to the view, inside its tested area
          EXPECT_GE(k.x, c.radius);
          EXPECT_LT(k.x, win.w - c.radius);
          EXPECT_GE(k.y, c.radius);
          EXPECT_LT(k.y, win.h - c.radius);
        }
      }
      const Options o = options(c.pattern, 20, Comparison::strict, Score::threshold, Nms::strict);
      SPEC_EXPECT_KEYPOINTS(detect(view, o, kernel()), oracle_detect(copy.view(), o));
    }
  }
}

TEST_P(OutputTest, RowBandsConcatenateToTheWholeImage) {
  const Canvas img = noise(61, 47, 6);
  fastcorner::Detector detector;
  for (const Circle& c : kCircles) {
    for (const Options& base : representative(c.pattern, 25)) {
      Options o = base;
      o.kernel = kernel();
      const std::vector<Keypoint> whole = detect(img.view(), o, kernel());
      for (int band : {1, 5, 47}) {
        std::vector<Keypoint> joined;
        for (int y = 0; y < img.height; y += band) {
          std::vector<Keypoint> part(img.width * band + 1);
          const Result r = detector.detect_rows(img.view(), o, y, std::min(img.height, y + band), part.data(), part.size());
          ASSERT_EQ(r.status, Status::ok) << r.message;
          joined.insert(joined.end(), part.begin(), part.begin() + r.written);
        }
        SCOPED_TRACE(std::string(c.name) + " band " + std::to_string(band));
        SPEC_EXPECT_KEYPOINTS(joined, whole);
      }
    }
  }
}

TEST_P(OutputTest, OneDetectorReusedAcrossSizesGivesFreshResults) {
  fastcorner::Detector reused;
  const Canvas images[] = {noise(130, 90, 7), noise(9, 9, 8), noise(64, 3, 9), noise(33, 120, 10), noise(1, 1, 11)};
  // Round 1 takes the circles in reverse, so that a frame of the same size also follows one
  // of a smaller radius: a map column a smaller circle wrote must not leak into a larger
  // circle's frame (checked to fail when the detector clears its map only when the width
  // changes).
  constexpr int kCircleCount = static_cast<int>(sizeof(kCircles) / sizeof(kCircles[0]));
  for (int round = 0; round < 2; ++round)
    for (const Canvas& img : images)
      for (int i = 0; i < kCircleCount; ++i)
        for (Score score : {Score::threshold, Score::sad}) {
          const Circle& c = kCircles[round == 0 ? i : kCircleCount - 1 - i];
          Options o = options(c.pattern, 30, Comparison::strict, score, Nms::strict);
          o.kernel = kernel();
          std::vector<Keypoint> got;
          ASSERT_TRUE(reused.detect(img.view(), o, got).ok());
          SPEC_EXPECT_KEYPOINTS(got, detect(img.view(), o, kernel()));
          // The buffer overload agrees with the vector overload.
          std::vector<Keypoint> buffer(got.size() + 1);
          const Result r = reused.detect(img.view(), o, buffer.data(), buffer.size());
          ASSERT_TRUE(r.ok());
          buffer.resize(r.written);
          SPEC_EXPECT_KEYPOINTS(buffer, got);
        }
}

TEST_P(OutputTest, EveryOptionCombinationMatchesTheOracle) {
  const Canvas img = noise(40, 28, 12);
  for (const Circle& c : kCircles)
    for (int t : {0, 1, 20, 90, 254, 255})
      for (const Options& o : combinations(c.pattern, t)) {
        SCOPED_TRACE(std::string(c.name) + " t=" + std::to_string(o.threshold));
        SPEC_EXPECT_KEYPOINTS(detect(img.view(), o, kernel()), oracle_detect(img.view(), o));
      }
}

SPEC_INSTANTIATE_FOR_ALL_KERNELS(OutputTest);

}  // namespace
