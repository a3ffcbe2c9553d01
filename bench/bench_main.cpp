// fastcorner_bench: registers the comparison cases at startup and runs Google Benchmark.
//
//   headline/<photo>/<size>        default kernel vs cv::FAST, 9_16, t=20, strict NMS, 1 thread
//   memory/<photo>/<size>          the same on frames from memory (96 MB of copies), not the caches
//   threads/<photo>/<size>         1 vs 2 threads (frames of 2 MP and more)
//   matrix/<kernel>/<pattern>/<nms|nonms>/<photo>/<size>   every usable kernel, every pattern
//   baseline/sse2/<photo>/<size>   the sse2 kernel vs cv::FAST with setUseOptimized(false)
//   pairs/<kernel>/<twin>/<photo>/<size>   two kernels in the same iterations (9_16): a 512-bit
//                                  kernel against avx2, a portable kernel against its twin
//
// Without --benchmark_filter only headline/, memory/ and threads/ run (a few minutes); pass a filter
// for the rest, e.g. --benchmark_filter='^matrix/avx2/9_16/'. Kernels come from
// fastcorner::kernel_info, so new kernels appear by themselves; those this CPU lacks are
// left out. --images=DIR (or FASTCORNER_BENCH_IMAGES) replaces the bundled data/.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "comparison_cases.hpp"
#include "memory_floor.hpp"
#include "opencv_fast.hpp"
#include "photographs.hpp"

namespace fastcorner_bench {
namespace {

const char* const kDefaultFilter = "^(headline|memory|threads)/";

std::vector<std::string> usable_kernels() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (k.compiled && k.supported) names.push_back(k.name);
  }
  return names;
}

// Google Benchmark's own Time column is one iteration (one frame of each contender); the
// counters carry the per-contender medians.
void add(benchmark::internal::Benchmark* b) { b->Unit(benchmark::kMillisecond); }

void register_all(const std::vector<Frame>& frames) {
  const fastcorner::Options headline;  // 9_16, t=20, strict, threshold score, strict NMS
  for (const Frame& f : frames) {
    const std::string at = f.photo + "/" + f.size;
    add(benchmark::RegisterBenchmark(("headline/" + at).c_str(), [&f, headline](benchmark::State& s) {
      compare_with_opencv(s, f, headline, "auto", OpenCvMode::optimized);
    }));
    add(benchmark::RegisterBenchmark(("memory/" + at).c_str(), [&f, headline](benchmark::State& s) {
      compare_with_opencv(s, f, headline, "auto", OpenCvMode::optimized, FrameSource::memory);
    }));
    if (f.width * static_cast<long long>(f.height) >= 2000000)
      add(benchmark::RegisterBenchmark(("threads/" + at).c_str(), [&f, headline](benchmark::State& s) {
        compare_threads(s, f, headline, "auto", 2);
      }));
  }
  const std::vector<std::string> kernels = usable_kernels();
  for (const std::string& kernel : kernels) {
    for (int p = 0; p < 6; ++p) {
      for (const bool nms : {true, false}) {
        fastcorner::Options o;
        o.pattern = static_cast<fastcorner::Pattern>(p);
        o.nms = nms ? fastcorner::Nms::strict : fastcorner::Nms::none;
        for (const Frame& f : frames) {
          const std::string name = "matrix/" + kernel + "/" + fastcorner::pattern_name(o.pattern) +
                                   (nms ? "/nms/" : "/nonms/") + f.photo + "/" + f.size;
          add(benchmark::RegisterBenchmark(name.c_str(), [&f, o, kernel](benchmark::State& s) {
            compare_with_opencv(s, f, o, kernel, OpenCvMode::optimized);
          }));
        }
      }
    }
    if (kernel == "sse2")
      for (const Frame& f : frames) {
        const std::string name = "baseline/sse2/" + f.photo + "/" + f.size;
        add(benchmark::RegisterBenchmark(name.c_str(), [&f, headline](benchmark::State& s) {
          compare_with_opencv(s, f, headline, "sse2", OpenCvMode::baseline);
        }));
      }
  }
  // The issues' kernel-against-kernel bars (#5), each pair timed in the same iterations.
  static const char* const kPairs[][2] = {
      {"avx512", "avx2"},         {"avx512-vbmi2", "avx2"},  {"xsimd-avx2", "avx2"},
      {"hwy-avx2", "avx2"},       {"xsimd-avx512", "avx512"}, {"hwy-avx3", "avx512"},
      {"xsimd-sse2", "sse2"},     {"hwy-sse4", "sse2"},       {"xsimd-neon", "neon"},
      {"hwy-neon", "neon"}};
  auto usable = [&](const char* name) {
    for (const std::string& k : kernels)
      if (k == name) return true;
    return false;
  };
  for (const auto& pair : kPairs) {
    if (!usable(pair[0]) || !usable(pair[1])) continue;
    const std::string kernel = pair[0], twin = pair[1];
    for (const Frame& f : frames) {
      const std::string name = "pairs/" + kernel + "/" + twin + "/" + f.photo + "/" + f.size;
      add(benchmark::RegisterBenchmark(name.c_str(), [&f, headline, kernel, twin](benchmark::State& s) {
        compare_kernels(s, f, headline, kernel, twin);
      }));
    }
  }
}

// The CPU's model name from /proc/cpuinfo (x86 "model name"; ARM has no such line), so the
// JSON says which machine measured it, not the one that later turns it into tables.
std::string cpu_model() {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  if (!f) return "?";
  char line[512];
  std::string model = "?";
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "model name", 10) != 0) continue;
    const char* colon = std::strchr(line, ':');
    if (!colon) continue;
    model = colon + 1;
    model.erase(0, model.find_first_not_of(" \t"));
    model.erase(model.find_last_not_of(" \t\n") + 1);
    break;
  }
  std::fclose(f);
  return model;
}

}  // namespace
}  // namespace fastcorner_bench

int main(int argc, char** argv) {
  // Our own flag first (Google Benchmark rejects flags it does not know).
  std::string images = std::getenv("FASTCORNER_BENCH_IMAGES") ? std::getenv("FASTCORNER_BENCH_IMAGES")
                                                              : FASTCORNER_BENCH_DATA_DIR;
  std::vector<char*> args;
  bool has_filter = false;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--images=", 9) == 0) {
      images = argv[i] + 9;
      continue;
    }
    if (std::strncmp(argv[i], "--benchmark_filter", 18) == 0) has_filter = true;
    args.push_back(argv[i]);
  }
  std::string default_filter = std::string("--benchmark_filter=") + fastcorner_bench::kDefaultFilter;
  if (!has_filter) args.push_back(&default_filter[0]);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);

  // Frames live until the end: the registered cases refer to them.
  static const std::vector<fastcorner_bench::Frame> frames = fastcorner_bench::load_frames(images);
  if (frames.empty()) {
    std::fprintf(stderr, "fastcorner_bench: no photographs in %s\n", images.c_str());
    return 1;
  }
  fastcorner_bench::register_all(frames);

  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  const fastcorner::DispatchInfo d = fastcorner::dispatch_info();
  benchmark::AddCustomContext("fastcorner_version", fastcorner::version());
  benchmark::AddCustomContext("fastcorner_auto_kernel", d.active_kernel);
  benchmark::AddCustomContext("opencv_version", fastcorner_bench::OpenCvFast::available()
                                                    ? fastcorner_bench::OpenCvFast::version()
                                                    : "not built with OpenCV");
  benchmark::AddCustomContext("floor_reader", fastcorner_bench::floor_reader_name());
  benchmark::AddCustomContext("images", images);
  benchmark::AddCustomContext("cpu_model", fastcorner_bench::cpu_model());
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (ran == 0) {  // a filter that matches nothing: no results, so not a success
    std::fprintf(stderr, "fastcorner_bench: no case matches the filter (--benchmark_list_tests lists them)\n");
    return 1;
  }
  return 0;
}
