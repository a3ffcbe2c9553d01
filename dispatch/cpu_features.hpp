// What the CPU and the OS let this process run, read once.
#ifndef FASTCORNER_DISPATCH_CPU_FEATURES_HPP
#define FASTCORNER_DISPATCH_CPU_FEATURES_HPP

namespace fastcorner {
namespace detail {

struct CpuFeatures {
  bool sse2 = false;
  bool sse3 = false;
  bool ssse3 = false;
  bool sse41 = false;
  bool sse42 = false;
  bool avx2 = false;        // CPUID AVX2 and the OS saves YMM state
  bool avx512bw = false;    // CPUID AVX-512 F+BW and the OS saves opmask and ZMM state
  bool avx512vbmi = false;  // with avx512bw
  bool avx512vbmi2 = false; // with avx512bw: byte compress and expand
  bool popcnt = false;
  bool avx512cd = false;    // with avx512bw (the set xsimd and Highway build AVX-512 with)
  bool avx512dq = false;    // with avx512bw
  bool avx512vl = false;    // with avx512bw
  bool neon = false;        // aarch64: always; armv7: HWCAP_NEON
  bool amd = false;         // CPUID vendor "AuthenticAMD": decides the priority of the 512-bit kernels
};

// Detected on first call (thread-safe), then cached.
const CpuFeatures& cpu_features() noexcept;

// The raw x86 facts cpu_features() decodes: the CPUID registers it reads and XCR0. Plain
// data on every target, so that the decoding rules are tested on any host with the facts of
// CPUs and operating systems this machine is not (tests/test_dispatch_rules.cpp).
struct CpuidFacts {
  unsigned max_leaf = 0;                             // CPUID.0:EAX
  unsigned vendor_ebx = 0, vendor_edx = 0, vendor_ecx = 0;  // CPUID.0: "Auth" "enti" "cAMD"
  unsigned leaf1_ecx = 0, leaf1_edx = 0;             // CPUID.1
  unsigned leaf7_ebx = 0, leaf7_ecx = 0;             // CPUID.(EAX=7, ECX=0)
  unsigned long long xcr0 = 0;  // what xgetbv reads; ignored unless CPUID.1:ECX.OSXSAVE
};
CpuFeatures decode_cpuid(const CpuidFacts& facts) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
