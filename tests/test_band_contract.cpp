// The band interface every kernel implements (src/core/kernel.hpp): "the kernel writes x in
// [radius, width - radius) of each row and nothing else". Every usable kernel, called
// directly on random bands (sub-ranges of rows, as the thread bands are), into a map filled
// with a canary byte: each pixel of its rows' columns must hold the reference kernel's
// strength, zeros included, and every other byte of the map (the columns outside, the
// padding up to the map's stride, the rows outside the band, the bytes before and after)
// must still hold the canary. The detector tests cannot see this: the detector zeroes its
// map before every frame, so a kernel that skips a pixel or writes a border column's zero
// passes them.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dispatch/kernels.hpp"
#include "dispatch/registry.hpp"
#include "spec/spec_support.hpp"
#include "src/core/patterns.hpp"
#include "support/test_images.hpp"

namespace {

constexpr std::uint8_t kCanary = 0xA5;
constexpr std::ptrdiff_t kMargin = 64;  // canary bytes before the first row and after the last

// The map of a band: `rows` rows of `stride` bytes between two margins, all canary.
struct CanaryMap {
  std::vector<std::uint8_t> bytes;
  CanaryMap(int rows, std::ptrdiff_t stride)
      : bytes(static_cast<std::size_t>(rows * stride + 2 * kMargin), kCanary) {}
  std::uint8_t* first_row() { return bytes.data() + kMargin; }
};

class BandContractTest : public spec::KernelTest {};

TEST_P(BandContractTest, WritesEveryPixelOfItsColumnsAndNothingElse) {
  const fastcorner::detail::KernelEntry* kernel = fastcorner::detail::find_kernel(GetParam().c_str());
  // the expected strengths: reference's, or for reference itself scalar's (which the random
  // suites check against reference), so that no instance compares a kernel with itself
  const fastcorner::detail::KernelEntry* reference =
      fastcorner::detail::find_kernel(GetParam() == "reference" ? "scalar" : "reference");
  ASSERT_NE(kernel, nullptr);
  ASSERT_NE(reference, nullptr);
  std::mt19937 rng(4242);
  const int rounds = spec::reduced_scale() ? 60 : 240;
  for (int round = 0; round < rounds; ++round) {
    const auto pattern = static_cast<fastcorner::Pattern>(round % 6);
    // widths up to a few 64-pixel blocks, and every tenth round rows of several chunks
    const int w = round % 10 == 0 ? 4000 + static_cast<int>(rng() % 500) : 1 + static_cast<int>(rng() % 300);
    const int h = 1 + static_cast<int>(rng() % 24);
    fctest::OwnedImage img = fctest::make_image(w, h, w + static_cast<int>(rng() % 5), rng() % 64);
    fctest::fill(img, static_cast<fctest::Content>(rng() % static_cast<int>(fctest::Content::count)), rng);
    fastcorner::detail::BandJob job;
    fastcorner::detail::set_job_geometry(pattern, img.stride, job);
    const int r = job.radius;
    if (w < 2 * r + 1 || h < 2 * r + 1) continue;
    job.image = img.data();
    job.stride = img.stride;
    job.width = w;
    job.height = h;
    static const int thresholds[] = {0, 1, 254, 255};
    job.t_strict = round % 3 == 0 ? thresholds[(round / 3) % 4] : static_cast<int>(rng() % 80);
    // a band of the rows the detector could hand one call: any [y_begin, y_end) inside
    // [r, h - r), empty included
    const int y0 = r + static_cast<int>(rng() % (h - 2 * r + 1));
    const int y1 = y0 + static_cast<int>(rng() % (h - r - y0 + 1));
    job.y_begin = y0;
    job.y_end = y1;
    const int rows = y1 - y0 + 1;  // and one row of canary below the band, which must stay so
    const std::ptrdiff_t stride = ((w + 63) & ~63) + static_cast<int>(rng() % 3) * 64;
    job.strength_stride = stride;
    // marks as the detector asks for them, where the kernel makes them (their contents are
    // test_suppress.cpp's)
    const std::ptrdiff_t words = stride / 4096 + 1;
    std::vector<std::uint64_t> marks(static_cast<std::size_t>(rows * words), 0);
    job.nonzero_steps = kernel->marks_steps ? marks.data() : nullptr;
    job.steps_stride = words;

    CanaryMap got(rows, stride);
    job.strength = got.first_row();
    kernel->classify(job);
    std::vector<std::uint8_t> want(static_cast<std::size_t>(rows * stride), 0);
    fastcorner::detail::BandJob ref_job = job;
    ref_job.strength = want.data();
    ref_job.nonzero_steps = nullptr;
    reference->classify(ref_job);

    const std::string where = std::string(kernel->name) + " round " + std::to_string(round) + ", " +
                              std::to_string(w) + "x" + std::to_string(h) + ", pattern " +
                              std::to_string(round % 6) + ", t " + std::to_string(job.t_strict) +
                              ", rows [" + std::to_string(y0) + ", " + std::to_string(y1) + ")";
    for (std::ptrdiff_t i = 0; i < kMargin; ++i) {
      ASSERT_EQ(got.bytes[i], kCanary) << where << ": wrote " << kMargin - i << " bytes before the map";
      ASSERT_EQ(got.bytes[got.bytes.size() - 1 - i], kCanary) << where << ": wrote past the map";
    }
    for (int row = 0; row < rows; ++row) {
      const std::uint8_t* g = got.first_row() + row * stride;
      const bool in_band = row < y1 - y0;
      for (std::ptrdiff_t x = 0; x < stride; ++x) {
        const bool own = in_band && x >= r && x < w - r;
        if (own)
          ASSERT_EQ(g[x], want[row * stride + x]) << where << ": pixel (" << x << ", " << y0 + row
                                                  << ") not the reference's strength";
        else
          ASSERT_EQ(g[x], kCanary) << where << ": wrote byte " << x << " of map row " << row
                                   << (in_band ? " (outside [r, w - r))" : " (below the band)");
      }
    }
  }
}

SPEC_INSTANTIATE_FOR_ALL_KERNELS(BandContractTest);

}  // namespace
