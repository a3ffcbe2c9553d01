#!/usr/bin/env bash
# ARM cross builds under qemu-user: the whole suite (but for the x86 kernels' cases) on
# aarch64 and on armv7 with NEON, and the same armv7 binaries on an emulated CPU without
# NEON (scalar must pass, NEON reported unsupported).
#
# Budget: emulation is ~10x slower than native, so the suite runs with
# FASTCORNER_TEST_SCALE=0.05 (500 random images per pattern and kernel instead of 10,000;
# every x86 kernel gets the full count in the native CI run). The three NEON kernels, which
# only these runs can test, then get the full 10,000 per pattern, all three on each image in
# one run (random_images below).
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/install-deps.sh core simd cross
start=$(date +%s)
export FASTCORNER_TEST_SCALE=${FASTCORNER_TEST_SCALE:-0.05}

# random_images QEMU TRIPLE BUILD KERNEL ALSO: the kernel's random images against the
# reference at the full 10,000 per pattern, and the kernels ALSO names (a comma-separated
# list) against the same reference keypoints image by image (FASTCORNER_TEST_ALSO,
# tests/test_random_equivalence.cpp). The reference is nearly all of a run's time, so three
# kernels cost little more than one. The suite has run the file's other, unscaled tests of
# each kernel; this one must run and pass in both shards, and not skip. qemu runs one
# thread, so the images go to two processes side by side (FASTCORNER_TEST_SHARD): half the
# time on armv7, where one process took 215 s for neon alone.
random_images() {
  local dir out0 out1 pid0 pid1 status=0 also
  dir=$(mktemp -d)
  FASTCORNER_TEST_SHARD=0/2 FASTCORNER_TEST_ALSO="$5" env -u FASTCORNER_TEST_SCALE "$1" -L "/usr/$2" \
    "$3/tests/test_random_equivalence" --gtest_filter="*MatchesReferenceOnRandomImages/$4" >"$dir/0" 2>&1 &
  pid0=$!
  FASTCORNER_TEST_SHARD=1/2 FASTCORNER_TEST_ALSO="$5" env -u FASTCORNER_TEST_SCALE "$1" -L "/usr/$2" \
    "$3/tests/test_random_equivalence" --gtest_filter="*MatchesReferenceOnRandomImages/$4" >"$dir/1" 2>&1 &
  pid1=$!
  wait "$pid0" || status=1
  wait "$pid1" || status=1
  out0=$(cat "$dir/0") out1=$(cat "$dir/1")
  rm -rf "$dir"
  for out in "$out0" "$out1"; do
    # each shard ran, passed, was not scaled, and took every kernel of ALSO
    [ "$status" -eq 0 ] && grep -Eq '\[  PASSED  \] [1-9][0-9]* tests?\.' <<<"$out" && ! grep -q SKIPPED <<<"$out" &&
      grep -q 'FASTCORNER_TEST_SHARD' <<<"$out" && ! grep -q 'FASTCORNER_TEST_SCALE' <<<"$out" ||
      { echo "$out0"; echo "$out1"; echo "40-cross: $4 did not pass at 10,000 images per pattern on $2" >&2; exit 1; }
    for also in ${5//,/ }; do
      grep -q "FASTCORNER_TEST_ALSO: $also too" <<<"$out" ||
        { echo "$out"; echo "40-cross: $also was not run beside $4 on $2" >&2; exit 1; }
    done
  done
  echo "== 40-cross: $4 and $5 vs reference, 10,000 images per pattern on $2 (two shards): passed"
}

# The dispatcher checks NEON alone (HWCAP_NEON on armv7, nothing on aarch64), so no NEON
# kernel's object may hold an instruction of a feature beyond it: a NEON CPU without it
# (a Cortex-A8 or A9 has no VFPv4 fused multiply-add, many cores no crypto) would fault.
# Highway builds its NEON target with +crypto on aarch64 and +neon-vfpv4 on armv7 (none of
# those instructions appeared, twenty-fifth session; a later Highway could emit them), and
# a compiler could put a vfma in the other two. qemu's default CPUs have all of it, so the
# runs below would not notice.
# A deny-list of the instructions of the features beyond NEON (ARMv8.1 to 8.6, crypto, SVE;
# on armv7 VFPv4 and the ARMv8 AArch32 additions): an object of a compiled-in kernel that
# is missing fails the check too.
neon_only() {  # OBJDUMP BUILD PATTERN
  local found object kernel listing
  for object in "${neon_objects[@]}"; do
    kernel=${object#src/*/CMakeFiles/fastcorner_kernel_}; kernel=${kernel%%.dir/*}
    if [ ! -f "$2/$object" ]; then
      if grep -Eq "^FASTCORNER_KERNEL_NAMES:INTERNAL=.* $kernel( |\$)" "$2/CMakeCache.txt"; then
        echo "40-cross: $kernel is compiled in but $2/$object is missing" >&2; exit 1
      fi
      echo "== 40-cross: $kernel not compiled in here: nothing to check"; continue
    fi
    listing=$("$1" -d "$2/$object")  # an objdump failure stops the step (set -e)
    # mnemonic and operands, one space between: "udot v0.4s, v1.16b, v2.16b"
    found=$(awk -F'\t' 'NF >= 3 {print $3 " " $4}' <<<"$listing" | { grep -Ec "$3" || [ $? -eq 1 ]; })
    [ "$found" -eq 0 ] ||
      { echo "40-cross: $2/$object has $found instructions beyond NEON ('$3')" >&2; exit 1; }
    echo "== 40-cross: $2/$object has no instruction beyond NEON"
  done
}
neon_objects=(src/neon/CMakeFiles/fastcorner_kernel_neon.dir/kernel_sources/neon_classify_neon.cpp.o
              src/xsimd/CMakeFiles/fastcorner_kernel_xsimd_neon.dir/kernel_sources/xsimd_neon_classify_neon.cpp.o
              src/hwy/CMakeFiles/fastcorner_kernel_hwy_neon.dir/kernel_sources/hwy_neon_classify_hwy.cpp.o)
a64_beyond_neon='^(aes[de]|aesi?mc|pmull2?|sha[0-9][a-z0-9]*|eor3|bcax|rax1|xar|sm3[a-z0-9]+|sm4[a-z]*|[su]dot|usdot|sudot|sqrdml[as]h|fml[as]l2?|[su]mmla|usmmla|bf(dot|mmla|mlal[bt]|cvtn?2?)|fcmla|fcadd|frint(32|64)[xz]|ld[1-4][bhwdq]|st[1-4][bhwdq])( |$)| z[0-9]+\.| p[0-9]+[/.]'
a32_beyond_neon='^(vfm[as]|vfnm[as]|vrint[anpmxzr]|vmaxnm|vminnm|vsel(eq|ge|gt|vs)|v[su]dot|vqrdml[as]h|crc32c?[bhw]|aes(e|d|mc|imc)|sha[0-9][a-z0-9]*|vcvt[anpm]|vcvtb|vcvtt)(\.[^ ]*)?( |$)|^vcvt\.(f16\.f32|f32\.f16) |^vmull\.p64 '

# The suite's cases of the x86 kernels (600 of 1,100: every kernel-parameterised test, for
# each of the ten) are left out of the ARM runs: they are not compiled there and would only
# skip, each in a qemu process of its own (about a minute of the two runs). The forcing
# tests, which check that FASTCORNER_KERNEL=avx2 falls back on ARM, still run.
x86_cases='/(sse2|avx2|avx512|avx512_vbmi2|xsimd_sse2|xsimd_avx2|xsimd_avx512|hwy_sse4|hwy_avx2|hwy_avx3)([^_a-z0-9]|$)'
# The NEON kernels' random images at 500 per pattern are left out too: random_images runs
# all three at the full count right after. So is the learned tree's exhaustive check of its
# 43 million 16-pixel configurations (tree_decide, plain C++ that only the tests call; the
# native and sanitizer runs have it): under qemu it took 24 and 36 s, the last test of
# each suite, with the other CPU idle.
left_out="$x86_cases|MatchesReferenceOnRandomImages/(neon|xsimd_neon|hwy_neon)([^_a-z0-9]|\$)|^LearnedTree\.Exact16PointTreesOnAll3To16Configurations\$"
CROSS_CTEST_ARGS="-E $left_out" scripts/cross-test.sh aarch64 build-cross-aarch64
random_images qemu-aarch64 aarch64-linux-gnu build-cross-aarch64 neon xsimd-neon,hwy-neon
neon_only aarch64-linux-gnu-objdump build-cross-aarch64 "$a64_beyond_neon"
echo "== 40-cross: aarch64 done ($(( $(date +%s) - start )) s)"
# armv7: the whole suite too, but for the x86 kernels' cases and most of those of reference
# and tree, the two plain C++ kernels no product runs (about 145 of the suite's 480 CPU-seconds
# under qemu-arm; the native and aarch64 runs have every case of theirs). Their guard-page and
# small-image cases stay, and the run without NEON below compares tree with reference on
# random images.
plain_cases='^(Kernels/(OpenCvGolden|OutputTest|NmsTest|SegmentTest|ScoreTest|ValidationTest)|AllKernels/(KernelEquivalence|Threads))\.[A-Za-z]+/(reference|tree)([^_a-z0-9]|$)'
CROSS_CTEST_ARGS="-E $left_out|$plain_cases" scripts/cross-test.sh armv7 build-cross-armv7
random_images qemu-arm arm-linux-gnueabihf build-cross-armv7 neon xsimd-neon,hwy-neon
neon_only arm-linux-gnueabihf-objdump build-cross-armv7 "$a32_beyond_neon"
echo "== 40-cross: armv7 done ($(( $(date +%s) - start )) s)"
# On the CPU without NEON the kernels that must run are scalar, tree and reference; the NEON
# ones must be skipped as unsupported, and dispatch must fall back. The rest of the suite,
# scalar's photograph and output tests included, already ran on armv7 above, so this run is
# the randomised comparisons and the dispatch tests (94 s for every scalar and reference
# test, 2026-12-14).
CROSS_CTEST_ARGS="-R (KernelEquivalence.*/(scalar|reference|neon|tree)|forcing|Forcing|KernelSelection)" \
  scripts/cross-test.sh armv7-noneon build-cross-armv7
echo "== 40-cross: armv7 without NEON done ($(( $(date +%s) - start )) s)"
