#!/usr/bin/env bash
# bench-unbundled.sh: the speed bars of issues #3 and #5 on photographs that are not in this
# repository: eight of OpenCV's sample photographs (Debian 12's opencv-doc package, fetched
# with `apt-get download` and unpacked into out/unbundled/, not installed), each at its own
# size and resampled to 1920x1080, as scripts/bench.sh does with the bundled ones. Runs the
# 9_16 cases of avx2, avx512, avx512-vbmi2 (the default on Intel CPUs) and sse2, the sse2
# baseline, and 7_12 and 5_8 for avx2 and avx512; writes out/benchmarks-unbundled.json and
# the results part of docs/benchmarks-unbundled.md. Needs the network once (the package is
# 96 MB).
# Usage: scripts/bench-unbundled.sh [extra fastcorner_bench arguments]
# Environment: FASTCORNER_BENCH_BUILD (build directory, default build-bench).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FASTCORNER_BENCH_BUILD:-build-bench}
photos=(aero1.jpg baboon.jpg building.jpg butterfly.jpg fruits.jpg home.jpg leuvenA.jpg messi5.jpg)
dir=out/unbundled
scripts/install-deps.sh core simd bench
if [ ! -f "$dir/photos/${photos[-1]}" ]; then
  echo "== fetching opencv-doc (OpenCV's sample data) into $dir/"
  rm -rf "$dir" && mkdir -p "$dir/deb" "$dir/photos"
  (cd "$dir/deb" && apt-get download opencv-doc)
  dpkg-deb -x "$dir"/deb/opencv-doc_*.deb "$dir/deb/root"
  for p in "${photos[@]}"; do
    cp "$dir/deb/root/usr/share/doc/opencv-doc/examples/data/$p" "$dir/photos/"
  done
  cp "$dir/deb/root/usr/share/doc/opencv-doc/copyright" "$dir/photos/COPYRIGHT-opencv-doc"
  rm -rf "$dir/deb"
fi
# The load before the build: sampled after it, it records the build's own -j2 load.
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
echo "== building the harness in $build/"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target fastcorner_bench >/dev/null
frames='([0-9]+x[0-9]+-own|1920x1080)'
filter="^matrix/(avx2|avx512|avx512-vbmi2|sse2)/9_16/nms/[^/]+/$frames\$|^matrix/(avx2|avx512)/(7_12|5_8)/nms/[^/]+/$frames\$|^baseline/sse2/[^/]+/$frames\$|^pairs/(avx512|avx512-vbmi2)/avx2/[^/]+/$frames\$"
echo "== $build/bench/fastcorner_bench on $dir/photos (a few minutes)"
"$build/bench/fastcorner_bench" --images="$dir/photos" --benchmark_filter="$filter" \
  --benchmark_min_time=0.5 --benchmark_out=out/benchmarks-unbundled.json \
  --benchmark_out_format=json "$@"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
python3 scripts/bench_report.py out/benchmarks-unbundled.json \
  --markdown docs/benchmarks-unbundled.md \
  --command "scripts/bench-unbundled.sh${*:+ $*}" --per-frame \
  --note "load average (1, 5, 15 min) before the build: $load_before; after the run: $load_after"
echo "== results: docs/benchmarks-unbundled.md (raw: out/benchmarks-unbundled.json)"
