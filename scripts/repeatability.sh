#!/usr/bin/env bash
# repeatability.sh [BUILD_DIR]: the repeatability evaluation of docs/repeatability.md.
# Builds tools/repeatability (needs Eigen; OpenCV adds its FAST and Harris for comparison),
# runs it on data/ (graf1 -> graf3 with H1to3p.xml, and the bundled photographs warped,
# blurred, noisy and relit) and rewrites docs/repeatability-tables.md and
# docs/repeatability.svg. Not part of CI; about 4 s once the tool is built.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-repeatability}
scripts/install-deps.sh core eval
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j2 --target repeatability >/dev/null
"$build"/tools/repeatability --data data --threshold 5 \
  --markdown docs/repeatability-tables.md --svg docs/repeatability.svg
