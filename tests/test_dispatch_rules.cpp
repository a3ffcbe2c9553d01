// The dispatcher's rules on CPUs and operating systems this machine is not (issue 3):
//  - decode_cpuid: CPUID bits count only with the OS's XSAVE state (AVX2 needs XCR0's SSE and
//    AVX bits, AVX-512 its opmask and ZMM bits too, and XCR0 counts only with OSXSAVE);
//  - choose_kernel: the kernel "auto" takes for a CPU, and what FASTCORNER_KERNEL does when
//    it names a kernel that CPU cannot run;
//  - resolve_kernel: Options::kernel naming such a kernel is kernel_unavailable.
// The test on this machine's own CPU is test_forcing (KernelInfo, ForcedByEnvironment); here
// the CPUs are written down as the CPUID registers and XCR0 they report, so every rule runs
// on any host, the ARM builds under qemu included.
#include <gtest/gtest.h>

#include <cstring>
#include <initializer_list>
#include <string>
#include <utility>

#include "dispatch/cpu_features.hpp"
#include "dispatch/registry.hpp"
#include "src/core/validate.hpp"

namespace {

using fastcorner::detail::AutoChoice;
using fastcorner::detail::CpuFeatures;
using fastcorner::detail::CpuidFacts;
using fastcorner::detail::KernelEntry;
using fastcorner::detail::choose_kernel;
using fastcorner::detail::concrete_kernel;
using fastcorner::detail::decode_cpuid;
using fastcorner::detail::find_kernel;

// CPUID bits (Intel SDM vol. 2A, CPUID; AMD's are the same for these)
constexpr unsigned kSse2 = 1u << 26;                                   // leaf 1 EDX
constexpr unsigned kSse3 = 1u << 0, kSsse3 = 1u << 9, kSse41 = 1u << 19, kSse42 = 1u << 20,  // leaf 1 ECX
    kPopcnt = 1u << 23, kOsxsave = 1u << 27, kAvx = 1u << 28;
constexpr unsigned kAvx2 = 1u << 5, kAvx512f = 1u << 16, kAvx512dq = 1u << 17,  // leaf 7 EBX
    kAvx512cd = 1u << 28, kAvx512bw = 1u << 30, kAvx512vl = 1u << 31;
constexpr unsigned kVbmi = 1u << 1, kVbmi2 = 1u << 6;  // leaf 7 ECX
// XCR0: x87, SSE, AVX; then opmask, ZMM_Hi256, Hi16_ZMM
constexpr unsigned long long kXcr0Ymm = 0x7, kXcr0Zmm = 0xe7;

// f with the vendor string of CPUID.0 (EBX, EDX, ECX)
CpuidFacts with_vendor(CpuidFacts f, unsigned ebx, unsigned edx, unsigned ecx) {
  f.vendor_ebx = ebx;
  f.vendor_edx = edx;
  f.vendor_ecx = ecx;
  return f;
}
CpuidFacts intel() { return with_vendor(CpuidFacts(), 0x756e6547, 0x49656e69, 0x6c65746e); }  // "GenuineIntel"
// The first x86-64 CPUs: SSE2 and nothing the kernels need beyond it, no leaf 7.
CpuidFacts baseline_x86_64() {
  CpuidFacts f = intel();
  f.max_leaf = 5;
  f.leaf1_edx = kSse2;
  return f;
}
// Haswell: AVX2, no AVX-512; an OS that saves YMM state.
CpuidFacts haswell() {
  CpuidFacts f = intel();
  f.max_leaf = 13;
  f.leaf1_edx = kSse2;
  f.leaf1_ecx = kSse3 | kSsse3 | kSse41 | kSse42 | kPopcnt | kOsxsave | kAvx;
  f.leaf7_ebx = kAvx2;
  f.xcr0 = kXcr0Ymm;
  return f;
}
// Skylake-SP: AVX-512 F, CD, DQ, BW, VL, no VBMI.
CpuidFacts skylake_x() {
  CpuidFacts f = haswell();
  f.leaf7_ebx |= kAvx512f | kAvx512cd | kAvx512dq | kAvx512bw | kAvx512vl;
  f.xcr0 = kXcr0Zmm;
  return f;
}
// Ice Lake and later Intel cores: VBMI and VBMI2 too.
CpuidFacts ice_lake() {
  CpuidFacts f = skylake_x();
  f.leaf7_ecx = kVbmi | kVbmi2;
  return f;
}
// The same CPU with AMD's vendor string.
CpuidFacts as_amd(const CpuidFacts& f) {
  return with_vendor(f, 0x68747541, 0x69746e65, 0x444d4163);  // "AuthenticAMD"
}
// Zen 3: AVX2 only. Zen 4 and 5: the AVX-512 of Ice Lake.
CpuidFacts zen3() { return as_amd(haswell()); }
CpuidFacts zen4() { return as_amd(ice_lake()); }

TEST(DecodeCpuid, NoLeavesNoFeatures) {
  const CpuFeatures f = decode_cpuid(CpuidFacts());
  EXPECT_FALSE(f.sse2);
  EXPECT_FALSE(f.avx2);
  EXPECT_FALSE(f.amd);
  // registers beyond the highest leaf are not CPUID's answer, whatever they hold
  CpuidFacts only_leaf0 = haswell();
  only_leaf0.max_leaf = 0;
  const CpuFeatures g = decode_cpuid(only_leaf0);
  EXPECT_FALSE(g.sse2 || g.avx2 || g.popcnt);
}

TEST(DecodeCpuid, TheVendorStringDecidesAmd) {
  EXPECT_TRUE(decode_cpuid(zen3()).amd);
  EXPECT_FALSE(decode_cpuid(haswell()).amd);
  CpuidFacts almost = zen3();
  almost.vendor_ecx ^= 1u << 24;  // "cAMD" -> "cAME"
  EXPECT_FALSE(decode_cpuid(almost).amd);
}

TEST(DecodeCpuid, BaselineHasSse2Only) {
  const CpuFeatures f = decode_cpuid(baseline_x86_64());
  EXPECT_TRUE(f.sse2);
  EXPECT_FALSE(f.ssse3 || f.sse41 || f.sse42 || f.popcnt || f.avx2 || f.avx512bw);
}

TEST(DecodeCpuid, HaswellHasAvx2AndNoAvx512) {
  const CpuFeatures f = decode_cpuid(haswell());
  EXPECT_TRUE(f.sse2 && f.ssse3 && f.sse41 && f.sse42 && f.popcnt && f.avx2);
  EXPECT_FALSE(f.avx512bw || f.avx512vbmi || f.avx512vbmi2 || f.avx512cd || f.avx512dq ||
               f.avx512vl);
}

TEST(DecodeCpuid, Avx2NeedsTheOsToSaveYmmState) {
  CpuidFacts no_ymm = haswell();
  no_ymm.xcr0 = 0x3;  // x87 and SSE only
  EXPECT_FALSE(decode_cpuid(no_ymm).avx2);
  EXPECT_TRUE(decode_cpuid(no_ymm).sse42);  // the SSE kernels still run
  CpuidFacts no_sse_state = haswell();
  no_sse_state.xcr0 = 0x5;  // x87 and AVX without SSE: not a valid OS setting, and no AVX
  EXPECT_FALSE(decode_cpuid(no_sse_state).avx2);
}

TEST(DecodeCpuid, Xcr0CountsOnlyWithOsxsave) {
  CpuidFacts no_osxsave = skylake_x();
  no_osxsave.leaf1_ecx &= ~kOsxsave;  // xgetbv not enabled: XCR0 was not read
  const CpuFeatures f = decode_cpuid(no_osxsave);
  EXPECT_FALSE(f.avx2);
  EXPECT_FALSE(f.avx512bw);
  EXPECT_TRUE(f.sse2);
}

TEST(DecodeCpuid, Avx2NeedsTheAvxBitToo) {
  CpuidFacts no_avx = haswell();
  no_avx.leaf1_ecx &= ~kAvx;
  EXPECT_FALSE(decode_cpuid(no_avx).avx2);
}

TEST(DecodeCpuid, Avx512NeedsTheOsToSaveOpmaskAndZmmState) {
  EXPECT_TRUE(decode_cpuid(skylake_x()).avx512bw);
  for (unsigned long long missing : {0x20ull, 0x40ull, 0x80ull}) {
    CpuidFacts partial = skylake_x();
    partial.xcr0 &= ~missing;
    SCOPED_TRACE(missing);
    const CpuFeatures f = decode_cpuid(partial);
    EXPECT_FALSE(f.avx512bw || f.avx512cd || f.avx512dq || f.avx512vl);
    EXPECT_TRUE(f.avx2);
  }
}

TEST(DecodeCpuid, Avx512NeedsFoundationAndByteWords) {
  for (unsigned missing : {kAvx512f, kAvx512bw}) {
    CpuidFacts partial = ice_lake();
    partial.leaf7_ebx &= ~missing;
    const CpuFeatures f = decode_cpuid(partial);
    EXPECT_FALSE(f.avx512bw || f.avx512vbmi || f.avx512vbmi2);
    EXPECT_TRUE(f.avx2);
  }
}

TEST(DecodeCpuid, VbmiOnIceLakeNotOnSkylake) {
  const CpuFeatures sky = decode_cpuid(skylake_x()), ice = decode_cpuid(ice_lake());
  EXPECT_TRUE(sky.avx512bw && sky.avx512cd && sky.avx512dq && sky.avx512vl);
  EXPECT_FALSE(sky.avx512vbmi || sky.avx512vbmi2);
  EXPECT_TRUE(ice.avx512vbmi && ice.avx512vbmi2);
}

TEST(DecodeCpuid, NoLeaf7NoAvx2) {
  CpuidFacts old = haswell();
  old.max_leaf = 6;  // the leaf-7 registers are not CPUID's answer then
  EXPECT_FALSE(decode_cpuid(old).avx2);
  EXPECT_TRUE(decode_cpuid(old).sse42);
}

bool compiled(const char* name) {
  const KernelEntry* k = find_kernel(name);
  return k != nullptr && k->classify != nullptr;
}
// The first of `names` compiled into this build (scalar always is).
std::string first_compiled(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (compiled(name)) return name;
  return "(none)";
}

// What auto takes: the priority list's first kernel the CPU runs, with avx512 first on AMD
// CPUs that have it (dispatch/registry.cpp). Each list is that order, written out, of the
// kernels the CPU runs, so that builds that leave kernels out are checked too.
TEST(ChooseKernel, AutoOnEachCpu) {
  struct Case {
    const char* cpu;
    CpuidFacts facts;
    std::string expected;
  };
  const Case cases[] = {
      {"no features", CpuidFacts(), first_compiled({"scalar"})},
      {"x86-64 baseline", baseline_x86_64(), first_compiled({"sse2", "xsimd-sse2", "scalar"})},
      {"Haswell", haswell(),
       first_compiled({"avx2", "xsimd-avx2", "hwy-avx2", "sse2", "xsimd-sse2", "hwy-sse4",
                       "scalar"})},
      {"Haswell, OS without YMM state", [] { CpuidFacts f = haswell(); f.xcr0 = 0x3; return f; }(),
       first_compiled({"sse2", "xsimd-sse2", "hwy-sse4", "scalar"})},
      {"Skylake-X", skylake_x(),
       first_compiled({"avx2", "avx512", "xsimd-avx2", "hwy-avx2", "xsimd-avx512", "hwy-avx3",
                       "sse2", "xsimd-sse2", "hwy-sse4", "scalar"})},
      {"Ice Lake", ice_lake(),
       first_compiled({"avx512-vbmi2", "avx2", "avx512", "xsimd-avx2", "hwy-avx2",
                       "xsimd-avx512", "hwy-avx3", "sse2", "xsimd-sse2", "hwy-sse4", "scalar"})},
      {"Zen 3", zen3(),
       first_compiled({"avx2", "xsimd-avx2", "hwy-avx2", "sse2", "xsimd-sse2", "hwy-sse4",
                       "scalar"})},
      {"Zen 4", zen4(),
       first_compiled({"avx512", "avx512-vbmi2", "avx2", "xsimd-avx2", "hwy-avx2",
                       "xsimd-avx512", "hwy-avx3", "sse2", "xsimd-sse2", "hwy-sse4", "scalar"})},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.cpu);
    const AutoChoice choice = choose_kernel(decode_cpuid(c.facts), nullptr);
    ASSERT_NE(choice.kernel, nullptr);
    EXPECT_EQ(choice.kernel->name, c.expected);
    EXPECT_STREQ(choice.requested, "");
    EXPECT_STREQ(choice.fallback_reason, "");
    // the AMD rule is named only where it chose
    const bool amd_rule = std::strstr(choice.basis, "AMD") != nullptr;
    EXPECT_EQ(amd_rule, std::string(c.cpu) == "Zen 4" && compiled("avx512"));
  }
}

TEST(ChooseKernel, ArmWithNeon) {
  CpuFeatures neon;
  neon.neon = true;
  EXPECT_EQ(choose_kernel(neon, nullptr).kernel->name,
            first_compiled({"neon", "xsimd-neon", "hwy-neon", "scalar"}));
  EXPECT_STREQ(choose_kernel(CpuFeatures(), nullptr).kernel->name, "scalar");
}

// FASTCORNER_KERNEL naming a kernel the CPU cannot run: the best kernel it can, and why.
TEST(ChooseKernel, ForcingAKernelTheCpuCannotRunFallsBack) {
  const CpuFeatures hsw = decode_cpuid(haswell());
  const std::string best = choose_kernel(hsw, nullptr).kernel->name;
  for (const char* name : {"avx512", "avx512-vbmi2", "xsimd-avx512", "hwy-avx3", "neon"}) {
    SCOPED_TRACE(name);
    const AutoChoice c = choose_kernel(hsw, name);
    EXPECT_EQ(c.kernel->name, best);
    EXPECT_STREQ(c.requested, name);
    EXPECT_STREQ(c.fallback_reason,
                 compiled(name) ? "FASTCORNER_KERNEL names a kernel this CPU cannot run; "
                                  "using the best supported one"
                                : "FASTCORNER_KERNEL names a kernel not compiled into this "
                                  "build; using the best supported one");
    EXPECT_EQ(std::strstr(c.basis, "forced"), nullptr);
  }
  // and on the baseline CPU, AVX2 is out of reach as well
  const CpuFeatures base = decode_cpuid(baseline_x86_64());
  const AutoChoice c = choose_kernel(base, "avx2");
  EXPECT_EQ(c.kernel->name, first_compiled({"sse2", "xsimd-sse2", "scalar"}));
  EXPECT_STRNE(c.fallback_reason, "");
}

// The Highway target "hwy" runs on Haswell: the first of AVX2 and SSE4 compiled in.
const char* best_hwy_on_haswell() {
  return compiled("hwy-avx2") ? "hwy-avx2" : compiled("hwy-sse4") ? "hwy-sse4" : nullptr;
}

TEST(ChooseKernel, ForcingAKernelTheCpuRunsIsHonoured) {
  const CpuFeatures hsw = decode_cpuid(haswell());
  const bool hwy_x86 = compiled("hwy-avx3") || compiled("hwy-avx2") || compiled("hwy-sse4");
  for (const char* name : {"avx2", "sse2", "hwy-sse4", "hwy", "scalar", "reference", "tree"}) {
    if (!compiled(name) || (std::strcmp(name, "hwy") == 0 && !hwy_x86)) continue;
    SCOPED_TRACE(name);
    const AutoChoice c = choose_kernel(hsw, name);
    EXPECT_STREQ(c.kernel->name, name == std::string("hwy") ? best_hwy_on_haswell() : name);
    EXPECT_STREQ(c.fallback_reason, "");
    EXPECT_STREQ(c.basis, "forced by FASTCORNER_KERNEL");
  }
}

// "hwy" stands for the best Highway target the CPU runs: forced, that target's entry runs
// and is reported (it was reported as "hwy", with the AVX2 NMS beside hwy-avx3's 64-pixel
// steps: a review session, twenty-eighth session); every other entry stands for itself.
TEST(ChooseKernel, HwyRunsAsTheTargetItStandsFor) {
  const KernelEntry* hwy = find_kernel("hwy");
  ASSERT_NE(hwy, nullptr);
  const std::pair<CpuidFacts, const char*> cpus[] = {
      {haswell(), best_hwy_on_haswell()},
      {skylake_x(), compiled("hwy-avx3") ? "hwy-avx3" : best_hwy_on_haswell()},
  };
  for (const auto& cpu : cpus) {
    if (cpu.second == nullptr) continue;  // no x86 Highway target compiled in
    const KernelEntry* ran = concrete_kernel(hwy, decode_cpuid(cpu.first));
    EXPECT_STREQ(ran->name, cpu.second);
    EXPECT_EQ(find_kernel(cpu.second), ran);
  }
  EXPECT_EQ(concrete_kernel(find_kernel("avx2"), decode_cpuid(skylake_x())), find_kernel("avx2"));
}

TEST(ChooseKernel, UnsetEmptyAutoAndBogusNames) {
  const CpuFeatures hsw = decode_cpuid(haswell());
  const std::string best = choose_kernel(hsw, nullptr).kernel->name;
  for (const char* env : {"", "auto"}) {
    const AutoChoice c = choose_kernel(hsw, env);
    EXPECT_EQ(c.kernel->name, best);
    EXPECT_STREQ(c.requested, env);
    EXPECT_STREQ(c.fallback_reason, "");
  }
  const AutoChoice bogus = choose_kernel(hsw, "avx3000");
  EXPECT_EQ(bogus.kernel->name, best);
  EXPECT_STREQ(bogus.fallback_reason,
               "FASTCORNER_KERNEL names no kernel; using the best supported one");
}

// "hwy" is Highway's best target the CPU runs: supported wherever one of them is.
TEST(KernelSupport, HwyFollowsItsTargets) {
  const KernelEntry* hwy = find_kernel("hwy");
  ASSERT_NE(hwy, nullptr);
  const bool any_x86_target = compiled("hwy-avx3") || compiled("hwy-avx2") || compiled("hwy-sse4");
  EXPECT_EQ(hwy->supported(decode_cpuid(haswell())), any_x86_target);
  EXPECT_EQ(hwy->supported(decode_cpuid(baseline_x86_64())), false);  // no SSE4.2
  CpuFeatures neon;
  neon.neon = true;
  EXPECT_EQ(hwy->supported(neon), compiled("hwy-neon"));
}

// Each kernel's needs, as its build flags state them (src/*/CMakeLists.txt).
TEST(KernelSupport, EachKernelOnEachCpu) {
  struct Case {
    const char* kernel;
    bool haswell, skylake_x, ice_lake;
  };
  const Case cases[] = {
      {"sse2", true, true, true},          {"hwy-sse4", true, true, true},
      {"avx2", true, true, true},          {"avx512", false, true, true},
      {"xsimd-avx512", false, true, true}, {"hwy-avx3", false, true, true},
      {"avx512-vbmi2", false, false, true}, {"neon", false, false, false},
      {"scalar", true, true, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.kernel);
    const KernelEntry* k = find_kernel(c.kernel);
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->supported(decode_cpuid(haswell())), c.haswell);
    EXPECT_EQ(k->supported(decode_cpuid(skylake_x())), c.skylake_x);
    EXPECT_EQ(k->supported(decode_cpuid(ice_lake())), c.ice_lake);
  }
  // xsimd's AVX-512 build needs CD and DQ, Highway's AVX3 DQ and VL, the VBMI2 kernel POPCNT
  CpuidFacts no_cd = skylake_x();
  no_cd.leaf7_ebx &= ~kAvx512cd;
  EXPECT_FALSE(find_kernel("xsimd-avx512")->supported(decode_cpuid(no_cd)));
  EXPECT_TRUE(find_kernel("hwy-avx3")->supported(decode_cpuid(no_cd)));
  CpuidFacts no_vl = skylake_x();
  no_vl.leaf7_ebx &= ~kAvx512vl;
  EXPECT_FALSE(find_kernel("hwy-avx3")->supported(decode_cpuid(no_vl)));
  EXPECT_TRUE(find_kernel("xsimd-avx512")->supported(decode_cpuid(no_vl)));
  // -msse4.2 also enables SSE3, SSSE3 and POPCNT, and -mavx2 and -mavx512* all of -msse4.2
  // (GCC 12), so every kernel built with them needs them: hwy-sse4 was "supported" without
  // SSSE3, whose pshufb its code holds (a review session; a VM may hide such bits).
  for (const unsigned bit : {kSse3, kSsse3, kSse41, kSse42, kPopcnt}) {
    SCOPED_TRACE(bit);
    CpuidFacts missing = ice_lake();
    missing.leaf1_ecx &= ~bit;
    for (const char* name : {"hwy-sse4", "avx2", "xsimd-avx2", "hwy-avx2", "avx512", "avx512-vbmi2",
                             "xsimd-avx512", "hwy-avx3"})
      EXPECT_FALSE(find_kernel(name)->supported(decode_cpuid(missing))) << name;
    EXPECT_TRUE(find_kernel("sse2")->supported(decode_cpuid(missing)));
  }
}

// Options::kernel naming a kernel the CPU cannot run: kernel_unavailable, with the reason.
TEST(ResolveKernel, PerCallOnACpuThatCannotRunIt) {
  using fastcorner::Status;
  using fastcorner::detail::Check;
  using fastcorner::detail::resolve_kernel;
  const CpuFeatures hsw = decode_cpuid(haswell());
  Check error{Status::ok, ""};
  if (compiled("avx512")) {
    EXPECT_EQ(resolve_kernel("avx512", hsw, error), nullptr);
    EXPECT_EQ(error.status, Status::kernel_unavailable);
    EXPECT_STREQ(error.message, "this CPU cannot run this kernel");
  }
  if (compiled("avx2")) {
    error = Check{Status::ok, ""};
    const KernelEntry* k = resolve_kernel("avx2", hsw, error);
    ASSERT_NE(k, nullptr);
    EXPECT_STREQ(k->name, "avx2");
    EXPECT_EQ(error.status, Status::ok);
    error = Check{Status::ok, ""};
    EXPECT_EQ(resolve_kernel("avx2", decode_cpuid(baseline_x86_64()), error), nullptr);
    EXPECT_EQ(error.status, Status::kernel_unavailable);
  }
  error = Check{Status::ok, ""};
  const KernelEntry* scalar = resolve_kernel("scalar", CpuFeatures(), error);
  ASSERT_NE(scalar, nullptr);
  EXPECT_STREQ(scalar->name, "scalar");
  error = Check{Status::ok, ""};
  EXPECT_EQ(resolve_kernel("avx3000", hsw, error), nullptr);
  EXPECT_EQ(error.status, Status::unknown_kernel);
}

}  // namespace
