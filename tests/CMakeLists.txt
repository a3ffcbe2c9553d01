# The benchmark report's script (scripts/bench_report.py) on made-up results: no GoogleTest
# and no build needed, only Python 3, which scripts/bench.sh installs. A host script, so not
# in cross builds (whose tests run under the target's emulator; the native run has it).
if(NOT CMAKE_CROSSCOMPILING)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME bench_report COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_report.py)
  else()
    message(STATUS "Python 3 not found: the bench_report test is not run")
  endif()
endif()

# The GoogleTest suite. Natively it uses Debian's libgtest-dev; when cross-compiling it
# builds GoogleTest for the target from Debian's source package.
if(CMAKE_CROSSCOMPILING AND EXISTS /usr/src/googletest/CMakeLists.txt)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set(FASTCORNER_GTEST_LIBS gtest gtest_main)
else()
  find_package(GTest)
  if(NOT GTest_FOUND)  # optional, as the design card has it: the library builds without it
    message(WARNING "GoogleTest not found (Debian: libgtest-dev): the tests are not built")
    return()
  endif()
  set(FASTCORNER_GTEST_LIBS GTest::gtest GTest::gtest_main)
endif()
include(GoogleTest)

add_library(fastcorner_test_support STATIC support/test_images.cpp support/guarded_buffer.cpp)
target_include_directories(fastcorner_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(fastcorner_test_support PUBLIC fastcorner ${FASTCORNER_GTEST_LIBS})

# fastcorner_add_test(<name> <sources>...): one test binary, its cases discovered by ctest.
# test_tree holds the learned tree's exhaustive check, the longest case under the sanitizers
# (20 s): a high COST makes a parallel ctest start it first instead of ending the run with
# the other CPUs idle.
function(fastcorner_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fastcorner_test_support)
  target_compile_definitions(${name} PRIVATE FASTCORNER_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(cost "")
  if(name STREQUAL "test_tree")
    set(cost PROPERTIES COST 1000)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 ${cost})
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The program's own tests need the program (cli/, FASTCORNER_BUILD_CLI).
if(NOT TARGET fastcorner_cli)
  list(FILTER test_sources EXCLUDE REGEX "/test_(cli|image_io)\\.cpp$")
endif()
foreach(src IN LISTS test_sources)
  get_filename_component(name ${src} NAME_WE)
  fastcorner_add_test(${name} ${src})
endforeach()

# The threading test also reads the real photographs, through the CLI's image reader.
if(TARGET test_threads AND TARGET fastcorner_imageio)
  target_link_libraries(test_threads PRIVATE fastcorner_imageio)
  target_compile_definitions(test_threads PRIVATE FASTCORNER_HAVE_IMAGEIO=1)
endif()

# The CLI tests run the built program (under the cross emulator when cross-compiling) and
# read images with its image library.
if(TARGET test_image_io)
  target_link_libraries(test_image_io PRIVATE fastcorner_imageio)
endif()
if(TARGET test_cli)
  target_link_libraries(test_cli PRIVATE fastcorner_imageio)
  add_dependencies(test_cli fastcorner_cli)
  set(cli_emulator "")
  if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
    string(REPLACE ";" "|" cli_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")  # '|' between words
  endif()
  target_compile_definitions(test_cli PRIVATE FASTCORNER_CLI_PATH="$<TARGET_FILE:fastcorner_cli>"
    FASTCORNER_CLI_EMULATOR="${cli_emulator}")
endif()

# The contract tests the glob above cannot make: the C API compiled as C, FASTCORNER_KERNEL
# once per process, the OpenCV golden files (tests/contract.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/contract.cmake)
