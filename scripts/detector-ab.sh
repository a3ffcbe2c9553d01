#!/usr/bin/env bash
# detector-ab.sh REV [KERNEL...]: the whole detector of this tree against the one of revision
# REV (NMS and output included), on the bundled photographs at their own size and at
# 1920x1080, timed as the benchmark harness times it: both builds in one process
# (tools/detector_ab.cpp loads each as a shared object and drives it through the C API),
# alternating iteration by iteration, every timed frame right after a cv::FAST call on it.
# scripts/kernel-ab.sh times a kernel alone, which tells small kernel changes from a shared
# machine's noise better, but cannot see what a kernel does to the code after it
# (docs/kernels-x86-log.md, seventh session).
#
#   scripts/detector-ab.sh HEAD avx512-vbmi2          # uncommitted changes against the last commit
#   FASTCORNER_AB_PATTERN=5_8 scripts/detector-ab.sh HEAD~3 avx2
#
# KERNEL: any name `fastcorner kernels` lists (default avx2); FASTCORNER_AB_ITERATIONS frames
# per photograph and side (800; a quarter at 1920x1080); FASTCORNER_AB_THREADS fastcorner's
# threads per frame (1); FASTCORNER_AB_COLD=1 frames that come from memory, not the caches
# (each timed frame a different copy of the photograph, 96 MB of them); FASTCORNER_AB_IMAGES
# the photographs (data/*.png; for example "out/unbundled/photos/*.jpg", which
# scripts/bench-unbundled.sh fetches). Needs OpenCV
# (scripts/install-deps.sh bench). Builds in build-ab/ (the current library, as
# kernel-ab.sh) and build-ab/detector-ab-rev/ (REV's). The same tree on both sides gives
# 0.99 to 1.00. Exits non-zero when the two revisions find different numbers of keypoints
# on a frame.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n '2,23p' "$0"; exit 2; }
case "$1" in -h|--help) sed -n '2,23p' "$0"; exit 0 ;; esac
rev=$1
# a revision before anything is built (a mistyped one built the whole library first)
git rev-parse --verify --quiet "$rev^{commit}" >/dev/null ||
  { echo "$(basename "$0"): '$rev' is not a revision of this repository" >&2; exit 2; }
shift
[ $# -ge 1 ] || set -- avx2
build=${FASTCORNER_AB_BUILD:-build-ab}
pattern=${FASTCORNER_AB_PATTERN:-9_16}
iterations=${FASTCORNER_AB_ITERATIONS:-800}
pkg-config --exists opencv4 ||
  { echo "detector-ab: needs pkg-config and OpenCV (scripts/install-deps.sh core bench)" >&2; exit 2; }
configure() {  # SOURCE BUILD: the static library, position-independent for the shared object
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF \
    -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON >/dev/null
  cmake --build "$2" -j2 --target fastcorner fastcorner_imageio >/dev/null
}
configure . "$build"
old_src="$build/detector-ab-rev"
rm -rf "$old_src"
mkdir -p "$old_src"
git archive "$rev" | tar -x -C "$old_src"
configure "$old_src" "$old_src/build"
shared() {  # LIBRARY_DIR OUTPUT
  "${CXX:-g++}" -shared -o "$2" -Wl,--whole-archive "$1/libfastcorner.a" -Wl,--no-whole-archive -lpthread
}
shared "$build" "$build/detector_ab_new.so"
shared "$old_src/build" "$build/detector_ab_old.so"
# shellcheck disable=SC2046
"${CXX:-g++}" -O2 -std=c++17 -I. -Iinclude $(pkg-config --cflags opencv4) -DFASTCORNER_BENCH_IMAGEIO \
  tools/detector_ab.cpp bench/photographs.cpp "$build/cli/libfastcorner_imageio.a" \
  $(pkg-config --libs opencv4) -ldl -lpthread -o "$build/detector_ab"

status=0
for kernel in "$@"; do
  when="after a cv::FAST call on the frame"
  [ "${FASTCORNER_AB_COLD:-0}" = 0 ] || when="on frames from memory (FASTCORNER_AB_COLD)"
  echo "$kernel, $pattern, t = 20, strict NMS, ${FASTCORNER_AB_THREADS:-1} thread(s), whole detector $when;" \
    "medians of $iterations paired frames (a quarter at 1920x1080)"
  "$build/detector_ab" "$build/detector_ab_old.so" "$build/detector_ab_new.so" "$kernel" "$pattern" \
    "$iterations" ${FASTCORNER_AB_IMAGES:-data/*.png} || status=1
done
exit $status
