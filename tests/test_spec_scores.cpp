// docs/SPEC.md section 4, by hand, for every kernel: threshold scores and SAD values worked
// out in the comments, "corner at t iff score >= t", inclusive = strict + 1, SAD sums that
// need more than 8 bits, and score none. Each image is (2r+1)^2, so only the centre is tested.
#include "spec/spec_oracle.hpp"
#include "spec/spec_support.hpp"

namespace {

using namespace spec;

class ScoreTest : public KernelTest {};

const Circle& c9_16 = kCircles[0];

// A 7x7 image for 9_16 with centre p and ring pixels ring[0..15].
Canvas ring16(int p, const int (&ring)[16]) {
  Canvas img(7, 7, p);
  for (int k = 0; k < 16; ++k) img.set_ring(c9_16, 3, 3, k, ring[k]);
  return img;
}

TEST_P(ScoreTest, ThresholdScoreIsTheSmallestDifferenceOfTheBestArcMinusOne) {
  // p = 100, one brighter arc 0..8 of 150 .. 230: min diff 150 - 100 = 50, score 50 - 1 = 49.
  const Canvas a = ring16(100, {150, 160, 170, 180, 190, 200, 210, 220, 230, 100, 100, 100, 100, 100, 100, 100});
  SPEC_EXPECT_KEYPOINTS(detect(a.view(), options(Pattern::p9_16, 20), kernel()), {{3, 3, 49}});
  // Ten brighter pixels: arc 0..8 has min 120 - 100 = 20, arc 1..9 has min 130 - 100 = 30;
  // the best arc wins: score 30 - 1 = 29.
  const Canvas b = ring16(100, {120, 180, 180, 180, 180, 180, 180, 180, 180, 130, 100, 100, 100, 100, 100, 100});
  for (int t : {0, 5, 20, 29})  // the score does not depend on t
    SPEC_EXPECT_KEYPOINTS(detect(b.view(), options(Pattern::p9_16, t), kernel()), {{3, 3, 29}});
  // Corner at t iff score >= t: at t = 30, 130 > 130 fails and arc 0..8 has 120 > 130 false.
  SPEC_EXPECT_KEYPOINTS(detect(b.view(), options(Pattern::p9_16, 30), kernel()), {});
  // Inclusive: score 29 + 1 = 30, a corner at inclusive t = 30 (130 >= 130), not at 31.
  SPEC_EXPECT_KEYPOINTS(detect(b.view(), options(Pattern::p9_16, 30, Comparison::inclusive), kernel()), {{3, 3, 30}});
  SPEC_EXPECT_KEYPOINTS(detect(b.view(), options(Pattern::p9_16, 31, Comparison::inclusive), kernel()), {});
  // Darker, wrapping arc 12..15,0..4 of p = 200: diffs 60, 70, 80, 90, 90, 100, 110, 120,
  // 140; min 60, score 59. Ring pixel 5 at 195 is darker only by 5: it does not lower the best arc.
  const Canvas d = ring16(200, {110, 100, 90, 80, 60, 195, 200, 200, 200, 200, 200, 200, 140, 130, 120, 110});
  SPEC_EXPECT_KEYPOINTS(detect(d.view(), options(Pattern::p9_16, 20), kernel()), {{3, 3, 59}});
}

TEST_P(ScoreTest, ThresholdScoreOnEveryPattern) {
  // Arc of n at diffs 40, 50, 60, ... from start 3, plus pixel 2 at diff 35 (an arc of
  // n + 1): arcs [2 .. n+1] min 35, [3 .. n+2] min 40: score 40 - 1 = 39; darker alike.
  for (const Circle& c : kCircles) {
    for (int polarity : {+1, -1}) {
      SCOPED_TRACE(std::string(c.name) + (polarity > 0 ? " brighter" : " darker"));
      const int p = polarity > 0 ? 60 : 195;
      Canvas img(2 * c.radius + 1, 2 * c.radius + 1, p);
      for (int j = 0; j < c.arc; ++j) img.set_ring(c, c.radius, c.radius, 3 + j, p + polarity * (40 + 10 * j));
      img.set_ring(c, c.radius, c.radius, 2, p + polarity * 35);
      SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 30), kernel()), {{c.radius, c.radius, 39}});
      SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 30, Comparison::inclusive), kernel()),
                            {{c.radius, c.radius, 40}});
      // At t = 35, pixel 2 no longer passes: still arc [3 .. n+2], score 39.
      SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 35), kernel()), {{c.radius, c.radius, 39}});
      SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 39), kernel()), {{c.radius, c.radius, 39}});
      SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 40), kernel()), {});
    }
  }
}

TEST_P(ScoreTest, SadWorkedOutByHand) {
  // p = 100, t = 20 (strict: brighter iff x > 120, darker iff x < 80):
  //   ring 0..8 = 150: brighter, 9 terms of 150 - 100 - 20 = 30   -> 270
  //   ring 9 = 120: not brighter (120 > 120 is false)            -> 0
  //   ring 10 = 121: brighter, though off the arc: 121 - 120     -> 1
  //   ring 11 = 80: not darker;  ring 14 = 100: neither
  //   ring 12 = 60: darker, 100 - 60 - 20 = 20; ring 13 = 79: 1  -> S_dark = 21
  //   ring 15 = 130: brighter, 130 - 120 = 10
  //   S_bright = 270 + 1 + 10 = 281, V = max(281, 21) = 281.
  const Canvas img = ring16(100, {150, 150, 150, 150, 150, 150, 150, 150, 150, 120, 121, 80, 60, 79, 100, 130});
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 20, Comparison::strict, Score::sad), kernel()), {{3, 3, 281}});
  // Inclusive t = 20 (brighter iff x >= 120, terms x - 100 - 20 >= 0): ring 9 joins with a
  // term of 0, ring 11 joins the darker class with 0: S_bright = 281, S_dark = 21, V = 281.
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 20, Comparison::inclusive, Score::sad), kernel()), {{3, 3, 281}});
  // Inclusive t = 21 (brighter iff x >= 121): 9 * (150 - 121) = 261, + 121 - 121 = 0,
  // + 130 - 121 = 9: S_bright = 270; darker iff x <= 79: 100 - 60 - 21 = 19, 79: 0; V = 270.
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 21, Comparison::inclusive, Score::sad), kernel()), {{3, 3, 270}});
  // Strict t = 10 (x > 110, x < 90): 9 * 40 + (120-110) + (121-110) + (130-110) = 401;
  // darker: (100-80-10) + (100-60-10) + (100-79-10) = 10 + 30 + 11 = 51; V = 401.
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 10, Comparison::strict, Score::sad), kernel()), {{3, 3, 401}});
  // The same image's threshold score: arcs [15, 0..7] min 30, [0..8] min 50: 50 - 1 = 49.
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 20), kernel()), {{3, 3, 49}});
}

TEST_P(ScoreTest, SadTakesTheLargerClassEvenWhenItIsTheDarker) {
  // p = 200, t = 10: ring 0..8 = 100 (darker, 200 - 100 - 10 = 90 each: 810), ring 9 = 255
  // (brighter: 255 - 200 - 10 = 45), ring 10 = 211 (1), the rest 200. V = max(46, 810).
  const Canvas img = ring16(200, {100, 100, 100, 100, 100, 100, 100, 100, 100, 255, 211, 200, 200, 200, 200, 200});
  SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(Pattern::p9_16, 10, Comparison::strict, Score::sad), kernel()), {{3, 3, 810}});
}

TEST_P(ScoreTest, SadNeedsSixteenBits) {
  // p = 0, every ring pixel 255, t = 0: N * (255 - 0 - 0) = 4080, 3060, 2040.
  // Inclusive t = 1: N * (255 - 0 - 1) = 4064, 3048, 2032.
  for (const Circle& c : kCircles) {
    SCOPED_TRACE(c.name);
    Canvas img(2 * c.radius + 1, 2 * c.radius + 1, 0);
    for (int k = 0; k < c.ring; ++k) img.set_ring(c, c.radius, c.radius, k, 255);
    const int strict = c.ring == 16 ? 4080 : c.ring == 12 ? 3060 : 2040;
    const int inclusive = c.ring == 16 ? 4064 : c.ring == 12 ? 3048 : 2032;
    SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 0, Comparison::strict, Score::sad), kernel()),
                          {{c.radius, c.radius, strict}});
    SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 1, Comparison::inclusive, Score::sad), kernel()),
                          {{c.radius, c.radius, inclusive}});
    // Threshold score of the same: 255 - 1 = 254 strict, 255 inclusive.
    SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 0), kernel()), {{c.radius, c.radius, 254}});
    SPEC_EXPECT_KEYPOINTS(detect(img.view(), options(c.pattern, 1, Comparison::inclusive), kernel()), {{c.radius, c.radius, 255}});
  }
}

TEST_P(ScoreTest, ScoreNoneReportsZeroAtTheSamePoints) {
  Canvas img(31, 19, 0);
  unsigned s = 12345;
  for (auto& px : img.pixels) px = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 23);
  for (const Circle& c : kCircles) {
    SCOPED_TRACE(c.name);
    std::vector<Keypoint> with = detect(img.view(), options(c.pattern, 15, Comparison::strict, Score::threshold, Nms::none), kernel());
    const std::vector<Keypoint> none = detect(img.view(), options(c.pattern, 15, Comparison::strict, Score::none, Nms::none), kernel());
    ASSERT_FALSE(with.empty());
    for (Keypoint& k : with) k.score = 0;
    SPEC_EXPECT_KEYPOINTS(none, with);
  }
}

TEST_P(ScoreTest, AllScoresMatchTheOracleOnNoise) {
  Canvas img(45, 33, 0);
  unsigned s = 99;
  for (auto& px : img.pixels) px = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 23);
  for (const Circle& c : kCircles)
    for (Comparison cmp : {Comparison::strict, Comparison::inclusive})
      for (Score score : {Score::threshold, Score::sad})
        for (int t : {1, 30, 90}) {
          SCOPED_TRACE(std::string(c.name) + " t=" + std::to_string(t));
          const Options o = options(c.pattern, t, cmp, score, Nms::none);
          SPEC_EXPECT_KEYPOINTS(detect(img.view(), o, kernel()), oracle_detect(img.view(), o));
        }
}

// The SAD sums in saturating bytes (src/core/sad_score.cpp) at the thresholds where p + t
// passes 255 or p - t falls below 0, on noise with a third of its pixels 0 or 255, and a
// width that leaves a tail after the 16-pixel groups.
TEST_P(ScoreTest, SadMatchesTheOracleAtExtremeThresholds) {
  Canvas img(53, 29, 0);
  unsigned s = 7;
  for (auto& px : img.pixels) {
    s = s * 1103515245u + 12345u;
    const unsigned r = s >> 16;
    px = static_cast<std::uint8_t>(r % 3 == 0 ? 0 : r % 3 == 1 ? 255 : (r >> 2) & 0xff);
  }
  for (const Circle& c : kCircles)
    for (Comparison cmp : {Comparison::strict, Comparison::inclusive})
      for (int t : {0, 1, 2, 100, 200, 253, 254, 255}) {
        if (cmp == Comparison::inclusive && t == 0) continue;  // inclusive thresholds are 1..255
        SCOPED_TRACE(std::string(c.name) + " t=" + std::to_string(t));
        const Options o = options(c.pattern, t, cmp, Score::sad, Nms::none);
        SPEC_EXPECT_KEYPOINTS(detect(img.view(), o, kernel()), oracle_detect(img.view(), o));
      }
}

SPEC_INSTANTIATE_FOR_ALL_KERNELS(ScoreTest);

}  // namespace
