// detector_loop: the whole detector (Detector::detect into a caller's buffer, NMS and output
// included) in a loop over one frame at a time: a steady load for perf. Not a measure of
// the harness's speed: a frame timed again and again finds the branch predictor trained on
// it, which hid most of the NMS's cost until the eleventh session; scripts/detector-ab.sh
// (tools/detector_ab.cpp) times each frame right after a cv::FAST call instead, as the
// harness does. (Until then detector-ab.sh ran this loop against two revisions.)
//
//   detector_loop KERNEL PATTERN ITERATIONS IMAGE...     PATTERN: 9_16, 7_12 or 5_8
//
// For each photograph at its own size and resampled to 1920x1080 (the harness's frames,
// bench/photographs.cpp): one line "photo size ms keypoints", ms the mean per detect over
// ITERATIONS frames (a quarter of that at 1920x1080) after one warm-up frame. t = 20, strict
// NMS, one thread.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/photographs.hpp"
#include "fastcorner/fastcorner.hpp"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: detector_loop KERNEL PATTERN ITERATIONS IMAGE...\n");
    return 2;
  }
  fastcorner::Options options;
  options.kernel = argv[1];
  const std::string pattern = argv[2];
  if (pattern == "9_16") options.pattern = fastcorner::Pattern::p9_16;
  else if (pattern == "7_12") options.pattern = fastcorner::Pattern::p7_12;
  else if (pattern == "5_8") options.pattern = fastcorner::Pattern::p5_8;
  else {
    std::fprintf(stderr, "detector_loop: pattern '%s' is not 9_16, 7_12 or 5_8\n", argv[2]);
    return 2;
  }
  const int iterations = std::atoi(argv[3]) > 4 ? std::atoi(argv[3]) : 4;
  fastcorner::Detector detector;
  std::vector<fastcorner::Keypoint> out(1 << 20);
  std::vector<fastcorner_bench::Frame> frames;
  std::string error;
  if (!fastcorner_bench::load_ab_frames(std::vector<std::string>(argv + 4, argv + argc), frames, error)) {
    std::fprintf(stderr, "detector_loop: %s\n", error.c_str());
    return 1;
  }
  for (const fastcorner_bench::Frame& frame : frames) {
    const bool own = frame.size.find("-own") != std::string::npos;
    const int n = own ? iterations : iterations / 4;
    fastcorner::Result r = detector.detect(frame.view(), options, out.data(), out.size());
    // ("hwy" runs, and names, the Highway target it stands for)
    const bool ran_it = std::strcmp(r.kernel, argv[1]) == 0 ||
                        (std::strcmp(argv[1], "hwy") == 0 && std::strncmp(r.kernel, "hwy-", 4) == 0);
    if (r.status != fastcorner::Status::ok || !ran_it) {
      std::fprintf(stderr, "detector_loop: %s: %s (kernel %s)\n", frame.photo.c_str(),
                   r.message ? r.message : "failed", r.kernel);
      return 1;
    }
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < n; ++k) r = detector.detect(frame.view(), options, out.data(), out.size());
    const double ms = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 1e3 / n;
    std::printf("%s %s %.5f %zu\n", frame.photo.c_str(), frame.size.c_str(), ms, r.written);
  }
  return 0;
}
