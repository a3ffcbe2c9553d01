// The AVX-512BW kernel: 64 pixels per step, every pattern (src/x86/segment_test_blocks.inl
// holds the algorithm; avx512_ops.inl the AVX-512BW operations it is built from).
#include <immintrin.h>

#include <utility>  // std::integer_sequence: compile time only, no code

#include "../../dispatch/kernels.hpp"

namespace fastcorner {
namespace avx512 {
namespace {

#include "avx512_ops.inl"

struct O : Avx512Ops {};

#include "../x86/segment_test_blocks.inl"

}  // namespace

// Leaves with the upper halves of the vector registers clean whatever the compiler did
// inside: GCC 12 put no VZEROUPPER on the way out of avx512-vbmi2 once its chunk test was a
// function of its own, and the detector's baseline (SSE) code after the kernel then ran
// slower (docs/kernels-x86.md, seventh session). scripts/check-disasm.sh checks every wide
// kernel's entry for it.
void classify_band(const detail::BandJob& job) {
  classify_band_impl(job);
  _mm256_zeroupper();
}

}  // namespace avx512
}  // namespace fastcorner
