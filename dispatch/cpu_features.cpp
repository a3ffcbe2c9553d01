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
  CpuFeatures f;
  unsigned int eax, ebx, ecx, edx;
  if (!__get_cpuid(0, &eax, &ebx, &ecx, &edx)) return f;
  f.amd = ebx == 0x68747541 && edx == 0x69746e65 && ecx == 0x444d4163;  // "Auth" "enti" "cAMD"
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return f;
  f.sse2 = (edx >> 26) & 1;
  f.ssse3 = (ecx >> 9) & 1;
  f.sse41 = (ecx >> 19) & 1;
  f.sse42 = (ecx >> 20) & 1;
  f.popcnt = (ecx >> 23) & 1;
  const bool osxsave = (ecx >> 27) & 1;
  const bool avx = (ecx >> 28) & 1;
  unsigned long long xcr0 = 0;
  if (osxsave) xcr0 = read_xcr0();
  const bool os_ymm = (xcr0 & 0x6) == 0x6;            // SSE and AVX state
  const bool os_zmm = os_ymm && (xcr0 & 0xe0) == 0xe0;  // opmask, ZMM_Hi256, Hi16_ZMM
  if (!__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) return f;
  f.avx2 = avx && os_ymm && ((ebx >> 5) & 1);
  const bool avx512f = (ebx >> 16) & 1;
  const bool avx512bw = (ebx >> 30) & 1;
  f.avx512bw = f.avx2 && os_zmm && avx512f && avx512bw;
  f.avx512vbmi = f.avx512bw && ((ecx >> 1) & 1);
  f.avx512vbmi2 = f.avx512bw && ((ecx >> 6) & 1);
  f.avx512cd = f.avx512bw && ((ebx >> 28) & 1);
  f.avx512dq = f.avx512bw && ((ebx >> 17) & 1);
  f.avx512vl = f.avx512bw && ((ebx >> 31) & 1);
  return f;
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

const CpuFeatures& cpu_features() noexcept {
  static const CpuFeatures features = detect();
  return features;
}

}  // namespace detail
}  // namespace fastcorner
