// Kernel forcing, both ways (docs/STYLE.md; issue 3):
//  - FASTCORNER_KERNEL, read once per process: ctest runs ForcedByEnvironment once per
//    kernel name (and for a bogus name, "auto" and empty) with the variable set
//    (tests/contract.cmake). A usable kernel must be the one that runs (dispatch_info(),
//    kernel_info().active and Result::kernel all say so); anything else falls back to the
//    best auto-eligible kernel and dispatch_info() says why. Never an abort, never a print.
//  - Options::kernel per call: a usable kernel runs; unusable ones give kernel_unavailable,
//    unknown names unknown_kernel, whatever FASTCORNER_KERNEL says.
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include "dispatch/cpu_features.hpp"
#include "dispatch/kernels.hpp"
#include "dispatch/registry.hpp"
#include "spec/spec_support.hpp"

namespace {

using namespace spec;
using fastcorner::detail::KernelEntry;

// What auto must pick when nothing (usable) is forced: on an AMD CPU avx512 when it is
// usable (the Zen 5 measurement, dispatch/registry.cpp), else the first usable auto-eligible
// entry.
const KernelEntry* best_auto_kernel() {
  const KernelEntry* avx512 = fastcorner::detail::find_kernel("avx512");
  if (fastcorner::detail::cpu_features().amd && avx512 != nullptr && fastcorner::detail::usable(*avx512))
    return avx512;
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const KernelEntry& k = fastcorner::detail::registry_entry(i);
    if (k.auto_eligible && fastcorner::detail::usable(k)) return &k;
  }
  return nullptr;
}

Canvas noise_image() {
  Canvas img(67, 45, 0);
  unsigned s = 77;
  for (auto& px : img.pixels) px = static_cast<std::uint8_t>((s = s * 1103515245u + 12345u) >> 24);
  return img;
}

TEST(ForcedByEnvironment, UsableKernelRunsOthersFallBackWithAReason) {
  const char* env = std::getenv("FASTCORNER_KERNEL");
  std::string requested = env ? env : "";
  // The choice, and the first frame after it, print nothing whatever the variable says (a
  // print planted in the fallback passed every test: a review session).
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const fastcorner::DispatchInfo d = fastcorner::dispatch_info();
  {
    const Canvas img = noise_image();
    fastcorner::Detector first;
    std::vector<Keypoint> corners;
    EXPECT_TRUE(first.detect(img.view(), Options{}, corners).ok());
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_NE(d.active_kernel, nullptr);
  ASSERT_NE(d.requested, nullptr);
  ASSERT_NE(d.fallback_reason, nullptr);
  // The dispatcher keeps a copy of at most 63 bytes; a longer value is cut and ends in "..."
  if (requested.size() > 63) requested = requested.substr(0, 60) + "...";
  EXPECT_EQ(requested, d.requested);

  const KernelEntry* named = requested.empty() || requested == "auto"
                                 ? nullptr
                                 : fastcorner::detail::find_kernel(requested.c_str());
  const bool honoured = named != nullptr && fastcorner::detail::usable(*named);
  // "hwy" runs, and is reported as, the Highway target it stands for
  const char* expected =
      honoured ? fastcorner::detail::concrete_kernel(named, fastcorner::detail::cpu_features())->name
               : best_auto_kernel()->name;
  EXPECT_STREQ(d.active_kernel, expected) << "FASTCORNER_KERNEL='" << requested << "'";
  // The basis names the rule that chose: the variable, the AMD rule, or the list's order.
  ASSERT_NE(d.basis, nullptr);
  const std::string basis = d.basis;
  const bool amd_rule = !honoured && std::string(expected) == "avx512" &&
                        fastcorner::detail::cpu_features().amd;
  const char* rule = honoured ? "FASTCORNER_KERNEL" : amd_rule ? "AMD CPU" : "priority list";
  EXPECT_NE(basis.find(rule), std::string::npos) << basis;
  if (honoured || requested.empty() || requested == "auto") {
    EXPECT_STREQ(d.fallback_reason, "");
  } else {
    // The reason names the cause: no such kernel, not compiled in, or not supported here.
    const std::string reason = d.fallback_reason;
    EXPECT_FALSE(reason.empty()) << "fallback from '" << requested << "' without a reason";
    const char* cause = named == nullptr ? "no kernel"
                        : named->classify == nullptr ? "not compiled"
                                                     : "cannot run";
    EXPECT_NE(reason.find(cause), std::string::npos) << reason;
  }

  // kernel_info() marks exactly the running kernel active...
  int active = 0;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    if (!k.active) continue;
    ++active;
    EXPECT_STREQ(k.name, expected);
    EXPECT_TRUE(k.compiled && k.supported);
  }
  EXPECT_EQ(active, 1);

  // ...and auto detection runs it, with the reference's output.
  const Canvas img = noise_image();
  fastcorner::Detector detector;
  std::vector<Keypoint> got, want;
  Options o;
  o.threshold = 10;
  for (const char* name : {static_cast<const char*>(nullptr), "auto"}) {
    o.kernel = name;
    const Result r = detector.detect(img.view(), o, got);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    EXPECT_STREQ(r.kernel, expected);
  }
  o.kernel = "reference";
  ASSERT_TRUE(detector.detect(img.view(), o, want).ok());
  EXPECT_TRUE(same(got, want));
  ASSERT_FALSE(want.empty());
}

TEST(PerCallForcing, EveryKernelByName) {
  const Canvas img = noise_image();
  fastcorner::Detector detector;
  std::vector<Keypoint> want;
  Options o;
  o.threshold = 10;
  o.kernel = "reference";
  ASSERT_TRUE(detector.detect(img.view(), o, want).ok());
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    SCOPED_TRACE(k.name);
    o.kernel = k.name;
    Keypoint out[4] = {{-7, -7, -7}, {-7, -7, -7}, {-7, -7, -7}, {-7, -7, -7}};
    const Result r = detector.detect(img.view(), o, out, 4);
    if (k.compiled && k.supported) {
      EXPECT_EQ(r.status, Status::truncated);  // far more than 4 corners
      // the forced kernel is the one that ran; "hwy" is reported as the target it ran (it was
      // reported as "hwy", and the frame took the AVX2 NMS beside hwy-avx3: a review session)
      if (std::strcmp(k.name, "hwy") == 0) {
        EXPECT_EQ(std::strncmp(r.kernel, "hwy-", 4), 0) << r.kernel;
        EXPECT_STREQ(r.kernel, fastcorner::detail::concrete_kernel(fastcorner::detail::find_kernel("hwy"),
                                                                   fastcorner::detail::cpu_features())
                                   ->name);
      } else {
        EXPECT_STREQ(r.kernel, k.name);
      }
      EXPECT_EQ(r.found, want.size());
    } else {
      EXPECT_EQ(r.status, Status::kernel_unavailable) << fastcorner::status_name(r.status);
      EXPECT_GT(std::strlen(r.message), 0u);
      EXPECT_EQ(out[0].x, -7);  // nothing written
    }
  }
  for (const char* bogus : {"bogus", "Avx2", "scalar2", "-"}) {
    o.kernel = bogus;
    EXPECT_EQ(detector.detect(img.view(), o, want).status, Status::unknown_kernel) << bogus;
  }
}

TEST(PerCallForcing, KernelNamesAreUniqueAndAutoIsNotOne) {
  std::vector<std::string> names = all_kernel_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_NE(names[i], "auto");
    EXPECT_FALSE(names[i].empty());
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]);
  }
  EXPECT_TRUE(kernel_usable("scalar"));
  EXPECT_TRUE(kernel_usable("reference"));
}

// "supported" is whether this CPU could run the kernel, compiled in or not, so that a
// build that leaves a kernel out still tells its user what the CPU would run (until the
// twenty-fifth session it said "no" for every kernel left out). Checked against the
// compiler's own CPU test where there is one; .ci/steps/08-minimal-build.sh runs this in a
// build without the 512-bit, xsimd and Highway kernels.
TEST(KernelInfo, SupportedIsTheCpusAnswerCompiledInOrNot) {
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    SCOPED_TRACE(k.name);
    EXPECT_EQ(k.supported, fastcorner::detail::supported_here(fastcorner::detail::registry_entry(i)));
    const std::string name = k.name;
    if (name == "scalar" || name == "reference" || name == "tree") EXPECT_TRUE(k.supported);
#if defined(__x86_64__) || defined(__i386__)
    if (name == "sse2" || name == "xsimd-sse2") EXPECT_EQ(k.supported, !!__builtin_cpu_supports("sse2"));
    if (name == "avx2" || name == "xsimd-avx2" || name == "hwy-avx2")
      EXPECT_EQ(k.supported, !!__builtin_cpu_supports("avx2"));
    if (name == "avx512")
      EXPECT_EQ(k.supported, __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw"));
    if (name == "avx512-vbmi2")
      EXPECT_EQ(k.supported, __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("avx512vbmi2") &&
                                 __builtin_cpu_supports("popcnt"));
    if (name == "xsimd-avx512")
      EXPECT_EQ(k.supported, __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
                                 __builtin_cpu_supports("avx512dq"));
    if (name == "hwy-avx3")
      EXPECT_EQ(k.supported, __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
                                 __builtin_cpu_supports("avx512vl"));
    if (name == "hwy-sse4")
      EXPECT_EQ(k.supported, __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2"));
    if (name == "neon" || name == "xsimd-neon" || name == "hwy-neon") EXPECT_FALSE(k.supported);
#endif
  }
}

// An index past the list gives an empty entry, not a crash (the C API's answer is
// FC_INVALID_ARGUMENT, tests/test_c_api.c).
TEST(KernelInfo, AnIndexPastTheListIsEmpty) {
  for (std::size_t past : {fastcorner::kernel_count(), fastcorner::kernel_count() + 1, ~std::size_t{0}}) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(past);
    EXPECT_STREQ(k.name, "");
    EXPECT_STREQ(k.description, "");
    EXPECT_FALSE(k.compiled || k.supported || k.active);
  }
}

#if defined(__x86_64__) || defined(__i386__)
// The AMD rule (avx512 first) rests on the CPUID vendor; the dispatch tests read the same
// flag, so it is checked here against the compiler's own reading.
TEST(CpuFeatures, TheVendorIsTheCompilersAnswer) {
  EXPECT_EQ(fastcorner::detail::cpu_features().amd, !!__builtin_cpu_is("amd"));
}
#endif

// The tests above know a kernel ran by its name in the result, which the detector takes from
// the registry entry it ran; and every kernel gives the same keypoints by design. So an entry
// that named one kernel and held another's code (a planted "avx2" entry with sse2's function
// passed every test: a review session) is seen only here, against a table of the kernels'
// own functions kept apart from dispatch/registry.cpp, by the same FASTCORNER_WITH_<kernel>
// the library is built with (tests/contract.cmake).
struct OwnCode {
  const char* name;
  fastcorner::detail::ClassifyBandFn classify;
};
const OwnCode kOwnCode[] = {
    {"reference", &fastcorner::reference::classify_band},
    {"scalar", &fastcorner::scalar::classify_band},
#ifdef FASTCORNER_WITH_TREE
    {"tree", &fastcorner::tree::classify_band},
#endif
#ifdef FASTCORNER_WITH_SSE2
    {"sse2", &fastcorner::sse2::classify_band},
#endif
#ifdef FASTCORNER_WITH_AVX2
    {"avx2", &fastcorner::avx2::classify_band},
#endif
#ifdef FASTCORNER_WITH_AVX512
    {"avx512", &fastcorner::avx512::classify_band},
#endif
#ifdef FASTCORNER_WITH_AVX512_VBMI2
    {"avx512-vbmi2", &fastcorner::avx512_vbmi2::classify_band},
#endif
#ifdef FASTCORNER_WITH_NEON
    {"neon", &fastcorner::neon::classify_band},
#endif
#ifdef FASTCORNER_WITH_XSIMD_SSE2
    {"xsimd-sse2", &fastcorner::xsimd_sse2::classify_band},
#endif
#ifdef FASTCORNER_WITH_XSIMD_AVX2
    {"xsimd-avx2", &fastcorner::xsimd_avx2::classify_band},
#endif
#ifdef FASTCORNER_WITH_XSIMD_AVX512
    {"xsimd-avx512", &fastcorner::xsimd_avx512::classify_band},
#endif
#ifdef FASTCORNER_WITH_XSIMD_NEON
    {"xsimd-neon", &fastcorner::xsimd_neon::classify_band},
#endif
#ifdef FASTCORNER_WITH_HWY_SSE4
    {"hwy-sse4", &fastcorner::hwy_sse4::classify_band},
#endif
#ifdef FASTCORNER_WITH_HWY_AVX2
    {"hwy-avx2", &fastcorner::hwy_avx2::classify_band},
#endif
#ifdef FASTCORNER_WITH_HWY_AVX3
    {"hwy-avx3", &fastcorner::hwy_avx3::classify_band},
#endif
#ifdef FASTCORNER_WITH_HWY_NEON
    {"hwy-neon", &fastcorner::hwy_neon::classify_band},
#endif
};

TEST(KernelEntries, EachNameRunsItsOwnCode) {
  using fastcorner::detail::KernelEntry;
  for (std::size_t i = 0; i < fastcorner::detail::registry_size(); ++i) {
    const KernelEntry& k = fastcorner::detail::registry_entry(i);
    SCOPED_TRACE(k.name);
    const OwnCode* own = nullptr;
    for (const OwnCode& c : kOwnCode) own = std::strcmp(c.name, k.name) == 0 ? &c : own;
    if (std::strcmp(k.name, "hwy") == 0) {
      // "hwy" runs the entry of the Highway target it stands for, which is checked here too
      EXPECT_EQ(own, nullptr);
      if (k.classify == nullptr || !fastcorner::detail::usable(k)) continue;
      const KernelEntry* target = fastcorner::detail::concrete_kernel(&k, fastcorner::detail::cpu_features());
      ASSERT_NE(target, nullptr);
      EXPECT_EQ(std::strncmp(target->name, "hwy-", 4), 0) << target->name;
      continue;
    }
    if (own == nullptr) {
      EXPECT_EQ(k.classify, nullptr) << "compiled in, but not in this test's table";
    } else {
      EXPECT_EQ(k.classify, own->classify) << "the entry holds another kernel's code";
    }
  }
  for (const OwnCode& c : kOwnCode)  // every kernel the build has is registered
    EXPECT_NE(fastcorner::detail::find_kernel(c.name), nullptr) << c.name;
}

#ifdef FASTCORNER_FORCING_NAMES
// tests/contract.cmake makes one forcing.<name> ctest entry per registry name it finds in
// dispatch/registry.cpp: make sure that scan missed no kernel.
TEST(ForcingEntries, EveryRegisteredKernelHasOne) {
  std::stringstream list(FASTCORNER_FORCING_NAMES);
  std::vector<std::string> scanned;
  for (std::string name; std::getline(list, name, ',');) scanned.push_back(name);
  for (const std::string& name : all_kernel_names()) {
    bool found = false;
    for (const std::string& s : scanned) found = found || s == name;
    EXPECT_TRUE(found) << name << " has no forcing." << name << " ctest entry";
  }
}
#endif

}  // namespace
