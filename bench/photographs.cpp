// Loading and resampling of the benchmark frames (see photographs.hpp).
#include "photographs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#if defined(FASTCORNER_BENCH_IMAGEIO)
#include "cli/image_io.hpp"
#elif defined(FASTCORNER_BENCH_OPENCV)
#include <opencv2/imgcodecs.hpp>
#endif

namespace fastcorner_bench {

bool load_gray_file(const std::string& path, Frame& out, std::string& error) {
#if defined(FASTCORNER_BENCH_IMAGEIO)
  fastcorner::io::GrayImage image;
  if (!fastcorner::io::load_gray(path, image, error)) return false;
  out.width = image.width;
  out.height = image.height;
  out.pixels.assign(image.data(), image.data() + static_cast<std::size_t>(image.width) * image.height);
  return true;
#elif defined(FASTCORNER_BENCH_OPENCV)
  const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) {
    error = "OpenCV cannot read it";
    return false;
  }
  out.width = gray.cols;
  out.height = gray.rows;
  out.pixels.resize(static_cast<std::size_t>(gray.cols) * gray.rows);
  for (int y = 0; y < gray.rows; ++y) std::copy(gray.ptr(y), gray.ptr(y) + gray.cols, &out.pixels[y * gray.cols]);
  return true;
#else
  (void)path;
  (void)out;
  error = "built without an image reader";
  return false;
#endif
}

Frame resample(const Frame& source, int width, int height) {
  Frame out;
  out.photo = source.photo;
  out.size = std::to_string(width) + "x" + std::to_string(height);
  out.width = width;
  out.height = height;
  out.pixels.resize(static_cast<std::size_t>(width) * height);
  const double sx = static_cast<double>(source.width) / width;
  const double sy = static_cast<double>(source.height) / height;
  for (int y = 0; y < height; ++y) {
    const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, source.height - 1.0);
    const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, source.height - 1);
    const double wy = fy - y0;
    const std::uint8_t* r0 = &source.pixels[static_cast<std::size_t>(y0) * source.width];
    const std::uint8_t* r1 = &source.pixels[static_cast<std::size_t>(y1) * source.width];
    for (int x = 0; x < width; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, source.width - 1.0);
      const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, source.width - 1);
      const double wx = fx - x0;
      const double top = r0[x0] + wx * (r0[x1] - r0[x0]);
      const double bottom = r1[x0] + wx * (r1[x1] - r1[x0]);
      out.pixels[static_cast<std::size_t>(y) * width + x] =
          static_cast<std::uint8_t>(std::lround(top + wy * (bottom - top)));
    }
  }
  return out;
}

std::vector<Frame> load_frames(const std::string& dir) {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".png" || ext == ".pgm" || ext == ".jpg") paths.push_back(entry.path().string());
  }
  if (ec) std::fprintf(stderr, "fastcorner_bench: cannot list %s: %s\n", dir.c_str(), ec.message().c_str());
  std::sort(paths.begin(), paths.end());
  std::vector<Frame> frames;
  for (const std::string& path : paths) {
    Frame own;
    std::string error;
    if (!load_gray_file(path, own, error)) {
      std::fprintf(stderr, "fastcorner_bench: skipping %s: %s\n", path.c_str(), error.c_str());
      continue;
    }
    own.photo = std::filesystem::path(path).stem().string();
    own.size = std::to_string(own.width) + "x" + std::to_string(own.height) + "-own";
    // 64x48: a pyramid's top or a patch, narrower than a 512-bit block and its borders
    // (70 pixels), so the kernels' narrow-row path is timed too
    const struct { int w, h; } sizes[] = {{64, 48}, {640, 480}, {1920, 1080}, {3840, 2160}};
    for (const auto& s : sizes) frames.push_back(resample(own, s.w, s.h));
    frames.push_back(std::move(own));
  }
  return frames;
}

FramePool::FramePool(const fastcorner::ImageView& view) : view_(view) {
  // the view's bytes: its rows at its stride, the last one only as wide as the image
  const std::size_t bytes = static_cast<std::size_t>(view.stride) * static_cast<std::size_t>(view.height - 1) +
                            static_cast<std::size_t>(view.width);
  pitch_ = (bytes + 4095) / 4096 * 4096;
  count_ = std::max<std::size_t>(3, (std::size_t{96} << 20) / pitch_);
  storage_.resize(count_ * pitch_ + 4096);
  std::uint8_t* first = storage_.data() + (4096 - reinterpret_cast<std::uintptr_t>(storage_.data()) % 4096) % 4096;
  for (std::size_t i = 0; i < count_; ++i) std::memcpy(first + i * pitch_, view.data, bytes);
  first_ = first;
}

fastcorner::ImageView FramePool::next() {
  fastcorner::ImageView v = view_;
  v.data = first_ + (next_++ % count_) * pitch_;
  return v;
}

bool load_ab_frames(const std::vector<std::string>& paths, std::vector<Frame>& frames, std::string& error) {
  std::vector<Frame> own;
  for (const std::string& path : paths) {
    Frame frame;
    if (!load_gray_file(path, frame, error)) {
      error = path + ": " + error;
      return false;
    }
    frame.photo = std::filesystem::path(path).stem().string();
    frame.size = std::to_string(frame.width) + "x" + std::to_string(frame.height) + "-own";
    own.push_back(std::move(frame));
  }
  frames = own;
  for (const Frame& frame : own) frames.push_back(resample(frame, 1920, 1080));
  return true;
}

}  // namespace fastcorner_bench
