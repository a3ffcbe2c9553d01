#!/usr/bin/env bash
# bench.sh: the whole performance comparison on a fresh machine. Installs what is missing
# (scripts/install-deps.sh core simd bench: compiler, CMake, xsimd and Highway for the
# portable kernels, Google Benchmark, OpenCV), builds the harness in Release, runs it
# (fastcorner vs cv::FAST on every bundled photograph at its own size, 64x48, 640x480,
# 1920x1080 and 3840x2160, with frames in the caches and from memory;
# 1 vs 2 threads; every kernel at own size and
# 1920x1080, 7_12 and 5_8 for the hand-written x86 kernels), writes
# the Google Benchmark JSON to out/benchmarks.json and turns it into the tables and the plot
# of docs/benchmarks.md and docs/benchmarks.svg.
# Usage: scripts/bench.sh [extra fastcorner_bench arguments, e.g. --benchmark_min_time=2]
# Environment: FASTCORNER_BENCH_BUILD (build directory, default build-bench).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FASTCORNER_BENCH_BUILD:-build-bench}
scripts/install-deps.sh core simd bench
# The load before the build: sampled after it, it records the build's own -j2 load.
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
echo "== building the harness in $build/"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target fastcorner_bench >/dev/null
frames='([0-9]+x[0-9]+-own|1920x1080)'
filter="^(headline|memory|threads)/|^matrix/[^/]+/9_16/nms/[^/]+/$frames\$|^matrix/(sse2|avx2|avx512|avx512-vbmi2)/(7_12|5_8)/nms/[^/]+/$frames\$|^baseline/sse2/[^/]+/$frames\$|^pairs/[^/]+/[^/]+/[^/]+/$frames\$"
mkdir -p out
echo "== $build/bench/fastcorner_bench (a few minutes)"
"$build/bench/fastcorner_bench" --benchmark_filter="$filter" --benchmark_min_time=0.5 \
  --benchmark_out=out/benchmarks.json --benchmark_out_format=json "$@"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
python3 scripts/bench_report.py out/benchmarks.json --markdown docs/benchmarks.md \
  --svg docs/benchmarks.svg --command "scripts/bench.sh${*:+ $*}" \
  --note "load average (1, 5, 15 min) before the build: $load_before; after the run: $load_after"
echo "== results: docs/benchmarks.md, docs/benchmarks.svg (raw: out/benchmarks.json)"
