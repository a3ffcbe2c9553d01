# The AVX-512BW kernel (x86 only). Off with -DFASTCORNER_WITH_AVX512=OFF; skipped with a
# warning when the compiler cannot build AVX-512BW intrinsics. Only F and BW: that is what
# the dispatcher checks (with the OS's opmask and ZMM state).
if(FASTCORNER_X86)
  option(FASTCORNER_WITH_AVX512 "Build the hand-written AVX-512BW kernel" ON)
  if(FASTCORNER_WITH_AVX512)
    fastcorner_probe(FASTCORNER_AVX512_COMPILES FLAGS -mavx512f -mavx512bw CODE "
      #include <immintrin.h>
      int main() { if (_mm512_test_epi8_mask(_mm512_min_epu8(_mm512_set1_epi8(3), _mm512_set1_epi8(4)),
                                             _mm512_adds_epu8(_mm512_set1_epi8(3), _mm512_set1_epi8(4)))) {} }")
    if(FASTCORNER_AVX512_COMPILES)
      fastcorner_add_kernel(NAME avx512 FLAGS -mavx512f -mavx512bw SOURCES classify_avx512.cpp suppress_avx512.cpp)
    else()
      message(WARNING "fastcorner: the compiler cannot build AVX-512BW code; the avx512 kernel is left out")
    endif()
  endif()
  # The same with lane compaction (VBMI2 byte compress/expand, VBMI byte permutes, and
  # POPCNT): the dispatcher checks all three CPUID bits.
  option(FASTCORNER_WITH_AVX512_VBMI2 "Build the hand-written AVX-512 VBMI2 kernel" ON)
  if(FASTCORNER_WITH_AVX512_VBMI2)
    fastcorner_probe(FASTCORNER_AVX512_VBMI2_COMPILES FLAGS -mavx512f -mavx512bw -mavx512vbmi -mavx512vbmi2 -mpopcnt CODE "
      #include <immintrin.h>
      int main() { if (_mm_popcnt_u64(_mm512_test_epi8_mask(_mm512_maskz_compress_epi8(5, _mm512_set1_epi8(3)),
                                                            _mm512_permutexvar_epi8(_mm512_set1_epi8(1),
                                                                                    _mm512_set1_epi8(2))))) {} }")
    if(FASTCORNER_AVX512_VBMI2_COMPILES)
      fastcorner_add_kernel(NAME avx512_vbmi2 FLAGS -mavx512f -mavx512bw -mavx512vbmi -mavx512vbmi2 -mpopcnt
                            SOURCES classify_avx512_vbmi2.cpp)
    else()
      message(WARNING "fastcorner: the compiler cannot build AVX-512 VBMI2 code; the avx512-vbmi2 kernel is left out")
    endif()
  endif()
endif()
