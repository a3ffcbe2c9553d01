#!/usr/bin/env bash
# check-disasm.sh [LIBRARY]: disassembles the static library and fails if a 256-bit (ymm)
# instruction lies in a function whose name does not name an AVX2-or-wider instruction set,
# or a 512-bit (zmm) instruction in one that does not name AVX-512. That is how code built
# with -mavx2 leaks into the baseline path (docs/STYLE.md, pitfall 1: an inline function or
# template instantiated in an ISA file and kept by the linker for everyone).
#
# A function may hold ymm when its demangled name has an ISA token: avx2, avx512..., or
# Highway's N_AVX2 / N_AVX3... (namespaces such as fastcorner::avx2, template arguments
# such as xsimd::avx2 or xsimd::avx); zmm only with avx512... or N_AVX3.... So that the check can fail,
# it also insists on finding ymm in fastcorner::avx2 and zmm in fastcorner::avx512 when
# those kernels are compiled in.
#
# And every wide kernel's entry (fastcorner::<isa>::classify_band, isa naming AVX2 or wider)
# must hold a VZEROUPPER: a kernel that returns with dirty upper halves slows the baseline
# SSE code after it (docs/kernels-x86.md, seventh session).
set -euo pipefail
lib=${1:-build/libfastcorner.a}
[ -f "$lib" ] || { echo "check-disasm: no library at $lib" >&2; exit 2; }
command -v objdump >/dev/null || { echo "check-disasm: objdump not found (binutils)" >&2; exit 2; }

report=$(objdump -d -C --no-show-raw-insn "$lib" | awk '
  function lower(s) { return tolower(s) }
  /^In archive / { next }
  /^[^ \t].*:[ \t]+file format / { obj = $1; sub(/:$/, "", obj); next }
  /^[0-9a-f]+ <.*>:$/ {
    sym = $0; sub(/^[0-9a-f]+ </, "", sym); sub(/>:$/, "", sym)
    if (lower(sym) ~ /^fastcorner::[a-z0-9_]*avx(2|3|512)[a-z0-9_]*::classify_band\(/ &&
        sym !~ /^fastcorner::N_/ && !(sym in entry))  # N_AVX2:: is the Highway target, not an entry
      entry[sym] = 0
    next
  }
  /vzeroupper/ { if (sym in entry) entry[sym]++ }
  /%ymm/ || /%zmm/ {
    s = lower(sym)
    # (xsimd::avx too: xsimd builds its AVX2 batches on its AVX ones, and in an unoptimised
    # build their conversions stay functions of their own, named for AVX)
    wide_ok = (s ~ /(^|[^a-z0-9])(n_)?avx(2|3|512|[^a-z0-9]|$)/)
    zmm_ok = (s ~ /(^|[^a-z0-9])(n_)?avx(3|512)/)
    if ($0 ~ /%zmm/) {
      if (!zmm_ok) bad[obj " :: " sym " (zmm)"]++
      if (sym ~ /^(void )?fastcorner::avx512::/) own_zmm++
    } else {
      if (!wide_ok) bad[obj " :: " sym " (ymm)"]++
      if (sym ~ /^(void )?fastcorner::avx2::/) own_ymm++
    }
  }
  END {
    n = 0
    for (k in bad) { print "BAD " bad[k] " instructions in " k; n++ }
    for (k in entry) { entries++; if (entry[k] == 0) print "DIRTY " k }
    print "ENTRIES " entries + 0
    print "OWN_YMM " own_ymm + 0
    print "OWN_ZMM " own_zmm + 0
  }')

status=0
if grep -q '^BAD ' <<<"$report"; then
  echo "check-disasm: wide vector instructions outside the kernels built for them:" >&2
  grep '^BAD ' <<<"$report" >&2
  status=1
fi
if grep -q '^DIRTY ' <<<"$report"; then
  echo "check-disasm: wide kernel entries without a VZEROUPPER on the way out:" >&2
  sed -n 's/^DIRTY /  /p' <<<"$report" >&2
  status=1
fi
entries=$(sed -n 's/^ENTRIES //p' <<<"$report")
symbols=$(nm -C "$lib" 2>/dev/null || true)
own_ymm=$(sed -n 's/^OWN_YMM //p' <<<"$report")
own_zmm=$(sed -n 's/^OWN_ZMM //p' <<<"$report")
if grep -q 'fastcorner::avx2::classify_band' <<<"$symbols" && [ "$own_ymm" -eq 0 ]; then
  echo "check-disasm: the avx2 kernel is compiled in but no ymm instruction was found in it:" \
       "the check is not seeing what it should" >&2
  status=1
fi
if grep -q 'fastcorner::avx512::classify_band' <<<"$symbols" && [ "$own_zmm" -eq 0 ]; then
  echo "check-disasm: the avx512 kernel is compiled in but no zmm instruction was found in it" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "check-disasm: ok ($lib: $own_ymm ymm instructions in fastcorner::avx2, $own_zmm zmm in fastcorner::avx512, none outside AVX2/AVX-512 code; $entries wide kernel entries, each with a VZEROUPPER)"
exit "$status"
