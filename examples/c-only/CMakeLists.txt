# A consumer with no C++ enabled at all, linking the installed fastcorner with the C driver:
#   cmake -S examples/c-only -B build-c-only -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.16)
project(fastcorner_example_c_only C)

find_package(fastcorner 0.1 REQUIRED CONFIG)

add_executable(count_corners_c_only ../count_corners.c)
target_link_libraries(count_corners_c_only PRIVATE fastcorner::fastcorner)
