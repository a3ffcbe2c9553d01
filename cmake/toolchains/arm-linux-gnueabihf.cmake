# Cross build for 32-bit ARMv7 Linux, hard-float (Debian armhf), with g++-arm-linux-gnueabihf.
#
# The whole library is built for the armhf baseline (ARMv7-A, VFPv3-D16, no NEON), so it
# runs on any armhf CPU; only the NEON kernels' own files (src/neon, and xsimd-neon's and
# hwy-neon's) add -mfpu=neon, and the dispatcher runs them only where getauxval(AT_HWCAP)
# reports NEON. ctest runs the binaries through qemu-arm,
# whose default CPU has NEON.
#   cmake -S . -B build-armv7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(FASTCORNER_TARGET_TRIPLE arm-linux-gnueabihf)

set(CMAKE_C_COMPILER ${FASTCORNER_TARGET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FASTCORNER_TARGET_TRIPLE}-g++)
set(CMAKE_STRIP ${FASTCORNER_TARGET_TRIPLE}-strip CACHE FILEPATH "")
set(FASTCORNER_ARM_BASE_FLAGS "-march=armv7-a -mfpu=vfpv3-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${FASTCORNER_ARM_BASE_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${FASTCORNER_ARM_BASE_FLAGS}")

# Appended, so that -DCMAKE_FIND_ROOT_PATH=<prefix> can add an installed target tree.
list(APPEND CMAKE_FIND_ROOT_PATH /usr/${FASTCORNER_TARGET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# qemu-arm's default CPU has NEON; QEMU_CPU=cortex-r5f in the environment of ctest
# emulates an ARMv7 CPU with VFPv3-D16 and no NEON (HWCAP_NEON 0, NEON code dies with SIGILL).
# An absolute path: tests that spawn the CLI through the emulator use execve, not a PATH search.
find_program(FASTCORNER_QEMU qemu-arm)
if(NOT FASTCORNER_QEMU)
  set(FASTCORNER_QEMU qemu-arm)  # not installed yet: scripts/install-deps.sh cross
endif()
set(CMAKE_CROSSCOMPILING_EMULATOR "${FASTCORNER_QEMU};-L;/usr/${FASTCORNER_TARGET_TRIPLE}")
