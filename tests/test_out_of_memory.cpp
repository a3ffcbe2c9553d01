// Memory that cannot be had during a frame: Status::out_of_memory with a message, never an
// abort (the API is noexcept and the library is built without exceptions; what grows
// during a frame grows through src/core/growth.cpp), and nothing of the caller's changed.
// This binary replaces the global operator new (support/allocation_hook.hpp) so that a test
// can make every allocation above a size, or after a count, fail while it calls the detector.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.h"
#include "fastcorner/fastcorner.hpp"
#include "src/core/parallel_detect.hpp"  // set_min_pixels_per_thread
#include "support/allocation_hook.hpp"

namespace {
std::atomic<std::size_t> g_limit{0};  // 0: none; else allocations above it fail
std::atomic<int> g_allowed{-1};       // -1: no count; else how many more allocations succeed
}  // namespace
bool fctest::allocation_refused(std::size_t size) {
  const std::size_t limit = g_limit.load(std::memory_order_relaxed);
  if (limit != 0 && size > limit) return true;
  for (int n = g_allowed.load(); n >= 0;) {
    if (n == 0) return true;
    if (g_allowed.compare_exchange_weak(n, n - 1)) break;
  }
  return false;
}

namespace {

using fastcorner::Keypoint;
using fastcorner::Status;

// Allocations above `bytes` fail while it lives.
struct MemoryLimit {
  explicit MemoryLimit(std::size_t bytes) { g_limit.store(bytes); }
  ~MemoryLimit() { g_limit.store(0); }
};
constexpr std::size_t kLimit = 64 * 1024;

// Noise: tens of thousands of corners without NMS, so a list of them needs far more than
// kLimit; or a flat frame of the same size, which has none.
std::vector<std::uint8_t> frame(int width, int height, bool noise) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height, 128);
  std::uint32_t s = 1;
  if (noise)
    for (auto& p : pixels) p = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
  return pixels;
}

const std::vector<Keypoint> kBefore{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};

bool same(const std::vector<Keypoint>& a, const std::vector<Keypoint>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Keypoint)) == 0);
}

fastcorner::Options no_nms(int threads) {
  fastcorner::Options o;
  o.nms = fastcorner::Nms::none;
  o.threads = threads;
  return o;
}

class OutOfMemory : public ::testing::TestWithParam<int> {  // the thread count
 protected:
  void SetUp() override { fastcorner::detail::set_min_pixels_per_thread(0); }
  void TearDown() override { fastcorner::detail::set_min_pixels_per_thread(-1); }
};

// The detector's working buffers cannot be had (a frame wider than the limit allows for a
// strip of strengths): the vector and the buffer keep what they held.
TEST_P(OutOfMemory, WorkspaceRefusedLeavesTheOutputAsItWas) {
  const int w = 8192, h = 64;
  const auto pixels = frame(w, h, true);
  const fastcorner::ImageView view{pixels.data(), w, h, w};
  fastcorner::Detector detector;
  std::vector<Keypoint> out = kBefore;
  std::vector<Keypoint> buffer(100, Keypoint{-1, -1, -1});
  fastcorner::Result to_vector, to_buffer;
  {
    MemoryLimit limit(kLimit);
    to_vector = detector.detect(view, no_nms(GetParam()), out);
    to_buffer = detector.detect(view, no_nms(GetParam()), buffer.data(), buffer.size());
  }
  EXPECT_EQ(to_vector.status, Status::out_of_memory);
  EXPECT_STRNE(to_vector.message, "");
  EXPECT_EQ(to_vector.written, 0u);
  EXPECT_TRUE(same(out, kBefore));
  EXPECT_EQ(to_buffer.status, Status::out_of_memory);
  EXPECT_EQ(to_buffer.written, 0u);
  for (const Keypoint& k : buffer) ASSERT_EQ(k.x, -1);
}

// A frame too large for the memory after a warmed-up one: out_of_memory, and the detector
// keeps the buffers it had, so the earlier frame runs again with every allocation refused.
// (Each buffer was let go before its larger successor was asked for: after one such frame
// the next ordinary one allocated again, or failed where memory was short; a review
// session's report, twenty-eighth session.)
TEST_P(OutOfMemory, FrameTooLargeKeepsTheWarmedUpBuffers) {
  const auto small = frame(640, 480, true), large = frame(8192, 64, true);
  const fastcorner::ImageView small_view{small.data(), 640, 480, 640}, large_view{large.data(), 8192, 64, 8192};
  fastcorner::Options options;
  options.threads = GetParam();
  fastcorner::Detector detector;
  std::vector<Keypoint> want, out;
  ASSERT_TRUE(detector.detect(small_view, options, want).ok());
  ASSERT_GT(want.size(), 10u);
  out.reserve(want.size());
  fastcorner::Result refused;
  {
    MemoryLimit limit(kLimit);
    refused = detector.detect(large_view, options, out);
  }
  ASSERT_EQ(refused.status, Status::out_of_memory);
  g_allowed.store(0);
  const Status again = detector.detect(small_view, options, out).status;
  g_allowed.store(-1);
  EXPECT_EQ(again, Status::ok);
  EXPECT_TRUE(same(out, want));
}

// The working buffers exist (a flat frame of the same size ran first), but the list of
// keypoints cannot grow: out_of_memory, the caller's vector as it was; and once memory is
// there again the same detector gives what a fresh one gives.
TEST_P(OutOfMemory, KeypointListRefusedLeavesTheVectorAsItWas) {
  const int w = 1024, h = 512;
  const auto flat = frame(w, h, false), noise = frame(w, h, true);
  const fastcorner::ImageView flat_view{flat.data(), w, h, w}, noise_view{noise.data(), w, h, w};
  const fastcorner::Options options = no_nms(GetParam());
  fastcorner::Detector detector;
  std::vector<Keypoint> out;
  ASSERT_TRUE(detector.detect(flat_view, options, out).ok());
  out = kBefore;
  fastcorner::Result r;
  {
    MemoryLimit limit(kLimit);
    r = detector.detect(noise_view, options, out);
  }
  EXPECT_EQ(r.status, Status::out_of_memory);
  EXPECT_STRNE(r.message, "");
  EXPECT_TRUE(same(out, kBefore));

  fastcorner::Detector fresh;
  std::vector<Keypoint> expected;
  ASSERT_TRUE(fresh.detect(noise_view, options, expected).ok());
  ASSERT_GT(expected.size() * sizeof(Keypoint), kLimit);  // the case is what it says
  ASSERT_TRUE(detector.detect(noise_view, options, out).ok());
  EXPECT_TRUE(same(out, expected));
}

// Everything the detector keeps has grown (the same frame ran first), but the caller's own
// vector cannot hold the keypoints: out_of_memory, the vector as it was.
TEST_P(OutOfMemory, CallersVectorRefusedLeavesItAsItWas) {
  const int w = 1024, h = 512;
  const auto noise = frame(w, h, true);
  const fastcorner::ImageView view{noise.data(), w, h, w};
  const fastcorner::Options options = no_nms(GetParam());
  fastcorner::Detector detector;
  std::vector<Keypoint> warm;
  ASSERT_TRUE(detector.detect(view, options, warm).ok());
  std::vector<Keypoint> out = kBefore;
  fastcorner::Result r;
  {
    MemoryLimit limit(kLimit);
    r = detector.detect(view, options, out);
  }
  EXPECT_EQ(r.status, Status::out_of_memory);
  EXPECT_TRUE(same(out, kBefore));
}

// The C API's detector is two allocations, the handle and the detector's state; when the
// second fails, fc_detector_create returns NULL as its header says (it returned a handle on
// which every call failed with out_of_memory).
TEST(OutOfMemoryCApi, DetectorWithoutItsStateIsNull) {
  g_allowed.store(1);  // the handle, not the state
  fc_detector* refused_state = fc_detector_create();
  g_allowed.store(-1);
  EXPECT_EQ(refused_state, nullptr);
  fc_detector_destroy(refused_state);
  fc_detector* detector = fc_detector_create();
  ASSERT_NE(detector, nullptr);
  fc_detector_destroy(detector);
}

// No allocation per frame once the detector has seen its largest frame, on one thread: a
// large and a small frame alternating, into a buffer and into a vector, with threshold and
// SAD scores, all run while every allocation is refused, and give what they gave before.
// (A workspace that reallocated for a smaller frame, or a staged list let go after each
// frame, passed every other test: a mutation review, twenty-sixth session.) Results are
// kept in fixed arrays while allocations are refused, since a failing assertion allocates.
TEST(NoAllocation, WarmedUpFramesOfOtherSizesAllocateNothing) {
  const std::vector<std::uint8_t> big = frame(640, 480, true), small = frame(64, 48, true);
  // Narrower and taller than the first: the buffers are rows of the widest frame's width.
  const std::vector<std::uint8_t> tall = frame(320, 900, true);
  constexpr int kViews = 3;
  const fastcorner::ImageView views[kViews] = {
      {big.data(), 640, 480, 640}, {small.data(), 64, 48, 64}, {tall.data(), 320, 900, 320}};
  for (const fastcorner::Score score : {fastcorner::Score::threshold, fastcorner::Score::sad}) {
    fastcorner::Options options;
    options.score = score;
    fastcorner::Detector detector;
    std::vector<Keypoint> want[kViews], buffer(1 << 17), out;
    for (int v = 0; v < kViews; ++v) {  // the warm-up, and the expectations
      ASSERT_TRUE(detector.detect(views[v], options, want[v]).ok());
      ASSERT_TRUE(detector.detect(views[v], options, buffer.data(), buffer.size()).ok());
      ASSERT_GT(want[v].size(), 10u);
    }
    out.reserve(std::max({want[0].size(), want[1].size(), want[2].size()}));  // the caller's growth
    constexpr int kRounds = 3;
    Status vector_status[kRounds][kViews], buffer_status[kRounds][kViews];
    bool vector_same[kRounds][kViews], buffer_same[kRounds][kViews];
    g_allowed.store(0);
    for (int round = 0; round < kRounds; ++round)
      for (int v = kViews - 1; v >= 0; --v) {  // the later frames first: the warm-up's order
        vector_status[round][v] = detector.detect(views[v], options, out).status;
        vector_same[round][v] = same(out, want[v]);
        const fastcorner::Result r = detector.detect(views[v], options, buffer.data(), buffer.size());
        buffer_status[round][v] = r.status;
        buffer_same[round][v] = r.written == want[v].size() &&
                                std::memcmp(buffer.data(), want[v].data(), r.written * sizeof(Keypoint)) == 0;
      }
    g_allowed.store(-1);
    for (int round = 0; round < kRounds; ++round)
      for (int v = 0; v < kViews; ++v) {
        SCOPED_TRACE(std::string(score == fastcorner::Score::sad ? "sad" : "threshold") + " frame " +
                     std::to_string(v) + " round " + std::to_string(round));
        EXPECT_EQ(vector_status[round][v], Status::ok);
        EXPECT_TRUE(vector_same[round][v]);
        EXPECT_EQ(buffer_status[round][v], Status::ok);
        EXPECT_TRUE(buffer_same[round][v]);
      }
  }
}

// A detector warmed up under other rules, then asked for the default one (strict NMS,
// threshold scores, which has buffers of its own: the marks of the map's steps and a batch's
// survivors), or warmed up by threaded frames and then given a frame too small to share
// (the one-thread path, whose vector output is staged in the caller's list): no allocation
// either way. (Both allocated on their first such frame: an integrator's review, twenty-ninth
// session.)
TEST(NoAllocation, TheDefaultRuleAfterAWarmUpUnderOthers) {
  const std::vector<std::uint8_t> big = frame(640, 480, true), small = frame(64, 48, true);
  const fastcorner::ImageView views[2] = {{big.data(), 640, 480, 640}, {small.data(), 64, 48, 64}};
  fastcorner::Detector detector, fresh;
  fastcorner::Options other = no_nms(1), asymmetric;
  asymmetric.nms = fastcorner::Nms::asymmetric;
  std::vector<Keypoint> buffer(1 << 17), want[2];
  for (int v = 0; v < 2; ++v) {
    ASSERT_TRUE(fresh.detect(views[v], fastcorner::Options{}, want[v]).ok());
    ASSERT_GT(want[v].size(), 10u);
    for (const fastcorner::Options& o : {other, asymmetric})
      ASSERT_TRUE(detector.detect(views[v], o, buffer.data(), buffer.size()).ok());
  }
  Status status[2];
  bool same_output[2];
  g_allowed.store(0);
  for (int v = 1; v >= 0; --v) {
    const fastcorner::Result r = detector.detect(views[v], fastcorner::Options{}, buffer.data(), buffer.size());
    status[v] = r.status;
    same_output[v] = r.written == want[v].size() &&
                     std::memcmp(buffer.data(), want[v].data(), r.written * sizeof(Keypoint)) == 0;
  }
  g_allowed.store(-1);
  for (int v = 0; v < 2; ++v) {
    EXPECT_EQ(status[v], Status::ok) << "frame " << v;
    EXPECT_TRUE(same_output[v]) << "frame " << v;
  }
}

TEST(NoAllocation, AFrameTooSmallToShareAfterThreadedOnes) {
  // 1024x512 is shared by two threads at the library's own sizes (set_min_pixels_per_thread
  // is left as it is); 480x270 is too small and runs on the calling thread.
  const std::vector<std::uint8_t> big = frame(1024, 512, true), small = frame(480, 270, true);
  const fastcorner::ImageView big_view{big.data(), 1024, 512, 1024}, small_view{small.data(), 480, 270, 480};
  fastcorner::Options two = no_nms(2);
  fastcorner::Detector detector, fresh;
  std::vector<Keypoint> want, out;
  ASSERT_TRUE(fresh.detect(small_view, two, want).ok());
  (void)fastcorner::detail::take_last_frame_threads();
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(detector.detect(big_view, two, out).ok());
  ASSERT_EQ(fastcorner::detail::take_last_frame_threads(), 2) << "the large frame was not threaded";
  ASSERT_GT(out.size(), want.size());  // the caller's vector has room: only the library's lists count
  g_allowed.store(0);
  const Status status = detector.detect(small_view, two, out).status;
  g_allowed.store(-1);
  EXPECT_EQ(status, Status::ok);
  EXPECT_TRUE(same(out, want));
}

// Threads that cannot be had, or the memory a threaded frame needs beyond one thread's (the
// bands' lists, the helpers' workspaces): the frame runs on the threads it gets, at worst on
// the calling thread alone, and gives one thread's result (SPEC section 6). Every allocation
// after the n-th is refused, for each n until a frame got all it asked for; a warmed-up
// detector writing into a buffer needs none on one thread. (A frame whose helpers were all
// refused failed with out_of_memory where one thread succeeds: a review session,
// twenty-eighth session.)
TEST(OutOfThreads, AFrameRunsOnTheThreadsItGets) {
  const std::vector<std::uint8_t> pixels = frame(640, 480, true);
  const fastcorner::ImageView view{pixels.data(), 640, 480, 640};
  fastcorner::detail::set_min_pixels_per_thread(0);
  const fastcorner::Options one_thread;
  std::vector<Keypoint> want;
  {
    fastcorner::Detector reference;
    ASSERT_TRUE(reference.detect(view, one_thread, want).ok());
  }
  ASSERT_GT(want.size(), 100u);
  std::vector<Keypoint> buffer(want.size() + 10);
  for (const int threads : {2, 4}) {
    bool complete = false;
    for (int allowed = 0; allowed < 200 && !complete; ++allowed) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", allocations allowed " + std::to_string(allowed));
      fastcorner::Detector detector;
      ASSERT_TRUE(detector.detect(view, one_thread, buffer.data(), buffer.size()).ok());  // warmed up
      fastcorner::Options options;
      options.threads = threads;
      g_allowed.store(allowed);
      const fastcorner::Result r = detector.detect(view, options, buffer.data(), buffer.size());
      complete = g_allowed.load() > 0;  // it asked for fewer than it was allowed
      g_allowed.store(-1);
      EXPECT_EQ(r.status, Status::ok) << r.message;
      ASSERT_EQ(r.written, want.size());
      EXPECT_EQ(std::memcmp(buffer.data(), want.data(), want.size() * sizeof(Keypoint)), 0);
    }
    EXPECT_TRUE(complete) << "a threaded frame asked for 200 allocations or more";
  }
  fastcorner::detail::set_min_pixels_per_thread(-1);
}

INSTANTIATE_TEST_SUITE_P(Threads, OutOfMemory, ::testing::Values(1, 2, 4),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "threads" + std::to_string(info.param);
                         });

}  // namespace
