# The performance comparison harness (Google Benchmark): every compiled kernel x pattern x
# NMS x photograph and size, cv::FAST on the same pixels when OpenCV is found, and the
# streaming-read floor. Not part of the library; scripts/bench.sh runs it and publishes
# docs/benchmarks.md.
#
# Cross builds find the target's Google Benchmark only inside CMAKE_FIND_ROOT_PATH (the
# toolchain files search the cross sysroot and any tree added with -DCMAKE_FIND_ROOT_PATH);
# scripts/install-deps.sh cross-bench unpacks Debian's arm64 and armhf packages into such a
# tree and scripts/cross-bench.sh passes it (docs/cross.md, "Benchmarks on a board").
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  if(CMAKE_CROSSCOMPILING)
    message(STATUS "fastcorner bench: no Google Benchmark for ${CMAKE_SYSTEM_PROCESSOR} in "
                   "CMAKE_FIND_ROOT_PATH (scripts/install-deps.sh cross-bench, then "
                   "scripts/cross-bench.sh); the harness is not built")
  else()
    message(STATUS "fastcorner bench: Google Benchmark not found (Debian: libbenchmark-dev, "
                   "scripts/install-deps.sh bench); the harness is not built")
  endif()
  return()
endif()
find_package(OpenCV QUIET COMPONENTS core imgproc features2d imgcodecs)

add_executable(fastcorner_bench
  bench_main.cpp
  comparison_cases.cpp
  photographs.cpp
  memory_floor.cpp
  opencv_fast.cpp)
target_link_libraries(fastcorner_bench PRIVATE fastcorner benchmark::benchmark)
target_include_directories(fastcorner_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fastcorner_bench PRIVATE -Wall -Wextra)
target_compile_definitions(fastcorner_bench PRIVATE
  FASTCORNER_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(CMAKE_CROSSCOMPILING)
  # Google Benchmark is a shared library in Debian: on a board, the binary finds a copy of
  # libbenchmark.so.1debian next to itself, or the board's own libbenchmark1debian.
  set_property(TARGET fastcorner_bench APPEND PROPERTY BUILD_RPATH "\$ORIGIN")
  message(STATUS "fastcorner bench: Google Benchmark ${benchmark_VERSION} for "
                 "${CMAKE_SYSTEM_PROCESSOR} from ${benchmark_DIR}")
endif()

# The floor is read with the widest loads this CPU has; the AVX2 reader is its own file,
# chosen at run time, so the harness still runs on an SSE2-only machine.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(fastcorner_bench PRIVATE memory_floor_avx2.cpp)
  set_source_files_properties(memory_floor_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(fastcorner_bench PRIVATE FASTCORNER_BENCH_AVX2_FLOOR=1)
endif()

if(TARGET fastcorner_imageio)
  target_link_libraries(fastcorner_bench PRIVATE fastcorner_imageio)
  target_compile_definitions(fastcorner_bench PRIVATE FASTCORNER_BENCH_IMAGEIO=1)
endif()
if(OpenCV_FOUND)
  target_link_libraries(fastcorner_bench PRIVATE ${OpenCV_LIBS})
  target_include_directories(fastcorner_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(fastcorner_bench PRIVATE FASTCORNER_BENCH_OPENCV=1)
  message(STATUS "fastcorner bench: comparing with OpenCV ${OpenCV_VERSION}")
else()
  message(STATUS "fastcorner bench: OpenCV not found; no cv::FAST comparison")
endif()
if(NOT TARGET fastcorner_imageio AND NOT OpenCV_FOUND)
  message(STATUS "fastcorner bench: no image reader (CLI off and no OpenCV): the harness "
                 "will find no photographs")
endif()
