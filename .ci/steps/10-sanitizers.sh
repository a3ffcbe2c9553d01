#!/usr/bin/env bash
# The whole suite once more under AddressSanitizer and UndefinedBehaviorSanitizer.
# The randomised suites run at a tenth of their image counts here (FASTCORNER_TEST_SCALE):
# the sanitizers look for memory and UB errors, and the native run of scripts/test.sh has
# already compared every kernel at the full 10,000 images per pattern.
# -O1 -g1 (line tables only), the sanitizers' usual build: reports still name file and line,
# and the tree builds in 154 s instead of 377 s with -O2 -g (the portable kernels' templates
# dominate); the tests take the same time either way.
set -euo pipefail
cd "$(dirname "$0")/../.."
flags="-O1 -g1 -DNDEBUG"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DFASTCORNER_SANITIZE=ON \
  -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
FASTCORNER_TEST_SCALE=${FASTCORNER_TEST_SCALE:-0.1} \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
