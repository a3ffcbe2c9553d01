#!/usr/bin/env bash
# cross-bench.sh TARGET [BUILD_DIR]: cross-builds the benchmark harness (bench/,
# fastcorner_bench) for an ARM board, packs it for copying, and runs it briefly under
# qemu-user to show that it starts and that its kernels include neon.
#   aarch64   64-bit ARM                     default dir build-xbench-aarch64
#   armv7     32-bit armhf (ARMv7-A + NEON)  default dir build-xbench-armv7
# Google Benchmark for the target comes from Debian's arm64 / armhf packages, unpacked by
# scripts/install-deps.sh cross-bench; OpenCV is not used (no cv::FAST comparison).
# Output: BUILD_DIR/board/ = stripped fastcorner_bench, libbenchmark.so.1debian, data/:
#   scp -r BUILD_DIR/board BOARD:fastcorner-bench
#   ssh BOARD 'cd fastcorner-bench && ./fastcorner_bench --images=data'
# Times printed under qemu are emulation times, not ARM speeds.
# Environment: JOBS (parallel build jobs, default: nproc); XBENCH_FILTER (the qemu run's
# --benchmark_filter, default ^matrix/(neon|scalar)/9_16/nms/graf1/); XBENCH_MIN_TIME
# (default 0.01 s per case); FASTCORNER_CROSS_GBENCH_ROOT (see install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/cross-bench.sh aarch64|armv7 [BUILD_DIR]" >&2; exit 2; }
target=$1
case "$target" in
  aarch64) toolchain=cmake/toolchains/aarch64-linux-gnu.cmake; triple=aarch64-linux-gnu
           qemu=qemu-aarch64 ;;
  armv7)   toolchain=cmake/toolchains/arm-linux-gnueabihf.cmake; triple=arm-linux-gnueabihf
           qemu=qemu-arm ;;
  *) echo "cross-bench.sh: unknown target '$target'" >&2; exit 2 ;;
esac
build=${2:-build-xbench-$target}
jobs=${JOBS:-$(nproc)}
filter=${XBENCH_FILTER:-'^matrix/(neon|scalar)/9_16/nms/graf1/'}
min_time=${XBENCH_MIN_TIME:-0.01}
gbench=${FASTCORNER_CROSS_GBENCH_ROOT:-/opt/fastcorner-cross-gbench}/$triple

scripts/install-deps.sh core cross-bench
# Tests and tools off: only the harness and what it links (the library, the CLI's image
# reader). CMAKE_FIND_ROOT_PATH adds the target's Google Benchmark to the sysroot search.
cmake -S . -B "$build" -DCMAKE_TOOLCHAIN_FILE="$PWD/$toolchain" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_FIND_ROOT_PATH="$gbench" -DFASTCORNER_BUILD_TESTS=OFF -DFASTCORNER_BUILD_TOOLS=OFF \
  -DFASTCORNER_BUILD_BENCH=ON -DFASTCORNER_BUILD_CLI=ON | grep -E '^-- fastcorner' || true
cmake --build "$build" --target fastcorner_bench -j"$jobs"
bin=$build/bench/fastcorner_bench

# Nothing from the host may be linked in: every needed library is the target's.
needed=$("$triple-readelf" -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
echo "cross-bench.sh: $bin: $("$triple-readelf" -h "$bin" | sed -n 's/ *Machine: *//p'); needs: $needed"

board=$build/board
rm -rf "$board"
mkdir -p "$board/data"
"$triple-strip" -o "$board/fastcorner_bench" "$bin"
cp -L "$gbench/usr/lib/$triple/libbenchmark.so.1debian" "$board/"
cp data/*.png data/SOURCES.md "$board/data/"
echo "cross-bench.sh: $bin $(stat -c %s "$bin") B; stripped $board/fastcorner_bench" \
     "$(stat -c %s "$board/fastcorner_bench") B; libbenchmark.so.1debian" \
     "$(stat -c %s "$board/libbenchmark.so.1debian") B"

# The packed copy under qemu, as it would run on the board ($ORIGIN finds the library).
# Only graf1 is decoded (faster start under emulation).
run_images=$build/qemu-images
mkdir -p "$run_images"
cp data/graf1.png "$run_images/"
run=("$qemu" -L "/usr/$triple" "$board/fastcorner_bench" --images="$run_images")
list=$("${run[@]}" --benchmark_list_tests --benchmark_filter='^matrix/[^/]+/9_16/nms/')
kernels=$(sed -n 's|^matrix/\([^/]*\)/.*|\1|p' <<<"$list" | sort -u | tr '\n' ' ')
echo "cross-bench.sh: kernels in the harness under $qemu: $kernels"
if ! grep -qE "(^| )neon( |$)" <<<"$kernels"; then
  echo "cross-bench.sh: the neon kernel is missing from the harness" >&2
  exit 1
fi
echo "cross-bench.sh: under qemu the times below are emulation times, not ARM speeds"
"${run[@]}" --benchmark_filter="$filter" --benchmark_min_time="$min_time"
