// The registry table and the one-time choice of the "auto" kernel.
//
// Order is priority: the dispatcher takes the first entry that is compiled in, supported
// by this CPU and eligible (on AMD CPUs avx512 first: best_usable()). FASTCORNER_KERNEL can
// force any usable entry; otherwise, or when it names something unusable, the best usable
// kernel runs and auto_choice() says why.
#include "registry.hpp"

#include <cstdlib>
#include <cstring>

#include "cpu_features.hpp"
#include "kernels.hpp"
#include "../src/core/suppress.hpp"

namespace fastcorner {
namespace detail {
namespace {

// What each kernel needs of the CPU: the flags its files are built with, and what GCC lets
// those flags imply: -msse4.2 enables SSE3, SSSE3, SSE4.1 and POPCNT too, and -mavx2 and
// -mavx512* all of -msse4.2 (`gcc -mavx2 -dM -E`), so code built with them may use any of it.
bool always(const CpuFeatures&) { return true; }
bool has_sse2(const CpuFeatures& f) { return f.sse2; }
bool has_sse42(const CpuFeatures& f) { return f.sse3 && f.ssse3 && f.sse41 && f.sse42 && f.popcnt; }
bool has_avx2(const CpuFeatures& f) { return f.avx2 && has_sse42(f); }
bool has_avx512bw(const CpuFeatures& f) { return f.avx512bw && has_sse42(f); }
bool has_avx512vbmi2(const CpuFeatures& f) {  // VBMI for vpermb, VBMI2 for byte compress and expand
  return has_avx512bw(f) && f.avx512vbmi && f.avx512vbmi2;
}
bool has_neon(const CpuFeatures& f) { return f.neon; }


#ifdef FASTCORNER_WITH_AVX512_VBMI2
constexpr ClassifyBandFn kAvx512Vbmi2 = &avx512_vbmi2::classify_band;
#else
constexpr ClassifyBandFn kAvx512Vbmi2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_AVX512
constexpr ClassifyBandFn kAvx512 = &avx512::classify_band;
#else
constexpr ClassifyBandFn kAvx512 = nullptr;
#endif
// The NMS of the default rule at a kernel's own width, so that a process that forces a
// kernel runs no wider instruction: the 512-bit kernels' own, 64 pixels per step (built
// with the avx512 kernel), and the 128-bit ones' baseline, 16 pixels per SSE2 step
// (src/core/suppress.cpp), which the plain C++ kernels take too. The others use the CPU's
// choice (strict_nms: AVX2).
#ifdef FASTCORNER_WITH_AVX512
constexpr StrictNms kSuppress512{&avx512::keep_strict_steps, &avx512::mark_nonzero_steps};
#else
constexpr StrictNms kSuppress512{nullptr, nullptr};
#endif
constexpr StrictNms kSuppress128{&keep_strict_steps_baseline, &mark_nonzero_steps_baseline};
// The SIMD kernels mark the steps of the map that hold a strength as they store them
// (BandJob::nonzero_steps), which spares the NMS a scan of the whole map; scalar, tree and
// reference leave it to the scan. So does avx512-vbmi2, which no longer marks: in its expansion
// loop of a few cycles per block the marks cost a fifth of the kernel, and the scan of a
// strip still in cache less (0.906 of the time with the scan; docs/kernels-x86-log.md).
constexpr bool kMarksSteps = true, kScanMarks = false;
#ifdef FASTCORNER_WITH_AVX2
constexpr ClassifyBandFn kAvx2 = &avx2::classify_band;
#else
constexpr ClassifyBandFn kAvx2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_SSE2
constexpr ClassifyBandFn kSse2 = &sse2::classify_band;
#else
constexpr ClassifyBandFn kSse2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_NEON
constexpr ClassifyBandFn kNeon = &neon::classify_band;
#else
constexpr ClassifyBandFn kNeon = nullptr;
#endif

#ifdef FASTCORNER_WITH_XSIMD_AVX512
constexpr ClassifyBandFn kXsimdAvx512 = &xsimd_avx512::classify_band;
#else
constexpr ClassifyBandFn kXsimdAvx512 = nullptr;
#endif
#ifdef FASTCORNER_WITH_XSIMD_AVX2
constexpr ClassifyBandFn kXsimdAvx2 = &xsimd_avx2::classify_band;
#else
constexpr ClassifyBandFn kXsimdAvx2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_XSIMD_SSE2
constexpr ClassifyBandFn kXsimdSse2 = &xsimd_sse2::classify_band;
#else
constexpr ClassifyBandFn kXsimdSse2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_XSIMD_NEON
constexpr ClassifyBandFn kXsimdNeon = &xsimd_neon::classify_band;
#else
constexpr ClassifyBandFn kXsimdNeon = nullptr;
#endif
// xsimd's avx512bw architecture is built with -mavx512f/cd/dq/bw.
bool has_xsimd_avx512(const CpuFeatures& f) {
  return has_avx512bw(f) && f.avx512cd && f.avx512dq;
}

#ifdef FASTCORNER_WITH_HWY_AVX3
constexpr ClassifyBandFn kHwyAvx3 = &hwy_avx3::classify_band;
#else
constexpr ClassifyBandFn kHwyAvx3 = nullptr;
#endif
#ifdef FASTCORNER_WITH_HWY_AVX2
constexpr ClassifyBandFn kHwyAvx2 = &hwy_avx2::classify_band;
#else
constexpr ClassifyBandFn kHwyAvx2 = nullptr;
#endif
#ifdef FASTCORNER_WITH_HWY_SSE4
constexpr ClassifyBandFn kHwySse4 = &hwy_sse4::classify_band;
#else
constexpr ClassifyBandFn kHwySse4 = nullptr;
#endif
#ifdef FASTCORNER_WITH_HWY_NEON
constexpr ClassifyBandFn kHwyNeon = &hwy_neon::classify_band;
#else
constexpr ClassifyBandFn kHwyNeon = nullptr;
#endif
// Highway's AVX3 target is built with -mavx512f/vl/dq/bw, SSE4 with -msse4.2.
bool has_hwy_avx3(const CpuFeatures& f) { return has_avx512bw(f) && f.avx512dq && f.avx512vl; }

// "hwy": the best compiled-in Highway target this CPU runs, by fastcorner's CPU detection
// (no libhwy needed). Not always Highway's own choice: stock Highway 1.0.3 also wants BMI2,
// FMA and F16C for AVX2 and PCLMUL and AES for SSE4, which these objects are built without
// (src/hwy/CMakeLists.txt), so on a CPU that lacks them this picks the wider target. A call or
// FASTCORNER_KERNEL naming "hwy" runs that target's entry (concrete_kernel), so the result
// names it and the frame has its NMS; the entry's own function is the same choice.
const KernelEntry* best_hwy_entry(const CpuFeatures& f) {
  for (const char* target : {"hwy-avx3", "hwy-avx2", "hwy-sse4", "hwy-neon"}) {  // best first
    const KernelEntry* k = find_kernel(target);
    if (k != nullptr && usable_on(*k, f)) return k;
  }
  return nullptr;
}
bool has_hwy_target(const CpuFeatures& f) { return best_hwy_entry(f) != nullptr; }
[[maybe_unused]] void hwy_best_target(const BandJob& job) {
  static const ClassifyBandFn target = best_hwy_entry(cpu_features())->classify;  // once, thread-safe
  target(job);
}
// By the preprocessor: a function's address is not a constant expression under -fsanitize.
#if defined(FASTCORNER_WITH_HWY_AVX3) || defined(FASTCORNER_WITH_HWY_AVX2) || \
    defined(FASTCORNER_WITH_HWY_SSE4) || defined(FASTCORNER_WITH_HWY_NEON)
constexpr ClassifyBandFn kHwyBest = &hwy_best_target;
#else
constexpr ClassifyBandFn kHwyBest = nullptr;
#endif

#ifdef FASTCORNER_WITH_TREE
constexpr ClassifyBandFn kTree = &tree::classify_band;
#else
constexpr ClassifyBandFn kTree = nullptr;
#endif

const KernelEntry kRegistry[] = {
    // Priority on x86 as measured on a Sapphire Rapids Xeon (docs/kernels-x86.md): avx512-vbmi2
    // first, faster than avx2 on every frame of the benchmark (1.18x to 1.23x geomean: its
    // candidates packed 64 to a line). avx2 next: there 512-bit byte min/max issue on one
    // port against two for 256 bits, so avx512 without compaction was no faster (0.96x to
    // 0.99x). On AMD CPUs best_usable() takes avx512 first.
    {"avx512-vbmi2", "x86 AVX-512 VBMI2, 64 pixels per step, candidate lanes compacted",
     kAvx512Vbmi2, has_avx512vbmi2, true, kSuppress512, kScanMarks},
    {"avx2", "x86 AVX2, 32 pixels per step", kAvx2, has_avx2, true, {}, kMarksSteps},
    {"avx512", "x86 AVX-512BW, 64 pixels per step", kAvx512, has_avx512bw, true, kSuppress512,
     kMarksSteps},
    {"xsimd-avx2", "xsimd on x86 AVX2, 32 pixels per step (portable)", kXsimdAvx2, has_avx2, true,
     {}, kMarksSteps},
    {"hwy-avx2", "Google Highway, AVX2 target, 32 pixels per step (portable)", kHwyAvx2,
     has_avx2, true, {}, kMarksSteps},
    {"xsimd-avx512", "xsimd on x86 AVX-512BW, 64 pixels per step (portable)", kXsimdAvx512,
     has_xsimd_avx512, true, kSuppress512, kMarksSteps},
    {"hwy-avx3", "Google Highway, AVX3 target (AVX-512), 64 pixels per step (portable)",
     kHwyAvx3, has_hwy_avx3, true, kSuppress512, kMarksSteps},
    {"sse2", "x86 SSE2, 16 pixels per step", kSse2, has_sse2, true, kSuppress128, kMarksSteps},
    {"xsimd-sse2", "xsimd on x86 SSE2, 16 pixels per step (portable)", kXsimdSse2, has_sse2, true,
     kSuppress128, kMarksSteps},
    {"hwy-sse4", "Google Highway, SSE4 target, 16 pixels per step (portable)", kHwySse4,
     has_sse42, true, kSuppress128, kMarksSteps},
    {"neon", "ARM NEON, 16 pixels per step", kNeon, has_neon, true, {}, kMarksSteps},
    {"xsimd-neon", "xsimd on ARM NEON, 16 pixels per step (portable)", kXsimdNeon, has_neon, true,
     {}, kMarksSteps},
    {"hwy-neon", "Google Highway, NEON target, 16 pixels per step (portable)", kHwyNeon,
     has_neon, true, {}, kMarksSteps},
    {"hwy", "Google Highway, the best of its targets above that this CPU runs (portable)",
     kHwyBest, has_hwy_target, false, {}, kMarksSteps},
    // The plain C++ kernels take the baseline NMS too, so that forcing one keeps a process
    // off AVX (SSE2 is part of every x86-64 CPU).
    {"scalar", "portable C++, cardinal pre-test and early rejection", &scalar::classify_band,
     always, true, kSuppress128},
    {"tree", "portable C++, ID3 decision tree learned from photographs (tools/train_tree)",
     kTree, always, false, kSuppress128},
    {"reference", "brute-force segment test from the definition (the test oracle)",
     &reference::classify_band, always, false, kSuppress128},
};
constexpr std::size_t kRegistrySize = sizeof(kRegistry) / sizeof(kRegistry[0]);

constexpr const char* kByPriority = "the first kernel of the priority list that this CPU runs";
constexpr const char* kByAmdRule =
    "AMD CPU with AVX-512: avx512 ahead of the priority list, measured faster than "
    "avx512-vbmi2 and avx2 on Zen 5";
constexpr const char* kByEnvironment = "forced by FASTCORNER_KERNEL";

// The best kernel usable on a CPU with features f, and the rule that chose it
// (AutoChoice::basis).
const KernelEntry* best_usable(const CpuFeatures& f, const char*& basis) {
  // On AMD CPUs with AVX-512 avx512 comes first: on the Zen 5 this project measures, 512-bit
  // byte min/max issue on four ports and a byte compress or expand takes about five cycles,
  // and avx512 measured 1.15 of avx2's speed against avx512-vbmi2's 1.01 (9_16; ahead on 7_12
  // and 5_8 too; docs/kernels-x86.md). The table's order is the Xeon's.
  if (f.amd) {
    const KernelEntry* k = find_kernel("avx512");
    if (k != nullptr && k->auto_eligible && usable_on(*k, f)) {
      basis = kByAmdRule;
      return k;
    }
  }
  basis = kByPriority;
  for (const KernelEntry& k : kRegistry)
    if (k.auto_eligible && usable_on(k, f)) return &k;
  return nullptr;  // unreachable: scalar is always usable
}

}  // namespace

const KernelEntry* concrete_kernel(const KernelEntry* k, const CpuFeatures& features) noexcept {
  if (k == nullptr || std::strcmp(k->name, "hwy") != 0) return k;
  const KernelEntry* target = best_hwy_entry(features);
  return target != nullptr ? target : k;
}

AutoChoice choose_kernel(const CpuFeatures& features, const char* env) noexcept {
  AutoChoice c{nullptr, "", "", ""};
  c.kernel = best_usable(features, c.basis);
  if (env == nullptr || env[0] == '\0' || std::strcmp(env, "auto") == 0) {
    if (env != nullptr) c.requested = env;
    return c;
  }
  c.requested = env;
  const KernelEntry* k = find_kernel(env);
  switch (usability(k, features)) {
    case Usability::no_such_kernel:
      c.fallback_reason = "FASTCORNER_KERNEL names no kernel; using the best supported one";
      break;
    case Usability::not_compiled:
      c.fallback_reason = "FASTCORNER_KERNEL names a kernel not compiled into this build; "
                          "using the best supported one";
      break;
    case Usability::not_supported:
      c.fallback_reason = "FASTCORNER_KERNEL names a kernel this CPU cannot run; "
                          "using the best supported one";
      break;
    case Usability::usable:
      c.kernel = concrete_kernel(k, features);
      c.basis = kByEnvironment;
      break;
  }
  return c;
}

std::size_t registry_size() noexcept { return kRegistrySize; }
const KernelEntry& registry_entry(std::size_t index) noexcept { return kRegistry[index]; }

const KernelEntry* find_kernel(const char* name) noexcept {
  if (name == nullptr) return nullptr;
  for (const KernelEntry& k : kRegistry)
    if (std::strcmp(k.name, name) == 0) return &k;
  return nullptr;
}

StrictNms strict_nms() noexcept {
#ifdef FASTCORNER_WITH_AVX2
  static const StrictNms chosen =
      has_avx2(cpu_features())
          ? StrictNms{&avx2::keep_strict_steps, &avx2::mark_nonzero_steps}
          : StrictNms{nullptr, nullptr};
  return chosen;
#else
  return StrictNms{nullptr, nullptr};
#endif
}

// FASTCORNER_KERNEL, copied when the choice is made: the environment's storage may change
// or go later (setenv, putenv of a caller's buffer), and the choice reports what it was made
// from. A value longer than the copy is cut and ends in "...", so it names no kernel.
static const char* copy_of_kernel_variable() {
  static char copy[64];
  const char* value = std::getenv("FASTCORNER_KERNEL");
  if (value == nullptr) return nullptr;
  std::size_t n = 0;
  while (n + 1 < sizeof copy && value[n] != '\0') copy[n] = value[n], ++n;
  copy[n] = '\0';
  if (value[n] != '\0') std::memcpy(copy + n - 3, "...", 3);
  return copy;
}

const AutoChoice& auto_choice() noexcept {
  static const AutoChoice choice =  // C++11 magic static: once, thread-safe
      choose_kernel(cpu_features(), copy_of_kernel_variable());
  return choice;
}

}  // namespace detail
}  // namespace fastcorner
