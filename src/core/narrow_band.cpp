// Rows narrower than a kernel's block (narrow_band.hpp): copied into a scratch one block
// wide, classified there by the kernel, copied back.
#include "narrow_band.hpp"

#include <cstring>

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace detail {
namespace {

// The marks of row `row` of the band from its strengths (BandJob::nonzero_steps): the
// kernel classified a scratch, without marks.
void mark_row(const BandJob& job, std::ptrdiff_t row) noexcept {
  const std::uint8_t* strength = job.strength + row * job.strength_stride;
  std::uint64_t* marks = job.nonzero_steps + row * job.steps_stride;
  const int r = job.radius, x_end = job.width - r;
  for (int step = r >> 6; step <= (x_end - 1) >> 6; ++step) {  // a bit per 64 strengths
    const int lo = step * 64 > r ? step * 64 : r;
    const int hi = step * 64 + 64 < x_end ? step * 64 + 64 : x_end;
    unsigned any = 0;
    for (int x = lo; x < hi; ++x) any |= strength[x];
    if (any != 0) marks[step >> 6] |= std::uint64_t{1} << (step & 63);
  }
}

}  // namespace

void classify_narrow_band(const BandJob& job, int lanes, ClassifyBandFn blocks) noexcept {
  const int r = job.radius;
  const int x_end = job.width - r;  // the image's tested pixels are [r, x_end)
  if (x_end <= r || job.y_end <= job.y_begin) return;
  if (lanes < 1 || lanes > kMaxNarrowLanes) {  // no block of this project is that wide
    reference::classify_band(job);
    for (int y = job.y_begin; job.nonzero_steps != nullptr && y < job.y_end; ++y)
      mark_row(job, y - job.y_begin);
    return;
  }
  // With the copy of the job, 2.1 KB of stack (-fstack-usage), so that with the row
  // driver's frame and the deepest kernel's a detecting thread stays under the 32 KB the
  // README promises. Rows of 70 bytes (64 lanes) go 8 at a time, of 38 (32 lanes) 16, of 22
  // (16 lanes) 29.
  enum { kInBytes = 1024, kOutBytes = 640 };
  alignas(64) std::uint8_t in[kInBytes];
  alignas(64) std::uint8_t out[kOutBytes];
  const int width = lanes + 2 * r;  // one block and its borders
  int group = kInBytes / width - 2 * r;
  if (group > kOutBytes / width) group = kOutBytes / width;

  BandJob sub = job;  // the pattern, its ring and the threshold
  sub.image = in;
  sub.stride = width;
  sub.width = width;
  for (int k = 0; k < job.ring_size; ++k) sub.ring_offset[k] = job.ring_dy[k] * width + job.ring_dx[k];
  sub.y_begin = r;
  sub.strength = out;
  sub.strength_stride = width;
  sub.nonzero_steps = nullptr;  // made from the strengths copied back (mark_row)
  sub.steps_stride = 0;

  for (int y0 = job.y_begin; y0 < job.y_end; y0 += group) {
    const int rows = job.y_end - y0 < group ? job.y_end - y0 : group;
    for (int i = 0; i < rows + 2 * r; ++i) {  // the columns past the image are never kept
      std::uint8_t* to = in + i * width;
      std::memcpy(to, job.image + (y0 - r + i) * job.stride, static_cast<std::size_t>(job.width));
      std::memset(to + job.width, 0, static_cast<std::size_t>(width - job.width));
    }
    sub.height = rows + 2 * r;
    sub.y_end = r + rows;
    blocks(sub);
    for (int i = 0; i < rows; ++i) {
      const std::ptrdiff_t row = y0 - job.y_begin + i;
      std::memcpy(job.strength + row * job.strength_stride + r, out + i * width + r,
                  static_cast<std::size_t>(x_end - r));
      if (job.nonzero_steps != nullptr) mark_row(job, row);
    }
  }
}

}  // namespace detail
}  // namespace fastcorner
