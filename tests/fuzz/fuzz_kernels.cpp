// libFuzzer target: every usable kernel against the reference oracle on fuzzer-made images
// and options (docs/testing.md). Built by tests/fuzz/build.sh with clang-14
// -fsanitize=fuzzer,address,undefined; run by .ci/steps/20-fuzz.sh.
//
// Input layout: 8 header bytes, then pixels.
//   [0] width - 1 (1 .. 256: every tail of 16-, 32- and 64-lane kernels), plus 0, 1400, 4200
//       or 8150 by bits 2-3 of [7] (rows up to 8406 pixels: several chunks of the x86
//       kernels' blocks, 2048 pixels for AVX2, 3968 and 4096 for AVX-512, and the 8192 of
//       the 64-lane portable kernels)
//   [1] height - 1, modulo 48
//   [2] stride padding (0 .. 255 bytes past the width, filled from the input: must not matter)
//   [3] pattern, comparison, score, NMS (packed: 3 + 1 + 2 + 2 bits, out-of-range values
//       folded into range)
//   [4] threshold
//   [5] output capacity (0 = the vector overload; else the buffer API with that capacity)
//   [6] band split row for detect_rows (0 = whole image)
//   [7] bits 0-1, content transform: 0 raw bytes, 1 two-level (0/255), 2 low contrast,
//       3 quantised; bits 2-3, the width's multiple of 1400 (above); bits 4-5, threads - 1
//       (1 .. 4, on any image size: set_min_pixels_per_thread(0)); bits 6-7, the base
//       pointer's offset past a 64-byte boundary (0, 1, 31, 63)
// The pixels are the remaining bytes, repeated cyclically to fill the image. The image is
// an exactly sized heap block starting at its first pixel, so AddressSanitizer sees any read
// before the first or after the last pixel.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"
#include "src/core/parallel_detect.hpp"  // set_min_pixels_per_thread
#include "spec/spec_oracle.hpp"          // the independent SPEC oracle (tests/spec/)

namespace {

using fastcorner::Keypoint;

[[noreturn]] void fail(const char* kernel, const fastcorner::Options& o, int w, int h,
                       std::ptrdiff_t stride, const char* what) {
  std::fprintf(stderr,
               "fuzz_kernels: %s differs from reference (%s): %dx%d stride %td pattern %s "
               "t=%d comparison=%d score=%d nms=%d\n",
               kernel, what, w, h, stride, fastcorner::pattern_name(o.pattern), o.threshold,
               static_cast<int>(o.comparison), static_cast<int>(o.score), static_cast<int>(o.nms));
  std::abort();
}

bool same(const Keypoint* a, std::size_t na, const std::vector<Keypoint>& b, std::size_t nb) {
  if (na != nb) return false;
  for (std::size_t i = 0; i < na; ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].score != b[i].score) return false;
  return true;
}

}  // namespace

// Once: threads on images of any size, and the kernels this run compares named (with those
// compiled in that this CPU cannot run), so that a log shows what was fuzzed. A kernel that
// FASTCORNER_EXPECT_KERNELS lists but the build left out fails tests/fuzz/build.sh's
// configure, as it fails every other build's.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fastcorner::detail::set_min_pixels_per_thread(0);
  std::string compared, skipped;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (k.compiled) (k.supported ? compared : skipped) += std::string(" ") + k.name;
  }
  std::fprintf(stderr, "fuzz_kernels: comparing with reference:%s\n", compared.c_str());
  if (!skipped.empty())
    std::fprintf(stderr, "fuzz_kernels: compiled in, not runnable on this CPU:%s\n", skipped.c_str());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* input, std::size_t size) {
  if (size < 9) return 0;
  static const int kWide[4] = {0, 1400, 4200, 8150};
  const int w = 1 + input[0] + kWide[(input[7] >> 2) & 3];
  const int h = 1 + input[1] % 48;
  const std::ptrdiff_t stride = w + input[2];
  fastcorner::Options o;
  o.pattern = static_cast<fastcorner::Pattern>((input[3] & 7) % 6);
  o.comparison = static_cast<fastcorner::Comparison>((input[3] >> 3) & 1);
  o.score = static_cast<fastcorner::Score>(((input[3] >> 4) & 3) % 3);
  o.nms = static_cast<fastcorner::Nms>(((input[3] >> 6) & 3) % 3);
  if (o.score == fastcorner::Score::none) o.nms = fastcorner::Nms::none;
  o.threshold = input[4];
  if (o.comparison == fastcorner::Comparison::inclusive && o.threshold == 0) o.threshold = 1;
  const std::size_t capacity = input[5];
  const int band_split = input[6] % (h + 1);
  const int transform = input[7] & 3;
  o.threads = 1 + ((input[7] >> 4) & 3);
  static const int kOffsets[4] = {0, 1, 31, 63};
  const std::size_t offset = kOffsets[(input[7] >> 6) & 3];
  const std::uint8_t* pixels = input + 8;
  const std::size_t n_pixels = size - 8;

  // Exactly the bytes of the view: the last row ends at the end of the block.
  const std::size_t bytes = static_cast<std::size_t>(stride) * (h - 1) + w;
  // 64-byte aligned, then `offset` bytes on: the view still ends at the end of the block
  void* raw = nullptr;
  if (posix_memalign(&raw, 64, bytes + offset) != 0) return 0;
  std::unique_ptr<void, void (*)(void*)> storage(raw, std::free);
  std::uint8_t* const block = static_cast<std::uint8_t*>(raw) + offset;
  std::size_t next = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    std::uint8_t v = pixels[next];
    next = next + 1 == n_pixels ? 0 : next + 1;
    switch (transform) {
      case 1: v = v & 1 ? 255 : 0; break;
      case 2: v = static_cast<std::uint8_t>(120 + (v & 7)); break;
      case 3: v = static_cast<std::uint8_t>(v & 0xC0); break;
      default: break;
    }
    block[i] = v;
  }
  const fastcorner::ImageView view{block, w, h, stride};

  fastcorner::Detector detector;
  std::vector<Keypoint> want;
  o.kernel = "reference";
  const int threads = o.threads;
  o.threads = 1;  // the oracle: the reference on the calling thread
  if (!detector.detect(view, o, want).ok()) std::abort();
  // The reference shares everything but the segment test with the kernels (SAD, NMS, the
  // band driver, output): on small images hold it to the oracle written from the SPEC alone.
  if (static_cast<long>(w) * h <= 4096) {
    const std::vector<Keypoint> exact = spec::oracle_compute(view, o);
    if (!same(exact.data(), exact.size(), want, want.size()))
      fail("reference", o, w, h, stride, "spec oracle");
  }
  o.threads = threads;

  std::vector<Keypoint> got;
  std::vector<Keypoint> buffer(capacity);
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (!k.compiled || !k.supported || std::strcmp(k.name, "reference") == 0) continue;
    o.kernel = k.name;
    // the kernel that ran must be the one asked for ("hwy" runs its best target)
    auto ran = [&](const fastcorner::Result& r) {
      return std::strcmp(k.name, "hwy") == 0 ? std::strncmp(r.kernel, "hwy-", 4) == 0
                                             : std::strcmp(r.kernel, k.name) == 0;
    };
    if (capacity == 0) {
      const fastcorner::Result r = detector.detect(view, o, got);
      if (!r.ok() || !ran(r) || r.found != want.size() || r.written != want.size() ||
          !same(got.data(), got.size(), want, want.size()))
        fail(k.name, o, w, h, stride, "vector");
    } else {
      const fastcorner::Result r = detector.detect(view, o, buffer.data(), capacity);
      const std::size_t expect_written = want.size() < capacity ? want.size() : capacity;
      const auto expect_status = want.size() > capacity ? fastcorner::Status::truncated : fastcorner::Status::ok;
      if (r.status != expect_status || !ran(r) || r.found != want.size() ||
          !same(buffer.data(), r.written, want, expect_written))
        fail(k.name, o, w, h, stride, "buffer");
    }
    if (band_split > 0) {  // two row bands concatenate to the whole image's output
      std::vector<Keypoint> bands(want.size() + 1);
      const fastcorner::Result a = detector.detect_rows(view, o, 0, band_split, bands.data(), bands.size());
      const fastcorner::Result b = detector.detect_rows(view, o, band_split, h, bands.data() + a.written,
                                                        bands.size() - a.written);
      if (!a.ok() || !b.ok() || a.found + b.found != want.size() ||
          !same(bands.data(), a.written + b.written, want, want.size()))
        fail(k.name, o, w, h, stride, "row bands");
    }
  }
  return 0;
}
