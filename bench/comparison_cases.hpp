// The two kinds of measurement the harness registers.
//
// Both time their contenders inside the same benchmark iteration, one after the other, and
// report medians of the per-iteration times and of the per-iteration ratios: on a shared,
// noisy machine a burst of load then slows both sides of a ratio alike.
#ifndef FASTCORNER_BENCH_COMPARISON_CASES_HPP
#define FASTCORNER_BENCH_COMPARISON_CASES_HPP

#include <benchmark/benchmark.h>

#include <string>

#include "fastcorner/fastcorner.hpp"
#include "photographs.hpp"

namespace fastcorner_bench {

enum class OpenCvMode { none, optimized, baseline };  // baseline: cv::setUseOptimized(false)

// Where each timed frame comes from: the caches (the same frame every iteration, read by the
// contenders just before), or memory, as a camera's or a file's does: every contender's every
// frame is the next of enough copies of the photograph to fill 96 MB, more than the caches
// hold, so none of them has read it before.
enum class FrameSource { cached, memory };

// One frame through fastcorner (options, kernel), then the same frame through cv::FAST (if
// `opencv` != none and the options are 9_16 strict threshold-scored), then the floor read.
// Counters: ms, MPix_s, keypoints, floor_ms, x_floor; with OpenCV also cv_ms, cv_MPix_s,
// cv_keypoints, cv_x_floor, identical (1/0) and, only when identical, speedup (OpenCV time
// over fastcorner's). A mismatch is reported in the label instead of a ratio.
void compare_with_opencv(benchmark::State& state, const Frame& frame,
                         fastcorner::Options options, const std::string& kernel,
                         OpenCvMode opencv, FrameSource source = FrameSource::cached);

// The same frame and options on one thread and on `threads` threads, alternately, and as a
// yardstick the frame in `threads` bands on std::threads started per frame (detect_rows):
// what the machine gives a second thread at the moment, without fastcorner's pool.
// Counters: ms_1t, ms_Nt, speedup (median of paired 1-thread / N-thread times), MPix_s_Nt,
// ms_spawned, speedup_spawned, identical (1/0: the outputs are the same).
void compare_threads(benchmark::State& state, const Frame& frame, fastcorner::Options options,
                     const std::string& kernel, int threads);

// Two kernels on the same frame and options in the same iterations, taking turns to go
// first, each timed frame right after an untimed cv::FAST call on it where OpenCV is built in
// (as the matrix's frames follow one): the ratio of two kernels without the minutes between
// their matrix cases, in which a shared machine's speed moves. Counters: ms, twin_ms,
// vs_twin (median of the paired twin / kernel times: above 1, `kernel` is faster),
// keypoints; the two outputs must be identical (else an error).
void compare_kernels(benchmark::State& state, const Frame& frame, fastcorner::Options options,
                     const std::string& kernel, const std::string& twin);

}  // namespace fastcorner_bench

#endif
