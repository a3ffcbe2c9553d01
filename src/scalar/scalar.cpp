// The portable fast path, and the fallback on CPUs without SIMD.
//
// Per pixel: first the high-speed test on the four cardinal ring pixels (indices 0, N/4,
// N/2, 3N/4). An arc of n > N/2 contiguous pixels contains one of each opposite pair, so
// "(0 or N/2) and (N/4 or 3N/4)" is necessary; for 12_16 at least three of the four are.
// Most pixels stop there. Survivors get ring bitmasks, an arc test by shifts and ANDs,
// and the strength (max over arcs of the min difference) only over the arcs that pass.
#include "../../dispatch/kernels.hpp"
#include "../core/ring_strength.hpp"

namespace fastcorner {
namespace scalar {

void classify_band(const detail::BandJob& job) {
  const int n = job.ring_size;
  const int q = n / 4;
  const bool three_of_four = job.arc >= 3 * q;  // 12_16: the classic high-speed test
  const std::ptrdiff_t o0 = job.ring_offset[0], o1 = job.ring_offset[q],
                       o2 = job.ring_offset[2 * q], o3 = job.ring_offset[3 * q];
  for (int y = job.y_begin; y < job.y_end; ++y) {
    const std::uint8_t* row = job.image + y * job.stride;
    std::uint8_t* out = job.strength + (y - job.y_begin) * job.strength_stride;
    for (int x = job.radius; x < job.width - job.radius; ++x) {
      const std::uint8_t* c = row + x;
      const int p = c[0];
      const int hi = p + job.t_strict, lo = p - job.t_strict;
      const int a = c[o0], b = c[o1], d = c[o2], e = c[o3];
      const int bright4 = (a > hi) | (b > hi) << 1 | (d > hi) << 2 | (e > hi) << 3;
      const int dark4 = (a < lo) | (b < lo) << 1 | (d < lo) << 2 | (e < lo) << 3;
      bool maybe;
      if (three_of_four) {
        const int nb = (bright4 & 1) + (bright4 >> 1 & 1) + (bright4 >> 2 & 1) + (bright4 >> 3);
        const int nd = (dark4 & 1) + (dark4 >> 1 & 1) + (dark4 >> 2 & 1) + (dark4 >> 3);
        maybe = nb >= 3 || nd >= 3;
      } else {
        maybe = ((bright4 & 5) && (bright4 & 10)) || ((dark4 & 5) && (dark4 & 10));
      }
      out[x] = maybe ? static_cast<std::uint8_t>(detail::ring_strength(c, job, hi, lo)) : 0;
    }
  }
}

}  // namespace scalar
}  // namespace fastcorner
