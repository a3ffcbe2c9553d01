# The Highway kernels: classify_hwy.cpp compiled once per Highway target, each as its own
# object library with that target's -m flags and HWY_COMPILE_ONLY_STATIC (Highway's static
# dispatch then compiles exactly that target). fastcorner's registry chooses among them at
# run time, so nothing links libhwy: Debian ships only libhwy.so, and libfastcorner.a must
# need nothing beyond the C/C++ runtime. Highway is used header-only.
#
# The AVX2 and AVX3 targets are built without BMI2/FMA/F16C and SSE4 without PCLMUL/AES
# (Highway's HWY_DISABLE_* switches): the kernel needs none of them, and the registry then
# checks exactly the instruction sets the -m flags allow.
#
# Cross builds hide /usr/include (find-root mode ONLY) and must not see the host's headers:
# they get a private copy of the (header-only, architecture-independent) hwy headers.
option(FASTCORNER_WITH_HWY "Build the portable Google Highway kernels (needs libhwy-dev)" ON)
if(NOT FASTCORNER_WITH_HWY)
  message(STATUS "Highway kernels: off (FASTCORNER_WITH_HWY=OFF)")
  return()
endif()

find_path(FASTCORNER_HWY_INCLUDE_DIR hwy/highway.h NO_CMAKE_FIND_ROOT_PATH)
if(NOT FASTCORNER_HWY_INCLUDE_DIR)
  message(STATUS "Highway kernels: off (hwy/highway.h not found; apt-get install libhwy-dev)")
  return()
endif()
set(hwy_include ${FASTCORNER_HWY_INCLUDE_DIR})
if(CMAKE_CROSSCOMPILING)
  set(hwy_include ${CMAKE_BINARY_DIR}/third_party/hwy-include)
  file(COPY ${FASTCORNER_HWY_INCLUDE_DIR}/hwy DESTINATION ${hwy_include}
       FILES_MATCHING PATTERN "*.h")
endif()

set(hwy_common_defines HWY_COMPILE_ONLY_STATIC=1 HWY_DISABLE_PCLMUL_AES=1
    HWY_DISABLE_BMI2_FMA=1 HWY_DISABLE_F16C=1)
set(hwy_kernels "")

# fastcorner_add_hwy_kernel(<entry namespace> <Highway target> <flags>...)
function(fastcorner_add_hwy_kernel entry target)
  fastcorner_add_kernel(NAME ${entry} FLAGS ${ARGN} SOURCES classify_hwy.cpp
    DEFINES ${hwy_common_defines} FASTCORNER_HWY_ENTRY=${entry}
            FASTCORNER_HWY_EXPECTED_TARGET=${target})
  target_include_directories(fastcorner_kernel_${entry} SYSTEM PRIVATE ${hwy_include})
endfunction()

if(FASTCORNER_X86)
  fastcorner_add_hwy_kernel(hwy_sse4 HWY_SSE4 -msse4.2)
  fastcorner_add_hwy_kernel(hwy_avx2 HWY_AVX2 -mavx2)
  fastcorner_add_hwy_kernel(hwy_avx3 HWY_AVX3 -mavx512f -mavx512vl -mavx512dq -mavx512bw)
  set(hwy_kernels hwy_sse4 hwy_avx2 hwy_avx3)
elseif(FASTCORNER_ARM)
  if(FASTCORNER_ARM64)
    fastcorner_add_hwy_kernel(hwy_neon HWY_NEON)
  else()
    fastcorner_add_hwy_kernel(hwy_neon HWY_NEON -mfpu=neon)  # ARMv7: this file only
  endif()
  set(hwy_kernels hwy_neon)
else()
  message(STATUS "Highway kernels: off (no Highway target set up for ${CMAKE_SYSTEM_PROCESSOR})")
  return()
endif()
message(STATUS "Highway kernels: ${hwy_kernels} (headers from ${FASTCORNER_HWY_INCLUDE_DIR})")
