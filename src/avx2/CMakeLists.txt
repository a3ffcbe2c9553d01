# The AVX2 kernel (x86 only). Off with -DFASTCORNER_WITH_AVX2=OFF; skipped with a warning
# when the compiler cannot build AVX2 intrinsics. Only -mavx2, which in GCC also enables
# SSE3 to SSE4.2 and POPCNT: the dispatcher checks all of them (has_avx2 in
# dispatch/registry.cpp) and the OS's YMM state. No BMI/LZCNT/FMA flags.
if(FASTCORNER_X86)
  option(FASTCORNER_WITH_AVX2 "Build the hand-written AVX2 kernel" ON)
  if(FASTCORNER_WITH_AVX2)
    fastcorner_probe(FASTCORNER_AVX2_COMPILES FLAGS -mavx2 CODE "
      #include <immintrin.h>
      int main() { if (_mm256_testz_si256(_mm256_min_epu8(_mm256_set1_epi8(3), _mm256_set1_epi8(4)),
                                          _mm256_adds_epu8(_mm256_set1_epi8(3), _mm256_set1_epi8(4)))) {} }")
    if(FASTCORNER_AVX2_COMPILES)
      fastcorner_add_kernel(NAME avx2 FLAGS -mavx2 SOURCES classify_avx2.cpp suppress_avx2.cpp)
    else()
      message(WARNING "fastcorner: the compiler cannot build AVX2 code; the avx2 kernel is left out")
    endif()
  endif()
endif()
