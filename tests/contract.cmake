# The contract tests that are not a plain GoogleTest binary per file (included from
# tests/CMakeLists.txt after the test_*.cpp glob):
#   - test_c_api: a C program over fastcorner.h, compiled as C99, and again as C89 with
#     -fshort-enums;
#   - forcing.<name>: test_forcing run once per kernel name with FASTCORNER_KERNEL set, since
#     the dispatcher reads it once per process;
#   - make_golden: the tool that writes tests/golden/*.csv with OpenCV (only when found), and
#     the OpenCV live comparison inside test_opencv_golden.

# ---- the C API, as C -------------------------------------------------------------------
add_executable(test_c_api ${CMAKE_CURRENT_SOURCE_DIR}/test_c_api.c)
set_target_properties(test_c_api PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF LINKER_LANGUAGE CXX)  # C++ linker: libfastcorner.a needs libstdc++
target_compile_options(test_c_api PRIVATE -Wall -Wextra -pedantic)
target_link_libraries(test_c_api PRIVATE fastcorner)
add_test(NAME c_api COMMAND test_c_api)
# The same program with the enums only as wide as their values need (-fshort-enums, the
# default of some embedded toolchains): the structs must keep the library's layout. As C89
# with -pedantic-errors, so that the header's promise of C89 is built too.
add_executable(test_c_api_short_enums ${CMAKE_CURRENT_SOURCE_DIR}/test_c_api.c)
set_target_properties(test_c_api_short_enums PROPERTIES C_STANDARD 90 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_compile_options(test_c_api_short_enums PRIVATE -Wall -Wextra -pedantic-errors -fshort-enums)
target_link_libraries(test_c_api_short_enums PRIVATE fastcorner)
add_test(NAME c_api_short_enums COMMAND test_c_api_short_enums)
# The C view of a FASTCORNER_KERNEL that is not honoured (fc_get_dispatch_info).
add_test(NAME c_api.unknown_kernel COMMAND test_c_api)
set_tests_properties(c_api.unknown_kernel PROPERTIES
  ENVIRONMENT "FASTCORNER_KERNEL=no-such-kernel")

# ---- FASTCORNER_KERNEL, one process per value ---------------------------------------------
# Every name in the registry (read from dispatch/registry.cpp, so new kernels are covered
# without editing this file), plus values that must fall back: a bogus name, "auto", empty.
if(TARGET test_forcing)
  file(STRINGS ${PROJECT_SOURCE_DIR}/dispatch/registry.cpp registry_lines
       REGEX "^ *\\{\"[A-Za-z0-9_-]+\", \"")
  set(forced_names "")
  foreach(line IN LISTS registry_lines)
    string(REGEX REPLACE "^ *\\{\"([A-Za-z0-9_-]+)\".*" "\\1" name "${line}")
    list(APPEND forced_names ${name})
  endforeach()
  list(REMOVE_DUPLICATES forced_names)
  list(JOIN forced_names "," forced_list)
  # FASTCORNER_WITH_<kernel>, as the library has them: KernelEntries.EachNameRunsItsOwnCode
  # checks the registry's functions against a table of its own.
  target_compile_definitions(test_forcing PRIVATE FASTCORNER_FORCING_NAMES="${forced_list}"
    ${FASTCORNER_KERNEL_DEFINES})
  foreach(name IN LISTS forced_names ITEMS bogus-kernel auto)
    add_test(NAME forcing.${name} COMMAND test_forcing --gtest_filter=ForcedByEnvironment.*)
    set_tests_properties(forcing.${name} PROPERTIES
      ENVIRONMENT "FASTCORNER_KERNEL=${name}")
  endforeach()
  add_test(NAME forcing.empty COMMAND test_forcing --gtest_filter=ForcedByEnvironment.*)
  set_tests_properties(forcing.empty PROPERTIES
    ENVIRONMENT "FASTCORNER_KERNEL=")
  # A value longer than the dispatcher's copy of it (63 bytes): reported cut, names no kernel.
  string(REPEAT "avx2" 25 long_value)
  add_test(NAME forcing.long_value COMMAND test_forcing --gtest_filter=ForcedByEnvironment.*)
  set_tests_properties(forcing.long_value PROPERTIES
    ENVIRONMENT "FASTCORNER_KERNEL=${long_value}")
endif()

# ---- OpenCV golden files -----------------------------------------------------------------
find_package(OpenCV QUIET COMPONENTS core features2d)
if(TARGET test_opencv_golden)
  target_compile_definitions(test_opencv_golden PRIVATE
    FASTCORNER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
  if(TARGET fastcorner_imageio)
    target_link_libraries(test_opencv_golden PRIVATE fastcorner_imageio)
    target_compile_definitions(test_opencv_golden PRIVATE FASTCORNER_HAVE_IMAGEIO=1)
  endif()
  if(OpenCV_FOUND AND NOT CMAKE_CROSSCOMPILING)
    target_include_directories(test_opencv_golden SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(test_opencv_golden PRIVATE opencv_core opencv_features2d)
    target_compile_definitions(test_opencv_golden PRIVATE FASTCORNER_HAVE_OPENCV=1)
  endif()
endif()
if(OpenCV_FOUND AND TARGET fastcorner_imageio AND NOT CMAKE_CROSSCOMPILING)
  add_executable(make_golden ${CMAKE_CURRENT_SOURCE_DIR}/golden/make_golden.cpp)
  target_include_directories(make_golden SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(make_golden PRIVATE fastcorner_imageio opencv_core opencv_features2d)
endif()
