#!/usr/bin/env bash
# The library and the program build in a Debug configuration too (-O0): the other steps
# build optimised code only, and at -O0 GCC 12 defines some AVX-512 intrinsics as macros
# that the xsimd AVX-512 kernel did not compile against (src/xsimd/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-debug -DCMAKE_BUILD_TYPE=Debug -DFASTCORNER_BUILD_TESTS=OFF \
  -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build build-debug -j"$(nproc)" >/dev/null
# Every kernel this build and CPU run, unoptimised and with its assertions on (no other
# step builds without NDEBUG), must give the reference kernel's keypoints on a photograph,
# under the default options and with SAD scores and the asymmetric rule.
kernels=$(build-debug/cli/fastcorner kernels | awk '$2 == "yes" && $3 == "yes" {print $1}')
for opts in "" "--score sad --nms asymmetric --pattern 12_16"; do
  # shellcheck disable=SC2086
  want=$(build-debug/cli/fastcorner detect data/box_in_scene.png --kernel reference --quiet $opts)
  for k in $kernels; do
    # shellcheck disable=SC2086
    got=$(build-debug/cli/fastcorner detect data/box_in_scene.png --kernel "$k" --quiet $opts)
    [ "$got" = "$want" ] ||
      { echo "07-debug-build: $k differs from reference in the Debug build (options: ${opts:-default})" >&2; exit 1; }
  done
done
echo "07-debug-build: the Debug configuration builds, and its $(wc -w <<<"$kernels") kernels equal reference on a photograph"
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
