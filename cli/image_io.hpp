// Image input and output for the command-line program, the tests and the tools (never the
// library itself): binary PGM and PPM read by its own exact parser, PNG/JPEG/BMP decoded by
// stb_image (each file's structure checked first: JPEG's Huffman tables and frame size,
// PNG's chunks, BMP's raster), colour converted to gray with BT.601 weights in exact integer
// arithmetic, and PGM/PNG writers that replace the destination atomically (staged_file.hpp).
//
// Every function is noexcept and reports failure as `false` plus a one-line reason in
// `error` (the reason only; the caller adds the file name). Pixel buffers are allocated
// with non-throwing new after the dimensions have been checked against kMaxPixels.
#ifndef FASTCORNER_CLI_IMAGE_IO_HPP
#define FASTCORNER_CLI_IMAGE_IO_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fastcorner/fastcorner.hpp"
#include "staged_file.hpp"

namespace fastcorner::io {

// The largest image accepted, in pixels (width * height): 2^30, 1 GiB of gray pixels.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 30;

// A tightly packed (stride == width) 8-bit gray image that owns its pixels. Move-only.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::unique_ptr<std::uint8_t[]> pixels;

  std::uint8_t* data() noexcept { return pixels.get(); }
  const std::uint8_t* data() const noexcept { return pixels.get(); }
  ImageView view() const noexcept { return {pixels.get(), width, height, width}; }
  // Replaces the contents with an uninitialised width x height image. False (and the
  // image left empty) when the size is invalid, above kMaxPixels or out of memory.
  bool allocate(int new_width, int new_height, std::string& error) noexcept;
};

// BT.601 luma, rounded to nearest: (299 R + 587 G + 114 B + 500) / 1000, exact in integers.
constexpr std::uint8_t gray_from_rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept {
  return static_cast<std::uint8_t>((299u * r + 587u * g + 114u * b + 500u) / 1000u);
}

// Reads an image file as gray. Formats are recognised by their magic bytes, not by the
// file name: binary PGM (P5, maxval 1..255, bytes as stored), binary PPM (P6, the same, then
// BT.601), PNG, JPEG, BMP. Alpha is ignored; 16-bit PNG is reduced to 8 bits by stb_image.
bool load_gray(const std::string& path, GrayImage& out, std::string& error) noexcept;

// The same from bytes in memory. On failure (either function) `out` is left as it was, so
// while a file decodes into an image that holds one, both are in memory.
bool decode_gray(const std::uint8_t* bytes, std::size_t size, GrayImage& out,
                 std::string& error) noexcept;

// Writes a binary PGM (P5, maxval 255) of the view's pixels.
bool write_pgm(const std::string& path, const ImageView& image, std::string& error) noexcept;
// Writes a gray PNG of the view's pixels.
bool write_png_gray(const std::string& path, const ImageView& image, std::string& error) noexcept;
// Whether write_png_rgb (channels 3) or write_png_gray (1) can write an image of this size,
// else why not: to be asked before the pixels are made.
bool png_writable(int width, int height, int channels, std::string& error) noexcept;
// Writes an RGB PNG; `rgb` holds width * height * 3 bytes, rows tightly packed.
bool write_png_rgb(const std::string& path, const std::uint8_t* rgb, int width, int height,
                   std::string& error) noexcept;

// The same PNG staged in `file`, to be committed with the run's other outputs.
bool stage_png_rgb(StagedFile& file, const std::string& path, const std::uint8_t* rgb, int width,
                   int height, std::string& error) noexcept;

}  // namespace fastcorner::io

#endif  // FASTCORNER_CLI_IMAGE_IO_HPP
