# Example consumers of an INSTALLED fastcorner, as a separate project:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-examples && build-examples/count_corners_cpp
cmake_minimum_required(VERSION 3.16)
project(fastcorner_examples C CXX)

find_package(fastcorner 0.1 REQUIRED CONFIG)

add_executable(count_corners_c count_corners.c)
target_link_libraries(count_corners_c PRIVATE fastcorner::fastcorner)

add_executable(count_corners_cpp count_corners.cpp)
target_compile_features(count_corners_cpp PRIVATE cxx_std_14)  # ImageView{...}: an aggregate with defaults
target_link_libraries(count_corners_cpp PRIVATE fastcorner::fastcorner)
