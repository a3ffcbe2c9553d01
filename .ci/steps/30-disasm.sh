#!/usr/bin/env bash
# No AVX or AVX-512 instruction outside the kernels built for them (scripts/check-disasm.sh),
# and a check that the check fails on planted leaks.
# Uses the library of the main CI build when it is there; otherwise builds only the library.
set -euo pipefail
cd "$(dirname "$0")/../.."
case "$(uname -m)" in x86_64|i?86) ;; *) echo "30-disasm: not x86, nothing to check"; exit 0 ;; esac
command -v objdump >/dev/null || { export DEBIAN_FRONTEND=noninteractive; apt-get update -qq && apt-get install -y -qq binutils >/dev/null; }
lib=build/libfastcorner.a
if [ ! -f "$lib" ]; then
  scripts/install-deps.sh core
  cmake -S . -B build-disasm -DCMAKE_BUILD_TYPE=Release -DFASTCORNER_BUILD_TESTS=OFF \
    -DFASTCORNER_BUILD_BENCH=OFF -DFASTCORNER_BUILD_CLI=OFF -DFASTCORNER_BUILD_TOOLS=OFF >/dev/null
  cmake --build build-disasm -j"$(nproc)" --target fastcorner
  lib=build-disasm/libfastcorner.a
fi
scripts/check-disasm.sh "$lib"

# The check must be able to fail: each of three planted leaks, added to a copy of the
# library, must make it fail. An AVX-512VL compare into a mask on xmm registers (EVEX, no
# zmm) in a baseline object; a function named for AVX2 with ymm code in a baseline object
# (the name alone must not pass it); AVX-512VL ternary logic on ymm in an AVX2 kernel's
# object, as a stray -mavx512vl or -march=native would leave there.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/evex_xmm.cpp" <<'CPP'
#include <immintrin.h>
namespace fastcorner { namespace detail {
__attribute__((target("avx512vl,avx512bw"))) unsigned probe(const void* p, __m128i t) {
  return _mm_cmpgt_epu8_mask(_mm_loadu_si128(static_cast<const __m128i*>(p)), t);
}
} }
CPP
cat >"$tmp/named_avx2.cpp" <<'CPP'
#include <immintrin.h>
namespace fastcorner { namespace detail {
__attribute__((target("avx2"))) void probe_avx2_state(__m256i* p) { p[0] = _mm256_adds_epu8(p[0], p[1]); }
} }
CPP
cat >"$tmp/evex_in_avx2.cpp" <<'CPP'
#include <immintrin.h>
namespace fastcorner { namespace avx2 {
__attribute__((target("avx2,avx512vl"))) __m256i probe(__m256i a, __m256i b) {
  return _mm256_ternarylogic_epi32(a, b, a, 0x96);
}
} }
CPP
for planted in evex_xmm:validate_probe.cpp.o named_avx2:cpu_features_probe.cpp.o evex_in_avx2:avx2_probe.cpp.o; do
  src=${planted%%:*} obj=${planted#*:}
  g++ -O2 -c "$tmp/$src.cpp" -o "$tmp/$obj"
  cp "$lib" "$tmp/lib.a" && ar q "$tmp/lib.a" "$tmp/$obj"
  if scripts/check-disasm.sh "$tmp/lib.a" >"$tmp/out" 2>&1; then
    cat "$tmp/out"; echo "30-disasm: the check passed a library with a planted leak ($src in $obj)" >&2; exit 1
  fi
  echo "== 30-disasm: a planted leak ($src in $obj) is caught: $(grep -m1 '^BAD' "$tmp/out")"
done
