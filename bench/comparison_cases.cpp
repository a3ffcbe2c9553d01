// The benchmark bodies (see comparison_cases.hpp).
#include "comparison_cases.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "memory_floor.hpp"
#include "opencv_fast.hpp"

namespace fastcorner_bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool opencv_comparable(const fastcorner::Options& o) {
  return o.pattern == fastcorner::Pattern::p9_16 && o.comparison == fastcorner::Comparison::strict &&
         (o.nms == fastcorner::Nms::strict ? o.score == fastcorner::Score::threshold
                                           : o.nms == fastcorner::Nms::none);
}

// 7_12 and 5_8: OpenCV has these types but its results are wrong there (docs/SPEC.md,
// section 7), so only its time is compared, never its keypoints.
bool opencv_times_only(const fastcorner::Options& o) {
  return (o.pattern == fastcorner::Pattern::p7_12 || o.pattern == fastcorner::Pattern::p5_8) &&
         o.comparison == fastcorner::Comparison::strict &&
         (o.nms == fastcorner::Nms::strict ? o.score == fastcorner::Score::threshold
                                           : o.nms == fastcorner::Nms::none);
}

bool same_keypoints(const fastcorner::Keypoint* a, std::size_t n,
                    const std::vector<fastcorner::Keypoint>& b) {
  if (n != b.size()) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].score != b[i].score) return false;
  return true;
}
bool same_keypoints(const std::vector<fastcorner::Keypoint>& a, const std::vector<fastcorner::Keypoint>& b) {
  return same_keypoints(a.data(), a.size(), b);
}
// The last timed call's output must be the untimed call's: a timed call that failed or
// was cut short would otherwise still be given a time and a ratio.
bool timed_output_holds(benchmark::State& state, const fastcorner::Result& r,
                        const std::vector<fastcorner::Keypoint>& buffer,
                        const std::vector<fastcorner::Keypoint>& reference) {
  if (!r.ok()) {
    state.SkipWithError(r.message);
    return false;
  }
  if (!same_keypoints(buffer.data(), r.found, reference)) {
    state.SkipWithError("a timed call's keypoints differ from the untimed call's");
    return false;
  }
  return true;
}

}  // namespace

void compare_with_opencv(benchmark::State& state, const Frame& frame, fastcorner::Options options,
                         const std::string& kernel, OpenCvMode opencv, FrameSource source) {
  const fastcorner::ImageView view = frame.view();
  options.kernel = kernel.c_str();
  fastcorner::Detector detector;
  std::vector<fastcorner::Keypoint> reference;
  fastcorner::Result r = detector.detect(view, options, reference);
  if (!r.ok()) {
    state.SkipWithError(r.message);
    return;
  }
  // A buffer with room to spare: the timed calls are the allocation-free form.
  std::vector<fastcorner::Keypoint> buffer(reference.size() + 1024);

  const bool times_only = opencv_times_only(options);
  const bool with_cv = opencv != OpenCvMode::none && OpenCvFast::available() &&
                       (opencv_comparable(options) || times_only);
  const bool nms = options.nms != fastcorner::Nms::none;
  OpenCvFast cv;
  bool identical = false;
  std::string why;
  if (with_cv) {
    OpenCvFast::configure(opencv == OpenCvMode::optimized);
    cv.detect(view, options.threshold, nms, options.pattern);
    identical = !times_only && cv.same_as(reference, nms, why);
  }

  std::vector<double> fc_s, cv_s, floor_s, ratio;
  fc_s.reserve(1024);
  cv_s.reserve(1024);
  floor_s.reserve(1024);
  ratio.reserve(1024);
  std::size_t cv_found = 0;
  std::unique_ptr<FramePool> pool;
  if (source == FrameSource::memory) pool = std::make_unique<FramePool>(view);
  bool fastcorner_first = true;
  for (auto _ : state) {
    // each contender's own frame: the same one, or from memory a copy no one has read yet
    const fastcorner::ImageView fc_view = pool ? pool->next() : view;
    const fastcorner::ImageView cv_view = pool ? pool->next() : view;
    const fastcorner::ImageView floor_view = pool ? pool->next() : view;
    // fastcorner and cv::FAST take turns to go first, so that neither always runs after
    // the same code (what the other left in the caches and the predictors)
    Clock::time_point t_fc0, t_fc1, t_cv0, t_cv1;
    auto run_fastcorner = [&] {
      t_fc0 = Clock::now();
      r = detector.detect(fc_view, options, buffer.data(), buffer.size());
      t_fc1 = Clock::now();
    };
    auto run_cv = [&] {
      t_cv0 = Clock::now();
      cv_found = cv.detect(cv_view, options.threshold, nms, options.pattern);
      t_cv1 = Clock::now();
    };
    const bool cv_first = with_cv && !fastcorner_first;
    if (cv_first) run_cv();
    run_fastcorner();
    if (with_cv && !cv_first) run_cv();
    fastcorner_first = !fastcorner_first;
    const Clock::time_point t2 = Clock::now();
    benchmark::DoNotOptimize(sum_pixels(floor_view.data, floor_view.width, floor_view.height, floor_view.stride));
    const Clock::time_point t3 = Clock::now();
    fc_s.push_back(seconds_between(t_fc0, t_fc1));
    floor_s.push_back(seconds_between(t2, t3));
    if (with_cv) {
      cv_s.push_back(seconds_between(t_cv0, t_cv1));
      ratio.push_back(cv_s.back() / fc_s.back());
    }
  }
  if (with_cv) OpenCvFast::configure(true);
  if (!timed_output_holds(state, r, buffer, reference)) return;

  const double fc = median(fc_s), fl = median(floor_s);
  state.counters["ms"] = 1e3 * fc;
  state.counters["MPix_s"] = frame.megapixels() / fc;
  state.counters["keypoints"] = static_cast<double>(r.found);
  state.counters["floor_ms"] = 1e3 * fl;
  state.counters["x_floor"] = fc / fl;
  std::string label = std::string(r.kernel) + " " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height);
  if (with_cv) {
    const double c = median(cv_s);
    state.counters["cv_ms"] = 1e3 * c;
    state.counters["cv_MPix_s"] = frame.megapixels() / c;
    state.counters["cv_keypoints"] = static_cast<double>(cv_found);
    state.counters["cv_x_floor"] = c / fl;
    if (times_only) {
      state.counters["time_ratio"] = median(ratio);  // OpenCV time / ours; outputs differ
      label += " (times only: OpenCV's 7_12/5_8 results are wrong, SPEC section 7)";
    } else {
      state.counters["identical"] = identical ? 1 : 0;
      if (identical) state.counters["speedup"] = median(ratio);
      else label += " MISMATCH with OpenCV (no ratio reported): " + why;
    }
    label += opencv == OpenCvMode::optimized ? " vs cv::FAST" : " vs cv::FAST setUseOptimized(false)";
  }
  if (pool) label += ", frames from memory";
  state.SetLabel(label);
}

void compare_threads(benchmark::State& state, const Frame& frame, fastcorner::Options options,
                     const std::string& kernel, int threads) {
  const fastcorner::ImageView view = frame.view();
  options.kernel = kernel.c_str();
  fastcorner::Options parallel = options;
  options.threads = 1;
  parallel.threads = threads;
  fastcorner::Detector one, many;
  std::vector<fastcorner::Keypoint> want, got;
  const fastcorner::Result r1 = one.detect(view, options, want);
  const fastcorner::Result rn = many.detect(view, parallel, got);
  if (!r1.ok() || !rn.ok()) {
    state.SkipWithError(r1.ok() ? rn.message : r1.message);
    return;
  }
  const bool identical = same_keypoints(want, got);
  // the timed calls' outputs (checked after the loop), and the yardstick's bands' own
  std::vector<fastcorner::Keypoint> one_out(want.size() + 1024), many_out(want.size() + 1024);
  std::vector<fastcorner::Keypoint> buffer(want.size() + 1024), other(want.size() + 1024);
  // The yardstick for what this machine can give a second thread right now: the frame cut
  // in `threads` row bands, each on a std::thread started for this frame (detect_rows).
  std::vector<fastcorner::Detector> band_detectors(threads);
  auto spawned_bands = [&] {
    std::vector<std::thread> workers;
    for (int i = 1; i < threads; ++i)
      workers.emplace_back([&, i] {
        band_detectors[i].detect_rows(view, options, frame.height * i / threads,
                                      frame.height * (i + 1) / threads, other.data(), other.size());
      });
    band_detectors[0].detect_rows(view, options, 0, frame.height / threads, buffer.data(), buffer.size());
    for (std::thread& w : workers) w.join();
  };
  spawned_bands();
  // One-thread frame, two-thread frame and yardstick in turn, every iteration. The pool's
  // helpers spin (with a pause) between the two-thread frames, beside the one-thread one:
  // on this machine a thread spinning so on the other vCPU left a one-thread frame's time
  // unchanged (tools/spinning_neighbour: 0.995 to 1.001 on 14 frames, twenty-seventh
  // session, docs/benchmarks.md), and blocks of each, timed apart, were far noisier.
  std::vector<double> one_s, many_s, spawn_s, ratio, spawn_ratio;
  for (std::vector<double>* v : {&one_s, &many_s, &spawn_s, &ratio, &spawn_ratio}) v->reserve(1024);
  fastcorner::Result r_many = rn, r_one = r1;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    r_one = one.detect(view, options, one_out.data(), one_out.size());
    const Clock::time_point t1 = Clock::now();
    r_many = many.detect(view, parallel, many_out.data(), many_out.size());
    const Clock::time_point t2 = Clock::now();
    spawned_bands();
    const Clock::time_point t3 = Clock::now();
    one_s.push_back(seconds_between(t0, t1));
    many_s.push_back(seconds_between(t1, t2));
    spawn_s.push_back(seconds_between(t2, t3));
    ratio.push_back(one_s.back() / many_s.back());
    spawn_ratio.push_back(one_s.back() / spawn_s.back());
  }
  if (!timed_output_holds(state, r_one, one_out, want) ||
      !timed_output_holds(state, r_many, many_out, got))
    return;
  const std::string n = std::to_string(threads);
  state.counters["ms_1t"] = 1e3 * median(one_s);
  state.counters["ms_" + n + "t"] = 1e3 * median(many_s);
  state.counters["MPix_s_" + n + "t"] = frame.megapixels() / median(many_s);
  state.counters["speedup"] = median(ratio);
  state.counters["ms_spawned"] = 1e3 * median(spawn_s);
  state.counters["speedup_spawned"] = median(spawn_ratio);
  state.counters["keypoints"] = static_cast<double>(want.size());
  state.counters["identical"] = identical ? 1 : 0;
  state.SetLabel(std::string(r1.kernel) + " " + std::to_string(frame.width) + "x" +
                 std::to_string(frame.height) + ", 1 vs " + n + " threads" +
                 (identical ? "" : " OUTPUT DIFFERS"));
}

void compare_kernels(benchmark::State& state, const Frame& frame, fastcorner::Options options,
                     const std::string& kernel, const std::string& twin) {
  const fastcorner::ImageView view = frame.view();
  fastcorner::Options other = options;
  options.kernel = kernel.c_str();
  other.kernel = twin.c_str();
  fastcorner::Detector mine, theirs;
  std::vector<fastcorner::Keypoint> want, got;
  const fastcorner::Result r1 = mine.detect(view, options, want);
  const fastcorner::Result r2 = theirs.detect(view, other, got);
  if (!r1.ok() || !r2.ok()) {
    state.SkipWithError(r1.ok() ? r2.message : r1.message);
    return;
  }
  if (!same_keypoints(want, got)) {
    state.SkipWithError("the two kernels' keypoints differ");
    return;
  }
  std::vector<fastcorner::Keypoint> mine_out(want.size() + 1024), theirs_out(want.size() + 1024);
  const bool nms = options.nms != fastcorner::Nms::none;
  const bool with_cv = OpenCvFast::available();
  OpenCvFast cv;
  if (with_cv) OpenCvFast::configure(true);
  std::vector<double> mine_s, theirs_s, ratio;
  for (std::vector<double>* v : {&mine_s, &theirs_s, &ratio}) v->reserve(1024);
  fastcorner::Result rm = r1, rt = r2;
  bool mine_first = true;
  for (auto _ : state) {
    auto timed = [&](fastcorner::Detector& d, const fastcorner::Options& o,
                     std::vector<fastcorner::Keypoint>& out, fastcorner::Result& r) {
      if (with_cv) cv.detect(view, options.threshold, nms, options.pattern);
      const Clock::time_point t0 = Clock::now();
      r = d.detect(view, o, out.data(), out.size());
      return seconds_between(t0, Clock::now());
    };
    double a, b;
    if (mine_first) {
      a = timed(mine, options, mine_out, rm);
      b = timed(theirs, other, theirs_out, rt);
    } else {
      b = timed(theirs, other, theirs_out, rt);
      a = timed(mine, options, mine_out, rm);
    }
    mine_first = !mine_first;
    mine_s.push_back(a);
    theirs_s.push_back(b);
    ratio.push_back(b / a);
  }
  if (!timed_output_holds(state, rm, mine_out, want) || !timed_output_holds(state, rt, theirs_out, got))
    return;
  state.counters["ms"] = 1e3 * median(mine_s);
  state.counters["twin_ms"] = 1e3 * median(theirs_s);
  state.counters["vs_twin"] = median(ratio);
  state.counters["keypoints"] = static_cast<double>(want.size());
  state.SetLabel(std::string(rm.kernel) + " vs " + rt.kernel + " " + std::to_string(frame.width) +
                 "x" + std::to_string(frame.height));
}

}  // namespace fastcorner_bench
