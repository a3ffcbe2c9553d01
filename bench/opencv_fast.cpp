// The cv::FAST side of the comparison (see opencv_fast.hpp).
#include "opencv_fast.hpp"

#include <cstdio>

#if defined(FASTCORNER_BENCH_OPENCV)
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#endif

namespace fastcorner_bench {

#if defined(FASTCORNER_BENCH_OPENCV)
struct OpenCvFast::State {
  std::vector<cv::KeyPoint> keypoints;
};
bool OpenCvFast::available() { return true; }
const char* OpenCvFast::version() { return CV_VERSION; }
void OpenCvFast::configure(bool use_optimized) {
  cv::setNumThreads(1);
  cv::setUseOptimized(use_optimized);
}
OpenCvFast::OpenCvFast() : state_(new State) {}
OpenCvFast::~OpenCvFast() = default;

std::size_t OpenCvFast::detect(const fastcorner::ImageView& view, int threshold, bool nms,
                               fastcorner::Pattern pattern) {
  // A header over the caller's bytes: no copy, the same pixels fastcorner reads.
  const cv::Mat image(view.height, view.width, CV_8UC1, const_cast<std::uint8_t*>(view.data),
                      static_cast<std::size_t>(view.stride));
  const cv::FastFeatureDetector::DetectorType type =
      pattern == fastcorner::Pattern::p7_12  ? cv::FastFeatureDetector::TYPE_7_12
      : pattern == fastcorner::Pattern::p5_8 ? cv::FastFeatureDetector::TYPE_5_8
                                             : cv::FastFeatureDetector::TYPE_9_16;
  cv::FAST(image, state_->keypoints, threshold, nms, type);
  return state_->keypoints.size();
}

bool OpenCvFast::same_as(const std::vector<fastcorner::Keypoint>& expected, bool nms,
                         std::string& why) const {
  const std::vector<cv::KeyPoint>& got = state_->keypoints;
  char buf[200];
  for (std::size_t i = 0; i < got.size() && i < expected.size(); ++i) {
    const int x = static_cast<int>(got[i].pt.x), y = static_cast<int>(got[i].pt.y);
    const int response = static_cast<int>(got[i].response);
    if (x != expected[i].x || y != expected[i].y || (nms && response != expected[i].score)) {
      std::snprintf(buf, sizeof buf, "keypoint #%zu: OpenCV (%d,%d,%d), fastcorner (%d,%d,%d)", i,
                    x, y, response, expected[i].x, expected[i].y, expected[i].score);
      why = buf;
      return false;
    }
  }
  if (got.size() != expected.size()) {
    std::snprintf(buf, sizeof buf, "OpenCV found %zu keypoints, fastcorner %zu", got.size(),
                  expected.size());
    why = buf;
    return false;
  }
  return true;
}
#else
struct OpenCvFast::State {};
bool OpenCvFast::available() { return false; }
const char* OpenCvFast::version() { return ""; }
void OpenCvFast::configure(bool) {}
OpenCvFast::OpenCvFast() = default;
OpenCvFast::~OpenCvFast() = default;
std::size_t OpenCvFast::detect(const fastcorner::ImageView&, int, bool, fastcorner::Pattern) { return 0; }
bool OpenCvFast::same_as(const std::vector<fastcorner::Keypoint>&, bool, std::string& why) const {
  why = "built without OpenCV";
  return false;
}
#endif

}  // namespace fastcorner_bench
