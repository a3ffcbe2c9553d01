// docs/SPEC.md section 1: the view is all a kernel may read. For every usable kernel and
// every pattern, images whose last pixel is the last readable byte before a PROT_NONE page
// (a SIMD tail that loads past the end of the last row faults), and images whose first
// pixel is the first byte after a PROT_NONE page (nothing before the first pixel may be
// read either). Widths 1 to 262 cover every tail length of 16-, 32- and 64-lane kernels,
// after up to three blocks (6 + 3 * 64 + 63 = 261; 200 until the thirty-first session);
// heights around each pattern's 2r + 1; stride == width and stride > width. The output is
// also checked against the scalar kernel on a plain copy.
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <random>
#include <tuple>

#include "spec/spec_support.hpp"
#include "support/guarded_buffer.hpp"

namespace {

using namespace spec;

// Memory whose first byte comes right after a PROT_NONE page.
class FrontGuardedBuffer {
 public:
  explicit FrontGuardedBuffer(std::size_t bytes) {
    page_ = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    mapped_ = page_ + (bytes + page_ - 1) / page_ * page_;
    void* p = mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    base_ = static_cast<std::uint8_t*>(p);
    if (mprotect(base_, page_, PROT_NONE) != 0) {
      munmap(base_, mapped_);
      base_ = nullptr;
    }
  }
  ~FrontGuardedBuffer() {
    if (base_) munmap(base_, mapped_);
  }
  FrontGuardedBuffer(const FrontGuardedBuffer&) = delete;
  FrontGuardedBuffer& operator=(const FrontGuardedBuffer&) = delete;
  bool ok() const { return base_ != nullptr; }
  std::uint8_t* data() { return base_ + page_; }

 private:
  std::uint8_t* base_ = nullptr;
  std::size_t page_ = 0, mapped_ = 0;
};

class GuardPageTest : public KernelTest {
 protected:
  // Runs the options of one case on `view` and compares with the reference on `tight`.
  void check(const fastcorner::ImageView& view, const Canvas& tight, int width, int height,
             std::ptrdiff_t stride, const char* where) {
    for (const Circle& c : kCircles) {
      // Low thresholds on noise: most blocks hold candidates, so every code path runs.
      const Options cases[] = {options(c.pattern, 8, Comparison::strict, Score::threshold, Nms::strict),
                               options(c.pattern, 1, Comparison::inclusive, Score::sad, Nms::none)};
      // One of the two cases per pattern and width, alternating, to keep the run short.
      const int i = (width + static_cast<int>(c.pattern)) % 2;
      {
        Options o = cases[i];
        o.kernel = kernel();
        const Result r = detector_.detect(view, o, got_);
        ASSERT_EQ(r.status, Status::ok) << r.message;
        // The expected output: the scalar kernel (itself checked against the reference by
        // the random equivalence test) on the tight copy, computed once per image for all
        // kernels (each image has its own fixed seed); for scalar itself the reference's.
        const bool is_scalar = std::string(kernel()) == "scalar";
        const char* baseline = is_scalar ? "reference" : "scalar";
        static std::map<std::tuple<int, int, int, int, bool>, std::vector<Keypoint>> expected_memo;
        const auto key = std::make_tuple(width, height, static_cast<int>(c.pattern), i, is_scalar);
        auto it = expected_memo.find(key);
        if (it == expected_memo.end()) {
          o.kernel = baseline;
          std::vector<Keypoint> want;
          EXPECT_TRUE(baseline_.detect(tight.view(), o, want).ok());
          it = expected_memo.emplace(key, want).first;
        }
        const std::vector<Keypoint>& want_ = it->second;
        ASSERT_TRUE(same(got_, want_)) << where << " " << c.name << " " << width << "x" << height
                                       << " stride " << stride << ": got " << got_.size()
                                       << " keypoints, " << baseline << " on a copy " << want_.size();
      }
    }
  }
  fastcorner::Detector detector_, baseline_;
  std::vector<Keypoint> got_;
};

TEST_P(GuardPageTest, NoReadOutsideTheView) {
  // The reference kernel has no lanes and so no tails: a sample of widths is enough for it.
  const int width_step = std::string(kernel()) == "reference" ? 7 : 1;
  for (int width = 1; width <= 262; width += width_step) {
    // Under FASTCORNER_TEST_SCALE < 1 (qemu): fewer heights, still every width.
    static const std::vector<int> heights =
        reduced_scale() ? std::vector<int>{1, 3, 7, 8} : std::vector<int>{1, 3, 5, 7, 8, 12};
    for (int height : heights) {
      const Canvas tight = [&] {
        std::mt19937 rng(static_cast<unsigned>(width * 1000 + height));  // same image in every run
        Canvas img(width, height, 0);
        for (auto& px : img.pixels) px = static_cast<std::uint8_t>(rng() & 255);
        return img;
      }();
      for (std::ptrdiff_t stride : {std::ptrdiff_t{width}, std::ptrdiff_t{width} + 1 + width % 13}) {
        const std::size_t bytes = static_cast<std::size_t>(stride) * (height - 1) + width;
        auto lay_out = [&](std::uint8_t* data) {
          std::memset(data, 0xEE, bytes);  // padding: garbage that must not matter
          for (int y = 0; y < height; ++y) std::memcpy(data + y * stride, &tight.pixels[static_cast<std::size_t>(y) * width], width);
        };
        fctest::GuardedBuffer after(bytes);  // the last pixel touches the guard page
        ASSERT_TRUE(after.ok());
        lay_out(after.data());
        check({after.data(), width, height, stride}, tight, width, height, stride, "last pixel before PROT_NONE");
        FrontGuardedBuffer before(bytes);  // the first pixel follows the guard page
        ASSERT_TRUE(before.ok());
        lay_out(before.data());
        check({before.data(), width, height, stride}, tight, width, height, stride, "first pixel after PROT_NONE");
        if (HasFatalFailure()) return;
      }
    }
  }
}

// Every row of the view between PROT_NONE pages: each row's last pixel right before one
// (a read into the padding between width and stride faults, which the test above, with
// its one guard after the last row, cannot see), or each row's first pixel right after one
// (a read before x = 0 of any row). Widths 1 to 262 and some that cut a row into several
// of the x86 kernels' chunks of blocks (64 blocks: 1024, 2048 and 4096 pixels). A review
// session's stricter harness, made a test in the twenty-fifth session.
class RowGuardedImage {
 public:
  // rows of `width` bytes, each in its own run of pages, `last_at_guard`: each row ends
  // right before a PROT_NONE page, else each row starts right after one
  RowGuardedImage(int width, int height, bool last_at_guard) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    stride_ = static_cast<std::ptrdiff_t>((static_cast<std::size_t>(width) + page - 1) / page * page + page);
    mapped_ = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height) + page;
    void* p = mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    base_ = static_cast<std::uint8_t*>(p);
    // row y owns [y * stride, (y + 1) * stride); its guard is that run's last page
    // (last_at_guard) or its first one, and one more page closes the last run
    for (int y = 0; y <= height; ++y) {
      std::uint8_t* guard = base_ + static_cast<std::size_t>(y) * stride_ +
                            (last_at_guard ? static_cast<std::size_t>(stride_) - page : 0);
      if (y == height) guard = base_ + mapped_ - page;
      if (mprotect(guard, page, PROT_NONE) != 0) {
        munmap(base_, mapped_);
        base_ = nullptr;
        return;
      }
    }
    data_ = last_at_guard ? base_ + (stride_ - static_cast<std::ptrdiff_t>(page)) - width : base_ + page;
  }
  ~RowGuardedImage() {
    if (base_) munmap(base_, mapped_);
  }
  RowGuardedImage(const RowGuardedImage&) = delete;
  RowGuardedImage& operator=(const RowGuardedImage&) = delete;
  bool ok() const { return base_ != nullptr; }
  std::uint8_t* data() { return data_; }
  std::ptrdiff_t stride() const { return stride_; }

 private:
  std::uint8_t* base_ = nullptr;
  std::uint8_t* data_ = nullptr;
  std::ptrdiff_t stride_ = 0;
  std::size_t mapped_ = 0;
};

TEST_P(GuardPageTest, EveryRowBetweenGuardPages) {
  std::vector<int> widths;
  const int width_step = std::string(kernel()) == "reference" ? 7 : 1;
  for (int width = 1; width <= 262; width += width_step) widths.push_back(width);
  for (int width : {255, 257, 1023, 1025, 2047, 2049, 4100}) widths.push_back(width);
  static const std::vector<int> heights =
      reduced_scale() ? std::vector<int>{3, 7, 8} : std::vector<int>{1, 3, 5, 7, 8, 12};
  for (int width : widths) {
    for (int height : heights) {
      std::mt19937 rng(static_cast<unsigned>(width * 1000 + height));  // as above: same memo
      Canvas tight(width, height, 0);
      for (auto& px : tight.pixels) px = static_cast<std::uint8_t>(rng() & 255);
      for (const bool last_at_guard : {true, false}) {
        RowGuardedImage img(width, height, last_at_guard);
        ASSERT_TRUE(img.ok());
        for (int y = 0; y < height; ++y)
          std::memcpy(img.data() + y * img.stride(), &tight.pixels[static_cast<std::size_t>(y) * width], width);
        check({img.data(), width, height, img.stride()}, tight, width, height, img.stride(),
              last_at_guard ? "every row's last pixel before PROT_NONE" : "every row's first pixel after PROT_NONE");
        if (HasFatalFailure()) return;
      }
    }
  }
}

SPEC_INSTANTIATE_FOR_ALL_KERNELS(GuardPageTest);

}  // namespace
