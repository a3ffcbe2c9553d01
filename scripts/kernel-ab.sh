#!/usr/bin/env bash
# kernel-ab.sh REV [KERNEL...]: the hand-written x86 kernels of this tree against the same
# kernels at revision REV, timed in one process, alternating frame by frame (tools/kernel_ab.cpp)
# on the bundled photographs at their own size and at 1920x1080. Separate runs of two
# binaries on a shared machine differ by more than most kernel changes; this does not.
#
#   scripts/kernel-ab.sh HEAD avx2 avx512        # uncommitted changes against the last commit
#   FASTCORNER_AB_PATTERN=5_8 scripts/kernel-ab.sh HEAD~1 avx2
#   scripts/kernel-ab.sh HEAD avx2:avx512        # this tree's avx512 against its avx2
#
# KERNEL: sse2, avx2 (default), avx512, avx512-vbmi2, or A:B, two of them from this tree (A
# as "old", B as "new"; REV is then not used). REV's kernels are compiled from its
# src/common, src/x86, src/sse2, src/avx2 and src/avx512 with the flags CMake gives those
# directories (checked to give 1.00 when REV is the tree itself) and the entry renamed
# classify_band_old, against this tree's src/core, so REV must have the same
# src/core/kernel.hpp (checked). Builds in build-ab/ (FASTCORNER_AB_BUILD);
# FASTCORNER_AB_ITERATIONS frames per photograph (400); FASTCORNER_AB_IMAGES the photographs
# (data/*.png; for example "out/unbundled/photos/*.jpg", which scripts/bench-unbundled.sh
# fetches). Exits non-zero when the two revisions' strength maps differ on any frame, or
# their NMS marks where REV's kernel makes them.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n '2,20p' "$0"; exit 2; }
case "$1" in -h|--help) sed -n '2,20p' "$0"; exit 0 ;; esac
rev=$1
# a revision before anything is built (a mistyped one built the whole library first)
git rev-parse --verify --quiet "$rev^{commit}" >/dev/null ||
  { echo "$(basename "$0"): '$rev' is not a revision of this repository" >&2; exit 2; }
shift
[ $# -ge 1 ] || set -- avx2
git diff --quiet "$rev" -- src/core/kernel.hpp ||
  { echo "kernel-ab: $rev has another src/core/kernel.hpp than this tree" >&2; exit 2; }
build=${FASTCORNER_AB_BUILD:-build-ab}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF \
  -DFASTCORNER_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target fastcorner fastcorner_imageio >/dev/null

old="$build/kernel-ab-old"
rm -rf "$old"
mkdir -p "$old"
git archive "$rev" src/common src/x86 src/sse2 src/avx2 src/avx512 | tar -x -C "$old"
ln -s "$PWD/dispatch" "$old/dispatch"
ln -s "$PWD/src/core" "$old/src/core"
compile_old() {  # FLAGS... SOURCE OBJECT
  local n=$#
  "${CXX:-g++}" -O3 -DNDEBUG -fPIC -fno-lto -fno-exceptions -std=c++17 \
    -Dclassify_band=classify_band_old "${@:1:n-2}" \
    -c "$old/${*:n-1:1}" -o "$old/${*:n:1}"
}
compile_old -msse2 src/sse2/classify_sse2.cpp sse2.o
compile_old -mavx2 src/avx2/classify_avx2.cpp avx2.o
compile_old -mavx512f -mavx512bw src/avx512/classify_avx512.cpp avx512.o
compile_old -mavx512f -mavx512bw -mavx512vbmi -mavx512vbmi2 -mpopcnt src/avx512/classify_avx512_vbmi2.cpp vbmi2.o

"${CXX:-g++}" -O2 -std=c++17 -I. -Iinclude -DFASTCORNER_BENCH_IMAGEIO tools/kernel_ab.cpp \
  bench/photographs.cpp "$old"/*.o "$build/cli/libfastcorner_imageio.a" "$build/libfastcorner.a" \
  -lpthread -o "$build/kernel_ab"
status=0
for kernel in "$@"; do
  "$build/kernel_ab" "$kernel" "${FASTCORNER_AB_ITERATIONS:-400}" ${FASTCORNER_AB_IMAGES:-data/*.png} || status=1
done
exit $status
