// docs/SPEC.md section 1 (and the option rules of sections 3 to 5): each invalid input gives
// its own status and a message, and nothing is written to the output. The output buffer is
// filled with a sentinel before every call and must come back unchanged.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <limits>

#include "spec/spec_support.hpp"

namespace {

using namespace spec;
using fastcorner::ImageView;

constexpr int kCapacity = 8;
const Keypoint kSentinel{-7, -7, -7};

// Runs a detection that must fail with `want`, and checks that nothing was written.
void expect_error(const ImageView& image, const Options& o, Status want, Keypoint* out = nullptr,
                  std::size_t capacity = kCapacity) {
  Keypoint buffer[kCapacity];
  for (Keypoint& k : buffer) k = kSentinel;
  if (out == nullptr && capacity != 0) out = buffer;
  fastcorner::Detector detector;
  const Result r = detector.detect(image, o, out, capacity);
  EXPECT_EQ(r.status, want) << "got " << fastcorner::status_name(r.status) << ": " << r.message;
  EXPECT_FALSE(r.ok());
  ASSERT_NE(r.message, nullptr);
  EXPECT_GT(std::strlen(r.message), 0u) << "an error needs a message";
  EXPECT_EQ(r.written, 0u);
  EXPECT_EQ(r.found, 0u);
  for (const Keypoint& k : buffer) {
    EXPECT_EQ(k.x, kSentinel.x);
    EXPECT_EQ(k.y, kSentinel.y);
    EXPECT_EQ(k.score, kSentinel.score);
  }
  // The row-band API validates the same way, and writes nothing either.
  for (Keypoint& k : buffer) k = kSentinel;
  const Result rows = detector.detect_rows(image, o, 0, image.height > 0 ? image.height : 0, out, capacity);
  EXPECT_EQ(rows.status, want) << "detect_rows: got " << fastcorner::status_name(rows.status);
  ASSERT_NE(rows.message, nullptr);
  EXPECT_GT(std::strlen(rows.message), 0u) << "detect_rows: an error needs a message";
  EXPECT_EQ(rows.written, 0u);
  EXPECT_EQ(rows.found, 0u);
  for (const Keypoint& k : buffer)
    EXPECT_TRUE(k.x == kSentinel.x && k.y == kSentinel.y && k.score == kSentinel.score) << "detect_rows wrote";
}

// An image full of corners, so that any write on error would be visible.
struct Noise {
  std::uint8_t pixels[32 * 32];
  Noise() {
    unsigned s = 5;
    for (std::uint8_t& p : pixels) p = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
  }
  ImageView view() const { return {pixels, 32, 32, 32}; }
};

class ValidationTest : public KernelTest {
 protected:
  Options opts() const {
    Options o;
    o.threshold = 5;
    o.kernel = kernel();
    return o;
  }
  Noise noise;
};

TEST_P(ValidationTest, TheNoiseImageReallyHasCorners) {
  Keypoint buffer[kCapacity];
  fastcorner::Detector detector;
  const Result r = detector.detect(noise.view(), opts(), buffer, kCapacity);
  EXPECT_EQ(r.status, Status::truncated);
  EXPECT_GT(r.found, static_cast<std::size_t>(kCapacity));
}

TEST_P(ValidationTest, NullDataWithNonZeroSize) {
  expect_error({nullptr, 32, 32, 32}, opts(), Status::null_data);
  expect_error({nullptr, 1, 1, 1}, opts(), Status::null_data);
}

TEST_P(ValidationTest, NullDataOfAnEmptyImageIsFine) {
  fastcorner::Detector detector;
  Keypoint buffer[kCapacity];
  for (const ImageView v : {ImageView{nullptr, 0, 0, 0}, ImageView{nullptr, 0, 10, 0}, ImageView{nullptr, 10, 0, 10}}) {
    const Result r = detector.detect(v, opts(), buffer, kCapacity);
    EXPECT_EQ(r.status, Status::ok) << r.message;
    EXPECT_EQ(r.found, 0u);
  }
}

TEST_P(ValidationTest, NegativeSizes) {
  expect_error({noise.pixels, -1, 32, 32}, opts(), Status::negative_size);
  expect_error({noise.pixels, 32, -1, 32}, opts(), Status::negative_size);
  expect_error({noise.pixels, INT_MIN, INT_MIN, 32}, opts(), Status::negative_size);
}

TEST_P(ValidationTest, StrideSmallerThanWidth) {
  expect_error({noise.pixels, 32, 16, 31}, opts(), Status::stride_too_small);
  expect_error({noise.pixels, 32, 16, 0}, opts(), Status::stride_too_small);
  expect_error({noise.pixels, 32, 16, -32}, opts(), Status::stride_too_small);  // bottom-up views are not supported
}

TEST_P(ValidationTest, SizesWhoseProductOverflows) {
  const std::ptrdiff_t max = std::numeric_limits<std::ptrdiff_t>::max();
  expect_error({noise.pixels, 32, 3, max / 2}, opts(), Status::size_overflow);
  // 7 rows of max / 4 bytes overflow; written so that stride >= width on 32-bit targets too.
  expect_error({noise.pixels, 32, 8, max / 4}, opts(), Status::size_overflow);
  // stride * height overflows though the last byte, at stride + 0, would be addressable: the
  // view's size is the product (SPEC section 1; a review session's case).
  expect_error({noise.pixels, 1, 2, max - 1}, opts(), Status::size_overflow);
  if (sizeof(std::ptrdiff_t) > 4) {  // on 32-bit these strides would be below the width
    expect_error({noise.pixels, INT_MAX, INT_MAX, max / 4}, opts(), Status::size_overflow);
    expect_error({noise.pixels, 32, INT_MAX, max / (INT_MAX / 2)}, opts(), Status::size_overflow);
  }
}

// The width must leave the detector's arithmetic in int (rows padded to 64, loops that step
// past the width) and its working rows addressable: on a 32-bit system 19 rows of bytes and
// 16-bit scores of a 226-million-pixel row wrapped size_t, and the kernel wrote past a
// 640-byte buffer (a review session's report, twenty-fifth session). One row, so that an
// image that passes has nothing to test and is never read.
TEST_P(ValidationTest, WidthsTheWorkingRowsCannotHold) {
  expect_error({noise.pixels, INT_MAX - 8191, 1, INT_MAX - 8191}, opts(), Status::size_overflow);
  expect_error({noise.pixels, INT_MAX, 1, INT_MAX}, opts(), Status::size_overflow);
  for (const int width : {40000000, 226050944, INT_MAX - 8192}) {
    const fastcorner::ImageView view{noise.pixels, width, 1, width};
    if (sizeof(std::ptrdiff_t) == 4) {
      expect_error(view, opts(), Status::size_overflow);
    } else {
      fastcorner::Detector detector;
      std::vector<Keypoint> out;
      const Result r = detector.detect(view, opts(), out);
      EXPECT_EQ(r.status, Status::ok) << width << ": " << r.message;
      EXPECT_TRUE(out.empty());
    }
  }
}

// Fewer rows than a circle needs: nothing is tested, so any stride is valid (only
// (height - 1) * stride + width must be addressable). The ring's offsets, radius * stride,
// were computed before that early return and overflowed (UBSan, under CI's sanitizer build).
TEST_P(ValidationTest, HugeStrideOfAFrameTooShortForTheCircle) {
  const std::ptrdiff_t max = std::numeric_limits<std::ptrdiff_t>::max();
  for (int p = 0; p < 6; ++p) {
    Options o = opts();
    o.pattern = static_cast<Pattern>(p);
    for (int h = 1; h < 2 * fastcorner::pattern_radius(o.pattern) + 1; ++h) {
      const fastcorner::ImageView view{noise.pixels, 32, h, h == 1 ? max : max / h};
      fastcorner::Detector detector;
      std::vector<Keypoint> out;
      const Result r = detector.detect(view, o, out);
      EXPECT_EQ(r.status, Status::ok) << "pattern " << p << ", " << h << " rows: " << r.message;
      EXPECT_TRUE(out.empty());
    }
  }
}

// A moved-from detector works as a new one (it answered out_of_memory: "the detector could
// not allocate its workspace"), and the one moved to keeps working; so do both sides of a
// move assignment, on one thread and on two.
TEST(DetectorMoves, BothSidesKeepWorking) {
  const std::vector<std::uint8_t> pixels = [] {
    std::vector<std::uint8_t> p(256 * 192);
    std::uint32_t s = 7;
    for (auto& v : p) v = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
    return p;
  }();
  const ImageView view{pixels.data(), 256, 192, 256};
  for (int threads : {1, 2}) {
    Options o;
    o.threads = threads;
    std::vector<Keypoint> expected, got;
    fastcorner::Detector fresh;
    ASSERT_TRUE(fresh.detect(view, o, expected).ok());
    ASSERT_FALSE(expected.empty());
    fastcorner::Detector a;
    ASSERT_TRUE(a.detect(view, o, got).ok());
    fastcorner::Detector b(std::move(a));
    for (fastcorner::Detector* d : {&a, &b}) {
      got.clear();
      const Result r = d->detect(view, o, got);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_TRUE(same(got, expected));
    }
    fastcorner::Detector c;
    c = std::move(b);
    for (fastcorner::Detector* d : {&b, &c}) {
      got.clear();
      ASSERT_TRUE(d->detect(view, o, got).ok());
      EXPECT_TRUE(same(got, expected));
    }
  }
}

TEST_P(ValidationTest, UnknownPattern) {
  for (int p : {-1, 6, 7, 1000}) {
    Options o = opts();
    o.pattern = static_cast<Pattern>(p);
    expect_error(noise.view(), o, Status::unknown_pattern);
  }
}

TEST_P(ValidationTest, ThresholdOutOfRange) {
  for (int t : {-1, 256, INT_MIN, INT_MAX}) {
    Options o = opts();
    o.threshold = t;
    expect_error(noise.view(), o, Status::threshold_out_of_range);
  }
  // Inclusive accepts [1, 255]: 0 is out of range there (it would be strict -1).
  for (int t : {0, -1, 256}) {
    Options o = opts();
    o.comparison = Comparison::inclusive;
    o.threshold = t;
    expect_error(noise.view(), o, Status::threshold_out_of_range);
  }
  // The ends of each range are valid.
  fastcorner::Detector detector;
  std::vector<Keypoint> out;
  for (Comparison cmp : {Comparison::strict, Comparison::inclusive})
    for (int t : {cmp == Comparison::strict ? 0 : 1, 255}) {
      Options o = opts();
      o.comparison = cmp;
      o.threshold = t;
      EXPECT_EQ(detector.detect(noise.view(), o, out).status, Status::ok);
    }
}

TEST_P(ValidationTest, ScoreNoneNeedsNmsNone) {
  for (Nms nms : {Nms::strict, Nms::asymmetric}) {
    Options o = opts();
    o.score = Score::none;
    o.nms = nms;
    expect_error(noise.view(), o, Status::invalid_options);
  }
}

TEST_P(ValidationTest, OptionValuesOutOfRange) {
  Options o = opts();
  o.comparison = static_cast<Comparison>(2);
  expect_error(noise.view(), o, Status::invalid_options);
  o = opts();
  o.score = static_cast<Score>(3);
  expect_error(noise.view(), o, Status::invalid_options);
  o = opts();
  o.nms = static_cast<Nms>(-1);
  expect_error(noise.view(), o, Status::invalid_options);
  o = opts();
  o.threads = -1;
  expect_error(noise.view(), o, Status::invalid_options);
}

TEST_P(ValidationTest, NullOutputWithCapacity) {
  Keypoint* null_out = nullptr;
  fastcorner::Detector detector;
  const Result r = detector.detect(noise.view(), opts(), null_out, 4);
  EXPECT_EQ(r.status, Status::invalid_argument);
  EXPECT_GT(std::strlen(r.message), 0u);
  // A null buffer of capacity 0 is fine: it counts the keypoints and reports truncation.
  const Result count = detector.detect(noise.view(), opts(), null_out, 0);
  EXPECT_EQ(count.status, Status::truncated);
  EXPECT_GT(count.found, 0u);
  EXPECT_EQ(count.written, 0u);
}

// A buffer over the image's pixels would take keypoints into rows not yet classified (a
// review found other corners, and Status::ok, with the buffer over the image's lower rows):
// it is refused, and neither the image nor the buffer changes. One byte of overlap counts,
// at either end of the image and at either end of a row; a buffer just outside the pixels,
// or inside the padding between two rows (not the view's, SPEC section 1), does not.
TEST_P(ValidationTest, OutputOverlappingTheImage) {
  // The first pixel 11 bytes into the storage and the last on a Keypoint boundary, so that
  // an aligned buffer can overlap either by exactly one byte; rows 96 bytes apart, 30 bytes
  // of padding after each row's 66 pixels.
  constexpr int kW = 66, kH = 48, kStride = 96;
  constexpr std::size_t kK = sizeof(Keypoint), kFirst = kK - 1;
  constexpr std::size_t kLast = kFirst + std::size_t{kH - 1} * kStride + kW - 1;
  static_assert(kLast % alignof(Keypoint) == 0 && kK % alignof(Keypoint) == 0, "layout");
  alignas(Keypoint) static unsigned char storage[kLast + 1 + 3 + 64 * kK];
  std::uint32_t seed = 7;
  for (unsigned char& b : storage) b = static_cast<unsigned char>((seed = seed * 1103515245u + 12345u) >> 24);
  const std::vector<unsigned char> before(storage, storage + sizeof storage);
  const fastcorner::ImageView view{storage + kFirst, kW, kH, kStride};
  auto pixels_unchanged = [&] {
    for (int y = 0; y < kH; ++y) {
      const std::size_t row = kFirst + std::size_t(y) * kStride;
      if (!std::equal(before.begin() + row, before.begin() + row + kW, storage + row)) return false;
    }
    return true;
  };
  fastcorner::Detector detector;
  std::vector<Keypoint> want;
  ASSERT_TRUE(detector.detect(view, opts(), want).ok());
  ASSERT_GT(want.size(), 2u);
  constexpr std::size_t kRow10End = kFirst + 10 * kStride + kW;  // one past row 10's last pixel
  static_assert(kRow10End % alignof(Keypoint) == 1 && (kFirst + 11 * kStride) % alignof(Keypoint) == 3, "layout");
  struct Case { std::size_t offset, capacity; };
  const Case overlapping[] = {
      {0, 1},                               // its last byte is the first pixel
      {kFirst + 20 * kStride + 1, 4},       // inside, over the lower rows
      {kLast, 64},                          // its first byte is the last pixel
      {kRow10End - 1, 1},                   // its first byte is row 10's last pixel
      {kFirst + 11 * kStride + 1 - kK, 1},  // from row 10's padding to row 11's first pixel
      {0, SIZE_MAX}};                       // a capacity past the end of memory
  for (const Case& c : overlapping) {
    Keypoint* out = reinterpret_cast<Keypoint*>(storage + c.offset);
    const Result r = detector.detect(view, opts(), out, c.capacity);
    EXPECT_EQ(r.status, Status::invalid_argument) << c.offset;
    EXPECT_EQ(r.written, 0u);
    EXPECT_GT(std::strlen(r.message), 0u);
    EXPECT_EQ(detector.detect_rows(view, opts(), 0, kH, out, c.capacity).status, Status::invalid_argument);
    EXPECT_TRUE(std::equal(before.begin(), before.end(), storage)) << c.offset;
  }
  // Just after the last pixel (the next aligned byte), and the 30-byte padding after row 10
  // (two keypoints from its first aligned byte, ending 3 bytes before row 11): allowed, the
  // same keypoints as into a buffer of its own, and the pixels unchanged.
  const Case allowed[] = {{kLast + 1 + 3, 64}, {kRow10End + 3, 2}};
  static_assert(kRow10End + 3 + 2 * kK < kFirst + 11 * kStride, "inside the padding");
  for (const Case& c : allowed) {
    Keypoint* out = reinterpret_cast<Keypoint*>(storage + c.offset);
    const Result r = detector.detect(view, opts(), out, c.capacity);
    EXPECT_EQ(r.status, want.size() > c.capacity ? Status::truncated : Status::ok) << c.offset << ": " << r.message;
    EXPECT_EQ(r.found, want.size()) << c.offset;
    const std::vector<Keypoint> got(out, out + r.written);
    EXPECT_TRUE(spec::same(got, std::vector<Keypoint>(want.begin(), want.begin() + r.written))) << c.offset;
    EXPECT_TRUE(pixels_unchanged()) << c.offset;
  }
}

TEST_P(ValidationTest, RowRangeOutOfTheImage) {
  fastcorner::Detector detector;
  Keypoint buffer[kCapacity];
  for (auto range : {std::pair<int, int>{-1, 5}, {5, 4}, {0, 33}}) {
    for (Keypoint& k : buffer) k = kSentinel;
    const Result r = detector.detect_rows(noise.view(), opts(), range.first, range.second, buffer, kCapacity);
    EXPECT_EQ(r.status, Status::invalid_argument);
    for (const Keypoint& k : buffer) EXPECT_EQ(k.x, kSentinel.x);
  }
}

TEST_P(ValidationTest, VectorOverloadReportsTheSameErrors) {
  fastcorner::Detector detector;
  // a vector that already holds keypoints, so that "left as it was" differs from "cleared"
  const std::vector<Keypoint> before(3, Keypoint{5, 6, 7});
  std::vector<Keypoint> out = before;
  EXPECT_EQ(detector.detect({nullptr, 4, 4, 4}, opts(), out).status, Status::null_data);
  EXPECT_TRUE(same(out, before));
  Options o = opts();
  o.threshold = 300;
  EXPECT_EQ(detector.detect(noise.view(), o, out).status, Status::threshold_out_of_range);
  EXPECT_EQ(detector.detect(noise.view(), o, out).written, 0u);
  EXPECT_TRUE(same(out, before));
}

SPEC_INSTANTIATE_FOR_ALL_KERNELS(ValidationTest);

// Not parameterised: kernel names that cannot run.
TEST(KernelSelection, UnknownKernel) {
  const Noise noise;
  for (const char* name : {"bogus", "", "AVX2", "scalar ", "avx2,sse2"}) {
    Options o;
    o.kernel = name;
    SCOPED_TRACE(std::string("kernel '") + name + "'");
    expect_error(noise.view(), o, Status::unknown_kernel);
  }
}

TEST(KernelSelection, UnavailableKernel) {
  // Any registered kernel not compiled in or not supported here (neon on x86, avx2 on ARM,
  // ...) is refused with kernel_unavailable, never run.
  const Noise noise;
  int tried = 0;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (k.compiled && k.supported) continue;
    Options o;
    o.kernel = k.name;
    SCOPED_TRACE(k.name);
    expect_error(noise.view(), o, Status::kernel_unavailable);
    ++tried;
  }
  if (tried == 0) GTEST_SKIP() << "every registered kernel is usable on this machine";
}

TEST(KernelSelection, AutoAndNullPickTheActiveKernel) {
  const Noise noise;
  fastcorner::Detector detector;
  std::vector<Keypoint> out;
  for (const char* name : {static_cast<const char*>(nullptr), "auto"}) {
    Options o;
    o.kernel = name;
    const Result r = detector.detect(noise.view(), o, out);
    EXPECT_EQ(r.status, Status::ok);
    EXPECT_STREQ(r.kernel, fastcorner::dispatch_info().active_kernel);
  }
}

TEST(StatusNames, EveryStatusHasItsOwnName) {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(Status::invalid_argument); ++s) {
    const char* n = fastcorner::status_name(static_cast<Status>(s));
    ASSERT_NE(n, nullptr);
    EXPECT_GT(std::strlen(n), 0u);
    for (const std::string& other : names) EXPECT_NE(other, n);
    names.push_back(n);
  }
}

}  // namespace
