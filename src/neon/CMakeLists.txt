# The ARM NEON kernel: aarch64 (where Advanced SIMD is part of the base ISA) and armv7 with
# NEON. On armv7 only this file gets -mfpu=neon; the float ABI comes from the toolchain
# flags, and the rest of the library stays at the baseline so it runs on CPUs without NEON.
option(FASTCORNER_WITH_NEON "Build the ARM NEON kernel (ARM targets only)" ON)
if(NOT FASTCORNER_ARM OR NOT FASTCORNER_WITH_NEON)
  return()
endif()

if(FASTCORNER_ARM64)
  set(neon_flags "")
else()
  set(neon_flags -mfpu=neon)
endif()

# (No semicolons in the probe: fastcorner_probe's arguments are a CMake list.)
fastcorner_probe(FASTCORNER_NEON_COMPILES FLAGS ${neon_flags} CODE "
  #include <arm_neon.h>
  int main() {
    if (vget_lane_u64(vreinterpret_u64_u8(vorr_u8(
            vget_low_u8(vqsubq_u8(vdupq_n_u8(7), vdupq_n_u8(1))),
            vget_high_u8(vminq_u8(vcgtq_u8(vdupq_n_u8(7), vdupq_n_u8(1)),
                                  vqaddq_u8(vdupq_n_u8(1), vdupq_n_u8(2)))))), 0)) {}
  }")

if(FASTCORNER_NEON_COMPILES)
  fastcorner_add_kernel(NAME neon FLAGS ${neon_flags} SOURCES classify_neon.cpp)
else()
  message(WARNING "fastcorner: the compiler cannot build NEON code; the neon kernel is left out")
endif()
