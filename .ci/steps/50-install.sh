#!/usr/bin/env bash
# The drop-in static library: `cmake --install` into a temporary prefix, natively and for
# aarch64, then the examples in examples/ built against each installed tree both ways
# (find_package, from a C and C++ project and from a C-only one, and pkg-config) and run
# (the aarch64 ones under qemu). Also checks that
# the installed tree has exactly the promised files and that the examples need nothing at
# run time beyond the C and C++ standard libraries.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
scripts/install-deps.sh core cross
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
lib_only=(-DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF -DFASTCORNER_BUILD_CLI=OFF
          -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_TOOLS=OFF)

# install_tree NAME BUILD_DIR [cmake args]: builds the library in BUILD_DIR (reusing an
# earlier CI step's tree when there is one) and installs it into $tmp/NAME.
install_tree() {
  local name=$1 build=$2
  shift 2
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S . -B "$build" "${lib_only[@]}" "$@" >/dev/null
  fi
  cmake --build "$build" --target fastcorner -j"$(nproc)"
  cmake --install "$build" --prefix "$tmp/$name" >/dev/null
  for f in lib/libfastcorner.a include/fastcorner/fastcorner.h include/fastcorner/fastcorner.hpp \
           lib/cmake/fastcorner/fastcornerConfig.cmake lib/cmake/fastcorner/fastcornerConfigVersion.cmake \
           lib/cmake/fastcorner/fastcornerTargets.cmake lib/pkgconfig/fastcorner.pc \
           share/doc/fastcorner/LICENSE; do
    [ -f "$tmp/$name/$f" ] || { echo "50-install: $name: $f was not installed" >&2; exit 1; }
  done
  # Every member of the archive has a name of its own, so a product that merges it into its
  # own library (ar x, then ar rcs) keeps every kernel.
  local twice
  twice=$(ar t "$tmp/$name/lib/libfastcorner.a" | sort | uniq -d)
  [ -z "$twice" ] || { echo "50-install: $name: archive members with the same name: $twice" >&2; exit 1; }
  # Only fastcorner::fastcorner is exported: no kernel object library leaks into the set.
  if grep -q "fastcorner_kernel" "$tmp/$name"/lib/cmake/fastcorner/fastcornerTargets*.cmake; then
    echo "50-install: $name: a kernel object library is in the export set" >&2; exit 1
  fi
}

# check_needed FILE: the dynamic dependencies are the C and C++ runtimes only.
check_needed() {
  local extra
  extra=$(readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' |
          grep -vE '^(libc|libm|libstdc\+\+|libgcc_s|libpthread|ld-linux.*)\.so' || true)
  [ -z "$extra" ] || { echo "50-install: $1 needs $extra at run time" >&2; exit 1; }
}

# build_examples NAME RUNNER [cmake args] -- [make args]
build_examples() {
  local name=$1 runner=$2
  shift 2
  local cmake_args=() make_args=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do cmake_args+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  make_args=("$@")
  local prefix=$tmp/$name
  # find_package(fastcorner) from a separate project; the tree is moved first, to prove
  # the package is relocatable.
  mv "$prefix" "$prefix-moved"
  prefix=$prefix-moved
  cmake -S examples -B "$tmp/ex-cmake-$name" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" "${cmake_args[@]}" >/dev/null
  cmake --build "$tmp/ex-cmake-$name" -j"$(nproc)" >/dev/null
  # A project with only C enabled: the package must name the C++ runtime itself.
  cmake -S examples/c-only -B "$tmp/ex-c-only-$name" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" "${cmake_args[@]}" >/dev/null
  cmake --build "$tmp/ex-c-only-$name" >/dev/null
  # The same sources with pkg-config only (PKG_CONFIG_LIBDIR hides the host's .pc files).
  # (no mkdir first: the Makefile makes OUT itself)
  PKG_CONFIG_LIBDIR="$prefix/lib/pkgconfig" make -s -C examples OUT="$tmp/ex-pc-$name" "${make_args[@]}"
  for exe in "$tmp"/ex-cmake-"$name"/count_corners_c "$tmp"/ex-cmake-"$name"/count_corners_cpp \
             "$tmp"/ex-c-only-"$name"/count_corners_c_only \
             "$tmp"/ex-pc-"$name"/count_corners_c "$tmp"/ex-pc-"$name"/count_corners_cpp; do
    check_needed "$exe"
    out=$($runner "$exe")
    # First line only, without a pipe into head (under pipefail, echo may die of SIGPIPE).
    echo "$name $(basename "$(dirname "$exe")")/$(basename "$exe"): ${out%%$'\n'*}"
    grep -qE ': [1-9][0-9]* corners' <<<"$out" || { echo "50-install: $exe found no corners" >&2; exit 1; }
  done
}

start=$(date +%s)
native_build=build-install-native
[ -f build/CMakeCache.txt ] && native_build=build  # scripts/test.sh's tree, in CI
install_tree native "$native_build"
build_examples native ""
# A product that merges the archive into its own (ar x, ar rcs) keeps every kernel.
merge=$tmp/merge
mkdir -p "$merge"
(cd "$merge" && ar x "$tmp/native-moved/lib/libfastcorner.a" && ar rcs libproduct.a ./*.o)
cc -O2 -I"$tmp/native-moved/include" examples/count_corners.c "$merge/libproduct.a" -lstdc++ -lm -lpthread \
  -o "$merge/count_corners"
out=$("$merge/count_corners")
grep -qE ': [1-9][0-9]* corners' <<<"$out" || { echo "50-install: the merged archive's example failed" >&2; exit 1; }
echo "native merged archive: ${out%%$'\n'*}"
echo "== 50-install: native done ($(( $(date +%s) - start )) s)"

cross_build=build-install-aarch64
[ -f build-cross-aarch64/CMakeCache.txt ] && cross_build=build-cross-aarch64  # from 40-cross
tc=$root/cmake/toolchains/aarch64-linux-gnu.cmake
install_tree aarch64 "$cross_build" -DCMAKE_TOOLCHAIN_FILE="$tc"
# Under the toolchain's find-root mode ONLY, the installed tree joins the find root.
build_examples aarch64 "qemu-aarch64 -L /usr/aarch64-linux-gnu" \
  -DCMAKE_TOOLCHAIN_FILE="$tc" -DCMAKE_FIND_ROOT_PATH="$tmp/aarch64-moved" -- \
  CC=aarch64-linux-gnu-gcc CXX=aarch64-linux-gnu-g++
echo "== 50-install: aarch64 done ($(( $(date +%s) - start )) s)"
