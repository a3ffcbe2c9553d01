// The frames the harness measures: every photograph of a directory as gray, at its own size
// and resampled to the standard video sizes. fastcorner and OpenCV are fed the very same
// bytes of each frame.
#ifndef FASTCORNER_BENCH_PHOTOGRAPHS_HPP
#define FASTCORNER_BENCH_PHOTOGRAPHS_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace fastcorner_bench {

struct Frame {
  std::string photo;  // file name without extension, e.g. "graf1"
  std::string size;   // "1920x1080", or "512x512-own" for the photograph's own size
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // tightly packed
  fastcorner::ImageView view() const { return {pixels.data(), width, height, width}; }
  double megapixels() const { return 1e-6 * width * height; }
};

// Gray image from a file (fastcorner's image reader, or OpenCV's when the CLI is not
// built); false with a reason when it cannot be read.
bool load_gray_file(const std::string& path, Frame& out, std::string& error);

// Bilinear resampling with pixel centres aligned (plain C++, deterministic): the frame at
// another size. The aspect ratio follows the target size.
Frame resample(const Frame& source, int width, int height);

// Every .png/.pgm/.jpg in `dir` (sorted by name), each at its own size and at 64x48,
// 640x480, 1920x1080 and 3840x2160. Errors go to stderr.
std::vector<Frame> load_frames(const std::string& dir);

// The A/B tools' frames (tools/kernel_ab.cpp, tools/detector_loop.cpp): every file of `paths`
// at its own size, then every one resampled to 1920x1080, named as load_frames names them.
// False with the reason when a file cannot be read.
bool load_ab_frames(const std::vector<std::string>& paths, std::vector<Frame>& frames, std::string& error);

// Frames that come from memory rather than the caches, as a camera's or a file's do (the
// harness's memory/ cases, detector_ab's FASTCORNER_AB_COLD): copies of a view, at least
// 96 MB of them, each at its own 4 KB page (as a large malloc'd frame would be), handed out
// round the pool, so that a copy read once is long gone from the caches when its turn comes
// again.
class FramePool {
 public:
  explicit FramePool(const fastcorner::ImageView& view);
  fastcorner::ImageView next();  // the next copy

 private:
  fastcorner::ImageView view_;
  std::vector<std::uint8_t> storage_;
  const std::uint8_t* first_ = nullptr;
  std::size_t pitch_ = 0, count_ = 0, next_ = 0;
};

}  // namespace fastcorner_bench

#endif
