// libFuzzer target: the image reader the CLI, the tests and the tools use
// (fastcorner::io::decode_gray, cli/image_io.cpp: fastcorner's own binary PGM and PPM
// parser, and its checks of PNG, JPEG and BMP files before stb_image decodes them) on
// arbitrary bytes, under AddressSanitizer and UBSan (tests/fuzz/build.sh). Whatever the
// bytes, it must return, and:
// - on failure, give a reason and leave the caller's image as it was (it starts from one
//   that holds pixels; nothing half-decoded escapes);
// - on success, give an image of a valid size within kMaxPixels whose every pixel can be
//   read (ASan checks the reads), and no reason.
// A binary PGM that decodes is also checked against the bytes: its pixels must be a run of
// the input's bytes, as stored (the parser never rescales).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "image_io.hpp"

namespace {

volatile unsigned sink;  // every pixel is read into it, so ASan sees each read

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_decode: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fastcorner::io::GrayImage image;
  std::string error;
  if (!image.allocate(3, 1, error)) fail("no 3x1 image to start from");
  image.data()[0] = 'a', image.data()[1] = 'b', image.data()[2] = 'c';
  const std::uint8_t* const before = image.data();
  const bool ok = fastcorner::io::decode_gray(data, size, image, error);
  if (!ok) {
    if (error.empty()) fail("failed without a reason");
    if (image.data() != before || image.width != 3 || image.height != 1 || image.data()[0] != 'a' ||
        image.data()[1] != 'b' || image.data()[2] != 'c')
      fail("failed and changed the caller's image");
    return 0;
  }
  if (!error.empty()) fail("succeeded with a reason");
  if (image.width <= 0 || image.height <= 0 || image.data() == nullptr) fail("empty image");
  const std::uint64_t pixels = std::uint64_t(image.width) * std::uint64_t(image.height);
  if (pixels > fastcorner::io::kMaxPixels) fail("image above kMaxPixels");
  unsigned sum = 0;
  for (std::uint64_t i = 0; i < pixels; ++i) sum += image.data()[i];
  sink = sum;
  // The image is bounded by the file, not only by kMaxPixels: each format this reader takes
  // codes every pixel in some bits of the file (PGM 8, PPM 24, BMP >= 1 bit, since its raster
  // must be in the file; JPEG >= 1 bit per 8x8 block of coded data; PNG >= 1 bit, through
  // deflate's ratio of at most 1032). Decoding a larger image means reading zeros past the
  // data, the stb_image behaviour the reader's checks refuse (docs/cli.md), found so far only
  // when it happened to pass 2 GB (-rss_limit_mb).
  const bool ppm = size >= 2 && data[0] == 'P' && data[1] == '6';
  const std::uint64_t per_byte = data[0] == 'P' ? 1 : data[0] == 'B' ? 8 : data[0] == 0xff ? 512 : 8 * 1032;
  if (pixels * (ppm ? 3 : 1) > per_byte * size) fail("image larger than its file can code");
  // A binary PGM's raster follows its header: the pixels are the input's bytes from there,
  // in order. The header's end is found here independently of the parser (Netpbm: three
  // numbers, each after whitespace and comments, then one whitespace byte).
  if (size >= 2 && data[0] == 'P' && data[1] == '5') {
    if (pixels > size) fail("PGM with more pixels than bytes");
    auto space = [](std::uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; };
    std::size_t at = 2;
    for (int number = 0; number < 3; ++number) {
      while (at < size && (space(data[at]) || data[at] == '#')) {
        if (data[at] == '#')
          while (at < size && data[at] != '\n' && data[at] != '\r') ++at;
        else
          ++at;
      }
      while (at < size && data[at] >= '0' && data[at] <= '9') ++at;
    }
    const std::size_t start = at + 1;  // past the one whitespace byte
    if (start > size || size - start < pixels) fail("PGM decoded from fewer bytes than its raster");
    for (std::uint64_t k = 0; k < pixels; ++k)
      if (data[start + k] != image.data()[k]) fail("PGM pixels are not the raster's bytes");
  }
  return 0;
}
