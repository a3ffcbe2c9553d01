#!/usr/bin/env bash
# The thread pool and the row bands under ThreadSanitizer: tests/test_threads (kernels,
# 1 to 8 threads, bands planned and guided, the pool kept across frames) in a build of the
# library and that test with -fsanitize=thread. A data race or a lock-order problem is
# reported and fails the step (halt_on_error). The threading is the same for every kernel,
# so four stand for all: scalar, avx2 (the default on CPUs without AVX-512), avx512 (the
# default on AMD CPUs with AVX-512, the Zen 5 of the later sessions) and avx512-vbmi2 (the
# default on Intel ones, with the largest per-band state); plus the pool's own tests
# (ThreadedFrames: helpers released by move assignment, no allocation on frames seen
# before) and the band planner. Randomised parts at a tenth of their counts, as in the
# other sanitizer step.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS=-fsanitize=thread \
  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DFASTCORNER_BUILD_BENCH=OFF \
  -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build build-tsan -j"$(nproc)" --target test_threads
TSAN_OPTIONS=halt_on_error=1 FASTCORNER_TEST_SCALE=${FASTCORNER_TEST_SCALE:-0.1} \
  build-tsan/tests/test_threads --gtest_brief=1 \
  --gtest_filter='*/scalar:*/avx2:*/avx512:*/avx512_vbmi2:GuidedBands.*:ThreadedFrames.*'
