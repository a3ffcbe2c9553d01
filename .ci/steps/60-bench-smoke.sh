#!/usr/bin/env bash
# Smoke test of the benchmark harness (not a benchmark: nothing here is timed against a
# bar). It builds fastcorner_bench in the main build directory (reusing the library built
# by scripts/test.sh), runs the smallest headline case for a few iterations, and fails
# unless the case ran and its cv::FAST comparison found identical keypoints.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/install-deps.sh core simd bench
cmake -S . -B build >/dev/null  # picks up Google Benchmark and OpenCV if just installed
cmake --build build -j"$(nproc)" --target fastcorner_bench
out=$(mktemp)
trap 'rm -f "$out"' EXIT
build/bench/fastcorner_bench --benchmark_filter='^headline/camera/640x480$' \
  --benchmark_min_time=0.01 --benchmark_format=json >"$out"
python3 - "$out" <<'PY'
import json, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if not b.get("error_occurred")]
assert len(runs) == 1, f"expected one benchmark result, got {len(runs)}"
r = runs[0]
assert r["keypoints"] > 0, "no keypoints"
assert r.get("identical") == 1, f"cv::FAST comparison not identical: {r.get('label')}"
assert r.get("speedup", 0) > 0, "no speed-up reported"
print(f"bench smoke: {r['name']}: {r['keypoints']:.0f} keypoints, identical to cv::FAST, "
      f"{r['ms']:.3f} ms, speed-up {r['speedup']:.2f}x (not asserted)")
PY
