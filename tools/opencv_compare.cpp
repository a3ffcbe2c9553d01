// opencv_compare: fastcorner's keypoints against cv::FAST's on your own photographs, for
// every kernel this CPU runs: the check that "each kernel gives output identical to OpenCV
// on real photographs" (issues 3 and 5), runnable on any image, not only the bundled ones
// whose golden files the tests hold.
//
//   opencv_compare [--reader opencv|fastcorner] [--kernels NAME,...] [--pattern P] IMAGE...
//
// Each image is read as OpenCV's own programs read it, cv::imread(IMREAD_GRAYSCALE) (the
// default), or by fastcorner's reader (--reader fastcorner; its gray from colour differs
// from OpenCV's, docs/cli.md, so the two readers give different pixels). Either way both
// detectors get the same pixels. Cases: thresholds 1, 5, 10, 20, 40,
// 80, 120, 200 and 254, with and without NMS (fastcorner: threshold score, strict NMS, or no
// NMS); the keypoints must be the same points in the same order, and with NMS the same
// responses. Kernels: every one this CPU runs (default), or those named; "auto" is the
// dispatcher's choice, which FASTCORNER_KERNEL can force. Each row names the kernel that ran.
// --pattern 7_12 or 5_8 compares OpenCV's modes that are wrong (docs/SPEC.md section 7): they
// differ, and the tool says so.
//
// Prints a Markdown table, one row per image and kernel, and the first difference of each
// case that differs. Exit status: 1 some case differs, else 2 for a usage error or an image
// that cannot be read, else 0 (every case of every image identical).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bench/opencv_fast.hpp"
#include "fastcorner/fastcorner.hpp"
#if defined(FASTCORNER_TOOLS_HAVE_IMAGEIO)
#include "cli/image_io.hpp"
#endif

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: opencv_compare [--reader opencv|fastcorner] [--kernels NAME,...] "
               "[--pattern 9_16|7_12|5_8] IMAGE...\n");
  return 2;
}

struct Gray {
  cv::Mat pixels;  // CV_8UC1
  std::string error;
};

Gray read_gray(const std::string& path, bool opencv_reader) {
  Gray g;
  if (opencv_reader) {
    g.pixels = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (g.pixels.empty()) g.error = "cv::imread could not read it";
    return g;
  }
#if defined(FASTCORNER_TOOLS_HAVE_IMAGEIO)
  fastcorner::io::GrayImage image;
  if (!fastcorner::io::load_gray(path, image, g.error)) return g;
  g.pixels = cv::Mat(image.height, image.width, CV_8UC1, image.data()).clone();
#else
  g.error = "this build has no fastcorner image reader (FASTCORNER_BUILD_CLI=OFF)";
#endif
  return g;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = list.find(',', from);
    const std::size_t to = comma == std::string::npos ? list.size() : comma;
    if (to > from) out.push_back(list.substr(from, to - from));
    from = to + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool opencv_reader = true;
  std::vector<std::string> kernels, images;
  fastcorner::Pattern pattern = fastcorner::Pattern::p9_16;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reader" && i + 1 < argc) {
      const std::string r = argv[++i];
      if (r != "opencv" && r != "fastcorner") return usage();
      opencv_reader = r == "opencv";
    } else if (a == "--kernels" && i + 1 < argc) {
      kernels = split(argv[++i]);
      if (kernels.empty()) return usage();
    } else if (a == "--pattern" && i + 1 < argc) {
      const std::string p = argv[++i];
      if (p == "9_16") {
        pattern = fastcorner::Pattern::p9_16;
      } else if (p == "7_12") {
        pattern = fastcorner::Pattern::p7_12;
      } else if (p == "5_8") {
        pattern = fastcorner::Pattern::p5_8;
      } else {
        return usage();
      }
    } else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage();
    } else {
      images.push_back(a);
    }
  }
  if (images.empty()) return usage();
  if (kernels.empty()) {
    for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
      const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
      if (k.compiled && k.supported) kernels.push_back(k.name);
    }
  }
  for (const std::string& name : kernels) {  // each named kernel must run here
    bool runs = name == "auto", known = runs;
    for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
      const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
      if (name != k.name) continue;
      known = true;
      runs = k.compiled && k.supported;
    }
    if (!runs) {
      std::fprintf(stderr, "opencv_compare: kernel '%s' %s (fastcorner kernels lists them)\n",
                   name.c_str(), known ? "cannot run here" : "does not exist");
      return 2;
    }
  }
  fastcorner_bench::OpenCvFast::configure(true);  // one thread, OpenCV's default dispatch

  const int thresholds[] = {1, 5, 10, 20, 40, 80, 120, 200, 254};
  const int cases = 2 * static_cast<int>(sizeof thresholds / sizeof thresholds[0]);
  std::printf("OpenCV %s cv::FAST against fastcorner %s, pattern %s, images read by %s; "
              "%d cases per image and kernel (thresholds 1 to 254, with and without NMS)\n\n",
              CV_VERSION, fastcorner::version(), fastcorner::pattern_name(pattern),
              opencv_reader ? "cv::imread(IMREAD_GRAYSCALE)" : "fastcorner's reader", cases);
  std::printf("| image | size | kernel | ran | identical cases | keypoints at t = 20, NMS |\n");
  std::printf("|---|---|---|---|---:|---:|\n");
  std::vector<std::string> differences;
  bool unreadable = false;
  fastcorner::Detector detector;
  for (const std::string& path : images) {
    const Gray gray = read_gray(path, opencv_reader);
    if (!gray.error.empty()) {
      std::fprintf(stderr, "opencv_compare: %s: %s\n", path.c_str(), gray.error.c_str());
      unreadable = true;
      continue;
    }
    const cv::Mat& img = gray.pixels;
    const fastcorner::ImageView view{img.data, img.cols, img.rows, static_cast<std::ptrdiff_t>(img.step)};
    // OpenCV's keypoints per case (the harness's wrapper, bench/opencv_fast.hpp), computed
    // once for all kernels
    std::vector<std::unique_ptr<fastcorner_bench::OpenCvFast>> expected;
    for (int nms = 1; nms >= 0; --nms)
      for (int t : thresholds) {
        expected.push_back(std::make_unique<fastcorner_bench::OpenCvFast>());
        expected.back()->detect(view, t, nms == 1, pattern);
      }
    for (const std::string& kernel : kernels) {
      int identical = 0;
      std::size_t at_20 = 0;
      std::string ran = "-";
      int c = 0;
      for (int nms = 1; nms >= 0; --nms)
        for (int t : thresholds) {
          fastcorner::Options o;
          o.pattern = pattern;
          o.threshold = t;
          o.nms = nms ? fastcorner::Nms::strict : fastcorner::Nms::none;
          o.kernel = kernel == "auto" ? nullptr : kernel.c_str();
          std::vector<fastcorner::Keypoint> ours;
          const fastcorner::Result r = detector.detect(view, o, ours);
          std::string why;
          bool same = false;
          if (!r.ok()) {
            why = std::string("fastcorner: ") + r.message;
          } else {
            ran = r.kernel;
            same = expected[c]->same_as(ours, nms == 1, why);
          }
          if (nms && t == 20) at_20 = ours.size();
          if (same) {
            ++identical;
          } else {
            differences.push_back(path + ", " + kernel + ", t = " + std::to_string(t) +
                                  (nms ? ", NMS: " : ", no NMS: ") + why);
          }
          ++c;
        }
      std::printf("| %s | %dx%d | %s | %s | %d of %d%s | %zu |\n", path.c_str(), img.cols, img.rows,
                  kernel.c_str(), ran.c_str(), identical, cases, identical == cases ? "" : " **differ**",
                  at_20);
    }
  }
  if (!differences.empty()) {
    std::printf("\n%zu cases differ:\n", differences.size());
    for (const std::string& d : differences) std::printf("- %s\n", d.c_str());
  } else if (!unreadable) {
    std::printf("\nEvery case identical.\n");
  }
  std::fflush(stdout);
  return !differences.empty() ? 1 : unreadable ? 2 : 0;
}
