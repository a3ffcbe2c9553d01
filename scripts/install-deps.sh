#!/usr/bin/env bash
# install-deps.sh [GROUP...]: installs the Debian 12 packages a fastcorner task needs, when
# missing. As root it runs apt-get (after apt-get update); otherwise it prints the exact
# apt-get line and exits 1.
#   core   compiler, CMake, GoogleTest, stb (image decoding for the CLI)   (default)
#   bench  Google Benchmark, OpenCV (the comparison)
#   simd   xsimd and Highway (the portable kernels)
#   eval   Eigen and OpenCV (repeatability evaluation)
#   cross  ARM cross compilers and qemu
#   cross-bench  the cross group, plus Google Benchmark for arm64 and armhf (Debian's
#          libbenchmark-dev:ARCH and libbenchmark1debian:ARCH, fetched with dpkg's multiarch
#          support and unpacked, not installed, into $FASTCORNER_CROSS_GBENCH_ROOT/<triple>,
#          default /opt/fastcorner-cross-gbench; docs/cross.md says why)
#   fuzz   clang and its runtime (libFuzzer)
set -euo pipefail
groups=("$@")
cross_bench=0
[ ${#groups[@]} -gt 0 ] || groups=(core)
pkgs=()
for g in "${groups[@]}"; do
  case "$g" in
    core) pkgs+=(g++ cmake make libgtest-dev libstb-dev pkg-config) ;;
    bench) pkgs+=(libbenchmark-dev libopencv-dev python3) ;;
    simd) pkgs+=(libxsimd-dev libhwy-dev) ;;
    eval) pkgs+=(libeigen3-dev libopencv-dev) ;;
    cross) pkgs+=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user googletest) ;;
    cross-bench) pkgs+=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user googletest)
                 cross_bench=1 ;;
    fuzz) pkgs+=(clang-14 libclang-rt-14-dev) ;;
    opencv) pkgs+=(libopencv-dev) ;;
    *) echo "install-deps.sh: unknown group '$g'" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "fastcorner needs: sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
[ "$cross_bench" -eq 1 ] || exit 0

# Google Benchmark for the ARM targets. `apt-get install libbenchmark-dev:arm64` would work
# (at the host's libc6 version: libc6:arm64=$(dpkg-query -W -f='${Version}' libc6), otherwise
# apt upgrades the host's libc6 to match), but it installs libc6:arm64 and libstdc++6:arm64
# into /lib/aarch64-linux-gnu, which the cross glibc's loader searches first, so every
# `qemu-aarch64 -L /usr/aarch64-linux-gnu` run on the machine would then mix the cross
# loader with another build of libc. Unpacking the two packages into a separate tree leaves
# the host and the cross sysroots as they were; the toolchain files take the tree through
# -DCMAKE_FIND_ROOT_PATH=<tree> (scripts/cross-bench.sh).
gbench_root=${FASTCORNER_CROSS_GBENCH_ROOT:-/opt/fastcorner-cross-gbench}
for arch in arm64 armhf; do
  case "$arch" in arm64) triple=aarch64-linux-gnu ;; armhf) triple=arm-linux-gnueabihf ;; esac
  tree=$gbench_root/$triple
  [ -f "$tree/.fastcorner-gbench" ] && continue
  if ! dpkg --print-foreign-architectures | grep -qx "$arch" \
     || ! apt-cache show "libbenchmark-dev:$arch" >/dev/null 2>&1; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "fastcorner needs: sudo dpkg --add-architecture $arch && sudo apt-get update" >&2
      exit 1
    fi
    dpkg --add-architecture "$arch"
    apt-get update -qq
  fi
  tmp=$(mktemp -d)
  [ "$(id -u)" -ne 0 ] || chown _apt "$tmp" 2>/dev/null || true  # as root apt downloads as _apt
  (cd "$tmp" && apt-get download -qq "libbenchmark-dev:$arch" "libbenchmark1debian:$arch")
  mkdir -p "$tree"
  for deb in "$tmp"/*.deb; do dpkg-deb -x "$deb" "$tree"; done
  dpkg-deb -f "$tmp"/libbenchmark-dev_*.deb Version >"$tree/.fastcorner-gbench"
  rm -rf "$tmp"
  echo "install-deps.sh: Google Benchmark $(cat "$tree/.fastcorner-gbench") for $arch in $tree" >&2
done
