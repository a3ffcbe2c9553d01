#include "patterns.hpp"

namespace fastcorner {
namespace detail {
namespace {

// A pattern's ring size, radius and offsets are those of its circle; only the arc differs.
template <int N>
constexpr PatternShape shape(int arc) {
  return {N, arc, Circle<N>::kRadius, Circle<N>::dx, Circle<N>::dy};
}

const PatternShape kShapes[] = {shape<16>(9), shape<16>(10), shape<16>(11),
                                shape<16>(12), shape<12>(7),  shape<8>(5)};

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
  job.nonzero_steps = nullptr;  // no marks unless the caller asks for them
  job.steps_stride = 0;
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
