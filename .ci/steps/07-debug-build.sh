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
# Its library passes the disassembly check too (an unoptimised build keeps xsimd's AVX
# conversions as functions of their own, which the check once refused).
scripts/check-disasm.sh build-debug/libfastcorner.a
# CMAKE_BUILD_TYPE=None, as Debian's debhelper configures, has no -O at all: the xsimd
# AVX-512 kernel, the one file that needs optimising to compile, builds there too.
if [ -d build-debug/src/xsimd/CMakeFiles/fastcorner_kernel_xsimd_avx512.dir ]; then
  cmake -S . -B build-none -DCMAKE_BUILD_TYPE=None -DFASTCORNER_BUILD_TESTS=OFF \
    -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF -DFASTCORNER_BUILD_CLI=OFF >/dev/null
  cmake --build build-none -j"$(nproc)" --target fastcorner_kernel_xsimd_avx512 >/dev/null
  echo "07-debug-build: the xsimd AVX-512 kernel builds with CMAKE_BUILD_TYPE=None"
fi
