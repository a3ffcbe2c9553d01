// detector_ab: the whole detector of two builds of fastcorner in one process, timed as the
// benchmark harness times it, for scripts/detector-ab.sh.
//
//   detector_ab OLD.so NEW.so KERNEL PATTERN ITERATIONS IMAGE...     PATTERN: 9_16, 7_12, 5_8
//
// FASTCORNER_AB_THREADS=N runs fastcorner's frames on N threads (fc_options.threads; 1).
// FASTCORNER_AB_COLD=1 times frames that come from memory instead, as a camera's or a file's
// do: every timed frame is the next of enough copies of the photograph to fill 96 MB, more
// than the caches hold, and no cv::FAST call comes before it.
//
// Each build is a shared object made from its libfastcorner.a, loaded with dlopen and driven
// through the C API (fastcorner.h), so both are in the process at once and alternate
// iteration by iteration, in both orders: a burst of load on a shared machine slows both
// sides of a ratio alike, where separate runs of two binaries differ by more than most
// changes. Every timed frame comes right after a cv::FAST call on the same frame, as in the
// harness's iterations where cv::FAST goes first (bench/comparison_cases.cpp: there the two
// take turns, and the floor's read comes between iterations): a detector timed on the same frame again and again
// finds the branch predictor trained on that frame, and in the eleventh session that hid an
// NMS cost of 10 to 30% of the frame (docs/kernels-x86-log.md, eleventh session).
//
// For each photograph at its own size and at 1920x1080 (bench/photographs.cpp): one line
// "photo size old-ms new-ms new/old [KEYPOINTS DIFFER]", the times the medians and the ratio
// the median of the per-iteration ratios; then the geometric mean. t = 20, strict NMS.
// Exits 1 when the two builds find different numbers of keypoints on a frame.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "bench/photographs.hpp"
#include "fastcorner/fastcorner.h"

namespace {

struct Build {
  decltype(&fc_default_options) default_options = nullptr;
  decltype(&fc_detector_create) create = nullptr;
  decltype(&fc_detect) detect = nullptr;
  fc_detector* detector = nullptr;
  bool load(const char* path) {
    void* so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (so == nullptr) {
      std::fprintf(stderr, "detector_ab: %s\n", dlerror());
      return false;
    }
    default_options = reinterpret_cast<decltype(default_options)>(dlsym(so, "fc_default_options"));
    create = reinterpret_cast<decltype(create)>(dlsym(so, "fc_detector_create"));
    detect = reinterpret_cast<decltype(detect)>(dlsym(so, "fc_detect"));
    if (default_options == nullptr || create == nullptr || detect == nullptr) {
      std::fprintf(stderr, "detector_ab: %s lacks the C API\n", path);
      return false;
    }
    detector = create();
    return detector != nullptr;
  }
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: detector_ab OLD.so NEW.so KERNEL PATTERN ITERATIONS IMAGE...\n");
    return 2;
  }
  Build builds[2];
  if (!builds[0].load(argv[1]) || !builds[1].load(argv[2])) return 2;
  const char* kernel = argv[3];
  const std::string pattern = argv[4];
  fc_pattern fc_type;
  cv::FastFeatureDetector::DetectorType cv_type;
  if (pattern == "9_16") fc_type = FC_PATTERN_9_16, cv_type = cv::FastFeatureDetector::TYPE_9_16;
  else if (pattern == "7_12") fc_type = FC_PATTERN_7_12, cv_type = cv::FastFeatureDetector::TYPE_7_12;
  else if (pattern == "5_8") fc_type = FC_PATTERN_5_8, cv_type = cv::FastFeatureDetector::TYPE_5_8;
  else {
    std::fprintf(stderr, "detector_ab: pattern '%s' is not 9_16, 7_12 or 5_8\n", argv[4]);
    return 2;
  }
  const int iterations = std::max(4, std::atoi(argv[5]));
  const char* threads_env = std::getenv("FASTCORNER_AB_THREADS");
  const int threads = threads_env != nullptr ? std::max(0, std::atoi(threads_env)) : 1;
  const char* cold_env = std::getenv("FASTCORNER_AB_COLD");
  const bool cold = cold_env != nullptr && std::atoi(cold_env) != 0;
  std::vector<fastcorner_bench::Frame> frames;
  std::string error;
  if (!fastcorner_bench::load_ab_frames(std::vector<std::string>(argv + 6, argv + argc), frames, error)) {
    std::fprintf(stderr, "detector_ab: %s\n", error.c_str());
    return 2;
  }
  cv::setNumThreads(1);
  std::vector<cv::KeyPoint> cv_keypoints;
  std::vector<fc_keypoint> out(1 << 20);
  int status = 0;
  double log_sum = 0;
  for (const fastcorner_bench::Frame& frame : frames) {
    const fc_image image{frame.pixels.data(), frame.width, frame.height, frame.width};
    // cold: copies of the frame, each timed frame the next (none is in a cache by then)
    std::unique_ptr<fastcorner_bench::FramePool> pool;
    if (cold) pool = std::make_unique<fastcorner_bench::FramePool>(frame.view());
    const cv::Mat mat(frame.height, frame.width, CV_8UC1, const_cast<std::uint8_t*>(frame.pixels.data()),
                      static_cast<std::size_t>(frame.width));
    const bool own = frame.size.find("-own") != std::string::npos;
    const int n = own ? iterations : iterations / 4;
    std::vector<double> ms[2], ratio;
    std::size_t found[2] = {0, 0};
    for (int it = 0; it < n; ++it) {
      double t[2];
      for (int turn = 0; turn < 2; ++turn) {
        const int side = (it + turn) % 2;  // both orders, alternately
        Build& b = builds[side];
        fc_image timed = image;
        if (pool)
          timed.data = pool->next().data;
        else
          cv::FAST(mat, cv_keypoints, 20, true, cv_type);
        fc_options options = b.default_options();
        options.kernel = kernel;
        options.pattern = fc_type;
        options.threads = threads;
        fc_result result;
        const auto start = std::chrono::steady_clock::now();
        b.detect(b.detector, &timed, &options, out.data(), out.size(), &result);
        t[side] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 1e3;
        // ("hwy" runs, and since the twenty-eighth session names, the Highway target it stands for)
        const std::string ran = result.kernel ? result.kernel : "";
        if (result.status != FC_OK || (ran != kernel && !(std::strcmp(kernel, "hwy") == 0 && ran.compare(0, 4, "hwy-") == 0))) {
          std::fprintf(stderr, "detector_ab: %s: %s (kernel %s)\n", frame.photo.c_str(),
                       result.message ? result.message : "failed", result.kernel ? result.kernel : "none");
          return 2;
        }
        found[side] = result.found;
      }
      ms[0].push_back(t[0]);
      ms[1].push_back(t[1]);
      ratio.push_back(t[1] / t[0]);
    }
    const double r = median(ratio);
    log_sum += std::log(r);
    const bool same = found[0] == found[1];
    if (!same) status = 1;
    std::printf("%-12s %-12s old %.4f ms  new %.4f ms  new/old %.3f%s\n", frame.photo.c_str(),
                frame.size.c_str(), median(ms[0]), median(ms[1]), r, same ? "" : "  KEYPOINTS DIFFER");
  }
  std::printf("geometric mean new/old %.3f over %zu frames\n", std::exp(log_sum / frames.size()),
              frames.size());
  return status;
}
