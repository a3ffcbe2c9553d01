// Detection of one frame by several threads: the frame's rows are cut into bands, the
// threads of the Detector's pool take bands one at a time, every band runs the ordinary
// single-threaded band driver (with the halo rows its NMS needs) into the keypoint list of
// the thread that runs it, and the bands' stretches of those lists are concatenated in
// band order. The output is therefore exactly
// that of one thread: the band driver's contract is that concatenating the bands of a
// partition of the rows gives detect()'s output.
#ifndef FASTCORNER_SRC_CORE_PARALLEL_DETECT_HPP
#define FASTCORNER_SRC_CORE_PARALLEL_DETECT_HPP

#include <cstddef>
#include <vector>

#include "detector_impl.hpp"
#include "fastcorner/fastcorner.hpp"
#include "thread_pool.hpp"

namespace fastcorner {
namespace detail {

// Everything a Detector keeps for threaded frames, so that a warmed-up Detector allocates
// nothing per frame: the pool, a workspace per helper and a keypoint list per thread. Each
// thread appends the keypoints of the bands it takes to its own list (at most the output's
// capacity per band), and band b's are band_results[b].written keypoints from band_begin[b]
// of thread band_thread[b]'s list. After a frame every list is reserved to the most keypoints
// a frame has stored, so that a frame no larger than one seen allocates nothing however
// its keypoints fall among the bands and the threads (per-band lists would grow whenever a
// band held more than it ever had).
struct ParallelState {
  ThreadPool pool;
  std::vector<Workspace> helper_workspaces;        // participant p >= 1 uses [p - 1]
  std::vector<std::vector<Keypoint>> thread_points;  // participant p's list, kept between frames
  std::size_t most_stored = 0;                     // the most keypoints a frame has stored
  std::vector<Result> band_results;
  std::vector<int> band_thread;
  std::vector<std::size_t> band_begin;
  std::vector<int> band_bounds;  // band b is rows [band_bounds[b], band_bounds[b + 1])
};

// How many threads a frame should use for options.threads (0 = one per core), counting the
// caller: 1 means "run on the calling thread". Small frames get fewer threads (waking a
// helper costs more than it saves), which changes speed only, never the output.
int plan_participants(const ImageView& image, const Options& options) noexcept;

// The guided bands of a frame of `height` rows on `participants` threads: bounds gets the
// first row of every band and a final `height` (band b is [bounds[b], bounds[b + 1])); returns
// the number of bands. Each band takes half of the rows not yet given out divided by the
// participants, but at least 16 rows (the last one: what is left). Depends only on its
// arguments, so the output order (band by band) never depends on the threads.
int plan_bands(int height, int participants, std::vector<int>& bounds);

// Tests only: the smallest share of a frame, in pixels, worth a thread of its own. 0 makes
// every frame use options.threads (even a 1x1 image, with empty bands); < 0 restores the
// default.
void set_min_pixels_per_thread(long long pixels) noexcept;
// Tests only: how many threads the last threaded frame ran on (0 if none since the last
// call), so that a test that asks for threads can check it got them.
int take_last_frame_threads() noexcept;

// detect() over `participants` threads (from plan_participants, > 1). Writes either the
// first `capacity` keypoints to `out` (out_vector == nullptr) or all of them to
// *out_vector (replaced). On any error nothing is written.
Result detect_parallel(ParallelState& state, Workspace& caller_workspace,
                       const ImageView& image, const Options& options, int participants,
                       Keypoint* out, std::size_t capacity,
                       std::vector<Keypoint>* out_vector) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
