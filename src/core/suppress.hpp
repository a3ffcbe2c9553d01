// Non-maximum suppression and keypoint listing for one row of the strength map.
//
// Shared by every kernel, compiled for the baseline. Rows of the map are zero outside the
// tested pixels (and the map has a zero row above and below), so every function may scan
// whole aligned 8-byte words and look at x - 1 and x + 1 without border cases.
#ifndef FASTCORNER_SRC_CORE_SUPPRESS_HPP
#define FASTCORNER_SRC_CORE_SUPPRESS_HPP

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
// x_end - x_begin <= kSuppressSpan, and the map rows are readable over [x_begin - 1, x_end + 32].
int suppress_span(const SuppressRows& rows, const SuppressRule& rule, int x_begin, int x_end,
                  std::int32_t* xs, std::int32_t* scores) noexcept;

// The default rule (threshold score, strict NMS) and the marks this CPU runs (the
// dispatcher's choice, else the baseline below), for a caller that looks them up once per
// frame. The detector runs the rule over the marked steps (dispatch/kernels.hpp) and
// suppress_span for every other rule.
StrictNms default_strict_nms() noexcept;

// The default rule and the marks in baseline code, 16 pixels per step with SSE2 (portable
// C++ elsewhere): the 128-bit kernels' own, and what runs where no ISA version is chosen.
// Same contracts as SuppressStepsFn and MarkStepsFn.
int suppress_strict_steps_baseline(const std::uint8_t* up, const std::uint8_t* cur,
                                   const std::uint8_t* down, int offset, int x0,
                                   std::uint64_t steps, std::int32_t* xs,
                                   std::int32_t* scores) noexcept;
void mark_nonzero_steps_baseline(const std::uint8_t* row, int count, std::uint64_t* words) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
