// Threaded detection of one frame (see parallel_detect.hpp).
//
// Bands, not threads, own the output: there are a few more bands than threads and the
// threads take them from an atomic counter, so a thread slowed down by another process
// on the same core does not hold the frame back, and the band order (hence the output
// order) does not depend on which thread ran which band.
#include "parallel_detect.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>

#include "../../dispatch/registry.hpp"
#include "band_driver.hpp"
#include "growth.hpp"
#include "validate.hpp"

namespace fastcorner {
namespace detail {

namespace {

// A thread must get at least this many pixels: below it, waking a helper (some
// microseconds on an idle machine) costs more than the helper saves. A chosen value, not a
// measured optimum (docs/threads.md).
constexpr long long kMinPixelsPerThread = 128 * 1024;
std::atomic<long long> min_pixels_per_thread{kMinPixelsPerThread};
std::atomic<int> last_frame_threads{0};  // take_last_frame_threads (tests)
// Guided bands: each band takes 1 / (kGuidedShare x threads) of the rows not yet given out,
// but at least kMinBandRows. Big bands first keep the count (and the two halo rows every
// band classifies again for its NMS) low; the small ones at the end let the threads finish
// together, where equal bands left one thread idle for half a band on average.
constexpr int kGuidedShare = 2;
constexpr int kMinBandRows = 16;
// Fewer rows than this per thread and a frame runs on fewer threads.
constexpr int kMinRowsPerThread = 64;
constexpr int kMaxThreads = 256;

struct FrameJob {
  ParallelState* state;
  Workspace* caller_workspace;
  const ImageView* image;
  const Options* options;
  std::size_t cap;  // keypoints a band keeps: the output's capacity
  int bands;
  std::atomic<int> next_band{0};
};

}  // namespace

// Guided bands (parallel_detect.hpp).
int plan_bands(int height, int participants, std::vector<int>& bounds) {
  bounds.clear();
  int y = 0;
  do {
    if (!append(bounds, y)) return 0;
    const int share = (height - y) / (kGuidedShare * participants);
    y += std::min(height - y, std::max(share, kMinBandRows));
  } while (y < height);
  if (!append(bounds, height)) return 0;
  return static_cast<int>(bounds.size()) - 1;
}

namespace {

void run_bands(void* context, int participant) {
  FrameJob& job = *static_cast<FrameJob*>(context);
  ParallelState& state = *job.state;
  Workspace& ws =
      participant == 0 ? *job.caller_workspace : state.helper_workspaces[participant - 1];
  std::vector<Keypoint>& list = state.thread_points[participant];
  for (;;) {
    const int band = job.next_band.fetch_add(1, std::memory_order_relaxed);
    if (band >= job.bands) return;
    state.band_thread[band] = participant;
    state.band_begin[band] = list.size();
    state.band_results[band] = detect_rows_appending(
        ws, *job.image, *job.options, state.band_bounds[band], state.band_bounds[band + 1], list, job.cap);
  }
}

// Which thread takes which band changes from frame to frame, and a thread may take none:
// after a frame every workspace is grown to the largest one, so that the next frame of the
// same size finds every workspace big enough for any band and allocates nothing.
void equalize_workspaces(ParallelState& state, Workspace& caller, int participants) {
  std::size_t strength = caller.strength_capacity, sad = caller.sad_capacity,
              marks = caller.marks_capacity;
  for (int p = 0; p + 1 < participants; ++p) {
    strength = std::max(strength, state.helper_workspaces[p].strength_capacity);
    sad = std::max(sad, state.helper_workspaces[p].sad_capacity);
    marks = std::max(marks, state.helper_workspaces[p].marks_capacity);
  }
  // A failed reservation is only a missed optimisation: the band driver reports it.
  caller.reserve(strength, sad, marks);
  for (int p = 0; p + 1 < participants; ++p) state.helper_workspaces[p].reserve(strength, sad, marks);
}

}  // namespace

int plan_participants(const ImageView& image, const Options& options) noexcept {
  int threads = options.threads;
  if (threads == 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  if (threads <= 1 || image.width <= 0 || image.height <= 0) return 1;
  const long long min_pixels = min_pixels_per_thread.load(std::memory_order_relaxed);
  if (min_pixels == 0) return std::min(threads, kMaxThreads);  // tests: threads on any size
  const long long pixels = static_cast<long long>(image.width) * image.height;
  const long long by_size = pixels / min_pixels;
  const long long by_rows = image.height / kMinRowsPerThread;
  const long long most = std::min({by_size, by_rows, static_cast<long long>(kMaxThreads)});
  return most <= 1 ? 1 : static_cast<int>(std::min<long long>(threads, most));
}

int take_last_frame_threads() noexcept {
  return last_frame_threads.exchange(0, std::memory_order_relaxed);
}

void set_min_pixels_per_thread(long long pixels) noexcept {
  min_pixels_per_thread.store(pixels < 0 ? kMinPixelsPerThread : pixels,
                              std::memory_order_relaxed);
}

Result detect_parallel(ParallelState& state, Workspace& caller_workspace,
                       const ImageView& image, const Options& options, int participants,
                       Keypoint* out, std::size_t capacity,
                       std::vector<Keypoint>* out_vector) noexcept {
  Result result;
  // Validate once, before any thread starts, so that errors come back exactly as from one
  // thread and nothing is written.
  Check check{Status::ok, ""};
  if (out_vector == nullptr && out == nullptr && capacity > 0)
    check = {Status::invalid_argument, "output buffer is null but capacity is not zero"};
  const KernelEntry* kernel = nullptr;
  if (check.status == Status::ok) kernel = validate_call(image, options, check);
  if (check.status != Status::ok) {
    result.status = check.status;
    result.message = check.message;
    return result;
  }
  result.kernel = kernel->name;

  // If the system refuses some threads, run with those it gave (same output); if it gave
  // none, the calling thread's own path, which writes into the caller's output and needs no
  // list of its own (a refused thread often means memory is short, and such frames would
  // fail with out_of_memory where one thread succeeds).
  participants = std::min(participants, 1 + state.pool.ensure_helpers(participants - 1));
  if (participants < 2) {
    const int height = image.height > 0 ? image.height : 0;
    return out_vector != nullptr ? detect_rows_vector(caller_workspace, image, options, 0, height, *out_vector)
                                 : detect_into(caller_workspace, image, options, 0, height, out, capacity);
  }
  const int bands = plan_bands(image.height, participants, state.band_bounds);
  const std::size_t n_bands = static_cast<std::size_t>(bands);
  if (bands == 0 || !grow_to(state.helper_workspaces, static_cast<std::size_t>(participants - 1)) ||
      !grow_to(state.thread_points, static_cast<std::size_t>(participants)) ||
      !grow_to(state.band_results, n_bands) || !grow_to(state.band_thread, n_bands) ||
      !grow_to(state.band_begin, n_bands)) {
    result.status = Status::out_of_memory;
    result.message = "could not allocate the bands of a threaded frame";
    return result;
  }
  for (int p = 0; p < participants; ++p) state.thread_points[p].clear();

  // The vector form keeps every keypoint, the buffer form the first `capacity` of each band
  // (enough for the first `capacity` of the frame).
  const std::size_t band_cap = out_vector != nullptr ? SIZE_MAX : capacity;
  FrameJob job{&state, &caller_workspace, &image, &options, band_cap, bands};
  state.pool.run(participants, &run_bands, &job);
  last_frame_threads.store(participants, std::memory_order_relaxed);
  equalize_workspaces(state, caller_workspace, participants);

  std::size_t found = 0, stored = 0;
  for (int b = 0; b < bands; ++b) {
    const Result& r = state.band_results[b];
    if (r.status != Status::ok) {
      result.status = r.status;
      result.message = r.message;
      return result;
    }
    found += r.found;
    stored += r.written;
  }
  // Room in every list for the most a frame has stored (a failure is only a missed
  // optimisation: the next frame's lists grow as they need).
  state.most_stored = std::max(state.most_stored, stored);
  for (int p = 0; p < participants; ++p) reserve(state.thread_points[p], state.most_stored);
  // A frame too small to share goes to the vector through the caller's staged list (the
  // one-thread path): room there too, so that it allocates nothing after a larger frame.
  if (out_vector != nullptr) reserve(caller_workspace.staged, state.most_stored);
  auto band_points = [&](int b) {
    return state.thread_points[state.band_thread[b]].data() + state.band_begin[b];
  };

  if (out_vector != nullptr) {
    // room for all of them first: if there is none, the caller's vector is as it was
    if (!reserve(*out_vector, found)) {
      result.status = Status::out_of_memory;
      result.message = kKeypointsOutOfMemory;
      return result;
    }
    out_vector->clear();
    for (int b = 0; b < bands; ++b)  // within the capacity: allocates nothing
      out_vector->insert(out_vector->end(), band_points(b),
                         band_points(b) + state.band_results[b].written);
    result.found = result.written = found;
    return result;
  }
  // The first `capacity` keypoints in raster order, and the total found (SPEC 6).
  std::size_t written = 0;
  for (int b = 0; b < bands && written < capacity; ++b) {
    const std::size_t n = std::min(state.band_results[b].written, capacity - written);
    if (n > 0) std::memcpy(out + written, band_points(b), n * sizeof(Keypoint));
    written += n;
  }
  result.found = found;
  result.written = written;
  if (found > capacity) {
    result.status = Status::truncated;
    result.message = truncated_message(capacity);
  }
  return result;
}

}  // namespace detail
}  // namespace fastcorner
