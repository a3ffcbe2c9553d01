#!/usr/bin/env bash
# cross-test.sh TARGET [BUILD_DIR] [extra cmake arguments...]: cross-builds fastcorner for an
# ARM target with Debian's cross compilers and runs the whole ctest suite under qemu-user.
#   aarch64        64-bit ARM (NEON always present)                    default dir build-aarch64
#   armv7          32-bit armhf: baseline ARMv7-A + VFPv3-D16, the NEON kernel dispatched at
#                  run time; tests on qemu-arm's default CPU (has NEON)  default dir build-armv7
#   armv7-noneon   the same armv7 build (reused if already built), tests on an emulated CPU
#                  without NEON (QEMU_CPU=cortex-r5f): the NEON kernels must be reported
#                  unsupported, dispatch must fall back, and the scalar kernel must pass
# Environment: JOBS (parallel build and test jobs, default: nproc); CROSS_CTEST_ARGS (extra
# ctest arguments, e.g. -R to run a subset); FASTCORNER_TEST_SCALE (default 0.05 here: 500
# random images per pattern and kernel instead of 10,000, since emulation is ~10x slower;
# 1 runs the full counts, over an hour on armv7).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/cross-test.sh aarch64|armv7|armv7-noneon [BUILD_DIR] [cmake args...]" >&2; exit 2; }
target=$1
shift
export FASTCORNER_TEST_SCALE=${FASTCORNER_TEST_SCALE:-0.05}
case "$target" in
  aarch64) toolchain=cmake/toolchains/aarch64-linux-gnu.cmake; triple=aarch64-linux-gnu
           qemu=qemu-aarch64; default_dir=build-aarch64 ;;
  armv7|armv7-noneon) toolchain=cmake/toolchains/arm-linux-gnueabihf.cmake
           triple=arm-linux-gnueabihf; qemu=qemu-arm; default_dir=build-armv7 ;;
  *) echo "cross-test.sh: unknown target '$target'" >&2; exit 2 ;;
esac
build=${1:-$default_dir}
shift || true
jobs=${JOBS:-$(nproc)}
scripts/install-deps.sh core simd cross
cmake -S . -B "$build" -DCMAKE_TOOLCHAIN_FILE="$PWD/$toolchain" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$jobs"

if [ "$target" = armv7-noneon ]; then
  export QEMU_CPU=cortex-r5f  # qemu-user reads it; ctest passes it to every test process
  # Visible proof that this CPU really lacks NEON and the suite knows it.
  out=$("$qemu" -L "/usr/$triple" "$build/tests/test_random_equivalence" \
        --gtest_filter='*/neon' 2>&1) || { echo "$out"; exit 1; }
  if ! grep -q "cannot run neon" <<<"$out"; then
    echo "cross-test.sh: under QEMU_CPU=$QEMU_CPU the neon kernel was not reported unsupported:" >&2
    echo "$out" >&2
    exit 1
  fi
  echo "cross-test.sh: QEMU_CPU=$QEMU_CPU: neon reported unsupported, as it must be"
fi
read -ra ctest_extra <<<"${CROSS_CTEST_ARGS:-}"
# --no-tests=error: a CROSS_CTEST_ARGS filter that matches nothing is a failure, not a pass
ctest --test-dir "$build" --output-on-failure --no-tests=error -j"$jobs" "${ctest_extra[@]}"
