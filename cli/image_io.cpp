// Reading and writing images for the CLI, the tests and the tools. The trick is order:
// every size is checked before anything is allocated, and allocations never throw, so a
// hostile header ("P5 100000 100000 255") is a message, not a crash. Binary PGM has its own
// exact parser (stb_image would also read it, but rescales nothing and checks less);
// everything else goes through stb_codec.
#include "image_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <new>
#include <utility>

#include "stb_codec.hpp"

namespace fastcorner::io {

namespace {

std::string errno_reason(int err) {
  switch (err) {
    case ENOENT: return "file not found";
    case EACCES: return "permission denied";
    case EISDIR: return "is a directory";
    default: return std::strerror(err);
  }
}

std::string to_text(std::uint64_t value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%llu", static_cast<unsigned long long>(value));
  return buffer;
}

// The messages name the dimensions as `width_text` and `height_text` (a PGM's as the file
// writes them, past its parser's saturation), else as numbers.
bool size_is_acceptable(std::uint64_t width, std::uint64_t height, const char* what,
                        std::string& error, const std::string& width_text = "",
                        const std::string& height_text = "") {
  const std::string dimensions = (width_text.empty() ? to_text(width) : width_text) + "x" +
                                 (height_text.empty() ? to_text(height) : height_text);
  if (width == 0 || height == 0) {
    error = std::string("invalid ") + what + " dimensions " + dimensions + " (zero width or height)";
    return false;
  }
  // Each factor is below 2^31 by construction of the callers, so the product fits.
  if (width > 0x7fffffff || height > 0x7fffffff || width * height > kMaxPixels) {
    error = std::string(what) + " dimensions " + dimensions + " are too large (limit 2^30 pixels)";
    return false;
  }
  return true;
}

// A whole file in memory, in a buffer that was allocated without throwing.
struct FileBytes {
  std::unique_ptr<std::uint8_t[]> data;
  std::size_t size = 0;
};

// Whether a file that starts with these bytes (all of it, if shorter) is of a format this
// reader decodes (defined with the formats, below).
bool decodable_start(const std::uint8_t* bytes, std::size_t size);

// The file's bytes; or, when its first 16 bytes are not the start of a format this reader
// decodes, only those, from which decode_gray() then says what the file is not. So neither
// /dev/zero nor gigabytes of something else are read whole before the format is known.
bool read_image_file(const std::string& path, FileBytes& file, std::string& error) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    error = errno_reason(errno);
    return false;
  }
  if (S_ISDIR(info.st_mode)) {
    error = "is a directory";
    return false;
  }
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = errno_reason(errno);
    return false;
  }
  auto fail = [&](int err) {
    ::close(fd);
    error = errno_reason(err);
    return false;
  };
  constexpr std::size_t kStartBytes = 16;
  std::uint8_t start[kStartBytes];
  std::size_t size = 0;
  while (size < kStartBytes) {
    const ssize_t n = ::read(fd, start + size, kStartBytes - size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(errno);
    if (n == 0) break;
    size += static_cast<std::size_t>(n);
  }
  if (size == 0) {
    ::close(fd);
    error = "empty file";
    return false;
  }
  const bool whole = decodable_start(start, size);
  // Regular files are read in one allocation of their size; pipes and devices grow a buffer.
  // 8 GiB, far above kMaxPixels; on 32-bit targets a quarter of the address space, so that
  // neither the size cast below nor the doubling of a pipe's buffer can wrap.
  constexpr std::uint64_t kMaxFileBytes =
      (std::uint64_t{1} << 33) < SIZE_MAX / 4 ? (std::uint64_t{1} << 33) : SIZE_MAX / 4;
  if (whole && S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > kMaxFileBytes) {
    ::close(fd);
    error = "file too large to read";
    return false;
  }
  std::size_t capacity = size;
  if (whole) {
    capacity = S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 65536;
    if (capacity < size) capacity = size;  // a file that grew since stat()
  }
  std::unique_ptr<std::uint8_t[]> data(new (std::nothrow) std::uint8_t[capacity + 1]);
  if (data) std::memcpy(data.get(), start, size);
  while (whole) {
    if (!data) {
      ::close(fd);
      error = "out of memory reading the file";
      return false;
    }
    if (size == capacity) {
      if (S_ISREG(info.st_mode)) break;  // read what stat() promised; ignore later growth
      if (capacity >= kMaxFileBytes) {
        ::close(fd);
        error = "file too large to read";
        return false;
      }
      std::unique_ptr<std::uint8_t[]> grown(new (std::nothrow) std::uint8_t[capacity * 2 + 1]);
      if (grown) std::memcpy(grown.get(), data.get(), size);
      data = std::move(grown);
      capacity *= 2;
      continue;
    }
    const ssize_t n = ::read(fd, data.get() + size, capacity - size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(errno);
    if (n == 0) break;
    size += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (!data) {
    error = "out of memory reading the file";
    return false;
  }
  file.data = std::move(data);
  file.size = size;
  return true;
}

// ---- binary PGM (P5) and PPM (P6) ------------------------------------------------------

bool is_pnm_space(std::uint8_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// A cursor over a PGM or PPM header (`kind` names it in messages): whitespace and '#'
// comments (to the end of the line) separate the fields.
struct HeaderReader {
  const std::uint8_t* bytes;
  std::size_t size;
  std::size_t pos;
  const char* kind;

  // Skips at least one separator (whitespace or comment). False at the end of the data.
  bool skip_separators(bool& skipped_any) {
    skipped_any = false;
    while (pos < size) {
      if (is_pnm_space(bytes[pos])) {
        ++pos;
        skipped_any = true;
      } else if (bytes[pos] == '#') {
        while (pos < size && bytes[pos] != '\n' && bytes[pos] != '\r') ++pos;
        skipped_any = true;
      } else {
        return true;
      }
    }
    return false;
  }

  // Reads the next decimal field, after its separators. A number of more than 13 digits
  // saturates (far above every limit, instead of overflowing); `written` then holds its
  // digits as the file has them (the first 20 and "..."), for the messages.
  bool read_field(const char* name, std::uint64_t& value, std::string& written, std::string& error) {
    bool separated = false;
    if (!skip_separators(separated)) {
      error = std::string("truncated ") + kind + " header (the " + name + " is missing)";
      return false;
    }
    if (!separated || bytes[pos] < '0' || bytes[pos] > '9') {
      error = std::string("corrupt ") + kind + " header: expected the " + name + " as a decimal number";
      return false;
    }
    value = 0;
    const std::size_t first = pos;
    while (pos < size && bytes[pos] >= '0' && bytes[pos] <= '9') {
      if (value < (std::uint64_t{1} << 40)) value = value * 10 + (bytes[pos] - '0');
      ++pos;
    }
    written = value < (std::uint64_t{1} << 40)
                  ? to_text(value)
                  : std::string(reinterpret_cast<const char*>(bytes + first), pos - first < 20 ? pos - first : 20) +
                        (pos - first > 20 ? "..." : "");
    if (pos == size) {
      error = std::string("truncated ") + kind + " header (nothing after the " + name + ")";
      return false;
    }
    return true;
  }
};

// Binary PGM (channels 1) or PPM (channels 3, converted with gray_from_rgb). PPM has its own
// parser too: stb_image 2.27 overflowed a signed int on a long width (tests/fuzz/fuzz_decode.cpp
// found it).
bool parse_pnm(const std::uint8_t* bytes, std::size_t size, int channels, GrayImage& out,
               std::string& error) {
  const char* kind = channels == 1 ? "PGM" : "PPM";
  HeaderReader header{bytes, size, 2, kind};
  std::uint64_t width = 0, height = 0, maxval = 0;
  std::string width_text, height_text, maxval_text;
  if (!header.read_field("width", width, width_text, error) ||
      !header.read_field("height", height, height_text, error) ||
      !header.read_field("maxval", maxval, maxval_text, error))
    return false;
  if (maxval == 0 || maxval > 65535) {
    error = std::string("corrupt ") + kind + " header: maxval " + maxval_text + " is outside 1..65535";
    return false;
  }
  if (maxval > 255) {
    error = std::string("16-bit ") + kind + " (maxval " + to_text(maxval) +
            ") is not supported, only maxval 1..255";
    return false;
  }
  // Exactly one whitespace character ends the header; the raster starts right after it.
  if (!is_pnm_space(bytes[header.pos])) {
    error = std::string("corrupt ") + kind + " header: no whitespace after the maxval";
    return false;
  }
  std::size_t raster = header.pos + 1;
  if (!size_is_acceptable(width, height, kind, error, width_text, height_text)) return false;
  std::uint64_t needed = width * height * static_cast<std::uint64_t>(channels);
  std::uint64_t present = size - raster;
  if (present < needed) {
    error = std::string("truncated ") + kind + ": pixel data has " + to_text(present) + " of " +
            to_text(needed) + " bytes";
    return false;
  }
  if (!out.allocate(static_cast<int>(width), static_cast<int>(height), error)) return false;
  // Samples are taken as stored for every maxval up to 255 (no rescaling): a pixel's value
  // is its byte, which is what other PGM readers (OpenCV, Netpbm's raw mode) report too.
  const std::uint8_t* in = bytes + raster;
  if (channels == 1) {
    std::memcpy(out.data(), in, static_cast<std::size_t>(needed));
  } else {
    const std::size_t count = static_cast<std::size_t>(width * height);
    for (std::size_t i = 0; i < count; ++i, in += 3) out.data()[i] = gray_from_rgb(in[0], in[1], in[2]);
  }
  return true;
}

// ---- everything else, through stb_image ---------------------------------------------------

enum class Format { pgm, ascii_pgm, other_netpbm, ppm, png, jpeg, bmp, unknown };

Format sniff(const std::uint8_t* b, std::size_t size) {
  if (size >= 2 && b[0] == 'P') {
    if (b[1] == '5') return Format::pgm;
    if (b[1] == '6') return Format::ppm;
    if (b[1] == '2') return Format::ascii_pgm;
    if (b[1] == '1' || b[1] == '3' || b[1] == '4' || b[1] == '7') return Format::other_netpbm;
  }
  static const std::uint8_t png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(b, png_signature, 8) == 0) return Format::png;
  if (size >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff) return Format::jpeg;
  if (size >= 2 && b[0] == 'B' && b[1] == 'M') return Format::bmp;
  return Format::unknown;
}

bool decodable_start(const std::uint8_t* bytes, std::size_t size) {
  const Format f = sniff(bytes, size);
  return f != Format::ascii_pgm && f != Format::other_netpbm && f != Format::unknown;
}

const char* format_name(Format f) {
  switch (f) {
    case Format::ppm: return "PPM";
    case Format::png: return "PNG";
    case Format::jpeg: return "JPEG";
    case Format::bmp: return "BMP";
    default: return "image";
  }
}

// Two things stb_image 2.27 (Debian 12's libstb-dev) does not check in a JPEG, checked
// first here, walking the markers as stb does: segments by their lengths, entropy-coded data
// byte by byte to the next marker (FF 00 is a stuffed byte, FF D0..D7 a restart).
// - A DHT segment's 16 code counts may add up to more than 256, and stb then writes past
//   the table's 257 code lengths and 256 values (fixed upstream in 2.28): a hostile JPEG
//   corrupts memory. Found by tests/fuzz/fuzz_decode.cpp.
// - The frame's size is not held to the data: stb reads zeros past the end of the coded
//   data, so 72 KB of a 548x342 photograph with its frame header set to 16000x16000 decoded
//   as a 256-megapixel image (10 s, 1.1 GB, four million keypoints of garbage). Every 8x8
//   block of the luma (or only) component takes at least one bit of Huffman-coded data (its
//   DC code, in the first scan that holds it; stb reads no arithmetic coding), so a frame
//   of more blocks than 8 per byte of the scans' entropy-coded data cannot be in it. Only
//   those bytes count: not the segments' (an APP or COM segment may be any size), nor what
//   follows the end-of-image marker (a file padded with zeros let the 16000x16000 frame
//   through while the bound was 8 blocks per byte of the file).
bool jpeg_segments_fit(const std::uint8_t* b, std::size_t size, std::string& error) {
  auto at = [b, size](std::size_t i) -> unsigned { return i < size ? b[i] : 0u; };  // stb reads 0 past the end
  auto be16 = [&at](std::size_t i) -> std::size_t { return at(i) << 8 | at(i + 1); };
  std::uint64_t most_blocks = 0, width = 0, height = 0;  // the largest frame declared
  std::uint64_t coded = 0;  // entropy-coded bytes (a stuffed FF 00 is one)
  bool in_scan = false;     // after an SOS segment, until the next marker but RST
  std::size_t i = 2;        // after SOI
  while (i + 1 < size) {
    if (b[i] != 0xff) {
      coded += in_scan;
      ++i;
      continue;
    }
    const unsigned m = b[i + 1];
    if (m == 0xff) {  // fill
      ++i;
      continue;
    }
    if (m == 0x00 || m == 0x01 || (m >= 0xd0 && m <= 0xd7)) {  // no length
      coded += in_scan && m == 0x00;
      i += 2;
      continue;
    }
    if (m == 0xd9) break;  // EOI
    in_scan = m == 0xda;   // SOS: its coded data follows its header
    const std::size_t length = be16(i + 2);
    if (m == 0xc0 || m == 0xc1 || m == 0xc2) {  // SOF: precision, height, width
      const std::uint64_t h = be16(i + 5), w = be16(i + 7);
      const std::uint64_t blocks = (w + 7) / 8 * ((h + 7) / 8);
      if (blocks > most_blocks) most_blocks = blocks, width = w, height = h;
    }
    if (m == 0xc4) {  // DHT: tables of 1 + 16 + n bytes while the segment lasts
      for (std::size_t t = i + 4; t < i + 2 + length;) {
        std::size_t n = 0;
        for (std::size_t k = 1; k <= 16; ++k) n += at(t + k);
        if (n > 256) {
          error = "corrupt JPEG (a Huffman table of " + to_text(n) + " codes; at most 256)";
          return false;
        }
        t += 17 + n;
      }
    }
    if (length < 2) break;  // stb stops there too
    i += 2 + length;
  }
  if (most_blocks > 8 * coded) {
    error = "corrupt JPEG (its frame of " + to_text(width) + "x" + to_text(height) +
            " pixels needs more data than the " + to_text(coded) + " bytes of its scans hold)";
    return false;
  }
  return true;
}

// stb_image reads a BMP's missing rows as zeros: a truncated file decoded as an image, and
// 236 bytes declaring 12 x 16,348,940 pixels took 5 s (found by tests/fuzz/fuzz_decode.cpp).
// A raster stb reads as uncompressed (BI_RGB, BI_BITFIELDS, and the values below) must be in
// the file.
bool bmp_raster_fits(const std::uint8_t* b, std::size_t size, std::string& error) {
  auto le = [b, size](std::size_t at, int bytes) -> std::uint64_t {
    std::uint64_t v = 0;
    for (int k = bytes - 1; k >= 0; --k) v = v << 8 | (at + k < size ? b[at + k] : 0u);
    return v;
  };
  // No early way out for a short file: stb reads the bytes past its end as zeros too, and an
  // OS/2 header ends at byte 26 (the fuzzer's 28 bytes declared 65,289 x 7,168 pixels of 8
  // bits, which stb expanded to 1.4 GB of RGB). le() reads missing bytes as zeros as stb does.
  const std::uint64_t offset = le(10, 4), header = le(14, 4);
  std::uint64_t width, height, bpp;
  std::int32_t compression = 0;
  if (header == 12) {  // OS/2 BITMAPCOREHEADER: 16-bit sizes
    width = le(18, 2), height = le(20, 2), bpp = le(24, 2);
  } else {
    width = le(18, 4), bpp = le(28, 2);
    // a signed int, as stb reads it: it refuses RLE (1, 2) and 4 and up, and reads every
    // other value, negative ones too, as an uncompressed raster (the fuzzer found 0xb9ffffff
    // with 134,144 x 3,074 pixels in 70 bytes taking 12 s)
    compression = static_cast<std::int32_t>(le(30, 4));
    const std::int64_t h = static_cast<std::int32_t>(le(22, 4));  // negative: top-down
    height = static_cast<std::uint64_t>(h < 0 ? -h : h);
  }
  if (compression == 1 || compression == 2 || compression >= 4) return true;  // stb refuses
  if (width == 0 || height == 0 || width > 0x7fffffff || bpp == 0 || bpp > 32) return true;
  const std::uint64_t row = (width * bpp + 31) / 32 * 4;  // 4 .. 2^34
  const std::uint64_t all_ones = ~std::uint64_t{0};
  const std::uint64_t needed = height > all_ones / row ? all_ones : row * height;
  const std::uint64_t present = offset < size ? size - offset : 0;
  if (present < needed) {
    error = "truncated BMP: pixel data has " + to_text(present) + " of " + to_text(needed) + " bytes";
    return false;
  }
  return true;
}

// The big-endian 32-bit number at b + at (PNG's lengths and sizes); the caller checks the room.
std::uint64_t read_be32(const std::uint8_t* b, std::size_t at) {
  return std::uint64_t{b[at]} << 24 | std::uint64_t{b[at + 1]} << 16 |
         std::uint64_t{b[at + 2]} << 8 | b[at + 3];
}

#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kFuzzingBuild = true;
#else
constexpr bool kFuzzingBuild = false;
#endif

// PNG's CRC-32 (the reflected polynomial 0xedb88320, as in zlib) of `size` bytes.
std::uint32_t png_crc(const std::uint8_t* bytes, std::size_t size) {
  struct Table {
    std::uint32_t entry[256];
    Table() {
      for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        entry[n] = c;
      }
    }
  };
  static const Table table;
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < size; ++i) c = table.entry[(c ^ bytes[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

// stb_image grows its buffer to a PNG chunk's declared length before it reads the chunk, so
// a few bytes declaring a 2 GiB IDAT made it allocate 2 GiB (found by
// tests/fuzz/fuzz_decode.cpp). Every chunk up to IEND must lie inside the file, and its CRC
// must match (stb checks none: a flipped byte in IDAT decoded as an image of damaged pixels;
// libpng, and so cv::imread, refuses such a file).
// `transparency` is set when a tRNS chunk comes before the first IDAT: stb then adds an
// alpha channel to gray and RGB images, which the decoder's size limit counts.
bool png_chunks_fit(const std::uint8_t* b, std::size_t size, bool& transparency, std::string& error) {
  std::size_t at = 8;  // after the signature
  bool before_data = true;
  transparency = false;
  while (at + 8 <= size) {
    const std::uint64_t length = read_be32(b, at);
    if (length + 12 > size - at) {
      error = "truncated or corrupt PNG (a chunk of " + to_text(length) + " bytes with " +
              to_text(size - at - 8) + " left in the file)";
      return false;
    }
    const std::size_t data_end = at + 8 + static_cast<std::size_t>(length);
    // (Not in the fuzzer's build, which would otherwise spend its mutations on the CRCs and
    // never reach stb_image; the usual libFuzzer convention, as libpng's fuzzer does.)
    if (!kFuzzingBuild && png_crc(b + at + 4, static_cast<std::size_t>(length) + 4) != read_be32(b, data_end)) {
      error = "corrupt PNG (the CRC of its " + std::string(reinterpret_cast<const char*>(b + at + 4), 4) +
              " chunk at byte " + to_text(at) + " does not match)";
      return false;
    }
    if (std::memcmp(b + at + 4, "IEND", 4) == 0) break;
    if (std::memcmp(b + at + 4, "IDAT", 4) == 0) before_data = false;
    if (before_data && std::memcmp(b + at + 4, "tRNS", 4) == 0) transparency = true;
    at += 12 + static_cast<std::size_t>(length);
  }
  return true;
}

bool decode_with_stb(const std::uint8_t* bytes, std::size_t size, Format format, GrayImage& out,
                     std::string& error) {
  const std::string name = format_name(format);
  if (format == Format::jpeg && !jpeg_segments_fit(bytes, size, error)) return false;
  if (format == Format::bmp && !bmp_raster_fits(bytes, size, error)) return false;
  bool transparency = false;
  if (format == Format::png && !png_chunks_fit(bytes, size, transparency, error)) return false;
  // PNG's size is at a fixed place (IHDR, bytes 16..23); check it here so the message gives
  // the dimensions (stb refuses such files too, but its info call loses the reason).
  if (format == Format::png && size >= 24 && std::memcmp(bytes + 12, "IHDR", 4) == 0) {
    const std::uint64_t w = read_be32(bytes, 16), h = read_be32(bytes, 20);
    if (!size_is_acceptable(w, h, "PNG", error)) return false;
    // stb_image 2.27 sizes its buffers in int: the decoded samples (16-bit ones before it
    // reduces them; a palette expanded to RGBA) and each row's filter byte must fit, or its
    // length wraps and the failed allocation's message is another format's ("no SOI"): a
    // 16 x 16,776,998 16-bit RGBA PNG, 2 GiB of samples, from the fuzzer.
    if (size >= 26 && w != 0 && h != 0) {
      const unsigned depth = bytes[24], colour = bytes[25];
      const std::uint64_t channels = (colour == 2 ? 3 : colour == 3 || colour == 6 ? 4 : colour == 4 ? 2 : 1) +
                                     (transparency && (colour == 0 || colour == 2) ? 1 : 0);
      const std::uint64_t samples = w * h * channels * (depth == 16 ? 2 : 1) + h;
      if (samples > 0x7fffffff) {
        error = "PNG dimensions are too large for the decoder (" + to_text(w) + "x" + to_text(h) +
                " pixels of " + to_text(channels) + " channels at " + to_text(depth) +
                " bits: more than 2 GiB of samples)";
        return false;
      }
    }
  }
  int width = 0, height = 0, channels = 0;
  std::string reason;
  if (!stb::probe(bytes, size, width, height, channels, reason)) {
    if (!stb::available()) {
      error = reason;
      return false;
    }
    // stb's info call reports only "unknown image type" once every format has said no; a
    // decode attempt (which fails in the same header checks, before allocating) says why.
    int w = 0, h = 0;
    if (std::uint8_t* pixels = stb::decode(bytes, size, 1, w, h, reason)) {
      stb::release(pixels);
      reason = "stb_image: header unreadable";
    }
    error = (reason.find("too large") != std::string::npos ? name + " dimensions are too large ("
                                                           : "truncated or corrupt " + name + " (") +
            reason + ")";
    return false;
  }
  if (!size_is_acceptable(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height),
                          name.c_str(), error))
    return false;
  // Gray sources are decoded to one channel as stored; colour ones to RGB, converted here
  // with fastcorner's exact BT.601 formula (stb's own conversion uses other weights).
  const int decoded_channels = channels <= 2 ? 1 : 3;
  int decoded_width = 0, decoded_height = 0;
  std::uint8_t* pixels =
      stb::decode(bytes, size, decoded_channels, decoded_width, decoded_height, reason);
  if (!pixels) {
    if (reason.find("outofmem") != std::string::npos)
      error = "out of memory decoding the " + name + " (" + reason + ")";
    else
      error = "truncated or corrupt " + name + " (" + reason + ")";
    return false;
  }
  if (decoded_width != width || decoded_height != height) {
    error = "corrupt " + name + " (its size changed while decoding)";
    stb::release(pixels);
    return false;
  }
  if (!out.allocate(decoded_width, decoded_height, error)) {
    stb::release(pixels);
    return false;
  }
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (decoded_channels == 1) {
    std::memcpy(out.data(), pixels, count);
  } else {
    const std::uint8_t* rgb = pixels;
    std::uint8_t* gray = out.data();
    for (std::size_t i = 0; i < count; ++i, rgb += 3) gray[i] = gray_from_rgb(rgb[0], rgb[1], rgb[2]);
  }
  stb::release(pixels);
  return true;
}

// Encodes a PNG and stages it in `file`.
bool encode_and_stage_png(StagedFile& file, const std::string& path, const std::uint8_t* pixels,
                          int width, int height, std::ptrdiff_t stride, int channels,
                          std::string& error) {
  if (!pixels || width <= 0 || height <= 0) {
    error = "cannot write an empty image";
    return false;
  }
  std::size_t encoded_size = 0;
  std::uint8_t* encoded = stb::encode_png(pixels, width, height, stride, channels, encoded_size, error);
  if (!encoded) return false;
  bool ok = file.stage(path, encoded, encoded_size, error);
  stb::release(encoded);
  return ok;
}

}  // namespace

bool GrayImage::allocate(int new_width, int new_height, std::string& error) noexcept {
  pixels.reset();
  width = height = 0;
  if (new_width <= 0 || new_height <= 0) {
    error = "invalid image dimensions";
    return false;
  }
  const std::uint64_t count = static_cast<std::uint64_t>(new_width) * static_cast<std::uint64_t>(new_height);
  if (count > kMaxPixels) {
    error = "image dimensions " + to_text(static_cast<std::uint64_t>(new_width)) + "x" +
            to_text(static_cast<std::uint64_t>(new_height)) + " are too large (limit 2^30 pixels)";
    return false;
  }
  pixels.reset(new (std::nothrow) std::uint8_t[static_cast<std::size_t>(count)]);
  if (!pixels) {
    error = "out of memory allocating a " + to_text(static_cast<std::uint64_t>(new_width)) + "x" +
            to_text(static_cast<std::uint64_t>(new_height)) + " image";
    return false;
  }
  width = new_width;
  height = new_height;
  return true;
}

namespace {

bool decode_into_empty(const std::uint8_t* bytes, std::size_t size, GrayImage& out,
                       std::string& error) {
  if (!bytes || size == 0) {
    error = "empty file";
    return false;
  }
  switch (Format format = sniff(bytes, size)) {
    case Format::pgm: return parse_pnm(bytes, size, 1, out, error);
    case Format::ppm: return parse_pnm(bytes, size, 3, out, error);
    case Format::ascii_pgm:
      error = "ASCII PGM (P2) is not supported; convert it to binary PGM (P5)";
      return false;
    case Format::other_netpbm:
      error = std::string("unsupported Netpbm format P") + static_cast<char>(bytes[1]) +
              " (only binary PGM P5 and PPM P6)";
      return false;
    case Format::unknown:
      error = "unknown image format: wrong magic bytes (not PGM, PPM, PNG, JPEG or BMP)";
      return false;
    default: return decode_with_stb(bytes, size, format, out, error);
  }
}

}  // namespace

// Decoded into an image of its own and moved into `out` only on success, so that a file
// that fails leaves the caller's image as it was (a reader that reuses one image keeps its
// last good frame).
bool decode_gray(const std::uint8_t* bytes, std::size_t size, GrayImage& out,
                 std::string& error) noexcept {
  GrayImage decoded;
  if (!decode_into_empty(bytes, size, decoded, error)) return false;
  out = std::move(decoded);
  return true;
}

bool load_gray(const std::string& path, GrayImage& out, std::string& error) noexcept {
  FileBytes file;
  if (!read_image_file(path, file, error)) return false;
  return decode_gray(file.data.get(), file.size, out, error);
}

bool write_pgm(const std::string& path, const ImageView& image, std::string& error) noexcept {
  if (!image.data || image.width <= 0 || image.height <= 0 || image.stride < image.width) {
    error = "cannot write an empty or invalid image";
    return false;
  }
  char header[64];
  int header_size = std::snprintf(header, sizeof header, "P5\n%d %d\n255\n", image.width, image.height);
  const std::size_t raster = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const std::size_t total = static_cast<std::size_t>(header_size) + raster;
  std::unique_ptr<std::uint8_t[]> file(new (std::nothrow) std::uint8_t[total]);
  if (!file) {
    error = "out of memory writing the PGM";
    return false;
  }
  std::memcpy(file.get(), header, static_cast<std::size_t>(header_size));
  for (int y = 0; y < image.height; ++y)
    std::memcpy(file.get() + header_size + static_cast<std::size_t>(y) * image.width,
                image.data + y * image.stride, static_cast<std::size_t>(image.width));
  return write_file_atomic(path, file.get(), total, error);
}

bool png_writable(int width, int height, int channels, std::string& error) noexcept {
  return stb::png_encodable(width, height, channels, error);
}

bool write_png_gray(const std::string& path, const ImageView& image, std::string& error) noexcept {
  if (image.stride < image.width) {
    error = "invalid image stride";
    return false;
  }
  StagedFile file;
  return encode_and_stage_png(file, path, image.data, image.width, image.height, image.stride, 1, error) &&
         file.commit(error);
}

bool stage_png_rgb(StagedFile& file, const std::string& path, const std::uint8_t* rgb, int width,
                   int height, std::string& error) noexcept {
  return encode_and_stage_png(file, path, rgb, width, height, static_cast<std::ptrdiff_t>(width) * 3, 3,
                              error);
}

bool write_png_rgb(const std::string& path, const std::uint8_t* rgb, int width, int height,
                   std::string& error) noexcept {
  StagedFile file;
  return stage_png_rgb(file, path, rgb, width, height, error) && file.commit(error);
}

}  // namespace fastcorner::io
