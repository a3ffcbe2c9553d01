// The band driver behind both APIs: a band of rows through the kernel, SAD scores,
// non-maximum suppression and keypoint output, into a caller's buffer or a list. All of it
// is shared by every kernel.
//
// The driver walks a band in strips of rows: the kernel classifies a strip into the
// strength map, then every row whose lower neighbour is classified is suppressed and
// emitted while the strip is still in cache. The map keeps one zero row above and below
// so that the untested border rows need no special case; for the default NMS rule, marks
// beside it say which 64-pixel steps of a row hold a strength at all.
#include "band_driver.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <utility>

#include "../../dispatch/registry.hpp"
#include "growth.hpp"
#include "patterns.hpp"
#include "sad_score.hpp"
#include "suppress.hpp"
#include "validate.hpp"

namespace fastcorner {
namespace detail {
namespace {

// Where the keypoints go: the caller's buffer (counting past its capacity) or a vector.
// push() takes survivors in raster order, as keypoints (the default rule) or as one row's
// x and scores (suppress_span).
struct BufferSink {
  Keypoint* out;
  std::size_t capacity;
  std::size_t found = 0;
  bool ran_out_of_memory() const { return false; }
  std::size_t room() const { return found < capacity ? capacity - found : 0; }
  // Those past the capacity are only counted.
  void push(const Keypoint* kps, int n) {
    const std::size_t kept = std::min(static_cast<std::size_t>(n), room());
    if (kept != 0) std::memcpy(out + found, kps, kept * sizeof(Keypoint));
    found += static_cast<std::size_t>(n);
  }
  void push(const std::int32_t* xs, int y, const std::int32_t* scores, int n) {
    const int kept = static_cast<int>(std::min(static_cast<std::size_t>(n), room()));
    for (int i = 0; i < kept; ++i) out[found + i] = Keypoint{xs[i], y, scores[i]};
    found += static_cast<std::size_t>(n);
  }
};
// Appended to a list the detector keeps, at most `cap` keypoints (those past it are only
// counted): Workspace::staged for the vector form of detect(), copied to the caller's vector
// once the frame is done so that an error leaves that as it was, or a thread's list in a
// threaded frame (parallel_detect.cpp). A list that cannot grow ends the frame as
// out_of_memory.
struct ListSink {
  std::vector<Keypoint>* list;
  std::size_t cap;
  std::size_t found = 0;
  bool failed = false;
  bool ran_out_of_memory() const { return failed; }
  void push(const Keypoint* kps, int n) {
    const std::size_t kept = std::min(static_cast<std::size_t>(n), found < cap ? cap - found : 0);
    if (!failed && kept != 0 && !append(*list, kps, kept)) failed = true;
    found += static_cast<std::size_t>(n);
  }
  void push(const std::int32_t* xs, int y, const std::int32_t* scores, int n) {
    constexpr int kBatch = 64;
    Keypoint batch[kBatch];
    for (int i = 0; i < n; i += kBatch) {
      const int m = std::min(kBatch, n - i);
      for (int j = 0; j < m; ++j) batch[j] = Keypoint{xs[i + j], y, scores[i + j]};
      push(batch, m);
    }
  }
};

}  // namespace

// Each buffer is replaced only once its larger successor exists: a frame too large for the
// memory leaves the detector with the buffers it had, so the next ordinary frame still needs
// no allocation.
template <class T>
static bool grow(std::unique_ptr<T[]>& buffer, std::size_t& capacity, std::size_t cells) noexcept {
  if (cells <= capacity) return true;
  std::unique_ptr<T[]> larger(new (std::nothrow) T[cells]);
  if (!larger) return false;
  buffer = std::move(larger);
  capacity = cells;
  return true;
}

bool Workspace::reserve(std::size_t strength_cells, std::size_t sad_cells,
                        std::size_t mark_words) noexcept {
  if (!grow(strength, strength_capacity, strength_cells) || !grow(sad, sad_capacity, sad_cells) ||
      !grow(marks, marks_capacity, mark_words))
    return false;
  if (mark_words > 0 && !survivors) {
    survivors.reset(new (std::nothrow) Keypoint[StepBatch::kMostSurvivors]);
    if (!survivors) return false;
  }
  return true;
}

template <class Sink>
Status run_rows(Workspace& ws, const KernelEntry& kernel, const ImageView& image,
                const Options& options, int y_begin, int y_end, Sink& sink) noexcept {
  const int r = pattern_radius(options.pattern), w = image.width, h = image.height;
  if (w < 2 * r + 1 || h < 2 * r + 1) return Status::ok;  // no tested pixel
  // (only now: with fewer than 2r + 1 rows, validation lets any stride through, and the
  // ring's offsets r * stride could overflow)
  BandJob job;
  set_job_geometry(options.pattern, image.stride, job);
  const bool inclusive = options.comparison == Comparison::inclusive;
  job.image = image.data;
  job.stride = image.stride;
  job.width = w;
  job.height = h;
  job.t_strict = inclusive ? options.threshold - 1 : options.threshold;

  const int halo = options.nms == Nms::none ? 0 : 1;
  const int out_begin = std::max(r, y_begin), out_end = std::min(h - r, y_end);
  if (out_begin >= out_end) return Status::ok;
  const int cls_begin = std::max(r, out_begin - halo), cls_end = std::min(h - r, out_end + halo);

  // The strength (and SAD) map is a rolling buffer of one strip plus three rows, so it stays
  // in cache: buffer row 0 and 1 hold rows s - 2 and s - 1 (carried over from the previous
  // strip, zero before the first), rows 2 .. 2 + len - 1 the strip [s, e), and row 2 + len
  // row e, zeroed for the last strip (no neighbour below the classified rows). Columns
  // outside [r, w - r) are zeroed once and never written by a kernel.
  const std::ptrdiff_t map_stride = (static_cast<std::ptrdiff_t>(w) + 63) & ~std::ptrdiff_t{63};
  const bool sad = options.score == Score::sad;
  // 64 zero bytes before and after the strength rows: NMS reads one pixel left of x = 0 and
  // up to 32 past the last word of the row below.
  constexpr std::ptrdiff_t kPad = 64;
  const std::size_t cells = static_cast<std::size_t>(kMapRows) * static_cast<std::size_t>(map_stride);
  // The default rule runs only where the marks say a row's 64-pixel steps hold a strength
  // (dispatch/kernels.hpp): the SIMD kernels mark them as they store; for scalar, tree and
  // reference the rule's `mark` scans the strip. A row's marks have a word more than its
  // steps need, which the kernels may OR 0 into. The marks (19 words per 4096 pixels of
  // width) and the survivors' buffer are reserved whatever the rule, so that a detector
  // warmed up under another rule allocates nothing when a frame asks for the default one.
  const bool default_rule = options.nms == Nms::strict && options.score == Score::threshold;
  const int steps = static_cast<int>(map_stride / 64);
  const std::ptrdiff_t mark_stride = steps / 64 + 1;
  const std::size_t mark_words = static_cast<std::size_t>(kMapRows * mark_stride);
  // The SAD rows likewise have 16 zero scores before and after them: NMS reads one score
  // left of x = 0 and up to 9 past the row's last word.
  constexpr std::ptrdiff_t kSadPad = 16;
  if (!ws.reserve(cells + 2 * kPad, sad ? cells + 2 * kSadPad : 0, mark_words)) return Status::out_of_memory;
  std::memset(ws.strength.get(), 0, cells + 2 * kPad);
  std::uint8_t* const map = ws.strength.get() + kPad;
  std::uint16_t* const sad_map = sad ? ws.sad.get() + kSadPad : nullptr;
  if (sad) std::memset(ws.sad.get(), 0, (cells + 2 * kSadPad) * sizeof(std::uint16_t));
  if (default_rule) std::memset(ws.marks.get(), 0, mark_words * sizeof(std::uint64_t));
  int strip = cls_begin;  // first row of the strip in the buffer
  auto map_row = [&](int y) { return map + (y - strip + 2) * map_stride; };
  auto sad_row = [&](int y) { return sad_map + (y - strip + 2) * map_stride; };
  auto marks_row = [&](int y) { return ws.marks.get() + (y - strip + 2) * mark_stride; };

  const int offset = inclusive ? 0 : 1;
  // NMS and output (suppress.cpp). The default rule's implementation is looked up once
  // (the kernel's own, or the CPU's): at 1920x1080 most rows hold only a few corners, and a
  // per-call dispatch cost about 1% of the frame.
  const SuppressRule rule{options.nms, options.score, offset};
  const StrictNms nms = kernel.suppress.keep != nullptr ? kernel.suppress : default_strict_nms();
  const bool kernel_marks = default_rule && kernel.marks_steps;
  // The default rule on the marked steps of rows [y_from, y_to), in batches that span rows:
  // the loops over a batch (the rule, the steps with survivors) exit once per batch, where
  // loops per row and per step mispredicted their exits on every other row and step. That
  // cost little while the same frame ran again and again, and 10 to 30% of the frame after
  // other work (a cv::FAST call, another frame): docs/kernels-x86.md.
  auto emit_marked_rows = [&](int y_from, int y_to) {
    StepBatch batch;
    Keypoint* const kps = ws.survivors.get();
    auto flush = [&] {
      nms.keep(batch.at, batch.count, map_stride, offset, batch.keep);
      sink.push(kps, list_survivors(batch, offset, kps));
      batch.count = 0;
    };
    for (int y = y_from; y < y_to; ++y) {
      const std::uint64_t* marks = marks_row(y);
      std::uint8_t* row = map_row(y);
      for (std::ptrdiff_t i = 0; i < mark_stride; ++i) {
        for (std::uint64_t steps = marks[i]; steps != 0; steps &= steps - 1) {
          if (batch.count == StepBatch::kSteps) flush();
          const int x = static_cast<int>(64 * (64 * i + __builtin_ctzll(steps)));
          batch.at[batch.count] = row + x;
          batch.x[batch.count] = x;
          batch.y[batch.count] = y;
          ++batch.count;
        }
      }
    }
    if (batch.count != 0) flush();
  };
  // Every other rule, one row in spans, so the survivors fit on the stack.
  const int scan_end = ((w - r) + 7) & ~7;  // whole words; the map is zero past w - r
  auto emit_row = [&](int y) {
    std::int32_t xs[kSuppressSpan], scores[kSuppressSpan];
    SuppressRows rows{{map_row(y - 1), map_row(y), map_row(y + 1)}, {nullptr, nullptr, nullptr}};
    if (sad) rows.sad[0] = sad_row(y - 1), rows.sad[1] = sad_row(y), rows.sad[2] = sad_row(y + 1);
    for (int x = 0; x < scan_end; x += kSuppressSpan) {
      const int end = std::min(x + static_cast<int>(kSuppressSpan), scan_end);
      const int n = suppress_span(rows, rule, x, end, xs, scores);
      sink.push(xs, y, scores, n);
    }
  };

  int next_out = out_begin;
  for (int s = cls_begin; s < cls_end; s += kStripRows) {
    const int e = std::min(s + kStripRows, cls_end);
    if (s != cls_begin) {  // carry rows s - 2 and s - 1 to the top of the buffer
      std::memcpy(map, map_row(s - 2), 2 * map_stride);
      if (sad) std::memcpy(sad_map, sad_row(s - 2), 2 * map_stride * sizeof(std::uint16_t));
      if (default_rule)
        std::memcpy(ws.marks.get(), marks_row(s - 2), 2 * mark_stride * sizeof(std::uint64_t));
    }
    strip = s;
    if (e == cls_end) {
      std::memset(map_row(e), 0, map_stride);
      if (sad) std::memset(sad_row(e), 0, map_stride * sizeof(std::uint16_t));
    }
    if (default_rule)  // the strip's marks, and the row below's (zero for the last strip)
      std::memset(marks_row(s), 0, (e - s + 1) * mark_stride * sizeof(std::uint64_t));
    job.y_begin = s;
    job.y_end = e;
    job.strength = map_row(s);
    job.strength_stride = map_stride;
    job.nonzero_steps = kernel_marks ? marks_row(s) : nullptr;
    job.steps_stride = mark_stride;
    kernel.classify(job);
    if (default_rule && !kernel_marks)
      for (int y = s; y < e; ++y) nms.mark(map_row(y), steps, marks_row(y));
    if (sad)
      for (int y = s; y < e; ++y) sad_scores_row(job, y, map_row(y), offset == 0 ? 1 : 0, sad_row(y));
    const int ready = e == cls_end ? out_end : std::min(out_end, e - halo);
    if (default_rule) {
      if (next_out < ready) {
        emit_marked_rows(next_out, ready);
        next_out = ready;
      }
    } else {
      for (; next_out < ready; ++next_out) emit_row(next_out);
    }
  }
  return Status::ok;
}

template <class Sink>
Result detect_with(Workspace& ws, const ImageView& image, const Options& options,
                   int y_begin, int y_end, Sink& sink) noexcept {
  Result result;
  Check check{Status::ok, ""};
  const KernelEntry* kernel = validate_call(image, options, check);
  if (check.status == Status::ok && (y_begin < 0 || y_end < y_begin || y_end > image.height))
    check = {Status::invalid_argument, "row range must satisfy 0 <= y_begin <= y_end <= height"};
  if (check.status != Status::ok) {
    result.status = check.status;
    result.message = check.message;
    return result;
  }
  result.kernel = kernel->name;
  result.status = run_rows(ws, *kernel, image, options, y_begin, y_end, sink);
  if (result.status == Status::out_of_memory) {
    result.message = "could not allocate the working buffers for this image size";
    return result;
  }
  if (sink.ran_out_of_memory()) {
    result.status = Status::out_of_memory;
    result.message = detail::kKeypointsOutOfMemory;
    return result;
  }
  result.found = sink.found;
  return result;
}

Result detect_into(Workspace& ws, const ImageView& image, const Options& options, int y_begin,
                   int y_end, Keypoint* out, std::size_t capacity) noexcept {
  if (out == nullptr && capacity > 0) {
    Result r;
    r.status = Status::invalid_argument;
    r.message = "output buffer is null but capacity is not zero";
    return r;
  }
  // Nothing may be written on error: validation happens before the first keypoint.
  BufferSink sink{out, capacity};
  Result r = detect_with(ws, image, options, y_begin, y_end, sink);
  if (r.status != Status::ok) return r;
  r.written = std::min(r.found, capacity);
  if (r.found > capacity) {
    r.status = Status::truncated;
    r.message = detail::truncated_message(capacity);
  }
  return r;
}

Result detect_rows_appending(Workspace& ws, const ImageView& image, const Options& options,
                             int y_begin, int y_end, std::vector<Keypoint>& list,
                             std::size_t cap) noexcept {
  ListSink sink{&list, cap};
  Result r = detect_with(ws, image, options, y_begin, y_end, sink);
  r.written = r.status == Status::ok ? std::min(r.found, cap) : 0;
  return r;
}

// The vector form on one thread: gathered in ws.staged, then copied, so that an error leaves
// `out` as it was.
Result detect_rows_vector(Workspace& ws, const ImageView& image, const Options& options,
                          int y_begin, int y_end, std::vector<Keypoint>& out) noexcept {
  ws.staged.clear();
  Result r = detect_rows_appending(ws, image, options, y_begin, y_end, ws.staged, SIZE_MAX);
  if (r.status != Status::ok) return r;
  if (!replace(out, ws.staged)) {
    Result failed;
    failed.status = Status::out_of_memory;
    failed.message = detail::kKeypointsOutOfMemory;
    return failed;
  }
  r.written = out.size();
  return r;
}

}  // namespace detail
}  // namespace fastcorner
