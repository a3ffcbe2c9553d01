// The dispatcher's choice is made once, thread-safe (issue 3): threads that make a process's
// first calls into the library at the same moment, some asking dispatch_info() first and some
// detecting first, all get the same kernel (the same registry entry: the same name pointer),
// and the frames agree. This binary holds this one test so that nothing before it has made
// the choice; .ci/steps/15-tsan.sh runs it under ThreadSanitizer, which reports a choice
// made without synchronisation even when the threads happen to agree.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace {

TEST(FirstCall, ThreadsThatChooseAtOnceAgree) {
  constexpr int kThreads = 8;
  const int width = 96, height = 64;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height);
  std::uint32_t s = 12345;
  for (auto& p : pixels) p = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
  const fastcorner::ImageView view{pixels.data(), width, height, width};

  std::atomic<int> waiting{kThreads};
  std::vector<const char*> chosen(kThreads, nullptr), ran(kThreads, nullptr);
  std::vector<std::size_t> found(kThreads, 0);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      waiting.fetch_sub(1);
      while (waiting.load() > 0) {
      }  // all start together
      fastcorner::Detector detector;
      std::vector<fastcorner::Keypoint> corners;
      fastcorner::Options options;
      options.threshold = 10;
      if (i % 2 == 0) chosen[i] = fastcorner::dispatch_info().active_kernel;
      const fastcorner::Result r = detector.detect(view, options, corners);
      if (i % 2 == 1) chosen[i] = fastcorner::dispatch_info().active_kernel;
      ran[i] = r.ok() ? r.kernel : nullptr;
      found[i] = r.found;
    });
  }
  for (std::thread& t : threads) t.join();

  const char* active = fastcorner::dispatch_info().active_kernel;
  ASSERT_NE(active, nullptr);
  for (int i = 0; i < kThreads; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(chosen[i], active);  // the same entry, not only the same name
    EXPECT_EQ(ran[i], active);
    EXPECT_EQ(found[i], found[0]);
  }
  EXPECT_GT(found[0], 0u);
}

}  // namespace
