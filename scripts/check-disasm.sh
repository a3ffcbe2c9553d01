#!/usr/bin/env bash
# check-disasm.sh [LIBRARY]: disassembles the static library and fails if an instruction
# needs more than the object it sits in was built for, or more than the function it sits in
# is named for. That is how code built with -mavx2 leaks into the baseline path
# (docs/STYLE.md, pitfall 1: an inline function or template instantiated in an ISA file and
# kept by the linker for everyone), and how a stray flag (-march=native, -mavx512vl in an
# AVX2 file) puts instructions a CPU lacks into a kernel it is told it can run.
#
# Each instruction is classed by its encoding and registers: AVX-512 when EVEX-encoded
# (first opcode byte 62), or touching zmm or a mask register %k; AVX when VEX-encoded
# (c4, c5) or touching ymm; anything else is the baseline. (EVEX covers AVX-512VL's xmm
# and ymm forms, which an AVX2 CPU cannot run either.)
# - The object: AVX-512 instructions only in the 512-bit kernels' objects (avx512_*,
#   avx512_vbmi2_*, xsimd_avx512_*, hwy_avx3_*), AVX ones only there or in the AVX2
#   kernels' (avx2_*, xsimd_avx2_*, hwy_avx2_*): the objects are named for their kernel
#   (cmake/kernels.cmake), the baseline ones for their source file.
# - The function: AVX only where its demangled name has an ISA token (avx2, avx512...,
#   Highway's N_AVX2 / N_AVX3..., namespaces such as fastcorner::avx2, template arguments
#   such as xsimd::avx2 or xsimd::avx), AVX-512 only with avx512... or N_AVX3..., so that a
#   COMDAT function the linker could give the baseline cannot carry them.
# The classes are three (baseline, AVX, AVX-512): an SSE2 object's SSSE3, SSE4 or POPCNT
# instruction, or a VBMI one in the avx512 object, is not seen; those kernels' instruction
# sets are held by their compile flags alone.
# So that the check can fail, it also insists on finding ymm in fastcorner::avx2 and zmm in
# fastcorner::avx512 when those kernels are compiled in.
#
# And every wide kernel's entry (fastcorner::<isa>::classify_band, isa naming AVX2 or wider)
# must hold a VZEROUPPER: a kernel that returns with dirty upper halves slows the baseline
# SSE code after it (docs/kernels-x86-log.md, seventh session).
set -euo pipefail
lib=${1:-build/libfastcorner.a}
[ -f "$lib" ] || { echo "check-disasm: no library at $lib" >&2; exit 2; }
command -v objdump >/dev/null || { echo "check-disasm: objdump not found (binutils)" >&2; exit 2; }

report=$(objdump -d -C "$lib" | awk -F'\t' '
  function lower(s) { return tolower(s) }
  /^In archive / { next }
  /^[^ \t].*:[ \t]+file format / {
    obj = $0; sub(/:[ \t]+file format.*/, "", obj)
    obj_level = obj ~ /^(avx512|avx512_vbmi2|xsimd_avx512|hwy_avx3)_/ ? 2 : obj ~ /^(avx2|xsimd_avx2|hwy_avx2)_/ ? 1 : 0
    next
  }
  /^[0-9a-f]+ <.*>:$/ {
    sym = $0; sub(/^[0-9a-f]+ </, "", sym); sub(/>:$/, "", sym)
    if (lower(sym) ~ /^fastcorner::[a-z0-9_]*avx(2|3|512)[a-z0-9_]*::classify_band\(/ &&
        sym !~ /^fastcorner::N_/ && !(sym in entry))  # N_AVX2:: is the Highway target, not an entry
      entry[sym] = 0
    next
  }
  NF < 3 || $1 !~ /^ *[0-9a-f]+:$/ { next }  # a long instruction'"'"'s second line of bytes
  {
    insn = $3
    if (insn ~ /vzeroupper/ && (sym in entry)) entry[sym]++
    bytes = $2; sub(/^((26|2e|36|3e|64|65|67) )+/, "", bytes)  # prefixes allowed before VEX/EVEX
    if (bytes ~ /^62 / || insn ~ /%zmm|%k[0-7]/) level = 2
    else if (bytes ~ /^c[45] / || insn ~ /%ymm/) level = 1
    else next
    s = lower(sym)
    # (xsimd::avx too: xsimd builds its AVX2 batches on its AVX ones, and in an unoptimised
    # build their conversions stay functions of their own, named for AVX)
    name_level = s ~ /(^|[^a-z0-9])(n_)?avx(3|512)/ ? 2 : s ~ /(^|[^a-z0-9])(n_)?avx(2|[^a-z0-9]|$)/ ? 1 : 0
    what = level == 2 ? "AVX-512" : "AVX"
    if (level > obj_level) bad[obj " :: " sym " (" what " in an object built for less)"]++
    else if (level > name_level) bad[obj " :: " sym " (" what " in a function not named for it)"]++
    if (insn ~ /%zmm/ && sym ~ /^(void )?fastcorner::avx512::/) own_zmm++
    if (insn ~ /%ymm/ && sym ~ /^(void )?fastcorner::avx2::/) own_ymm++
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
  echo "check-disasm: AVX or AVX-512 instructions outside the kernels built for them:" >&2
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
[ "$status" -eq 0 ] && echo "check-disasm: ok ($lib: $own_ymm ymm instructions in fastcorner::avx2, $own_zmm zmm in fastcorner::avx512, no VEX, EVEX, ymm, zmm or mask register outside the objects and functions built for them; $entries wide kernel entries, each with a VZEROUPPER)"
exit "$status"
