#!/usr/bin/env bash
# The library and the program build in a Debug configuration too (-O0): the other steps
# build optimised code only, and at -O0 GCC 12 defines some AVX-512 intrinsics as macros
# that the xsimd AVX-512 kernel did not compile against (src/xsimd/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-debug -DCMAKE_BUILD_TYPE=Debug -DFASTCORNER_BUILD_TESTS=OFF \
  -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build build-debug -j"$(nproc)" >/dev/null
# The xsimd AVX-512 kernel where this build and CPU have it (its failure must fail the step),
# else the dispatcher's choice.
kernels=$(build-debug/cli/fastcorner kernels)
if grep -qE '^xsimd-avx512 +yes +yes' <<<"$kernels"; then
  build-debug/cli/fastcorner detect data/graf1.png --kernel xsimd-avx512 --output /dev/null
else
  echo "07-debug-build: xsimd-avx512 not compiled in or not supported here: the default kernel instead"
  build-debug/cli/fastcorner detect data/graf1.png --output /dev/null
fi
echo "07-debug-build: the Debug configuration builds and detects"
