# The xsimd kernels: one source template, one object library per architecture, each built
# with only its own flags. xsimd is header-only; its CMake target wrongly links "xtl", so only
# its include directory is used. Cross builds hide /usr/include (find-root mode ONLY) and must
# not see the host's headers, so they get a private copy of the architecture-independent
# xsimd headers in the build tree.
option(FASTCORNER_WITH_XSIMD "Build the portable xsimd kernels (needs libxsimd-dev)" ON)
if(NOT FASTCORNER_WITH_XSIMD)
  message(STATUS "xsimd kernels: off (FASTCORNER_WITH_XSIMD=OFF)")
  return()
endif()

find_path(FASTCORNER_XSIMD_INCLUDE_DIR xsimd/xsimd.hpp NO_CMAKE_FIND_ROOT_PATH)
if(NOT FASTCORNER_XSIMD_INCLUDE_DIR)
  message(STATUS "xsimd kernels: off (xsimd/xsimd.hpp not found; apt-get install libxsimd-dev)")
  return()
endif()
set(xsimd_include ${FASTCORNER_XSIMD_INCLUDE_DIR})
if(CMAKE_CROSSCOMPILING)
  set(xsimd_include ${CMAKE_BINARY_DIR}/third_party/xsimd-include)
  file(COPY ${FASTCORNER_XSIMD_INCLUDE_DIR}/xsimd DESTINATION ${xsimd_include})
endif()

set(xsimd_kernels "")
if(FASTCORNER_X86)
  fastcorner_add_kernel(NAME xsimd_sse2 FLAGS -msse2 SOURCES classify_sse2.cpp)
  fastcorner_add_kernel(NAME xsimd_avx2 FLAGS -mavx2 SOURCES classify_avx2.cpp)
  fastcorner_add_kernel(NAME xsimd_avx512 FLAGS -mavx512f -mavx512cd -mavx512dq -mavx512bw
                        SOURCES classify_avx512.cpp)
  set(xsimd_kernels xsimd_sse2 xsimd_avx2 xsimd_avx512)
  # Without optimisation GCC 12 defines some AVX-512 intrinsics as macros that cast their
  # arguments, and xsimd 8.1's AVX-512BW select passes them batches: a Debug build failed
  # ("invalid cast ... to '__v64qi'"). That one file is optimised a little in every
  # configuration but the optimised ones CMake defines (Debug, None as debhelper passes it,
  # a project's own such as Coverage: None failed too).
  target_compile_options(fastcorner_kernel_xsimd_avx512 PRIVATE
    $<$<NOT:$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>,$<CONFIG:MinSizeRel>>>:-O1>)
elseif(FASTCORNER_ARM)
  set(neon_flags "")
  if(NOT FASTCORNER_ARM64)
    set(neon_flags -mfpu=neon)  # ARMv7: NEON on this file only (docs/STYLE.md, pitfall 8)
  endif()
  fastcorner_add_kernel(NAME xsimd_neon FLAGS ${neon_flags} SOURCES classify_neon.cpp)
  set(xsimd_kernels xsimd_neon)
else()
  message(STATUS "xsimd kernels: off (no xsimd architecture for ${CMAKE_SYSTEM_PROCESSOR})")
  return()
endif()
foreach(k IN LISTS xsimd_kernels)
  target_include_directories(fastcorner_kernel_${k} SYSTEM PRIVATE ${xsimd_include})
endforeach()
message(STATUS "xsimd kernels: ${xsimd_kernels} (headers from ${FASTCORNER_XSIMD_INCLUDE_DIR})")
