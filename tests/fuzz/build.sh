#!/usr/bin/env bash
# tests/fuzz/build.sh [BUILD_DIR]: builds the libFuzzer targets BUILD_DIR/fuzz_kernels and
# BUILD_DIR/fuzz_decode (default build-fuzz): libfastcorner.a and the image reader
# (cli/'s fastcorner_imageio, with stb_image) compiled by clang-14 with AddressSanitizer,
# UBSan and libFuzzer's coverage instrumentation, then tests/fuzz/fuzz_kernels.cpp and
# tests/fuzz/fuzz_decode.cpp linked against them with -fsanitize=fuzzer. Needs clang-14,
# libclang-rt-14-dev and libstb-dev (scripts/install-deps.sh core fuzz).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-fuzz}
expect=${FASTCORNER_EXPECT_KERNELS:-}
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# (UBSan leaves stb_image.h alone, ASan does not: tests/fuzz/ubsan-ignore.txt)
san="$san -fsanitize-ignorelist=$PWD/tests/fuzz/ubsan-ignore.txt"
# The reader skips PNG's CRC check in this build, so mutations reach stb_image (cli/image_io.cpp)
san="$san -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$san -fsanitize=fuzzer-no-link" -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" \
  -DFASTCORNER_EXPECT_KERNELS="${expect// /;}" \
  -DFASTCORNER_BUILD_TESTS=OFF -DFASTCORNER_BUILD_CLI=ON -DFASTCORNER_BUILD_BENCH=OFF \
  -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
cmake --build "$build" --target fastcorner fastcorner_imageio -j"$(nproc)"
clang++-14 -std=c++17 -O1 -g $san -fsanitize=fuzzer -Iinclude -I. -Itests tests/fuzz/fuzz_kernels.cpp \
  "$build/libfastcorner.a" -lgtest -pthread -o "$build/fuzz_kernels"
clang++-14 -std=c++17 -O1 -g $san -fsanitize=fuzzer -Iinclude -Icli tests/fuzz/fuzz_decode.cpp \
  "$build/cli/libfastcorner_imageio.a" "$build/libfastcorner.a" -pthread -o "$build/fuzz_decode"
echo "built $build/fuzz_kernels and $build/fuzz_decode"
