// The Detector of the C++ API: its state (the calling thread's workspace, the thread pool
// once a frame asks for threads) and its detect() calls, which check the caller's output
// and hand the frame to the band driver (band_driver.cpp) or to the threads
// (parallel_detect.cpp).
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

#include "detector_impl.hpp"
#include "fastcorner/fastcorner.hpp"
#include "band_driver.hpp"
#include "parallel_detect.hpp"
#include "validate.hpp"

namespace fastcorner {
namespace detail {

// Threads: whole row bands go to the Detector's pool (parallel_detect.cpp), created on the
// first threaded frame and kept.
ParallelState* parallel_state(Detector::Impl& impl) noexcept {
  if (!impl.parallel) impl.parallel.reset(new (std::nothrow) ParallelState);
  return impl.parallel.get();
}

}  // namespace detail

Detector::Detector() noexcept : impl_(new (std::nothrow) Impl) {}
Detector::~Detector() { delete impl_; }
// The moved-from detector gets state of its own, so that it works as a new one would (it
// answered out_of_memory, which misled); if there is no memory for it, it does answer that.
Detector::Detector(Detector&& other) noexcept : impl_(other.impl_) {
  other.impl_ = new (std::nothrow) Impl;
}
// Assignment releases this detector's buffers and helper threads at once, and the source
// starts empty as above (a swap left it holding them until its own end).
Detector& Detector::operator=(Detector&& other) noexcept {
  if (this != &other) {
    delete impl_;
    impl_ = other.impl_;
    other.impl_ = new (std::nothrow) Impl;
  }
  return *this;
}

namespace {
Result no_workspace() {
  Result r;
  r.status = Status::out_of_memory;
  r.message = "the detector could not allocate its workspace";
  return r;
}

// Whether the caller's buffer [out, out + capacity) shares a byte with the image's pixels
// (each row's `width` bytes; the padding between rows is not the view's and is never read,
// SPEC section 1, so a buffer there is the caller's to place). Keypoints written over pixels
// would land in rows not yet classified and change the corners found. An image validation
// refuses (null, sizes, a span that does not fit the address space) is left to it, so that
// its error is the one reported.
bool output_overlaps_image(const ImageView& image, const Keypoint* out, std::size_t capacity) noexcept {
  if (out == nullptr || capacity == 0 || image.width <= 0 || image.height <= 0 ||
      detail::validate_image(image).status != Status::ok)
    return false;
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(image.data);
  const std::uintptr_t rows = static_cast<std::uintptr_t>(image.height) - 1;
  const std::uintptr_t stride = static_cast<std::uintptr_t>(image.stride);
  const std::uintptr_t width = static_cast<std::uintptr_t>(image.width);
  if (first > UINTPTR_MAX - width || (rows != 0 && stride > (UINTPTR_MAX - first - width) / rows))
    return false;
  const std::uintptr_t end = first + rows * stride + width;
  const std::uintptr_t out_first = reinterpret_cast<std::uintptr_t>(out);
  const std::uintptr_t room = UINTPTR_MAX - out_first;
  const std::uintptr_t out_end =
      capacity > room / sizeof(Keypoint) ? UINTPTR_MAX : out_first + capacity * sizeof(Keypoint);
  if (out_end <= first || out_first >= end) return false;
  // The first row whose pixels end after out_first; the buffer overlaps the pixels iff that
  // row starts before the buffer ends (each later row starts later still).
  const std::uintptr_t y = out_first < first + width ? 0 : (out_first - first - width) / stride + 1;
  return y <= rows && first + y * stride < out_end;
}

Result overlapping_output() {
  Result r;
  r.status = Status::invalid_argument;
  r.message = "the output buffer overlaps the image";
  return r;
}
}  // namespace

Result Detector::detect(const ImageView& image, const Options& options, Keypoint* out,
                        std::size_t capacity) noexcept {
  if (impl_ == nullptr) return no_workspace();
  if (output_overlaps_image(image, out, capacity)) return overlapping_output();
  const int threads = detail::plan_participants(image, options);
  if (threads > 1 && detail::parallel_state(*impl_) != nullptr) {
    // A threaded frame needs more memory than one thread's (its bands' lists, the helpers'
    // workspaces): when it cannot be had, the frame runs on the calling thread alone, whose
    // result is the threaded one's by SPEC section 6 (and is out_of_memory only if one
    // thread's memory cannot be had either). Nothing of the caller's was touched.
    const Result r = detail::detect_parallel(*impl_->parallel, impl_->workspace, image, options,
                                             threads, out, capacity, nullptr);
    if (r.status != Status::out_of_memory) return r;
  }
  return detail::detect_into(impl_->workspace, image, options, 0,
                             image.height > 0 ? image.height : 0, out, capacity);
}

Result Detector::detect(const ImageView& image, const Options& options,
                        std::vector<Keypoint>& out) noexcept {
  if (impl_ == nullptr) return no_workspace();
  const int threads = detail::plan_participants(image, options);
  if (threads > 1 && detail::parallel_state(*impl_) != nullptr) {
    const Result r = detail::detect_parallel(*impl_->parallel, impl_->workspace, image, options,
                                             threads, nullptr, 0, &out);
    if (r.status != Status::out_of_memory) return r;  // else one thread, as above
  }
  return detail::detect_rows_vector(impl_->workspace, image, options, 0,
                                    image.height > 0 ? image.height : 0, out);
}

Result Detector::detect_rows(const ImageView& image, const Options& options, int y_begin,
                             int y_end, Keypoint* out, std::size_t capacity) noexcept {
  if (impl_ == nullptr) return no_workspace();
  if (output_overlaps_image(image, out, capacity)) return overlapping_output();
  return detail::detect_into(impl_->workspace, image, options, y_begin, y_end, out, capacity);
}

}  // namespace fastcorner
