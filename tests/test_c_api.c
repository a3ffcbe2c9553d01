/* The C API (include/fastcorner/fastcorner.h): default options, create/destroy, detection
 * with hand-checked output, bands of rows, truncation, every error status with nothing
 * written, the kernel list and per-call kernel forcing. A plain C program (no GoogleTest):
 * it prints each failed check and exits non-zero. Built twice (tests/contract.cmake): as
 * C99 with -pedantic, and as C89 with -pedantic-errors and -fshort-enums, so it keeps to
 * C89. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fastcorner/fastcorner.h"

static int failures = 0;

#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) {                                                   \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                    \
    }                                                                \
  } while (0)

enum { W = 24, H = 16, CAP = 8 };
static uint8_t pixels[W * H];

/* Dark dots (0) on a bright field (200): each is a corner with every arc 200 brighter,
 * strict threshold score 200 - 1 = 199; dots 5 apart never see each other's ring. */
static void draw_dots(void) {
  memset(pixels, 200, sizeof pixels);
  pixels[4 * W + 5] = 0;
  pixels[4 * W + 12] = 0;
  pixels[10 * W + 5] = 0;
  pixels[10 * W + 17] = 0;
}

static fc_image image(void) {
  fc_image img;
  img.data = pixels;
  img.width = W;
  img.height = H;
  img.stride = W;
  return img;
}

static void fill_sentinel(fc_keypoint* out, size_t n) {
  size_t i;
  for (i = 0; i < n; ++i) {
    out[i].x = -7;
    out[i].y = -7;
    out[i].score = -7;
  }
}

static int untouched(const fc_keypoint* out, size_t n) {
  size_t i;
  for (i = 0; i < n; ++i)
    if (out[i].x != -7 || out[i].y != -7 || out[i].score != -7) return 0;
  return 1;
}

/* A call that must fail with `want`, write nothing and explain itself. */
static void expect_error(fc_detector* det, const fc_image* img, const fc_options* o, fc_status want) {
  fc_keypoint out[CAP];
  fc_result r;
  fc_status s;
  fill_sentinel(out, CAP);
  s = fc_detect(det, img, o, out, CAP, &r);
  if (s != want) fprintf(stderr, "  expected status %d (%s), got %d (%s)\n", (int)want,
                         fc_status_string(want), (int)s, fc_status_string(s));
  CHECK(s == want);
  CHECK(r.status == want);
  CHECK(r.written == 0);
  CHECK(r.message != NULL && r.message[0] != '\0');
  CHECK(untouched(out, CAP));
}

static void test_defaults(void) {
  const fc_options o = fc_default_options();
  CHECK(o.pattern == FC_PATTERN_9_16);
  CHECK(o.threshold == 20);
  CHECK(o.comparison == FC_COMPARISON_STRICT);
  CHECK(o.score == FC_SCORE_THRESHOLD);
  CHECK(o.nms == FC_NMS_STRICT);
  CHECK(o.kernel == NULL);
  CHECK(o.threads == 1);
  CHECK(fc_version() != NULL && fc_version()[0] != '\0');
}

static void test_detect(fc_detector* det) {
  fc_image img = image();
  fc_options o = fc_default_options();
  fc_keypoint out[CAP];
  fc_result r;
  int pattern;
  draw_dots();
  for (pattern = FC_PATTERN_9_16; pattern <= FC_PATTERN_5_8; ++pattern) {
    o.pattern = (fc_pattern)pattern;
    fill_sentinel(out, CAP);
    CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK);
    CHECK(r.found == 4 && r.written == 4);
    CHECK(r.kernel != NULL && r.kernel[0] != '\0');
    /* Raster order: (5,4) (12,4) (5,10) (17,10), each scoring 199. */
    CHECK(out[0].x == 5 && out[0].y == 4 && out[0].score == 199);
    CHECK(out[1].x == 12 && out[1].y == 4 && out[1].score == 199);
    CHECK(out[2].x == 5 && out[2].y == 10 && out[2].score == 199);
    CHECK(out[3].x == 17 && out[3].y == 10 && out[3].score == 199);
    CHECK(untouched(out + 4, CAP - 4));
  }
  /* Inclusive: score = strict + 1 = 200. SAD, 9_16: 16 * (200 - 0 - 20) = 2880. */
  o = fc_default_options();
  o.comparison = FC_COMPARISON_INCLUSIVE;
  CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK && out[0].score == 200);
  o = fc_default_options();
  o.score = FC_SCORE_SAD;
  CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK && out[0].score == 2880);
  o.score = FC_SCORE_NONE;
  o.nms = FC_NMS_NONE;
  CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK && r.found == 4 && out[0].score == 0);
  /* The result pointer may be NULL. */
  o = fc_default_options();
  CHECK(fc_detect(det, &img, &o, out, CAP, NULL) == FC_OK);
}

/* Bands of rows: every partition of [0, H) into three bands (some empty), concatenated, gives
 * fc_detect's keypoints; a range outside [0, H) is refused and writes nothing. The dot at
 * (12,4) gets a weaker neighbour below it, (12,5), which the NMS suppresses: a band that
 * starts at row 5 must classify row 4 to know it. */
static void test_detect_rows(fc_detector* det) {
  fc_image img = image();
  fc_options o = fc_default_options();
  fc_keypoint whole[CAP], bands[CAP], out[CAP];
  fc_result r;
  size_t n = 0;
  int a, b;
  draw_dots();
  pixels[5 * W + 12] = 10; /* a corner of strict score 189 beside one of 199 */
  CHECK(fc_detect(det, &img, &o, whole, CAP, &r) == FC_OK && r.found == 4);
  o.nms = FC_NMS_NONE;
  CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK && r.found == 5); /* it is a corner */
  o.nms = FC_NMS_STRICT;
  for (a = 0; a <= H; ++a) {
    for (b = a; b <= H; ++b) {
      int cuts[4], band;
      cuts[0] = 0, cuts[1] = a, cuts[2] = b, cuts[3] = H;
      n = 0;
      fill_sentinel(bands, CAP);
      for (band = 0; band < 3; ++band) {
        CHECK(fc_detect_rows(det, &img, &o, cuts[band], cuts[band + 1], bands + n, CAP - n, &r) == FC_OK);
        n += r.written;
      }
      CHECK(n == 4 && memcmp(bands, whole, 4 * sizeof(fc_keypoint)) == 0 && untouched(bands + 4, CAP - 4));
    }
  }
  /* one band's keypoints are those of its rows only: rows [5, 11) hold (5,10) and (17,10) */
  CHECK(fc_detect_rows(det, &img, &o, 5, 11, out, CAP, &r) == FC_OK && r.written == 2);
  CHECK(out[0].x == 5 && out[0].y == 10 && out[1].x == 17 && out[1].y == 10);
  /* truncation and a NULL result as in fc_detect */
  CHECK(fc_detect_rows(det, &img, &o, 0, H, out, 1, &r) == FC_TRUNCATED && r.found == 4 && r.written == 1);
  CHECK(fc_detect_rows(det, &img, &o, 0, H, out, CAP, NULL) == FC_OK);
  {
    const int bad[][2] = {{-1, 4}, {4, 3}, {0, H + 1}};
    int i;
    for (i = 0; i < 3; ++i) {
      fill_sentinel(out, CAP);
      CHECK(fc_detect_rows(det, &img, &o, bad[i][0], bad[i][1], out, CAP, &r) == FC_INVALID_ARGUMENT);
      CHECK(r.written == 0 && r.message[0] != '\0' && untouched(out, CAP));
    }
  }
  CHECK(fc_detect_rows(NULL, &img, &o, 0, H, out, CAP, &r) == FC_INVALID_ARGUMENT);
  CHECK(fc_detect_rows(det, NULL, &o, 0, H, out, CAP, &r) == FC_INVALID_ARGUMENT);
  CHECK(fc_detect_rows(det, &img, NULL, 0, H, out, CAP, &r) == FC_INVALID_ARGUMENT);
}

static void test_patterns(void) {
  CHECK(fc_pattern_radius(FC_PATTERN_9_16) == 3 && fc_pattern_radius(FC_PATTERN_12_16) == 3);
  CHECK(fc_pattern_radius(FC_PATTERN_7_12) == 2 && fc_pattern_radius(FC_PATTERN_5_8) == 1);
  CHECK(strcmp(fc_pattern_name(FC_PATTERN_10_16), "10_16") == 0);
  CHECK(strcmp(fc_pattern_name(FC_PATTERN_5_8), "5_8") == 0);
  CHECK(fc_pattern_radius((fc_pattern)6) == 0 && fc_pattern_name((fc_pattern)6)[0] == '\0');
  CHECK(fc_pattern_radius((fc_pattern)-1) == 0 && fc_pattern_name((fc_pattern)-1)[0] == '\0');
}

static void test_truncation(fc_detector* det) {
  fc_image img = image();
  fc_options o = fc_default_options();
  fc_keypoint out[CAP];
  fc_result r;
  draw_dots();
  fill_sentinel(out, CAP);
  CHECK(fc_detect(det, &img, &o, out, 3, &r) == FC_TRUNCATED);
  CHECK(r.status == FC_TRUNCATED && r.found == 4 && r.written == 3);
  CHECK(out[2].x == 5 && out[2].y == 10); /* the first three in raster order */
  CHECK(untouched(out + 3, CAP - 3));
  /* Capacity 0 with a NULL buffer counts. */
  CHECK(fc_detect(det, &img, &o, NULL, 0, &r) == FC_TRUNCATED && r.found == 4 && r.written == 0);
  CHECK(fc_detect(det, &img, &o, out, 4, &r) == FC_OK);
}

static void test_errors(fc_detector* det) {
  fc_image img = image();
  fc_options o = fc_default_options();
  fc_image bad;
  fc_keypoint out[CAP];
  fc_result r;
  size_t i;
  draw_dots();

  bad = img;
  bad.data = NULL;
  expect_error(det, &bad, &o, FC_NULL_DATA);
  bad = img;
  bad.width = -1;
  expect_error(det, &bad, &o, FC_NEGATIVE_SIZE);
  bad = img;
  bad.height = -5;
  expect_error(det, &bad, &o, FC_NEGATIVE_SIZE);
  bad = img;
  bad.stride = W - 1;
  expect_error(det, &bad, &o, FC_STRIDE_TOO_SMALL);
  bad = img;
  bad.stride = PTRDIFF_MAX / 2;
  bad.height = 3;
  expect_error(det, &bad, &o, FC_SIZE_OVERFLOW);

  o.pattern = (fc_pattern)6;
  expect_error(det, &img, &o, FC_UNKNOWN_PATTERN);
  o = fc_default_options();
  o.threshold = 256;
  expect_error(det, &img, &o, FC_THRESHOLD_OUT_OF_RANGE);
  o.threshold = -1;
  expect_error(det, &img, &o, FC_THRESHOLD_OUT_OF_RANGE);
  o.threshold = 0;
  o.comparison = FC_COMPARISON_INCLUSIVE;
  expect_error(det, &img, &o, FC_THRESHOLD_OUT_OF_RANGE);
  o = fc_default_options();
  o.score = FC_SCORE_NONE; /* with NMS strict */
  expect_error(det, &img, &o, FC_INVALID_OPTIONS);
  o = fc_default_options();
  o.nms = (fc_nms)7;
  expect_error(det, &img, &o, FC_INVALID_OPTIONS);
  o = fc_default_options();
  o.kernel = "no-such-kernel";
  expect_error(det, &img, &o, FC_UNKNOWN_KERNEL);
  o = fc_default_options();
  for (i = 0; i < fc_kernel_count(); ++i) { /* any kernel this build or CPU cannot run */
    fc_kernel_info k;
    if (fc_get_kernel_info(i, &k) != FC_OK || (k.compiled && k.supported)) continue;
    o.kernel = k.name;
    expect_error(det, &img, &o, FC_KERNEL_UNAVAILABLE);
  }
  /* NULL output with capacity, NULL detector, image or options. */
  o = fc_default_options();
  CHECK(fc_detect(det, &img, &o, NULL, 4, &r) == FC_INVALID_ARGUMENT && r.message[0] != '\0');
  fill_sentinel(out, CAP);
  CHECK(fc_detect(NULL, &img, &o, out, CAP, &r) == FC_INVALID_ARGUMENT && untouched(out, CAP));
  CHECK(fc_detect(det, NULL, &o, out, CAP, &r) == FC_INVALID_ARGUMENT && untouched(out, CAP));
  CHECK(fc_detect(det, &img, NULL, out, CAP, &r) == FC_INVALID_ARGUMENT && untouched(out, CAP));
  CHECK(fc_detect(NULL, NULL, NULL, NULL, 0, NULL) == FC_INVALID_ARGUMENT);

  /* Every status has a distinct, non-empty description. */
  for (i = FC_OK; i <= FC_INVALID_ARGUMENT; ++i) {
    size_t j;
    const char* s = fc_status_string((fc_status)i);
    CHECK(s != NULL && s[0] != '\0');
    for (j = FC_OK; j < i; ++j) CHECK(strcmp(s, fc_status_string((fc_status)j)) != 0);
  }
}

/* The dispatcher's choice as C sees it: the active kernel of the list, the variable as set,
 * and a reason exactly when a set value was not honoured (contract.cmake runs this binary
 * with FASTCORNER_KERNEL=no-such-kernel too). Until the twenty-eighth session C had no way
 * to learn why its FASTCORNER_KERNEL was not honoured. */
static void test_dispatch_info(void) {
  const fc_dispatch_info d = fc_get_dispatch_info();
  const char* env = getenv("FASTCORNER_KERNEL");
  fc_kernel_info k;
  size_t i, active = 0;
  CHECK(d.active_kernel != NULL && d.requested != NULL && d.fallback_reason != NULL && d.basis != NULL);
  CHECK(d.basis[0] != '\0');
  CHECK(strcmp(d.requested, env != NULL ? env : "") == 0);
  for (i = 0; i < fc_kernel_count(); ++i)
    if (fc_get_kernel_info(i, &k) == FC_OK && k.active) {
      ++active;
      CHECK(strcmp(k.name, d.active_kernel) == 0);
    }
  CHECK(active == 1);
  if (env == NULL || env[0] == '\0') CHECK(d.fallback_reason[0] == '\0');
  if (env != NULL && strcmp(env, "no-such-kernel") == 0) {
    CHECK(strstr(d.fallback_reason, "names no kernel") != NULL);
    CHECK(strstr(d.basis, "FASTCORNER_KERNEL") == NULL);
  }
}

static void test_kernels(fc_detector* det) {
  fc_image img = image();
  fc_options o = fc_default_options();
  fc_keypoint out[CAP];
  fc_result r;
  fc_kernel_info k;
  size_t i, active = 0, usable = 0;
  draw_dots();
  CHECK(fc_kernel_count() >= 2);
  CHECK(fc_get_kernel_info(fc_kernel_count(), &k) == FC_INVALID_ARGUMENT);
  CHECK(fc_get_kernel_info(0, NULL) == FC_INVALID_ARGUMENT);
  for (i = 0; i < fc_kernel_count(); ++i) {
    CHECK(fc_get_kernel_info(i, &k) == FC_OK);
    CHECK(k.name != NULL && k.name[0] != '\0' && k.description != NULL);
    if (k.active) {
      ++active;
      CHECK(k.compiled && k.supported);
      o.kernel = NULL; /* auto runs the active kernel */
      CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK && strcmp(r.kernel, k.name) == 0);
    }
    if (!(k.compiled && k.supported)) continue;
    ++usable;
    /* Forced per call: it runs, says so, and gives the same four corners. */
    o.kernel = k.name;
    CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK);
    /* "hwy" runs, and names, the Highway target it stands for */
    CHECK(strcmp(r.kernel, k.name) == 0 || (strcmp(k.name, "hwy") == 0 && strncmp(r.kernel, "hwy-", 4) == 0));
    CHECK(r.found == 4 && out[3].x == 17 && out[3].y == 10 && out[3].score == 199);
  }
  CHECK(active == 1);
  CHECK(usable >= 2); /* scalar and reference at least */
  o.kernel = "auto";
  CHECK(fc_detect(det, &img, &o, out, CAP, &r) == FC_OK);
}

/* fc_options.threads: a negative count is an error with nothing written; four threads
 * give one thread's keypoints (on a frame big enough for the detector to use them). Until
 * the twenty-fifth session no C call set the field, so a C API that dropped it passed. */
enum { BW = 640, BH = 480, BCAP = 1 << 16 };
static uint8_t big[BW * BH];
static fc_keypoint one_thread[BCAP], four_threads[BCAP];

static void test_threads(fc_detector* det) {
  fc_image img;
  fc_options o = fc_default_options();
  fc_result r1, r4;
  uint32_t s = 12345;
  size_t i;
  for (i = 0; i < sizeof big; ++i) {
    s = s * 1103515245u + 12345u;
    big[i] = (uint8_t)(s >> 24);
  }
  img.data = big;
  img.width = BW;
  img.height = BH;
  img.stride = BW;
  o.threads = -1;
  expect_error(det, &img, &o, FC_INVALID_OPTIONS);
  o.threads = 1;
  CHECK(fc_detect(det, &img, &o, one_thread, BCAP, &r1) == FC_OK);
  CHECK(r1.found > 1000 && r1.written == r1.found);
  o.threads = 4;
  CHECK(fc_detect(det, &img, &o, four_threads, BCAP, &r4) == FC_OK);
  CHECK(r4.found == r1.found && r4.written == r1.written);
  CHECK(memcmp(one_thread, four_threads, r1.written * sizeof(fc_keypoint)) == 0);
}

int main(void) {
  fc_detector* det = fc_detector_create();
  fc_detector* other;
  CHECK(det != NULL);
  if (det == NULL) return 1;
  /* every enum as wide as an int, whatever the compiler's enum sizing (-fshort-enums) */
  CHECK(sizeof(fc_pattern) == sizeof(int) && sizeof(fc_comparison) == sizeof(int));
  CHECK(sizeof(fc_score) == sizeof(int) && sizeof(fc_nms) == sizeof(int) && sizeof(fc_status) == sizeof(int));
  test_defaults();
  test_detect(det);
  test_truncation(det);
  test_detect_rows(det);
  test_patterns();
  test_errors(det);
  test_kernels(det);
  test_dispatch_info();
  test_threads(det);
  /* A second detector lives alongside the first; a message outlives the detector that gave
     it (static storage: under ASan a message in the detector's memory fails here). */
  other = fc_detector_create();
  CHECK(other != NULL);
  {
    fc_image img = image();
    fc_options o = fc_default_options();
    fc_result r;
    char copy[256];
    o.threshold = 300;
    CHECK(fc_detect(other, &img, &o, NULL, 0, &r) == FC_THRESHOLD_OUT_OF_RANGE);
    strncpy(copy, r.message, sizeof copy - 1);
    copy[sizeof copy - 1] = '\0';
    fc_detector_destroy(other);
    CHECK(r.message[0] != '\0' && strcmp(r.message, copy) == 0);
  }
  fc_detector_destroy(det);
  if (failures == 0) printf("test_c_api: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
