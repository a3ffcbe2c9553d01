// port_throughput: how many of each instruction the x86 kernels are built from this CPU
// completes per cycle, measured. These are the facts behind docs/kernels-x86.md's account of
// what bounds each kernel (for example: whether 512-bit byte min/max issue on one port or
// two, which decides whether 64 lanes per step can beat two 32-lane AVX2 ports at all).
//
//   port_throughput        (x86-64 only; the AVX2 and AVX-512 rows are skipped, with the
//                           reason, on a CPU without AVX2 or AVX-512 BW/VBMI/VBMI2)
//
// A cycle is timed as one add of a chain of dependent 64-bit register adds (one cycle on
// every x86-64 core). Each instruction runs as eight independent streams (the destination is never a
// source, or eight destinations for the forms that merge into theirs), so its throughput,
// not its latency, is what is measured; loads read one 4 KB buffer that stays in L1. The
// best of five runs counts: a shared machine only ever makes a run slower.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace {

alignas(64) std::uint8_t buffer[4096];

constexpr long kIterations = 20000000;  // of eight instructions each

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Eight copies of one instruction: the body of most measurements.
#define EIGHT(x) x x x x x x x x
// A function timing `body` kIterations times (best of five runs), compiled for `isa` so that
// its asm may name the registers of that instruction set (the rest of the program is
// baseline x86-64, and calls these only on a CPU that has the instruction set).
#define MEASURE(function, isa, body, ...)                                                    \
  __attribute__((target(isa), noinline)) double function() {                               \
    double best = 1e30;                                                                     \
    for (int run = 0; run < 5; ++run) {                                                     \
      long n = kIterations;                                                                 \
      const std::uint8_t* p = buffer;                                                       \
      const double start = now();                                                           \
      __asm__ volatile("1:\n" body "dec %0\n jnz 1b" : "+r"(n) : "r"(p) : __VA_ARGS__);   \
      best = std::min(best, now() - start);                                                 \
    }                                                                                       \
    return best;                                                                            \
  }

#define AVX2 "avx2"
#define AVX512 "avx512f,avx512bw,avx512vbmi,avx512vbmi2"

// (register operands: Golden Cove and later fold chains of adds of an immediate at rename)
MEASURE(add_chain, "arch=x86-64", "mov $1, %%rdx\n" EIGHT("add %%rdx, %%rax\n"), "rax", "rdx", "cc")
MEASURE(max_ymm, AVX2, EIGHT("vpmaxub %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(subs_ymm, AVX2, EIGHT("vpsubusb %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(alignr_ymm, AVX2, EIGHT("vpalignr $3, %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(perm2i128_ymm, AVX2, EIGHT("vperm2i128 $0x21, %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(store_ymm, AVX2, EIGHT("vmovdqu %%ymm9, 64(%1)\n"), "memory")
MEASURE(adds_ymm, AVX2, EIGHT("vpaddusb %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(addb_ymm, AVX2, EIGHT("vpaddb %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(cmpeq_ymm, AVX2, EIGHT("vpcmpeqb %%ymm9, %%ymm8, %%ymm1\n"), "xmm1")
MEASURE(ptest_ymm, AVX2, EIGHT("vptest %%ymm9, %%ymm8\n"), "cc")
MEASURE(movemask_ymm, AVX2, EIGHT("vpmovmskb %%ymm9, %%eax\n"), "eax")
MEASURE(load_ymm, AVX2, EIGHT("vmovdqu 3(%1), %%ymm1\n"), "xmm1")
MEASURE(load_ymm_split, AVX2, EIGHT("vmovdqu 35(%1), %%ymm1\n"), "xmm1")
MEASURE(max_zmm, AVX512, EIGHT("vpmaxub %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(subs_zmm, AVX512, EIGHT("vpsubusb %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(adds_zmm, AVX512, EIGHT("vpaddusb %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(addb_zmm, AVX512, EIGHT("vpaddb %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(xor_zmm, AVX512, EIGHT("vpxord %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(cmp_zmm, AVX512, EIGHT("vpcmpub $6, %%zmm9, %%zmm8, %%k1\n"), "k1")
MEASURE(testm_zmm, AVX512, EIGHT("vptestmb %%zmm9, %%zmm8, %%k1\n"), "k1")
MEASURE(kmov_zmm, AVX512, EIGHT("kmovq %%k1, %%rax\n"), "rax")
MEASURE(kortest_zmm, AVX512, EIGHT("kortestq %%k1, %%k2\n"), "cc")
MEASURE(alignr_zmm, AVX512, EIGHT("vpalignr $3, %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(permb_zmm, AVX512, EIGHT("vpermb %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(permt2b_zmm, AVX512,  // the table is the destination: eight of them
        "vpermt2b %%zmm9, %%zmm8, %%zmm1\n vpermt2b %%zmm9, %%zmm8, %%zmm2\n"
        "vpermt2b %%zmm9, %%zmm8, %%zmm3\n vpermt2b %%zmm9, %%zmm8, %%zmm4\n"
        "vpermt2b %%zmm9, %%zmm8, %%zmm5\n vpermt2b %%zmm9, %%zmm8, %%zmm6\n"
        "vpermt2b %%zmm9, %%zmm8, %%zmm7\n vpermt2b %%zmm9, %%zmm8, %%zmm10\n",
        "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm10")
MEASURE(compress_zmm, AVX512, "kxnorq %%k0, %%k0, %%k1\n" EIGHT("vpcompressb %%zmm8, %%zmm1%{%%k1%}%{z%}\n"), "xmm1", "k1")
MEASURE(expand_zmm, AVX512, "kxnorq %%k0, %%k0, %%k1\n" EIGHT("vpexpandb %%zmm8, %%zmm1%{%%k1%}%{z%}\n"), "xmm1", "k1")
MEASURE(max_permb_zmm, AVX512, EIGHT("vpmaxub %%zmm9, %%zmm8, %%zmm1\n vpermb %%zmm9, %%zmm8, %%zmm2\n"), "xmm1", "xmm2")
MEASURE(max_xor_zmm, AVX512, EIGHT("vpmaxub %%zmm9, %%zmm8, %%zmm1\n vpxord %%zmm9, %%zmm8, %%zmm2\n"), "xmm1", "xmm2")
MEASURE(valignq_zmm, AVX512, EIGHT("valignq $2, %%zmm9, %%zmm8, %%zmm1\n"), "xmm1")
MEASURE(subs_alignr_zmm, AVX512, EIGHT("vpsubusb %%zmm9, %%zmm8, %%zmm1\n vpalignr $3, %%zmm9, %%zmm8, %%zmm2\n"), "xmm1", "xmm2")
MEASURE(subs_cmp_zmm, AVX512, EIGHT("vpsubusb %%zmm9, %%zmm8, %%zmm1\n vpcmpub $6, %%zmm9, %%zmm8, %%k1\n"), "xmm1", "k1")
MEASURE(subs_max_zmm, AVX512, EIGHT("vpsubusb %%zmm9, %%zmm8, %%zmm1\n vpmaxub %%zmm9, %%zmm8, %%zmm2\n"), "xmm1", "xmm2")
MEASURE(subs_alignr_ymm, AVX2, EIGHT("vpsubusb %%ymm9, %%ymm8, %%ymm1\n vpalignr $3, %%ymm9, %%ymm8, %%ymm2\n"), "xmm1", "xmm2")
MEASURE(subs_max_ymm, AVX2, EIGHT("vpsubusb %%ymm9, %%ymm8, %%ymm1\n vpmaxub %%ymm9, %%ymm8, %%ymm2\n"), "xmm1", "xmm2")
MEASURE(load_zmm, AVX512, EIGHT("vmovdqu64 64(%1), %%zmm1\n"), "xmm1")
MEASURE(load_zmm_split, AVX512, EIGHT("vmovdqu64 67(%1), %%zmm1\n"), "xmm1")

// `per_iteration` instructions per loop iteration (8, or 16 for the alternating pairs).
void row(const char* name, const char* note, double seconds, double cycle, int per_iteration = 8) {
  const double cycles = seconds / (kIterations * static_cast<double>(per_iteration)) / cycle;
  std::printf("| %-40s | %5.2f | %5.2f | %s |\n", name, 1.0 / cycles, cycles, note);
}

}  // namespace

int main() {
  const double cycle = add_chain() / (kIterations * 8.0);
  std::printf("Clock from a chain of dependent adds: %.2f GHz\n\n", 1e-9 / cycle);
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) {
    std::printf("This CPU has no AVX2: nothing to measure.\n");
    return 0;
  }
  std::printf("| instruction (8 independent streams) | per cycle | cycles each | what it stands for |\n");
  std::printf("|---|---:|---:|---|\n");
  row("vpmaxub ymm", "AVX2 byte min/max", max_ymm(), cycle);
  row("vpsubusb ymm", "AVX2 saturating subtract", subs_ymm(), cycle);
  row("vpalignr ymm", "AVX2 byte shift (a shuffle)", alignr_ymm(), cycle);
  row("vperm2i128 ymm", "AVX2 lane-crossing shuffle", perm2i128_ymm(), cycle);
  row("vmovdqu ymm store", "a 32-byte store", store_ymm(), cycle);
  row("vpaddusb ymm", "AVX2 saturating add", adds_ymm(), cycle);
  row("vpaddb ymm", "AVX2 wrapping add", addb_ymm(), cycle);
  row("vpcmpeqb ymm", "AVX2 byte compare", cmpeq_ymm(), cycle);
  row("vptest ymm", "AVX2 any-bit test", ptest_ymm(), cycle);
  row("vpmovmskb ymm", "AVX2 byte mask to a register", movemask_ymm(), cycle);
  row("vpsubusb ymm and vpalignr ymm, alternating", "saturating beside shuffles", subs_alignr_ymm(), cycle, 16);
  row("vpsubusb ymm and vpmaxub ymm, alternating", "saturating beside min/max", subs_max_ymm(), cycle, 16);
  row("vmovdqu ymm load, inside a cache line", "a 32-byte load", load_ymm(), cycle);
  row("vmovdqu ymm load, across cache lines", "a split 32-byte load", load_ymm_split(), cycle);
  if (!(__builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vbmi") &&
        __builtin_cpu_supports("avx512vbmi2"))) {
    std::printf("\nThis CPU lacks AVX-512 BW, VBMI or VBMI2: the 512-bit rows are left out.\n");
    return 0;
  }
  row("vpmaxub zmm", "512-bit byte min/max", max_zmm(), cycle);
  row("vpsubusb zmm", "512-bit saturating subtract", subs_zmm(), cycle);
  row("vpaddusb zmm", "512-bit saturating add", adds_zmm(), cycle);
  row("vpaddb zmm", "512-bit wrapping add", addb_zmm(), cycle);
  row("vpxord zmm", "512-bit logic (XOR, OR)", xor_zmm(), cycle);
  row("vpcmpub zmm -> k", "compare into a mask", cmp_zmm(), cycle);
  row("vptestmb zmm -> k", "any-bit test into a mask", testm_zmm(), cycle);
  row("kmovq k -> r64", "a mask to a register", kmov_zmm(), cycle);
  row("kortestq", "any bit of two masks", kortest_zmm(), cycle);
  row("vpalignr zmm", "512-bit byte shift", alignr_zmm(), cycle);
  row("valignq zmm", "512-bit lane-crossing shift", valignq_zmm(), cycle);
  row("vpsubusb zmm and vpalignr zmm, alternating", "saturating beside shuffles", subs_alignr_zmm(), cycle, 16);
  row("vpsubusb zmm and vpcmpub zmm, alternating", "saturating beside compares", subs_cmp_zmm(), cycle, 16);
  row("vpsubusb zmm and vpmaxub zmm, alternating", "saturating beside min/max", subs_max_zmm(), cycle, 16);
  row("vpermb zmm", "byte permute (VBMI)", permb_zmm(), cycle);
  row("vpermt2b zmm", "two-table byte permute", permt2b_zmm(), cycle);
  row("vpcompressb zmm {z}", "byte compress (VBMI2)", compress_zmm(), cycle);
  row("vpexpandb zmm {z}", "byte expand (VBMI2)", expand_zmm(), cycle);
  row("vpmaxub zmm and vpermb zmm, alternating", "min/max and permutes on different ports?", max_permb_zmm(), cycle, 16);
  row("vpmaxub zmm and vpxord zmm, alternating", "min/max beside logic", max_xor_zmm(), cycle, 16);
  row("vmovdqu64 zmm load, aligned", "a 64-byte load", load_zmm(), cycle);
  row("vmovdqu64 zmm load, at x + 3", "a 64-byte load at x +- 3 (always split)", load_zmm_split(), cycle);
  return 0;
}
