// fastcorner: FAST corner detection (Rosten and Drummond) with exactly defined results.
//
// The C++ API. Every function is noexcept: errors come back as a Status with a message,
// never as an exception. The detection contract is docs/SPEC.md.
#ifndef FASTCORNER_FASTCORNER_HPP
#define FASTCORNER_FASTCORNER_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fastcorner {

// An 8-bit single-channel image the detector reads and never writes. Only the bytes
// data[y * stride + x] with 0 <= x < width, 0 <= y < height are read.
struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // bytes from one row to the next, >= width
};

// Arc length n on an N-point circle ("n_N").
enum class Pattern : int { p9_16 = 0, p10_16, p11_16, p12_16, p7_12, p5_8 };
// strict: brighter iff I(x) > I(p) + t. inclusive: I(x) >= I(p) + t (the strict test with t-1).
enum class Comparison : int { strict = 0, inclusive };
// threshold: largest threshold at which p is still a corner. sad: Rosten-Drummond 2006
// sum of absolute differences. none: not computed (0), only with Nms::none.
enum class Score : int { threshold = 0, sad, none };
// 3x3 non-maximum suppression. strict: greater than all 8 neighbours. asymmetric: >= the
// row above and the left neighbour, > the right neighbour and the row below (OpenVX).
enum class Nms : int { strict = 0, asymmetric, none };

struct Options {
  Pattern pattern = Pattern::p9_16;
  int threshold = 20;  // [0, 255] strict, [1, 255] inclusive
  Comparison comparison = Comparison::strict;
  Score score = Score::threshold;
  Nms nms = Nms::strict;
  const char* kernel = nullptr;  // nullptr or "auto": the dispatcher's choice; else a kernel name
  int threads = 1;               // 1 = the calling thread only; 0 = one per core
};

struct Keypoint {
  std::int32_t x;
  std::int32_t y;
  std::int32_t score;
};

enum class Status : int {
  ok = 0,
  truncated,            // more keypoints than capacity: the first ones were written
  null_data,            // data is null but the image is not empty
  negative_size,        // width or height < 0
  stride_too_small,     // stride < width
  size_overflow,        // stride * height, or the detector's rows of this width, do not fit in
                        // memory addresses (width at most INT_MAX - 8192)
  unknown_pattern,      // pattern value out of range
  threshold_out_of_range,
  invalid_options,      // an option value out of range or an invalid combination
  unknown_kernel,       // no kernel has this name
  kernel_unavailable,   // the kernel exists but is not compiled in or not supported here
  out_of_memory,
  invalid_argument,     // a null output pointer with a non-zero capacity, an output buffer
                        // that overlaps the image, a row range outside it
};

// A short, stable, human-readable description of a status.
const char* status_name(Status status) noexcept;

struct Result {
  Status status = Status::ok;
  std::size_t found = 0;    // keypoints found (may exceed what was written)
  std::size_t written = 0;  // keypoints written to the caller's buffer
  const char* kernel = "";  // name of the kernel that ran (static storage)
  const char* message = ""; // why, when status != ok (static storage)
  bool ok() const noexcept { return status == Status::ok; }
};

// Radius of the circle of a pattern (3, 2 or 1), and the smallest image side with a
// tested pixel (2 * radius + 1).
int pattern_radius(Pattern pattern) noexcept;
const char* pattern_name(Pattern pattern) noexcept;  // "9_16", ... or "" if invalid

// A reusable detector. It keeps its working buffers, so detecting frame after frame
// allocates nothing once it has seen the widest frame (the buffers are rows of the width;
// with threads the tallest too, and with threads or into a std::vector the most
// keypoints). Not thread-safe: use one per thread.
class Detector {
 public:
  Detector() noexcept;
  ~Detector();
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;
  // A moved-from detector works as a new one does (its buffers start empty).
  Detector(Detector&& other) noexcept;
  Detector& operator=(Detector&& other) noexcept;

  // Writes at most `capacity` keypoints, in raster order, to `out`, which must not overlap
  // the image's pixels (invalid_argument; the padding between rows may hold it). On any
  // error nothing is written.
  Result detect(const ImageView& image, const Options& options, Keypoint* out,
                std::size_t capacity) noexcept;
  // Convenience: all keypoints into `out` (replaced). On any error, out_of_memory included,
  // `out` is left as it was: the keypoints are listed in the detector and copied to `out`
  // at the end. Allocates only while that list or `out` must grow.
  Result detect(const ImageView& image, const Options& options,
                std::vector<Keypoint>& out) noexcept;

  // The band-level API for callers with their own thread pool: keypoints whose row y
  // lies in [y_begin, y_end), exactly those of detect() in those rows. Concatenating the
  // bands of a partition of [0, height) in order gives detect()'s output.
  Result detect_rows(const ImageView& image, const Options& options, int y_begin, int y_end,
                     Keypoint* out, std::size_t capacity) noexcept;

  struct Impl;

 private:
  Impl* impl_;
};

// The kernels this build knows, in priority order. Unless forced, the dispatcher picks the
// first one that is compiled in, supported and eligible for "auto" (hwy, tree and reference
// run only when forced), except that on AMD CPUs avx512 comes first (README, "Kernels and
// dispatch"). A kernel runs only where compiled && supported.
struct KernelInfo {
  const char* name;         // "avx2", "sse2", "scalar", "reference", ...
  const char* description;  // the instruction set and the approach
  bool compiled;            // built into this library
  bool supported;           // this CPU and OS could run it (whether or not it is compiled in)
  bool active;              // what "auto" selects in this process
};
std::size_t kernel_count() noexcept;
// index < kernel_count(); past it, a KernelInfo with empty strings and every flag false.
KernelInfo kernel_info(std::size_t index) noexcept;

// What "auto" means in this process: the kernel chosen, the rule that chose it, and, when
// FASTCORNER_KERNEL named a kernel that could not be used, the reason it was not honoured
// ("" otherwise).
struct DispatchInfo {
  const char* active_kernel;
  const char* requested;        // value of FASTCORNER_KERNEL, or "" if unset
  const char* fallback_reason;  // "" when the request (if any) was honoured
  // "forced by FASTCORNER_KERNEL", "the first kernel of the priority list that this CPU
  // runs", or the AMD rule (avx512 first on AMD CPUs with AVX-512): never empty.
  const char* basis;
};
DispatchInfo dispatch_info() noexcept;

const char* version() noexcept;

}  // namespace fastcorner

#endif  // FASTCORNER_FASTCORNER_HPP
