// The image reader and writers of cli/image_io: the exact PGM parser on every malformed
// header we could think of, stb-decoded formats on the bundled photographs, the BT.601 gray
// formula, and the atomic writers (round trips, no file left behind on failure).
// 64-bit directory offsets on 32-bit targets: under qemu-arm on a 64-bit host, a 32-bit
// readdir() fails with EOVERFLOW on ext4's hashed offsets and lists nothing.
#define _FILE_OFFSET_BITS 64
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image_io.hpp"
#include "support/allocation_hook.hpp"

namespace {
std::atomic<std::size_t> g_refuse_above{0};  // 0: none; else allocations above it fail
}  // namespace
bool fctest::allocation_refused(std::size_t size) {
  const std::size_t limit = g_refuse_above.load(std::memory_order_relaxed);
  return limit != 0 && size > limit;
}

namespace {

using fastcorner::io::GrayImage;

// The names in a directory, sorted, without "." and "..".
std::vector<std::string> list_directory(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      std::string name = e->d_name;
      if (name != "." && name != "..") names.push_back(name);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/fastcorner_image_io_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    for (const std::string& name : list_directory(dir_)) std::remove(path(name).c_str());
    rmdir(dir_.c_str());
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  // Loads and expects failure whose reason contains `needle`.
  void expect_error(const std::string& file, const std::string& needle) const {
    GrayImage image;
    std::string error;
    EXPECT_FALSE(fastcorner::io::load_gray(file, image, error)) << file;
    EXPECT_NE(error.find(needle), std::string::npos) << "error was: " << error;
    EXPECT_EQ(image.data(), nullptr);
  }
  std::string dir_;
};

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string be32(std::uint32_t v) {
  std::string s;
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xff);
  return s;
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

// A PNG chunk with its length and CRC.
std::string png_chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

std::string ihdr(std::uint32_t width, std::uint32_t height, char depth, char colour) {
  return png_chunk("IHDR", be32(width) + be32(height) + depth + colour + std::string(3, '\0'));
}

// A PNG whose IHDR claims the given size (8-bit gray), with no image data.
std::string png_header_only(std::uint32_t width, std::uint32_t height) {
  return kPngSignature + ihdr(width, height, 8, 0);
}

// The PNG cut right after its first whole IDAT chunk (length, type, data, CRC): its chunks
// check out, and stb finds the data short. "" if it has no IDAT.
std::string png_cut_after_first_idat(const std::string& png) {
  const std::size_t idat = png.find("IDAT");
  if (idat == std::string::npos || idat < 4) return "";
  const std::size_t length = static_cast<unsigned char>(png[idat - 4]) << 24 | static_cast<unsigned char>(png[idat - 3]) << 16 |
                             static_cast<unsigned char>(png[idat - 2]) << 8 | static_cast<unsigned char>(png[idat - 1]);
  return png.substr(0, idat + 4 + length + 4);
}

// A whole PNG: `chunks` between IHDR and IDAT, and `filtered` (each row's filter byte and
// samples) in one stored deflate block.
std::string png_file(std::uint32_t width, std::uint32_t height, char depth, char colour,
                     const std::string& chunks, const std::string& filtered) {
  const std::uint16_t n = static_cast<std::uint16_t>(filtered.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : filtered) a = (a + c) % 65521, b = (b + a) % 65521;
  const std::string zlib = std::string("\x78\x01\x01", 3) + static_cast<char>(n & 0xff) +
                           static_cast<char>(n >> 8) + static_cast<char>(~n & 0xff) +
                           static_cast<char>((~n >> 8) & 0xff) + filtered + be32(b << 16 | a);
  return kPngSignature + ihdr(width, height, depth, colour) + chunks + png_chunk("IDAT", zlib) +
         png_chunk("IEND", "");
}

// Fills a stretch of the stack below the caller with a pattern, so that a decoder reading
// an uninitialised local finds it there rather than a lucky zero.
__attribute__((noinline)) void dirty_stack() {
  volatile unsigned char junk[1 << 16];
  for (std::size_t i = 0; i < sizeof junk; ++i) junk[i] = 0xab;
}

// `file` is a 4x1 image of indices 0, 1, 255, 0 into a palette of one entry of gray 124:
// loaded after the stack was dirtied, the indices past the palette must read black.
void expect_one_entry_palette(const std::string& file) {
  dirty_stack();
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(file, image, error)) << file << ": " << error;
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 1);
  const std::uint8_t want[4] = {124, 0, 0, 124};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(image.data()[i], want[i]) << file << ", pixel " << i;
}

TEST_F(ImageIo, PgmWithCommentsEverywhere) {
  std::string file = write("c.pgm", "P5# after magic\n#full line\n 3 # w\n2\n# before maxval\n255\n"
                                    "\x01\x02\x03\x04\x05\xff");
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(file, image, error)) << error;
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.view().stride, 3);
  const std::uint8_t expected[6] = {1, 2, 3, 4, 5, 255};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(image.data()[i], expected[i]) << i;
}

// Netpbm: a comment runs to the next carriage return or newline, so a file with classic
// Mac line ends (CR only) keeps its fields after a comment.
TEST_F(ImageIo, PgmCommentMayEndWithACarriageReturn) {
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(write("cr.pgm", "P5 # comment\r2 1 255\r\x07\x08"), image, error))
      << error;
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.data()[0], 7);
  EXPECT_EQ(image.data()[1], 8);
}

TEST_F(ImageIo, PgmSmallMaxvalKeepsBytesAsStored) {
  std::string file = write("m.pgm", std::string("P5 2 1 15\n\x0f\xc8", 12));
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(file, image, error)) << error;
  EXPECT_EQ(image.data()[0], 15);
  EXPECT_EQ(image.data()[1], 200);
}

TEST_F(ImageIo, PgmTrailingJunkIsIgnored) {
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(write("j.pgm", "P5 1 1 255\nAjunk after the raster"), image, error))
      << error;
  EXPECT_EQ(image.data()[0], 'A');
}

TEST_F(ImageIo, PgmRasterMayStartWithWhitespaceByte) {
  // The single whitespace after maxval ends the header; a following '\n' is a pixel (10).
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(write("w.pgm", "P5 2 1 255\n\n "), image, error)) << error;
  EXPECT_EQ(image.data()[0], 10);
  EXPECT_EQ(image.data()[1], 32);
}

TEST_F(ImageIo, PgmMaxvalOutOfRange) {
  expect_error(write("m0.pgm", "P5 1 1 0\nA"), "maxval 0");
  expect_error(write("m256.pgm", "P5 1 1 256\nAA"), "16-bit");
  expect_error(write("m65535.pgm", "P5 1 1 65535\nAA"), "16-bit");
  expect_error(write("m70000.pgm", "P5 1 1 70000\nAA"), "maxval 70000");
}

TEST_F(ImageIo, PgmTruncated) {
  expect_error(write("t1.pgm", "P5 4 4 255\nabc"), "truncated PGM: pixel data has 3 of 16 bytes");
  expect_error(write("t2.pgm", "P5 4 4 255\n"), "truncated PGM: pixel data has 0 of 16 bytes");
  expect_error(write("t3.pgm", "P5\n4 4"), "truncated PGM header");
  expect_error(write("t4.pgm", "P5"), "truncated PGM header");
  expect_error(write("t5.pgm", "P5 4 4 255"), "truncated PGM header");
}

TEST_F(ImageIo, PgmCorruptHeader) {
  expect_error(write("h1.pgm", "P5 x 4 255\nabcd"), "corrupt PGM header");
  expect_error(write("h2.pgm", "P5 -4 4 255\nabcd"), "corrupt PGM header");
  expect_error(write("h3.pgm", "P54 4 255\nabcd"), "corrupt PGM header");
  expect_error(write("h4.pgm", "P5 1 1 255Xabcd"), "no whitespace after the maxval");
  // A comment right after the maxval: whether its newline ends the header is read two ways
  // (Netpbm's description says not, its library yes), so the file is refused, not read a
  // byte off (docs/cli.md).
  expect_error(write("h5.pgm", "P5 1 1 255#c\n\nA"), "no whitespace after the maxval");
}

TEST_F(ImageIo, PgmAbsurdDimensionsAreRejectedBeforeAllocating) {
  expect_error(write("huge.pgm", "P5\n100000 100000\n255\n"), "too large");
  expect_error(write("wide.pgm", "P5 4294967296 1 255\n"), "too large");
  expect_error(write("digits.pgm", "P5 99999999999999999999999999 1 255\n"), "too large");
  // a number past the parser's saturation is named as the file writes it (it said 9999999999999)
  expect_error(write("digits.pgm", "P5 1 12345678901234567890123 255\n"),
               "dimensions 1x12345678901234567890... are too large");
  expect_error(write("maxval.pgm", "P5 1 1 123456789012345\nA"), "maxval 123456789012345 is outside");
  expect_error(write("limit.pgm", "P5 32769 32768 255\n"), "too large");  // 2^30 + 2^15 pixels
  expect_error(write("zero.pgm", "P5 0 5 255\n"), "zero width or height");
}

TEST_F(ImageIo, OtherNetpbmVariantsAreRejected) {
  expect_error(write("p2.pgm", "P2 2 1 255\n1 2\n"), "ASCII PGM (P2)");
  expect_error(write("p4.pbm", "P4 8 1\n\xff"), "unsupported Netpbm format P4");
  expect_error(write("p3.ppm", "P3 1 1 255\n1 2 3\n"), "unsupported Netpbm format P3");
}

TEST_F(ImageIo, WrongMagic) {
  expect_error(write("text.pgm", "hello, world\n"), "wrong magic");
  expect_error(write("gif.gif", "GIF89a\x01\x00\x01\x00"), "wrong magic");
}

// A file that does not start as an image is refused from its first bytes, not read whole
// first: a device that never ends, and a (sparse) file of 9 GiB, which was "too large to
// read" before its magic bytes were looked at, and a 1 GiB one, which was read whole.
TEST_F(ImageIo, NonImageIsRefusedFromItsFirstBytes) {
  if (access("/dev/zero", R_OK) == 0) expect_error("/dev/zero", "wrong magic");
  if (sizeof(off_t) < 8) return;  // (32-bit file offsets: no such files)
  for (const long long gib : {1LL, 9LL}) {
    const std::string name = write("huge.bin", "not an image");
    ASSERT_EQ(truncate(name.c_str(), gib << 30), 0);
    expect_error(name, "wrong magic");
  }
  // An image's start is read whole as before: its own checks decide.
  const std::string pgm = write("huge.pgm", "P5 4 4 255\n");
  ASSERT_EQ(truncate(pgm.c_str(), 9LL << 30), 0);
  expect_error(pgm, "too large to read");
}

TEST_F(ImageIo, FileSystemErrors) {
  expect_error(path("does_not_exist.pgm"), "file not found");
  expect_error(dir_, "is a directory");
  expect_error(write("empty.png", ""), "empty file");
}

TEST_F(ImageIo, BundledPhotographsDecodeToTheirSize) {
  struct Case { const char* name; int width, height; };
  const Case cases[] = {{"camera.png", 512, 512},   {"astronaut.png", 512, 512},
                        {"coffee.png", 600, 400},   {"box_in_scene.png", 512, 384},
                        {"graf1.png", 800, 640}};
  for (const Case& c : cases) {
    GrayImage image;
    std::string error;
    ASSERT_TRUE(fastcorner::io::load_gray(std::string(FASTCORNER_DATA_DIR) + "/" + c.name, image, error))
        << c.name << ": " << error;
    EXPECT_EQ(image.width, c.width) << c.name;
    EXPECT_EQ(image.height, c.height) << c.name;
  }
}

TEST_F(ImageIo, TruncatedAndCorruptPng) {
  const std::string png = read_file(std::string(FASTCORNER_DATA_DIR) + "/camera.png");
  ASSERT_GT(png.size(), 10000u);
  expect_error(write("cut.png", png.substr(0, png.size() / 3)), "truncated or corrupt PNG");
  expect_error(write("sig.png", png.substr(0, 8)), "truncated or corrupt PNG");
  std::string junk = png.substr(0, 8) + std::string(200, '\x5a');
  expect_error(write("junk.png", junk), "truncated or corrupt PNG");
  // Cut right after a whole IDAT chunk: stb reads zeros past the end and names a chunk type
  // of NUL bytes, an empty reason ("stb_image: )" was the message); the reason is text.
  const std::string cut = png_cut_after_first_idat(png);
  ASSERT_FALSE(cut.empty());
  GrayImage image;
  std::string error;
  EXPECT_FALSE(fastcorner::io::load_gray(write("cut2.png", cut), image, error));
  EXPECT_NE(error.find("truncated or corrupt PNG"), std::string::npos) << error;
  EXPECT_EQ(error.find("stb_image: )"), std::string::npos) << error;
  for (char c : error) EXPECT_TRUE(c >= ' ' && c <= '~') << static_cast<int>(c);
}

TEST_F(ImageIo, HugePngHeaderIsRejectedBeforeDecoding) {
  expect_error(write("huge.png", png_header_only(100000, 100000)), "too large");
  // Within the 2^30 pixels, but not within stb's int-sized buffers: 16 x 16,776,998 pixels of
  // 16-bit RGBA are 2 GiB of samples (stb's length wrapped, and it blamed the file's "SOI").
  const std::string rgba16 = kPngSignature + ihdr(16, 16776998, 16, 6);
  expect_error(write("rgba16.png", rgba16), "too large for the decoder");
  // The same pixels in 8-bit gray are 256 MiB: stb's to decode (here it finds no data).
  GrayImage image;
  std::string error;
  EXPECT_FALSE(fastcorner::io::load_gray(write("gray8.png", png_header_only(16, 16776998)), image, error));
  EXPECT_EQ(error.find("too large"), std::string::npos) << error;
}

// stb adds an alpha channel to a gray or RGB PNG with a tRNS chunk, and its buffers count it:
// 1024 x 281,250 pixels of 16-bit RGB are 1.7 GB of samples, 2.3 GB with the alpha (this was
// "out of memory" from stb). A zero-sized PNG gets the PGM's wording, not stb's.
TEST_F(ImageIo, PngTransparencyCountsAsAChannel) {
  const std::string rgb16 = kPngSignature + ihdr(1024, 281250, 16, 2);
  GrayImage image;
  std::string error;
  EXPECT_FALSE(fastcorner::io::load_gray(write("rgb16.png", rgb16), image, error));
  EXPECT_EQ(error.find("too large"), std::string::npos) << error;
  const std::string trns = png_chunk("tRNS", std::string("\x00\x01\x00\x02\x00\x03", 6));
  expect_error(write("rgb16_trns.png", rgb16 + trns), "4 channels at 16 bits: more than 2 GiB");
  expect_error(write("zero.png", png_header_only(0, 10)), "invalid PNG dimensions 0x10 (zero width or height)");
}

// stb_image checks no CRC: a flipped byte in IDAT decoded as an image of damaged pixels.
TEST_F(ImageIo, PngChunkWithAWrongCrcIsRefused) {
  const std::string png = read_file(std::string(FASTCORNER_DATA_DIR) + "/camera.png");
  const std::size_t idat = png.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  std::string damaged = png;
  damaged[idat + 100] ^= 0x10;
  expect_error(write("idat.png", damaged), "corrupt PNG (the CRC of its IDAT chunk at byte");
  std::string header = png;
  header[29] ^= 0x01;  // IHDR's CRC
  expect_error(write("ihdr.png", header), "the CRC of its IHDR chunk at byte 8 does not match");
  GrayImage image;
  std::string error;
  EXPECT_TRUE(fastcorner::io::decode_gray(reinterpret_cast<const std::uint8_t*>(png.data()), png.size(), image,
                                          error))
      << error;
}

// A palette shorter than the indices the pixels use: stb_image 2.27 left the missing entries
// uninitialised, so those pixels were stack garbage (a review session's report). They are
// black, as libpng reads them. PLTE holds one entry, (200, 100, 50): gray 124.
TEST_F(ImageIo, PaletteIndexBeyondThePaletteIsBlack) {
  const std::string plte = png_chunk("PLTE", "\xc8\x64\x32");
  const std::string png = png_file(4, 1, 8, 3, plte, std::string("\x00\x00\x01\xff\x00", 5));
  const std::string file = write("short_palette.png", png);
  for (int run = 0; run < 2; ++run) expect_one_entry_palette(file);
}

TEST(GrayFromRgb, Bt601IntegerFormula) {
  using fastcorner::io::gray_from_rgb;
  EXPECT_EQ(gray_from_rgb(0, 0, 0), 0);
  EXPECT_EQ(gray_from_rgb(255, 255, 255), 255);
  EXPECT_EQ(gray_from_rgb(255, 0, 0), 76);   // (76245 + 500) / 1000
  EXPECT_EQ(gray_from_rgb(0, 255, 0), 150);  // (149685 + 500) / 1000
  EXPECT_EQ(gray_from_rgb(0, 0, 255), 29);   // (29070 + 500) / 1000
  EXPECT_EQ(gray_from_rgb(10, 200, 30), 124);  // (2990 + 117400 + 3420 + 500) / 1000 = 124.31
  for (int v = 0; v < 256; ++v) {
    auto u = static_cast<std::uint8_t>(v);
    EXPECT_EQ(gray_from_rgb(u, u, u), v);  // the weights sum to 1000: gray stays gray
  }
}

TEST_F(ImageIo, ColourPngAndPpmAreConvertedWithBt601) {
  const std::uint8_t rgb[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 200, 30};
  std::string error;
  ASSERT_TRUE(fastcorner::io::write_png_rgb(path("rgb.png"), rgb, 2, 2, error)) << error;
  std::string ppm = "P6 2 2 255\n" + std::string(reinterpret_cast<const char*>(rgb), sizeof rgb);
  write("rgb.ppm", ppm);
  for (const char* name : {"rgb.png", "rgb.ppm"}) {
    GrayImage image;
    ASSERT_TRUE(fastcorner::io::load_gray(path(name), image, error)) << name << ": " << error;
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.data()[0], 76) << name;
    EXPECT_EQ(image.data()[1], 150) << name;
    EXPECT_EQ(image.data()[2], 29) << name;
    EXPECT_EQ(image.data()[3], 124) << name;
  }
}

// stb_image_write sizes its buffers in int: more than 1 GiB of rows is refused before the
// pixels are read (a 27000x27000 overlay overflowed them, then failed after 10 s), and no
// file is made. (The pixels given are a few bytes: the encoder must not touch them.)
TEST_F(ImageIo, PngTooLargeForTheEncoderIsRefusedBeforeEncoding) {
  const std::uint8_t few[16] = {};
  std::string error;
  EXPECT_FALSE(fastcorner::io::write_png_rgb(path("overlay.png"), few, 27000, 27000, error));
  EXPECT_NE(error.find("too large for the PNG encoder"), std::string::npos) << error;
  const fastcorner::ImageView gray{few, 40000, 30000, 40000};
  EXPECT_FALSE(fastcorner::io::write_png_gray(path("gray.png"), gray, error));
  EXPECT_NE(error.find("too large for the PNG encoder"), std::string::npos) << error;
  EXPECT_TRUE(list_directory(dir_).empty());
  // what the program asks before it detects and draws an overlay
  EXPECT_FALSE(fastcorner::io::png_writable(27000, 27000, 3, error));
  EXPECT_NE(error.find("too large for the PNG encoder"), std::string::npos) << error;
  EXPECT_TRUE(fastcorner::io::png_writable(18900, 18900, 3, error)) << error;
  EXPECT_FALSE(fastcorner::io::png_writable(18930, 18930, 3, error));
}

TEST_F(ImageIo, PgmAndGrayPngRoundTripFromAStridedView) {
  std::vector<std::uint8_t> storage(7 * 3);
  for (std::size_t i = 0; i < storage.size(); ++i) storage[i] = static_cast<std::uint8_t>(i * 37);
  const fastcorner::ImageView view{storage.data(), 5, 3, 7};
  std::string error;
  ASSERT_TRUE(fastcorner::io::write_pgm(path("r.pgm"), view, error)) << error;
  ASSERT_TRUE(fastcorner::io::write_png_gray(path("r.png"), view, error)) << error;
  EXPECT_EQ(read_file(path("r.pgm")).substr(0, 11), "P5\n5 3\n255\n");
  for (const char* name : {"r.pgm", "r.png"}) {
    GrayImage image;
    ASSERT_TRUE(fastcorner::io::load_gray(path(name), image, error)) << name << ": " << error;
    ASSERT_EQ(image.width, 5);
    ASSERT_EQ(image.height, 3);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) EXPECT_EQ(image.data()[y * 5 + x], storage[y * 7 + x]) << name;
  }
}

TEST_F(ImageIo, DecodeFromMemory) {
  const std::string pgm = "P5 2 1 255\nxy";
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::decode_gray(reinterpret_cast<const std::uint8_t*>(pgm.data()), pgm.size(),
                                          image, error))
      << error;
  EXPECT_EQ(image.data()[1], 'y');
  EXPECT_FALSE(fastcorner::io::decode_gray(nullptr, 0, image, error));
}

// A file that fails leaves the caller's image as it was, pixels included, whichever check
// refuses it: the sniffing, a header, the size limit, or stb_image while decoding.
TEST_F(ImageIo, FailureLeavesTheImageAsItWas) {
  const std::string png = read_file(std::string(FASTCORNER_DATA_DIR) + "/camera.png");
  ASSERT_GT(png.size(), 10000u);
  const std::string good = "P5 3 2 255\nabcdef";
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::decode_gray(reinterpret_cast<const std::uint8_t*>(good.data()), good.size(),
                                          image, error))
      << error;
  const std::uint8_t* const pixels = image.data();
  const std::string cut_for_stb = png_cut_after_first_idat(png);  // the chunks pass, stb fails
  ASSERT_FALSE(cut_for_stb.empty());
  const struct {
    const char* what;
    std::string bytes;
  } failing[] = {
      {"empty", ""},
      {"wrong magic", "GIF89a"},
      {"truncated PGM", "P5 4 4 255\nabc"},
      {"huge PGM", "P5 100000 100000 255\n"},
      {"16-bit PPM", "P6 1 1 65535\n012345"},
      {"PNG cut inside a chunk", png.substr(0, png.size() / 3)},
      {"PNG that stb fails", cut_for_stb},
      {"PNG too large", png_header_only(100000, 100000)},
  };
  for (const auto& f : failing) {
    error.clear();
    EXPECT_FALSE(fastcorner::io::decode_gray(reinterpret_cast<const std::uint8_t*>(f.bytes.data()),
                                             f.bytes.size(), image, error))
        << f.what;
    EXPECT_FALSE(error.empty()) << f.what;
    ASSERT_EQ(image.data(), pixels) << f.what;
    ASSERT_EQ(image.width, 3) << f.what;
    ASSERT_EQ(image.height, 2) << f.what;
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(image.data()), 6), "abcdef") << f.what;
  }
  EXPECT_FALSE(fastcorner::io::load_gray(write("cut.png", png.substr(0, png.size() / 3)), image, error));
  EXPECT_EQ(image.data(), pixels);
  // no memory for the new pixels: of PGM, and of a PNG (which stb decodes first)
  const std::string pgm = "P5 64 64 255\n" + std::string(64 * 64, 'z');
  for (const std::string* bytes : {&pgm, &png}) {
    g_refuse_above = 4000;
    error.clear();
    const bool decoded = fastcorner::io::decode_gray(reinterpret_cast<const std::uint8_t*>(bytes->data()),
                                                     bytes->size(), image, error);
    g_refuse_above = 0;
    EXPECT_FALSE(decoded);
    EXPECT_NE(error.find("out of memory"), std::string::npos) << error;
    ASSERT_EQ(image.data(), pixels);
    ASSERT_EQ(image.width, 3);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(image.data()), 6), "abcdef");
  }
}

// A replaced file keeps its permission bits, a link keeps pointing at the file it named (the
// file is replaced, not the link), a name near NAME_MAX works (the temporary's name is short),
// and a stage that is never committed changes nothing and leaves nothing.
TEST_F(ImageIo, AtomicWriteKeepsModeLinksAndLongNames) {
  std::string error;
  const std::string secret = write("secret.csv", "old");
  ASSERT_EQ(chmod(secret.c_str(), 0600), 0);
  ASSERT_TRUE(fastcorner::io::write_file_atomic(secret, "new", 3, error)) << error;
  struct stat info;
  ASSERT_EQ(stat(secret.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  EXPECT_EQ(read_file(secret), "new");

  write("target.csv", "old");
  ASSERT_EQ(symlink("target.csv", path("link.csv").c_str()), 0);
  ASSERT_TRUE(fastcorner::io::write_file_atomic(path("link.csv"), "via link", 8, error)) << error;
  ASSERT_EQ(lstat(path("link.csv").c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_EQ(read_file(path("target.csv")), "via link");

  const std::string long_name = path(std::string(250, 'n') + ".csv");
  ASSERT_TRUE(fastcorner::io::write_file_atomic(long_name, "long", 4, error)) << error;
  EXPECT_EQ(read_file(long_name), "long");
  {
    fastcorner::io::StagedFile staged;
    ASSERT_TRUE(staged.stage(secret, "never", 5, error)) << error;
    EXPECT_FALSE(staged.direct());
  }
  EXPECT_EQ(read_file(secret), "new");
  EXPECT_EQ(list_directory(dir_),
            (std::vector<std::string>{"link.csv", std::string(250, 'n') + ".csv", "secret.csv", "target.csv"}));
}

TEST_F(ImageIo, AtomicWriteReplacesAndFailsCleanly) {
  std::string error;
  write("out.txt", "old content");
  ASSERT_TRUE(fastcorner::io::write_file_atomic(path("out.txt"), "new", 3, error)) << error;
  EXPECT_EQ(read_file(path("out.txt")), "new");
  EXPECT_FALSE(fastcorner::io::write_file_atomic(path("no_dir/out.txt"), "x", 1, error));
  EXPECT_NE(error.find("no such directory"), std::string::npos) << error;
  EXPECT_FALSE(fastcorner::io::write_file_atomic(dir_, "x", 1, error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  // Nothing but out.txt is left in the directory (no temporary files).
  EXPECT_EQ(list_directory(dir_), std::vector<std::string>{"out.txt"});
}

// A file this process may not write is refused, although its directory would let the
// rename replace it (a run as another user replaced a read-only file and took it over).
// As root, the check runs in a child that has become nobody (uid 65534).
TEST_F(ImageIo, AtomicWriteRefusesAFileItMayNotWrite) {
  const std::string target = write("kept.csv", "old");
  if (geteuid() == 0) {
    ASSERT_EQ(chmod(dir_.c_str(), 0777), 0);  // the child may create its temporary there
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (setgid(65534) != 0 || setuid(65534) != 0) _exit(3);
      std::string error;
      const bool written = fastcorner::io::write_file_atomic(target, "new", 3, error);
      _exit(written ? 1 : error.find("Permission denied") != std::string::npos ? 0 : 2);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: replaced, 2: another reason, 3: could not become nobody";
  } else {
    ASSERT_EQ(chmod(target.c_str(), 0444), 0);
    std::string error;
    EXPECT_FALSE(fastcorner::io::write_file_atomic(target, "new", 3, error));
    EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  }
  EXPECT_EQ(read_file(target), "old");
  EXPECT_EQ(list_directory(dir_), std::vector<std::string>{"kept.csv"});
}

TEST(GrayImageAllocate, RejectsInvalidAndHugeSizes) {
  GrayImage image;
  std::string error;
  EXPECT_FALSE(image.allocate(0, 10, error));
  EXPECT_FALSE(image.allocate(-1, 10, error));
  EXPECT_FALSE(image.allocate(65536, 65536, error));
  EXPECT_NE(error.find("too large"), std::string::npos);
  EXPECT_EQ(image.data(), nullptr);
  ASSERT_TRUE(image.allocate(4, 3, error));
  EXPECT_EQ(image.width, 4);
  EXPECT_NE(image.data(), nullptr);
}

// Hostile inputs the decoder fuzzer (tests/fuzz/fuzz_decode.cpp) found against stb_image
// 2.27: each is refused with a reason, and nothing is decoded.
TEST_F(ImageIo, JpegHuffmanTableOfMoreThan256CodesIsRefused) {
  // SOI, then a DHT segment whose 16 counts add up to 16 * 17 = 272 codes (stb 2.27 wrote
  // past its 257 code lengths there), then EOI.
  std::string jpeg = "\xff\xd8\xff\xc4";
  const std::size_t length = 2 + 17 + 272;
  jpeg += static_cast<char>(length >> 8);
  jpeg += static_cast<char>(length & 0xff);
  jpeg += '\x00';  // class 0, table 0
  jpeg += std::string(16, '\x11');
  jpeg += std::string(272, '\x01');
  jpeg += "\xff\xd9";
  expect_error(write("dht.jpg", jpeg), "Huffman table of 272 codes");
}

TEST_F(ImageIo, JpegFrameLargerThanItsDataCanHoldIsRefused) {
  // The decoder fuzzer's 12x9 seed, as it is and with its frame header (SOF0) declaring
  // 4000x4000 pixels: 250,000 blocks, which the 125 bytes of its scan cannot code. stb 2.27
  // decoded such files, reading zeros past the data (a 16000x16000 one for 10 s).
  std::string jpeg = read_file(std::string(FASTCORNER_DATA_DIR) + "/../tests/fuzz/decode_corpus/gray.jpg");
  ASSERT_EQ(jpeg.size(), 737u);
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(write("gray.jpg", jpeg), image, error)) << error;
  EXPECT_EQ(image.width, 12);
  EXPECT_EQ(image.height, 9);
  std::size_t sof = jpeg.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  ASSERT_EQ(static_cast<unsigned char>(jpeg[sof + 5]), 0u);  // height 9
  ASSERT_EQ(static_cast<unsigned char>(jpeg[sof + 6]), 9u);
  auto set_frame = [&](int width, int height) {
    jpeg[sof + 5] = static_cast<char>(height >> 8), jpeg[sof + 6] = static_cast<char>(height & 0xff);
    jpeg[sof + 7] = static_cast<char>(width >> 8), jpeg[sof + 8] = static_cast<char>(width & 0xff);
  };
  set_frame(4000, 4000);
  expect_error(write("big.jpg", jpeg), "frame of 4000x4000 pixels needs more data than the 125 bytes of its scans");
  // Bytes that are not coded data do not count: zeros after the end-of-image marker (until
  // the twenty-fourth session the bound was 8 blocks per byte of the file, and 500,000 of
  // them let a 16000x16000 frame through), or a comment segment of 64 KB.
  expect_error(write("padded.jpg", jpeg + std::string(500000, '\0')), "needs more data than the 125 bytes");
  std::string comment = "\xff\xfe\xff\xff" + std::string(0xffff - 2, '\0');
  expect_error(write("commented.jpg", jpeg.substr(0, 2) + comment + jpeg.substr(2)),
               "needs more data than the 125 bytes");
  // 8 blocks per coded byte is the most that is let through: 1,000 blocks here (a frame of
  // 320x200 = 40 x 25 blocks, stb's to judge).
  set_frame(320, 200);
  GrayImage judged;
  if (!fastcorner::io::load_gray(write("edge.jpg", jpeg), judged, error))
    EXPECT_EQ(error.find("needs more data"), std::string::npos) << error;
  set_frame(320, 201);  // 40 x 26 blocks, one row more
  expect_error(write("over.jpg", jpeg), "needs more data");
}

TEST_F(ImageIo, PpmIsParsedLikePgm) {
  expect_error(write("long.ppm", "P6 " + std::string(80, '7') + " 1 255\n"), "too large");
  expect_error(write("t.ppm", "P6 2 2 255\nabc"), "truncated PPM");
  expect_error(write("h.ppm", "P6 2 x 255\nabc"), "corrupt PPM header");
  expect_error(write("m.ppm", "P6 1 1 256\nabcdef"), "16-bit PPM");
  GrayImage image;
  std::string error;
  // Samples as stored below maxval 255 too, then BT.601; data after the raster is ignored.
  ASSERT_TRUE(fastcorner::io::load_gray(write("s.ppm", "P6 1 1 15\n\x0f\x0f\x0fjunk"), image, error))
      << error;
  EXPECT_EQ(image.data()[0], 15);
}

// A 2x2 24-bit BMP (BI_RGB, bottom-up rows padded to 4 bytes), cut short: stb_image 2.27 read
// the missing rows as zeros and returned an image; fastcorner refuses it.
TEST_F(ImageIo, BmpDecodesAndATruncatedOneIsRefused) {
  auto le32 = [](std::uint32_t v) {
    std::string s(4, '\0');
    for (int k = 0; k < 4; ++k) s[k] = static_cast<char>(v >> (8 * k));
    return s;
  };
  const std::string rows =  // bottom row first, BGR: blue, white | red, green
      std::string("\xff\x00\x00\xff\xff\xff\x00\x00", 8) + std::string("\x00\x00\xff\x00\xff\x00\x00\x00", 8);
  std::string bmp = "BM" + le32(54 + 16) + le32(0) + le32(54) + le32(40) + le32(2) + le32(2) +
                    std::string("\x01\x00\x18\x00", 4) + le32(0) + le32(16) + le32(2835) +
                    le32(2835) + le32(0) + le32(0) + rows;
  ASSERT_EQ(bmp.size(), 70u);
  GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(write("ok.bmp", bmp), image, error)) << error;
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.data()[0], 76);   // red
  EXPECT_EQ(image.data()[1], 150);  // green
  EXPECT_EQ(image.data()[2], 29);   // blue
  EXPECT_EQ(image.data()[3], 255);  // white
  expect_error(write("cut.bmp", bmp.substr(0, 60)), "truncated BMP: pixel data has 6 of 16 bytes");
  // A few bytes that declare 12 x 16,348,940 pixels (the fuzzer's case: 5 s in stb).
  std::string tall = bmp.substr(0, 54) + std::string(182, '\x79');
  tall.replace(18, 8, le32(12) + le32(16348940));
  expect_error(write("tall.bmp", tall), "truncated BMP");
  // A compression field stb reads as a negative int, and so as no compression at all: 134,144
  // x 3,074 pixels in 70 bytes (the fuzzer's case: 12 s in stb under ASan).
  std::string odd = bmp;
  odd.replace(18, 8, le32(134144) + le32(3074));
  odd.replace(30, 4, le32(0xb9ffffffu));
  expect_error(write("odd.bmp", odd), "truncated BMP");
  // 28 bytes with an OS/2 header (12 bytes, 16-bit sizes) that declare 65,289 x 7,168 pixels
  // of 8 bits (the fuzzer's case: 1.4 GB of RGB from stb, 1.9 GB with our gray copy):
  // shorter than the 30 bytes below which the check once let stb decide.
  const std::string os2("BM\0\0\0\0\x36\0\0\0\x28\x01\0\0\x0c\0\0\0\x09\xff\0\x1c\x01\0\x08\0\0\0", 28);
  expect_error(write("os2.bmp", os2), "truncated BMP");
  // Top-down rows (a negative height): stb's size query gave the height as stored, and the
  // file was refused as 2 x 2^64 - 2 pixels.
  std::string top_down = bmp;
  top_down.replace(22, 4, le32(static_cast<std::uint32_t>(-2)));
  ASSERT_TRUE(fastcorner::io::load_gray(write("top_down.bmp", top_down), image, error)) << error;
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.data()[0], 29);   // blue: the file's first row is the top one now
  EXPECT_EQ(image.data()[1], 255);  // white
  EXPECT_EQ(image.data()[2], 76);   // red
  EXPECT_EQ(image.data()[3], 150);  // green
  // 8 bits per pixel and a colour table of one entry (BGR 50, 100, 200: gray 124), indices
  // 0, 1, 255, 0: the entries past it were uninitialised in stb and are black.
  const std::string indexed = "BM" + le32(58 + 4) + le32(0) + le32(58) + le32(40) + le32(4) + le32(1) +
                              std::string("\x01\x00\x08\x00", 4) + le32(0) + le32(4) + le32(2835) +
                              le32(2835) + le32(1) + le32(0) + std::string("\x32\x64\xc8\x00", 4) +
                              std::string("\x00\x01\xff\x00", 4);
  ASSERT_EQ(indexed.size(), 62u);
  expect_one_entry_palette(write("indexed.bmp", indexed));
  // RLE (1) stb refuses itself, with its own reason.
  std::string rle = bmp;
  rle.replace(30, 4, le32(1));
  expect_error(write("rle.bmp", rle), "RLE");
}

// A PNG chunk that declares more bytes than the file holds: stb_image 2.27 allocated its
// declared size (2 GiB in the fuzzer's case) before reading it; fastcorner refuses it first.
TEST_F(ImageIo, PngChunkLongerThanTheFileIsRefused) {
  const std::string png = read_file(std::string(FASTCORNER_DATA_DIR) + "/camera.png");
  ASSERT_GT(png.size(), 100u);
  std::string idat = png.substr(0, 33) + std::string("\x7f\xff\xff\xf0IDAT", 8) + std::string(64, 'x');
  expect_error(write("long.png", idat), "a chunk of 2147483632 bytes with 64 left");
}

}  // namespace
