// Non-maximum suppression and keypoint listing over the strength map: the default rule on
// batches of marked steps, and every rule over a span of one row.
//
// Shared by every kernel, compiled for the baseline. Rows of the map are zero outside the
// tested pixels (and the map has a zero row above and below), so every function may scan
// whole aligned 8-byte words and look at x - 1 and x + 1 without border cases.
#ifndef FASTCORNER_SRC_CORE_SUPPRESS_HPP
#define FASTCORNER_SRC_CORE_SUPPRESS_HPP

#include <cstddef>
#include <cstdint>

#include "../../dispatch/kernels.hpp"
#include "fastcorner/fastcorner.hpp"

namespace fastcorner {
namespace detail {

// The rows around row y of the maps: strength (kernel output) and, with Score::sad, the
// SAD scores of the corners (nullptr otherwise).
struct SuppressRows {
  const std::uint8_t* strength[3];  // rows y - 1, y, y + 1
  const std::uint16_t* sad[3];      // rows y - 1, y, y + 1, or nullptr
};

struct SuppressRule {
  Nms nms;
  Score score;
  int offset;  // threshold score = strength - offset (1 strict, 0 inclusive)
};

// Most pixels one call looks at: a 1920-pixel row is one call (1024 took 1 to 4% longer a
// 1920x1080 frame, scripts/detector-ab.sh); the detector keeps two int32 arrays of it on the stack.
enum { kSuppressSpan = 2048 };

// Corners of [x_begin, x_end) of the row that survive the rule, in ascending x: their x
// in xs[], their score in scores[]; returns how many. x_begin and x_end are multiples of 8,
// x_end - x_begin <= kSuppressSpan, the map rows are readable over [x_begin - 1, x_end + 32]
// and, with SAD scores, the SAD rows over [x_begin - 1, x_end + 9).
int suppress_span(const SuppressRows& rows, const SuppressRule& rule, int x_begin, int x_end,
                  std::int32_t* xs, std::int32_t* scores) noexcept;

// The default rule (threshold score, strict NMS) and the marks this CPU runs (the
// dispatcher's choice, else the baseline below), for a caller that looks them up once per
// frame. The detector runs the rule on batches of marked steps (dispatch/kernels.hpp) and
// suppress_span for every other rule.
StrictNms default_strict_nms() noexcept;

// The default rule and the marks in baseline code, 16 pixels per step with SSE2 (portable
// C++ elsewhere): the 128-bit kernels' own, and what runs where no ISA version is chosen.
// Same contracts as KeepStepsFn and MarkStepsFn.
void keep_strict_steps_baseline(const std::uint8_t* const* at, int count, std::ptrdiff_t stride,
                                int offset, std::uint64_t* keep) noexcept;
void mark_nonzero_steps_baseline(const std::uint8_t* row, int count, std::uint64_t* words) noexcept;

// A batch of marked 64-pixel steps for the default rule, in raster order: step i is the
// pixels (x[i] .. x[i] + 63, y[i]), at at[i] in the strength map; keep[i] is its survivors
// (KeepStepsFn). Up to kSteps steps; a batch spans rows, so that the loops over it exit once
// per batch rather than once per row.
struct StepBatch {
  enum { kSteps = 64 };
  // Most keypoints one batch lists: no two horizontal neighbours both survive, so at most 32
  // per step, and list_survivors writes up to 2 entries past the last.
  enum { kMostSurvivors = 32 * kSteps + 4 };
  const std::uint8_t* at[kSteps];
  int x[kSteps];
  int y[kSteps];
  std::uint64_t keep[kSteps];
  int count = 0;
};

// The survivors of a batch whose keep[] is filled, in raster order, as keypoints with their
// threshold scores (strength - offset); returns how many. `out` holds
// StepBatch::kMostSurvivors.
int list_survivors(const StepBatch& batch, int offset, Keypoint* out) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
