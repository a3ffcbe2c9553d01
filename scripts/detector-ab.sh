#!/usr/bin/env bash
# detector-ab.sh REV [KERNEL...]: the whole detector of this tree against the one of revision
# REV (Detector::detect with NMS and output; tools/detector_loop.cpp), on the bundled
# photographs at their own size and at 1920x1080. Each revision is its own binary; they run
# alternately, FASTCORNER_AB_ROUNDS times each (3), and each frame's best time counts.
# scripts/kernel-ab.sh times a kernel alone in one process, which tells small kernel changes
# from a shared machine's noise better, but cannot see what a kernel does to the code after
# it (docs/kernels-x86.md, seventh session).
#
#   scripts/detector-ab.sh HEAD avx512-vbmi2          # uncommitted changes against the last commit
#   FASTCORNER_AB_PATTERN=5_8 scripts/detector-ab.sh HEAD~3 avx2
#
# KERNEL: any name `fastcorner kernels` lists (default avx2); FASTCORNER_AB_ITERATIONS frames
# per photograph and round (2000; a quarter at 1920x1080). Builds in build-ab/ (the current
# library, as kernel-ab.sh) and build-ab/detector-ab-rev/ (REV's). Exits non-zero when the two
# revisions find different numbers of keypoints on a frame.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n '2,16p' "$0"; exit 2; }
rev=$1
shift
[ $# -ge 1 ] || set -- avx2
build=${FASTCORNER_AB_BUILD:-build-ab}
pattern=${FASTCORNER_AB_PATTERN:-9_16}
rounds=${FASTCORNER_AB_ROUNDS:-3}
iterations=${FASTCORNER_AB_ITERATIONS:-2000}
configure() {  # SOURCE BUILD
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF \
    -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
  cmake --build "$2" -j2 --target fastcorner fastcorner_imageio >/dev/null
}
configure . "$build"
old_src="$build/detector-ab-rev"
rm -rf "$old_src"
mkdir -p "$old_src"
git archive "$rev" | tar -x -C "$old_src"
configure "$old_src" "$old_src/build"
link() {  # INCLUDE_DIR LIBRARY_DIR OUTPUT: this tree's loop against a revision's library
  "${CXX:-g++}" -O2 -std=c++17 -I. -I"$1" -DFASTCORNER_BENCH_IMAGEIO tools/detector_loop.cpp \
    bench/photographs.cpp "$2/cli/libfastcorner_imageio.a" "$2/libfastcorner.a" -lpthread -o "$3"
}
link include "$build" "$build/detector_loop_new"
link "$old_src/include" "$old_src/build" "$build/detector_loop_old"

status=0
for kernel in "$@"; do
  runs=$(for ((r = 0; r < rounds; ++r)); do
    for side in old new; do "$build/detector_loop_$side" "$kernel" "$pattern" "$iterations" data/*.png |
      sed "s/^/$side /"; done
  done) || { echo "detector-ab: $kernel did not run" >&2; status=1; continue; }
  echo "$kernel, $pattern, t = 20, strict NMS, whole detector; best of $rounds alternating runs of $iterations frames"
  awk '
    { key = $2 " " $3; if (!(key in seen)) { seen[key] = 1; order[++n] = key }
      if (!((key, $1) in best) || $4 < best[key, $1]) best[key, $1] = $4
      kp[key, $1] = $5 }
    END {
      bad = 0; logsum = 0
      for (i = 1; i <= n; ++i) {
        k = order[i]; r = best[k, "new"] / best[k, "old"]; logsum += log(r)
        same = kp[k, "new"] == kp[k, "old"]; if (!same) bad = 1
        printf "%-28s old %.4f ms  new %.4f ms  new/old %.3f%s\n", k, best[k, "old"], best[k, "new"], r,
               same ? "" : "  KEYPOINT COUNTS DIFFER"
      }
      printf "geometric mean new/old %.3f over %d frames\n", exp(logsum / n), n
      exit bad
    }' <<<"$runs" || status=1
done
exit $status
