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
# Highway's static target comes from every flag, global ones too, so the flags also switch
# off the next wider target's instructions (a global -march=native or -march=x86-64-v3
# raised the SSE4 and AVX2 objects to AVX2 and AVX3, and the AVX3 one to AVX3_DL, which
# classify_hwy.cpp's static_assert refuses). What is still not the intended target (for
# example HWY_DISABLED_TARGETS in CMAKE_CXX_FLAGS) leaves the kernel out with a warning.
function(fastcorner_add_hwy_kernel entry target)
  cmake_push_check_state(RESET)
  # the build type's flags too: try_compile applies its own configuration's, not the build's
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${CMAKE_CXX_FLAGS_${config}};${ARGN}")
  set(CMAKE_REQUIRED_INCLUDES ${hwy_include})
  set(defines "")
  foreach(d IN LISTS hwy_common_defines)
    list(APPEND defines -D${d})
  endforeach()
  set(CMAKE_REQUIRED_DEFINITIONS ${defines})
  # (the cached answer is keyed by the flags, so a change of CMAKE_CXX_FLAGS asks again)
  string(MD5 key "${CMAKE_CXX_FLAGS} ${CMAKE_REQUIRED_FLAGS}")
  string(SUBSTRING ${key} 0 8 key)
  check_cxx_source_compiles("
    #include <hwy/highway.h>
    static_assert(HWY_TARGET == ${target}, \"another static target\");
    int main() { return 0; }" FASTCORNER_HWY_${target}_STATIC_${key})
  cmake_pop_check_state()
  if(NOT FASTCORNER_HWY_${target}_STATIC_${key})
    message(WARNING "fastcorner: the flags ${ARGN} (with CMAKE_CXX_FLAGS and the build "
                    "type's) do not give Highway the static target ${target}; the ${entry} "
                    "kernel is left out")
    return()
  endif()
  set(hwy_kernels ${hwy_kernels} ${entry} PARENT_SCOPE)
  fastcorner_add_kernel(NAME ${entry} FLAGS ${ARGN} SOURCES classify_hwy.cpp
    DEFINES ${hwy_common_defines} FASTCORNER_HWY_ENTRY=${entry}
            FASTCORNER_HWY_EXPECTED_TARGET=${target})
  target_include_directories(fastcorner_kernel_${entry} SYSTEM PRIVATE ${hwy_include})
endfunction()

if(FASTCORNER_X86)
  fastcorner_add_hwy_kernel(hwy_sse4 HWY_SSE4 -msse4.2 -mno-avx)
  fastcorner_add_hwy_kernel(hwy_avx2 HWY_AVX2 -mavx2 -mno-avx512f)
  # (AVX3_DL needs VNNI, VBMI, VBMI2, VAES, VPCLMULQDQ, VPOPCNTDQ and BITALG: without VBMI
  # it is out of reach)
  fastcorner_add_hwy_kernel(hwy_avx3 HWY_AVX3 -mavx512f -mavx512vl -mavx512dq -mavx512bw -mno-avx512vbmi)
elseif(FASTCORNER_ARM)
  if(FASTCORNER_ARM64)
    fastcorner_add_hwy_kernel(hwy_neon HWY_NEON)
  else()
    fastcorner_add_hwy_kernel(hwy_neon HWY_NEON -mfpu=neon)  # ARMv7: this file only
  endif()
else()
  message(STATUS "Highway kernels: off (no Highway target set up for ${CMAKE_SYSTEM_PROCESSOR})")
  return()
endif()
list(JOIN hwy_kernels " " hwy_kernel_list)
message(STATUS "Highway kernels: ${hwy_kernel_list} (headers from ${FASTCORNER_HWY_INCLUDE_DIR})")
