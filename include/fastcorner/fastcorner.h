/* fastcorner: the C API, over the same engine as the C++ API (fastcorner.hpp).
 *
 * Plain structs, enums and status codes; no function ever aborts or prints. A detector
 * keeps its working buffers between calls, so a frame loop allocates nothing once it has
 * seen its widest frame (with threads, its tallest and its most keypoints too: the buffers
 * are rows of the width, and the bands and their lists follow the height). One detector per
 * thread. The contract is docs/SPEC.md. */
#ifndef FASTCORNER_FASTCORNER_H
#define FASTCORNER_FASTCORNER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Every enum has a last member of value 0x7fffffff that is never a valid value: it makes the
 * enum as wide as an int under -fshort-enums too (a default of some embedded toolchains), so
 * the structs below have the same layout for the caller as for the library. */
typedef enum fc_pattern {
  FC_PATTERN_9_16 = 0,
  FC_PATTERN_10_16,
  FC_PATTERN_11_16,
  FC_PATTERN_12_16,
  FC_PATTERN_7_12,
  FC_PATTERN_5_8,
  FC_PATTERN_INT_SIZED_ = 0x7fffffff
} fc_pattern;

typedef enum fc_comparison {
  FC_COMPARISON_STRICT = 0,
  FC_COMPARISON_INCLUSIVE,
  FC_COMPARISON_INT_SIZED_ = 0x7fffffff
} fc_comparison;
typedef enum fc_score {
  FC_SCORE_THRESHOLD = 0,
  FC_SCORE_SAD,
  FC_SCORE_NONE,
  FC_SCORE_INT_SIZED_ = 0x7fffffff
} fc_score;
typedef enum fc_nms {
  FC_NMS_STRICT = 0,
  FC_NMS_ASYMMETRIC,
  FC_NMS_NONE,
  FC_NMS_INT_SIZED_ = 0x7fffffff
} fc_nms;

/* Same values, same meaning as fastcorner::Status (fastcorner.hpp). Only FC_OK and
 * FC_TRUNCATED carry output; on every other status nothing was written. */
typedef enum fc_status {
  FC_OK = 0,
  FC_TRUNCATED,              /* more keypoints than `capacity`: the first `capacity` in raster
                                order were written, `found` counts all (capacity 0 counts) */
  FC_NULL_DATA,              /* image data NULL but the image is not empty */
  FC_NEGATIVE_SIZE,          /* width or height < 0 */
  FC_STRIDE_TOO_SMALL,       /* stride < width */
  FC_SIZE_OVERFLOW,          /* stride * height, or the working rows of this width, do not fit
                                in memory addresses (width at most INT_MAX - 8192) */
  FC_UNKNOWN_PATTERN,        /* pattern out of range */
  FC_THRESHOLD_OUT_OF_RANGE, /* 0..255 strict, 1..255 inclusive */
  FC_INVALID_OPTIONS,        /* an option out of range or an invalid combination (score none
                                without nms none, threads < 0) */
  FC_UNKNOWN_KERNEL,         /* no kernel has this name */
  FC_KERNEL_UNAVAILABLE,     /* the kernel is not compiled in or this CPU cannot run it */
  FC_OUT_OF_MEMORY,
  FC_INVALID_ARGUMENT,       /* a NULL detector, image or options, out NULL with capacity > 0,
                                out overlapping the image, or (fc_detect_rows) a row range
                                outside 0 <= y_begin <= y_end <= height */
  FC_STATUS_INT_SIZED_ = 0x7fffffff
} fc_status;

typedef struct fc_image {
  const uint8_t* data;
  int width;
  int height;
  ptrdiff_t stride; /* bytes, >= width */
} fc_image;

typedef struct fc_options {
  fc_pattern pattern;
  int threshold;
  fc_comparison comparison;
  fc_score score;
  fc_nms nms;
  const char* kernel; /* NULL or "auto" for the dispatcher's choice */
  int threads;        /* 1 = calling thread; 0 = one per core */
} fc_options;

typedef struct fc_keypoint {
  int32_t x;
  int32_t y;
  int32_t score;
} fc_keypoint;

typedef struct fc_result {
  fc_status status;
  size_t found;
  size_t written;
  const char* kernel;  /* static storage */
  const char* message; /* why, when status != FC_OK (static storage) */
} fc_result;

typedef struct fc_detector fc_detector;

/* Defaults: 9_16, threshold 20, strict comparison, threshold score, strict NMS, auto. */
fc_options fc_default_options(void);

/* NULL when out of memory. */
fc_detector* fc_detector_create(void);
void fc_detector_destroy(fc_detector* detector);

/* Writes at most `capacity` keypoints to `out` in raster order; `out` must not overlap the
 * image's pixels (FC_INVALID_ARGUMENT; the padding between rows may hold it). FC_OK: all of
 * them were written; FC_TRUNCATED: the first `capacity` were (their output is valid, and
 * `found` is the total, so out = NULL with capacity 0 counts); any other status: nothing was
 * written.
 * `result` may be NULL; the status is also returned. result->message is never NULL. */
fc_status fc_detect(fc_detector* detector, const fc_image* image, const fc_options* options,
                    fc_keypoint* out, size_t capacity, fc_result* result);

/* The band-level call, for callers with their own threads (one detector per thread): the
 * keypoints of fc_detect whose row y lies in [y_begin, y_end), exactly those fc_detect finds
 * in those rows. Concatenating the bands of a partition of [0, height) in order gives
 * fc_detect's output (each band reads the rows around it that its NMS needs). A range
 * outside 0 <= y_begin <= y_end <= height is FC_INVALID_ARGUMENT. The call runs on the
 * calling thread alone: options->threads must be >= 0 and is otherwise not used. Output,
 * statuses, `result` (may be NULL) and the rules for `out` are those of fc_detect. */
fc_status fc_detect_rows(fc_detector* detector, const fc_image* image, const fc_options* options,
                         int y_begin, int y_end, fc_keypoint* out, size_t capacity,
                         fc_result* result);

/* The radius of a pattern's circle (3, 2 or 1; 0 for a value that is no pattern): images
 * with a side below 2 * radius + 1 have no tested pixel. And its name ("9_16", ...; "" for
 * a value that is no pattern). */
int fc_pattern_radius(fc_pattern pattern);
const char* fc_pattern_name(fc_pattern pattern);

const char* fc_status_string(fc_status status);

/* Kernels in priority order (the rule that picks one: fastcorner.hpp, KernelInfo).
 * `supported` is whether this CPU and OS could run it, compiled in or not; a kernel runs
 * only where both `compiled` and `supported` are non-zero. */
size_t fc_kernel_count(void);
typedef struct fc_kernel_info {
  const char* name;
  const char* description;
  int compiled;
  int supported;
  int active;
} fc_kernel_info;
/* Returns FC_INVALID_ARGUMENT for an index out of range. */
fc_status fc_get_kernel_info(size_t index, fc_kernel_info* info);

/* The dispatcher's choice for `auto`, made once per process (fastcorner.hpp, DispatchInfo):
 * the kernel it runs, the value of FASTCORNER_KERNEL ("" if unset), why that value was not
 * honoured ("" if it was, or was not set) and the rule that chose the kernel. Static storage. */
typedef struct fc_dispatch_info {
  const char* active_kernel;
  const char* requested;
  const char* fallback_reason;
  const char* basis;
} fc_dispatch_info;
fc_dispatch_info fc_get_dispatch_info(void);

const char* fc_version(void);

#ifdef __cplusplus
}
#endif

#endif /* FASTCORNER_FASTCORNER_H */
