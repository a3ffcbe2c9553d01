#!/usr/bin/env bash
# A build without the optional kernels (the 512-bit ones, xsimd, Highway): it must compile,
# its tests must pass, and the kernels left out must be reported as such: "not compiled"
# and, on a CPU that could run them, still "supported" (test_forcing, KernelInfo), and
# skipped by the kernel suites with the reason (docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-minimal -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_WITH_AVX512=OFF \
  -DFASTCORNER_WITH_AVX512_VBMI2=OFF -DFASTCORNER_WITH_XSIMD=OFF -DFASTCORNER_WITH_HWY=OFF \
  -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build build-minimal -j"$(nproc)" >/dev/null
kernels=$(build-minimal/cli/fastcorner kernels)
echo "$kernels"
for k in avx512 avx512-vbmi2 xsimd-sse2 xsimd-avx2 xsimd-avx512 hwy-sse4 hwy-avx2 hwy-avx3 hwy; do
  grep -Eq "^$k +no +" <<<"$kernels" ||
    { echo "08-minimal-build: $k is not listed as left out" >&2; exit 1; }
done
FASTCORNER_TEST_SCALE=${FASTCORNER_TEST_SCALE:-0.1} \
  ctest --test-dir build-minimal --output-on-failure -j"$(nproc)"
echo "08-minimal-build: a build without the optional kernels builds, tests and reports them"
