# The command-line program and its image input/output library. libfastcorner never
# depends on anything here; the CLI, the tests and the tools link fastcorner_imageio.

# stb_image / stb_image_write (Debian: libstb-dev, headers in /usr/include/stb). The
# headers are architecture-independent, so a cross build may use the host's copy.
find_path(FASTCORNER_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
if(NOT FASTCORNER_STB_INCLUDE_DIR AND EXISTS /usr/include/stb/stb_image.h)
  set(FASTCORNER_STB_INCLUDE_DIR /usr/include/stb CACHE PATH "stb headers" FORCE)
endif()

add_library(fastcorner_imageio STATIC image_io.cpp staged_file.cpp stb_codec.cpp)
target_include_directories(fastcorner_imageio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fastcorner_imageio PUBLIC fastcorner)
target_compile_options(fastcorner_imageio PRIVATE -Wall -Wextra)
# 64-bit file sizes on 32-bit targets too (armv7): stat() of a file over 2 GiB failed there
# with EOVERFLOW instead of the reader's own answer.
target_compile_definitions(fastcorner_imageio PRIVATE _FILE_OFFSET_BITS=64)
# stb_image 2.27 leaves a palette's unused entries uninitialised (a PNG's PLTE or a BMP's
# colour table shorter than the indices the pixels use), so such a file decoded to stack
# garbage that changed from run to run. Zeroed locals make those
# pixels black, as libpng, and so cv::imread, reads them. Clang 14 wants a second flag.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-ftrivial-auto-var-init=zero FASTCORNER_AUTO_VAR_INIT_ZERO)
set(stb_zero_locals -ftrivial-auto-var-init=zero)
if(NOT FASTCORNER_AUTO_VAR_INIT_ZERO)
  set(stb_zero_locals -ftrivial-auto-var-init=zero
      -enable-trivial-auto-var-init-zero-knowing-it-will-be-removed-from-clang)
  check_cxx_compiler_flag("${stb_zero_locals}" FASTCORNER_AUTO_VAR_INIT_ZERO_CLANG)
  if(NOT FASTCORNER_AUTO_VAR_INIT_ZERO_CLANG)
    set(stb_zero_locals "")
    message(WARNING "the compiler cannot zero stb_image's locals: a short palette decodes to garbage")
  endif()
endif()
set(stb_options -w ${stb_zero_locals})
if(FASTCORNER_SANITIZE)
  # stb_image has benign UB that UBSan (with -fno-sanitize-recover) would abort on, e.g.
  # memcpy(NULL, src, 0) for an empty PNG IDAT chunk; keep ASan on it, drop UBSan.
  list(APPEND stb_options -fno-sanitize=undefined)
endif()
set_source_files_properties(stb_codec.cpp PROPERTIES COMPILE_OPTIONS "${stb_options}")
if(FASTCORNER_STB_INCLUDE_DIR AND EXISTS ${FASTCORNER_STB_INCLUDE_DIR}/stb_image_write.h)
  target_include_directories(fastcorner_imageio SYSTEM PRIVATE ${FASTCORNER_STB_INCLUDE_DIR})
  target_compile_definitions(fastcorner_imageio PRIVATE FASTCORNER_HAVE_STB)
  message(STATUS "fastcorner CLI: PNG/JPEG/BMP through stb_image (${FASTCORNER_STB_INCLUDE_DIR})")
else()
  message(WARNING "stb_image not found (Debian: libstb-dev): the CLI reads and writes PGM only")
endif()

# The `fastcorner` program.
add_executable(fastcorner_cli main.cpp arguments.cpp output_formats.cpp overlay.cpp)
set_target_properties(fastcorner_cli PROPERTIES OUTPUT_NAME fastcorner)
target_link_libraries(fastcorner_cli PRIVATE fastcorner_imageio fastcorner)
target_compile_options(fastcorner_cli PRIVATE -Wall -Wextra)
