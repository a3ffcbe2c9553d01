#include "patterns.hpp"

namespace fastcorner {
namespace detail {
namespace {

const PatternShape kShapes[] = {
    {16, 9, 3, Circle<16>::dx, Circle<16>::dy},  {16, 10, 3, Circle<16>::dx, Circle<16>::dy},
    {16, 11, 3, Circle<16>::dx, Circle<16>::dy}, {16, 12, 3, Circle<16>::dx, Circle<16>::dy},
    {12, 7, 2, Circle<12>::dx, Circle<12>::dy},  {8, 5, 1, Circle<8>::dx, Circle<8>::dy},
};

}  // namespace

bool valid_pattern(Pattern p) noexcept {
  const int i = static_cast<int>(p);
  return i >= 0 && i < static_cast<int>(sizeof(kShapes) / sizeof(kShapes[0]));
}

const PatternShape& pattern_shape(Pattern p) noexcept { return kShapes[static_cast<int>(p)]; }

void set_job_geometry(Pattern p, std::ptrdiff_t stride, BandJob& job) noexcept {
  const PatternShape& s = pattern_shape(p);
  job.ring_size = s.ring_size;
  job.arc = s.arc;
  job.radius = s.radius;
  job.pattern = static_cast<int>(p);
  for (int k = 0; k < kMaxRing; ++k) {
    const int i = k < s.ring_size ? k : 0;
    job.ring_dx[k] = s.dx[i];
    job.ring_dy[k] = s.dy[i];
    job.ring_offset[k] = s.dy[i] * stride + s.dx[i];
  }
}

}  // namespace detail

int pattern_radius(Pattern pattern) noexcept {
  return detail::valid_pattern(pattern) ? detail::pattern_shape(pattern).radius : 0;
}

const char* pattern_name(Pattern pattern) noexcept {
  static const char* const kNames[] = {"9_16", "10_16", "11_16", "12_16", "7_12", "5_8"};
  return detail::valid_pattern(pattern) ? kNames[static_cast<int>(pattern)] : "";
}

}  // namespace fastcorner
