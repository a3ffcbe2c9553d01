// The band driver (band_driver.cpp): a band of rows through the kernel, the scores, the
// NMS and the output, on the calling thread. The Detector's one-thread calls and each
// thread of a threaded frame (parallel_detect.cpp) run it.
#ifndef FASTCORNER_SRC_CORE_BAND_DRIVER_HPP
#define FASTCORNER_SRC_CORE_BAND_DRIVER_HPP

#include <cstddef>
#include <vector>

#include "detector_impl.hpp"
#include "fastcorner/fastcorner.hpp"

namespace fastcorner {
namespace detail {

// The keypoints of detect() whose row lies in [y_begin, y_end), validated like detect(),
// appended to `list`: at most `cap` of them, the first in raster order (Result::written says
// how many; Result::found counts them all). On an error `list` holds whatever part was
// appended.
Result detect_rows_appending(Workspace& ws, const ImageView& image, const Options& options,
                             int y_begin, int y_end, std::vector<Keypoint>& list,
                             std::size_t cap) noexcept;

// detect_rows() on the calling thread, into a caller's buffer or vector (replaced): the
// one-thread paths, which a threaded frame given no helper takes too.
Result detect_into(Workspace& ws, const ImageView& image, const Options& options, int y_begin,
                   int y_end, Keypoint* out, std::size_t capacity) noexcept;
Result detect_rows_vector(Workspace& ws, const ImageView& image, const Options& options,
                          int y_begin, int y_end, std::vector<Keypoint>& out) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
