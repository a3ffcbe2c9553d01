// The detector's private state: working buffers that grow to the largest frame seen, and
// (once a frame asked for threads) the thread pool with its per-thread buffers.
#ifndef FASTCORNER_SRC_CORE_DETECTOR_IMPL_HPP
#define FASTCORNER_SRC_CORE_DETECTOR_IMPL_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace fastcorner {
namespace detail {

// The strength map is a rolling buffer of kStripRows rows plus three (band_driver.cpp), each
// padded to a multiple of 64 pixels, of bytes and, with SAD scores, 16-bit scores: what a
// frame's width must leave addressable (validate_image).
constexpr int kStripRows = 16;
constexpr int kMapRows = kStripRows + 3;

struct Workspace {
  std::unique_ptr<std::uint8_t[]> strength;  // kernel output, one byte per pixel
  std::size_t strength_capacity = 0;
  std::unique_ptr<std::uint16_t[]> sad;  // SAD scores of corners, when asked for
  std::size_t sad_capacity = 0;
  std::unique_ptr<std::uint64_t[]> marks;  // the NMS's marks: the map's non-zero 64-pixel steps
  std::size_t marks_capacity = 0;
  // The default rule's survivors of one batch of steps (StepBatch::kMostSurvivors, with the
  // marks): 24 KiB that would otherwise sit on the stack of every thread that detects.
  std::unique_ptr<Keypoint[]> survivors;
  // The keypoints of a frame that goes to the caller's vector, gathered here and copied
  // there only when the whole frame succeeded, so that on an error (memory that could not
  // be had) the caller's vector is as it was.
  std::vector<Keypoint> staged;
  bool reserve(std::size_t strength_cells, std::size_t sad_cells, std::size_t mark_words) noexcept;
};

// The message of Status::out_of_memory when the keypoints' list could not grow.
constexpr const char* kKeypointsOutOfMemory = "could not allocate memory for the keypoints";

// The message of Status::truncated, for both the single-thread and the threaded forms; with
// capacity 0 the call counted and wrote nothing.
inline const char* truncated_message(std::size_t capacity) noexcept {
  return capacity == 0 ? "more keypoints than the output capacity: capacity 0, so they were counted and none written"
                       : "more keypoints than the output capacity: the first ones in raster order were written";
}

struct ParallelState;  // parallel_detect.hpp

}  // namespace detail

struct Detector::Impl {
  detail::Workspace workspace;                     // the calling thread's
  std::unique_ptr<detail::ParallelState> parallel;  // threads: created on first use, kept
};

}  // namespace fastcorner

#endif
