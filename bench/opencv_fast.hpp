// cv::FAST on a frame, and the check that its keypoints are fastcorner's, without exposing
// OpenCV's headers to the rest of the harness. Without OpenCV, available() is false.
#ifndef FASTCORNER_BENCH_OPENCV_FAST_HPP
#define FASTCORNER_BENCH_OPENCV_FAST_HPP

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace fastcorner_bench {

class OpenCvFast {
 public:
  static bool available();
  static const char* version();
  // Pins OpenCV to one thread (FAST is serial anyway) and sets cv::setUseOptimized: true is
  // its default dispatch (AVX2 here), false its SSE2 baseline path.
  static void configure(bool use_optimized);

  OpenCvFast();
  ~OpenCvFast();
  // cv::FAST on the view with the type of `pattern` (9_16, 7_12 or 5_8; anything else is
  // run as 9_16); returns the number of keypoints.
  std::size_t detect(const fastcorner::ImageView& view, int threshold, bool nms,
                     fastcorner::Pattern pattern = fastcorner::Pattern::p9_16);
  // Are the last keypoints exactly `expected` (points, order, and responses when `nms`)?
  // If not, `why` says where they first differ.
  bool same_as(const std::vector<fastcorner::Keypoint>& expected, bool nms, std::string& why) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fastcorner_bench

#endif
