// spinning_neighbour: does a thread spinning with a pause instruction on the other CPU slow
// a one-thread frame? The benchmark's threads/ cases time one-thread frames between
// two-thread ones, while the pool's helpers spin between frames (src/core/thread_pool.hpp);
// on CPUs whose threads share a core that could flatter the two-thread speed-up.
//
//   spinning_neighbour ITERATIONS IMAGE...
//
// For each photograph at its own size and resampled to 1920x1080 (bench/photographs.cpp):
// the default kernel on one thread, t = 20, strict NMS, frames alternating between a
// neighbour thread that spins as the pool's helpers do (pause, and a yield every 256) and
// one that sleeps; before each frame the caller busy-waits 200 us, so that its core is
// equally busy either way. Prints the medians and their ratio (1.00: no effect).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "bench/photographs.hpp"
#include "fastcorner/fastcorner.hpp"

namespace {

using Clock = std::chrono::steady_clock;

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  __asm__ volatile("yield");
#endif
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: spinning_neighbour ITERATIONS IMAGE...\n");
    return 2;
  }
  const int iterations = std::max(8, std::atoi(argv[1]));
  std::vector<fastcorner_bench::Frame> frames;
  std::string error;
  if (!fastcorner_bench::load_ab_frames(std::vector<std::string>(argv + 2, argv + argc), frames, error)) {
    std::fprintf(stderr, "spinning_neighbour: %s\n", error.c_str());
    return 1;
  }
  enum { kSleep, kSpin, kQuit };
  std::atomic<int> mode{kSleep};
  std::thread neighbour([&] {
    for (;;) {
      const int m = mode.load(std::memory_order_relaxed);
      if (m == kQuit) return;
      if (m == kSpin) {
        for (int i = 0; i < 256; ++i) cpu_relax();
        std::this_thread::yield();
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
    }
  });
  fastcorner::Options options;
  options.threads = 1;
  fastcorner::Detector detector;
  std::vector<fastcorner::Keypoint> out(1 << 20);
  int status = 0;
  for (const fastcorner_bench::Frame& frame : frames) {
    std::vector<double> asleep, spinning;
    for (int k = 0; k < 2 * iterations; ++k) {
      const bool spin = k % 2 != 0;
      mode.store(spin ? kSpin : kSleep);
      const Clock::time_point busy_until = Clock::now() + std::chrono::microseconds(200);
      while (Clock::now() < busy_until) {
      }
      const Clock::time_point t0 = Clock::now();
      const fastcorner::Result r = detector.detect(frame.view(), options, out.data(), out.size());
      const Clock::time_point t1 = Clock::now();
      if (!r.ok()) {
        std::fprintf(stderr, "spinning_neighbour: %s: %s\n", frame.photo.c_str(), r.message);
        status = 1;
        break;
      }
      (spin ? spinning : asleep).push_back(std::chrono::duration<double>(t1 - t0).count());
    }
    if (asleep.empty() || spinning.empty()) continue;
    std::printf("%-13s %-12s neighbour asleep %.4f ms  spinning %.4f ms  spinning/asleep %.3f\n",
                frame.photo.c_str(), frame.size.c_str(), 1e3 * median(asleep),
                1e3 * median(spinning), median(spinning) / median(asleep));
  }
  mode.store(kQuit);
  neighbour.join();
  return status;
}
