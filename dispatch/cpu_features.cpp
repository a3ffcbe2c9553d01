// CPU feature detection: CPUID plus the OS's XSAVE state on x86, HWCAP on ARM.
//
// CPUID alone is not enough for AVX: the OS must have enabled saving of the wider
// registers (CPUID.1:ECX.OSXSAVE, then XCR0 read with xgetbv). Without that the first
// ymm instruction faults even though CPUID advertises AVX2.
#include "cpu_features.hpp"

#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64)
#define FASTCORNER_X86 1
#include <cpuid.h>
#endif
#if defined(__arm__) && defined(__linux__)
#include <sys/auxv.h>
#include <asm/hwcap.h>
#endif

namespace fastcorner {
namespace detail {
namespace {

#if FASTCORNER_X86
unsigned long long read_xcr0() {
  unsigned int eax = 0, edx = 0;
  // xgetbv with ecx = 0, as raw bytes so no -mxsave is needed on this file.
  __asm__ volatile(".byte 0x0f, 0x01, 0xd0" : "=a"(eax), "=d"(edx) : "c"(0));
  return (static_cast<unsigned long long>(edx) << 32) | eax;
}

CpuFeatures detect() {
  CpuidFacts facts;
  unsigned int eax, ebx, ecx, edx;
  if (!__get_cpuid(0, &eax, &ebx, &ecx, &edx)) return CpuFeatures();
  facts.max_leaf = eax;
  facts.vendor_ebx = ebx;
  facts.vendor_edx = edx;
  facts.vendor_ecx = ecx;
  if (facts.max_leaf >= 1 && __get_cpuid(1, &eax, &ebx, &ecx, &edx)) {
    facts.leaf1_ecx = ecx;
    facts.leaf1_edx = edx;
    if ((ecx >> 27) & 1) facts.xcr0 = read_xcr0();  // OSXSAVE: xgetbv is allowed
  }
  if (facts.max_leaf >= 7 && __get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) {
    facts.leaf7_ebx = ebx;
    facts.leaf7_ecx = ecx;
  }
  return decode_cpuid(facts);
}
#elif defined(__aarch64__)
CpuFeatures detect() {
  CpuFeatures f;
  f.neon = true;  // Advanced SIMD is mandatory in AArch64
  return f;
}
#elif defined(__arm__) && defined(__linux__)
CpuFeatures detect() {
  CpuFeatures f;
  f.neon = (getauxval(AT_HWCAP) & HWCAP_NEON) != 0;
  return f;
}
#else
CpuFeatures detect() { return CpuFeatures(); }
#endif

}  // namespace

CpuFeatures decode_cpuid(const CpuidFacts& facts) noexcept {
  CpuFeatures f;
  f.amd = facts.vendor_ebx == 0x68747541 && facts.vendor_edx == 0x69746e65 &&
          facts.vendor_ecx == 0x444d4163;  // "Auth" "enti" "cAMD"
  if (facts.max_leaf < 1) return f;
  const unsigned ecx1 = facts.leaf1_ecx, edx1 = facts.leaf1_edx;
  f.sse2 = (edx1 >> 26) & 1;
  f.sse3 = ecx1 & 1;
  f.ssse3 = (ecx1 >> 9) & 1;
  f.sse41 = (ecx1 >> 19) & 1;
  f.sse42 = (ecx1 >> 20) & 1;
  f.popcnt = (ecx1 >> 23) & 1;
  const bool osxsave = (ecx1 >> 27) & 1;
  const bool avx = (ecx1 >> 28) & 1;
  const unsigned long long xcr0 = osxsave ? facts.xcr0 : 0;
  const bool os_ymm = (xcr0 & 0x6) == 0x6;            // SSE and AVX state
  const bool os_zmm = os_ymm && (xcr0 & 0xe0) == 0xe0;  // opmask, ZMM_Hi256, Hi16_ZMM
  if (facts.max_leaf < 7) return f;
  const unsigned ebx7 = facts.leaf7_ebx, ecx7 = facts.leaf7_ecx;
  f.avx2 = avx && os_ymm && ((ebx7 >> 5) & 1);
  const bool avx512f = (ebx7 >> 16) & 1;
  const bool avx512bw = (ebx7 >> 30) & 1;
  f.avx512bw = f.avx2 && os_zmm && avx512f && avx512bw;
  f.avx512vbmi = f.avx512bw && ((ecx7 >> 1) & 1);
  f.avx512vbmi2 = f.avx512bw && ((ecx7 >> 6) & 1);
  f.avx512cd = f.avx512bw && ((ebx7 >> 28) & 1);
  f.avx512dq = f.avx512bw && ((ebx7 >> 17) & 1);
  f.avx512vl = f.avx512bw && ((ebx7 >> 31) & 1);
  return f;
}

const CpuFeatures& cpu_features() noexcept {
  static const CpuFeatures features = detect();
  return features;
}

}  // namespace detail
}  // namespace fastcorner
