#!/usr/bin/env bash
# compare-opencv.sh: fastcorner against OpenCV's cv::FAST on photographs of your own, for
# every kernel this CPU runs (pattern 9_16; 18 cases each: thresholds 1 to 254, with and
# without NMS; the same points, order and responses). Installs what is missing (core, simd,
# opencv), builds tools/opencv_compare in the repository's build-compare/, and runs it.
# Exit status 0 when every case is identical, 1 when one differs, 2 for an image that
# cannot be read.
# Usage: scripts/compare-opencv.sh [tool options] [IMAGE|DIR ...]
#   (default: the bundled photographs, data/*.png; a DIR stands for its .png, .jpg, .jpeg,
#   .bmp, .pgm and .ppm files)
#   tool options: --reader opencv|fastcorner (default opencv: cv::imread, IMREAD_GRAYSCALE),
#   --kernels NAME,... (default every kernel this CPU runs; "auto" is the dispatcher's choice,
#   which FASTCORNER_KERNEL forces), --pattern 7_12|5_8 (OpenCV's wrong modes: they differ)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)  # image paths stay relative to the caller's directory
build=$repo/build-compare
options=() inputs=()
while [ $# -gt 0 ]; do
  case $1 in
    --reader|--kernels|--pattern) [ $# -ge 2 ] || { echo "compare-opencv.sh: $1 needs a value" >&2; exit 2; }
                                  options+=("$1" "$2"); shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "compare-opencv.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) inputs+=("$1"); shift ;;
  esac
done
[ ${#inputs[@]} -gt 0 ] || inputs=("$repo/data")
images=()
for input in "${inputs[@]}"; do
  if [ -d "$input" ]; then
    while IFS= read -r -d '' f; do images+=("$f"); done < <(find "$input" -maxdepth 1 -xtype f \
      \( -iname '*.png' -o -iname '*.jpg' -o -iname '*.jpeg' -o -iname '*.bmp' -o -iname '*.pgm' \
      -o -iname '*.ppm' \) -print0 | sort -z)
  elif [ -e "$input" ]; then
    images+=("$input")
  else
    echo "compare-opencv.sh: $input: no such file or directory" >&2; exit 2
  fi
done
[ ${#images[@]} -gt 0 ] || { echo "compare-opencv.sh: no images in ${inputs[*]}" >&2; exit 2; }
"$repo/scripts/install-deps.sh" core simd opencv
echo "== building tools/opencv_compare in $build/"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF \
  -DFASTCORNER_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target opencv_compare >/dev/null
"$build/tools/opencv_compare" "${options[@]}" "${images[@]}"
