#!/usr/bin/env bash
# test.sh: installs what is missing, builds fastcorner and runs its whole test suite.
# Usage: scripts/test.sh [BUILD_DIR] [extra cmake arguments...]
# Environment: FASTCORNER_EXPECT_KERNELS, kernels that must be compiled in (space-separated,
# e.g. "sse2 avx2 avx512"): configure fails when one is left out, instead of its tests
# skipping (CI sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
scripts/install-deps.sh core simd
expect=${FASTCORNER_EXPECT_KERNELS:-}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_EXPECT_KERNELS="${expect// /;}" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" || status=$?
# ctest shows a skipped test as "***Skipped" only; the reason each gave (a kernel not compiled
# in, or one this CPU cannot run) is in its log: listed here, with how many tests gave it,
# after a failing run too (then the exit status is ctest's).
log="$build/Testing/Temporary/LastTest.log"
if [ -f "$log" ] && grep -q ': Skipped$' "$log"; then
  echo "Skipped tests, by reason (each test's output is in $log):"
  grep -A1 ': Skipped$' "$log" | grep -v -e ': Skipped$' -e '^--$' | sort | uniq -c | sort -rn
fi
exit "$status"
