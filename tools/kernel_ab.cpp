// kernel_ab: one hand-written x86 kernel of two revisions, timed in the same process,
// alternating frame by frame, so that a shared machine's bursts of load slow both alike.
// Built and run by scripts/kernel-ab.sh, which compiles the old revision's kernel under the
// entry name classify_band_old and links it beside the current library.
//
//   kernel_ab KERNEL ITERATIONS IMAGE...     KERNEL: sse2, avx2, avx512, avx512-vbmi2
//   kernel_ab A:B ITERATIONS IMAGE...        two kernels of this tree, A as "old", B as "new"
//
// The second form times one instruction set's kernel against another's (avx2:avx512: what
// the 512-bit kernel gains in the kernel alone, without the NMS and output that the harness's
// pairs include); their maps must be identical too, as every kernel's are, and so must their
// marks where both kernels make them.
//
// The kernel alone (strength map of every row band, no NMS, no output): 9_16 at t = 20, or
// 5_8 with FASTCORNER_AB_PATTERN=5_8. Each photograph at its own size and resampled to
// 1920x1080 by the benchmark's own code (bench/photographs.cpp), so the frames are the
// harness's; per frame, the first quartile of each side's per-frame times and their ratio,
// then the geometric mean of the ratios. The two strength maps must be identical, band by
// band, and so must the NMS marks where the old revision makes them (compare_bands, untimed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/photographs.hpp"
#include "src/core/kernel.hpp"
#include "src/core/patterns.hpp"

namespace fastcorner {
#define FASTCORNER_AB_ENTRIES(isa)                        \
  namespace isa {                                         \
  void classify_band(const detail::BandJob& job);         \
  void classify_band_old(const detail::BandJob& job);     \
  }
FASTCORNER_AB_ENTRIES(sse2)
FASTCORNER_AB_ENTRIES(avx2)
FASTCORNER_AB_ENTRIES(avx512)
FASTCORNER_AB_ENTRIES(avx512_vbmi2)
#undef FASTCORNER_AB_ENTRIES
}  // namespace fastcorner

namespace {

using Entry = void (*)(const fastcorner::detail::BandJob&);

// Seconds for the whole frame, band by band into `map` (16 rows, as the detector does).
double run_frame(Entry entry, fastcorner::detail::BandJob job, std::vector<std::uint8_t>& map,
                 int height) {
  job.strength = map.data() + 64;
  const auto start = std::chrono::steady_clock::now();
  for (int y = job.radius; y < height - job.radius; y += 16) {
    job.y_begin = y;
    job.y_end = std::min(y + 16, height - job.radius);
    entry(job);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What the untimed comparison found.
enum class Comparison { same, maps_differ, marks_differ };

// Untimed: both kernels band by band, each into its own map and marks (cleared before each
// band), compared after every band. (The timed runs reuse one band's map, so a comparison
// after them would see only the last band.) The marks count only when the old revision made
// some on this frame: a revision from before them, or a kernel that does not mark
// (avx512-vbmi2), leaves them clear. Two kernels of this tree (A:B) are held to the same
// marks only when both made some.
Comparison compare_bands(Entry old_entry, Entry new_entry, fastcorner::detail::BandJob job,
                         std::size_t map_size, std::size_t mark_words, int height,
                         bool two_kernels) {
  std::vector<std::uint8_t> old_map(map_size), new_map(map_size);
  std::vector<std::uint64_t> old_marks(mark_words), new_marks(mark_words);
  bool old_marked = false, new_marked = false, marks_same = true;
  for (int y = job.radius; y < height - job.radius; y += 16) {
    job.y_begin = y;
    job.y_end = std::min(y + 16, height - job.radius);
    std::fill(old_map.begin(), old_map.end(), 0xa5);  // what a kernel leaves unwritten differs
    std::fill(new_map.begin(), new_map.end(), 0x5a);
    std::fill(old_marks.begin(), old_marks.end(), 0);
    std::fill(new_marks.begin(), new_marks.end(), 0);
    job.strength = old_map.data() + 64;
    job.nonzero_steps = old_marks.data();
    old_entry(job);
    job.strength = new_map.data() + 64;
    job.nonzero_steps = new_marks.data();
    new_entry(job);
    const int x_begin = job.radius, x_end = job.width - job.radius;
    for (int r = 0; r < job.y_end - job.y_begin; ++r) {
      const std::uint8_t* a = old_map.data() + 64 + r * job.strength_stride;
      const std::uint8_t* b = new_map.data() + 64 + r * job.strength_stride;
      if (std::memcmp(a + x_begin, b + x_begin, static_cast<std::size_t>(x_end - x_begin)) != 0)
        return Comparison::maps_differ;
    }
    for (std::size_t i = 0; i < mark_words; ++i) {
      old_marked = old_marked || old_marks[i] != 0;
      new_marked = new_marked || new_marks[i] != 0;
    }
    marks_same = marks_same && old_marks == new_marks;
  }
  const bool held = old_marked && (new_marked || !two_kernels);
  return held && !marks_same ? Comparison::marks_differ : Comparison::same;
}

// The kernels by name: this tree's entry, and REV's (renamed classify_band_old by the script).
struct Kernel {
  const char* name;
  Entry current, old;
};
const Kernel kKernels[] = {
    {"sse2", fastcorner::sse2::classify_band, fastcorner::sse2::classify_band_old},
    {"avx2", fastcorner::avx2::classify_band, fastcorner::avx2::classify_band_old},
    {"avx512", fastcorner::avx512::classify_band, fastcorner::avx512::classify_band_old},
    {"avx512-vbmi2", fastcorner::avx512_vbmi2::classify_band, fastcorner::avx512_vbmi2::classify_band_old},
};
const Kernel* find_kernel(const std::string& name) {
  for (const Kernel& k : kKernels)
    if (name == k.name) return &k;
  return nullptr;
}

double first_quartile(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 4];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: kernel_ab KERNEL ITERATIONS IMAGE...\n");
    return 2;
  }
  const std::string kernel = argv[1];
  const int iterations = std::max(4, std::atoi(argv[2]));
  Entry old_entry = nullptr, new_entry = nullptr;
  const std::size_t colon = kernel.find(':');
  if (colon != std::string::npos) {  // A:B, both from this tree
    const Kernel *a = find_kernel(kernel.substr(0, colon)), *b = find_kernel(kernel.substr(colon + 1));
    if (a != nullptr && b != nullptr) old_entry = a->current, new_entry = b->current;
  } else if (const Kernel* k = find_kernel(kernel)) {  // REV's kernel against this tree's
    old_entry = k->old, new_entry = k->current;
  }
  if (old_entry == nullptr) {
    std::fprintf(stderr, "kernel_ab: unknown kernel '%s'\n", kernel.c_str());
    return 2;
  }
  const char* pattern_name = std::getenv("FASTCORNER_AB_PATTERN");
  const bool p5_8 = pattern_name != nullptr && std::string(pattern_name) == "5_8";
  const fastcorner::Pattern pattern = p5_8 ? fastcorner::Pattern::p5_8 : fastcorner::Pattern::p9_16;
  std::printf("%s, %s, t = 20, kernel alone; first quartile of %d frames (a quarter of that at 1920x1080)\n",
              kernel.c_str(), p5_8 ? "5_8" : "9_16", iterations);
  double log_sum = 0;
  int frames_done = 0, mismatches = 0;
  std::vector<fastcorner_bench::Frame> frames;
  std::string error;
  if (!fastcorner_bench::load_ab_frames(std::vector<std::string>(argv + 3, argv + argc), frames, error)) {
    std::fprintf(stderr, "kernel_ab: %s\n", error.c_str());
    return 1;
  }
  for (const fastcorner_bench::Frame& image : frames) {
    fastcorner::detail::BandJob job;
    fastcorner::detail::set_job_geometry(pattern, image.width, job);
    job.image = image.pixels.data();
    job.stride = image.width;
    job.width = image.width;
    job.height = image.height;
    job.t_strict = 20;
    job.strength_stride = (image.width + 63) & ~63;
    std::vector<std::uint8_t> old_map(16 * job.strength_stride + 128), new_map(old_map.size());
    // The NMS's marks, as the detector asks for them (a revision before the marks ignores them).
    std::vector<std::uint64_t> marks(16 * (job.strength_stride / 4096 + 1));
    job.nonzero_steps = marks.data();
    job.steps_stride = job.strength_stride / 4096 + 1;
    std::vector<double> old_times, new_times;
    const bool own = image.size.find("-own") != std::string::npos;
    const int n = own ? iterations : std::max(4, iterations / 4);
    for (int k = 0; k < n; ++k) {  // each goes first every other time
      if (k % 2 == 0) old_times.push_back(run_frame(old_entry, job, old_map, image.height));
      new_times.push_back(run_frame(new_entry, job, new_map, image.height));
      if (k % 2 != 0) old_times.push_back(run_frame(old_entry, job, old_map, image.height));
    }
    const Comparison found = compare_bands(old_entry, new_entry, job, old_map.size(), marks.size(), image.height,
                                           colon != std::string::npos);
    mismatches += found != Comparison::same;
    const double old_s = first_quartile(old_times), new_s = first_quartile(new_times);
    log_sum += std::log(new_s / old_s);
    ++frames_done;
    std::printf("%-13s %-12s old %.4f ms  new %.4f ms  new/old %.3f%s\n", image.photo.c_str(),
                image.size.c_str(), old_s * 1e3, new_s * 1e3, new_s / old_s,
                found == Comparison::maps_differ    ? "  MAPS DIFFER"
                : found == Comparison::marks_differ ? "  MARKS DIFFER"
                                                    : "");
  }
  std::printf("geometric mean new/old %.3f over %d frames\n", std::exp(log_sum / frames_done), frames_done);
  return mismatches == 0 ? 0 : 1;
}
