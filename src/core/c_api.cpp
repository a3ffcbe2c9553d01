// The C API: a thin layer over fastcorner::Detector. The enums have the same values on
// both sides (checked below), so options and statuses convert by cast.
#include "fastcorner/fastcorner.h"

#include <cstring>
#include <new>
#include <type_traits>

#include "fastcorner/fastcorner.hpp"

struct fc_detector {
  fastcorner::Detector detector;
};

static_assert(sizeof(fc_keypoint) == sizeof(fastcorner::Keypoint), "keypoint layouts differ");
static_assert(static_cast<int>(fastcorner::Status::invalid_argument) == FC_INVALID_ARGUMENT,
              "status values differ");
static_assert(static_cast<int>(fastcorner::Pattern::p5_8) == FC_PATTERN_5_8,
              "pattern values differ");

namespace {

// A C caller may store any int in an enum field. Reading it as the C++ enum type would be
// undefined for values outside the enumerators, so the bytes are read as the underlying
// type; validation then rejects what is out of range.
template <class CEnum, class CppEnum>
CppEnum enum_from_c(const CEnum& field) {
  std::underlying_type_t<CEnum> value;
  std::memcpy(&value, &field, sizeof value);
  return static_cast<CppEnum>(static_cast<int>(value));
}

// A detection call: the arguments checked and converted, `detect` run on them, the result
// copied out (result may be NULL).
template <class Detect>
fc_status run_call(fc_detector* detector, const fc_image* image, const fc_options* options,
                   fc_result* result, Detect detect) {
  fastcorner::Result r;
  if (detector == nullptr || image == nullptr || options == nullptr) {
    r.status = fastcorner::Status::invalid_argument;
    r.message = "detector, image and options must not be null";
  } else {
    const fastcorner::ImageView view{image->data, image->width, image->height, image->stride};
    fastcorner::Options o;
    o.pattern = enum_from_c<fc_pattern, fastcorner::Pattern>(options->pattern);
    o.threshold = options->threshold;
    o.comparison = enum_from_c<fc_comparison, fastcorner::Comparison>(options->comparison);
    o.score = enum_from_c<fc_score, fastcorner::Score>(options->score);
    o.nms = enum_from_c<fc_nms, fastcorner::Nms>(options->nms);
    o.kernel = options->kernel;
    o.threads = options->threads;
    r = detect(detector->detector, view, o);
  }
  if (result != nullptr) {
    result->status = static_cast<fc_status>(r.status);
    result->found = r.found;
    result->written = r.written;
    result->kernel = r.kernel;
    result->message = r.message;
  }
  return static_cast<fc_status>(r.status);
}

}  // namespace

extern "C" {

fc_options fc_default_options(void) {
  const fastcorner::Options d;
  fc_options o;
  o.pattern = static_cast<fc_pattern>(d.pattern);
  o.threshold = d.threshold;
  o.comparison = static_cast<fc_comparison>(d.comparison);
  o.score = static_cast<fc_score>(d.score);
  o.nms = static_cast<fc_nms>(d.nms);
  o.kernel = nullptr;
  o.threads = d.threads;
  return o;
}

fc_detector* fc_detector_create(void) {
  fc_detector* detector = new (std::nothrow) fc_detector;
  // A Detector whose own state could not be allocated answers every call with
  // out_of_memory; an empty frame asks it without work, so that NULL means what the header
  // says.
  if (detector != nullptr &&
      detector->detector.detect(fastcorner::ImageView{}, fastcorner::Options{}, nullptr, 0).status ==
          fastcorner::Status::out_of_memory) {
    delete detector;
    return nullptr;
  }
  return detector;
}

void fc_detector_destroy(fc_detector* detector) { delete detector; }

fc_status fc_detect(fc_detector* detector, const fc_image* image, const fc_options* options,
                    fc_keypoint* out, size_t capacity, fc_result* result) {
  return run_call(detector, image, options, result,
                  [&](fastcorner::Detector& d, const fastcorner::ImageView& view, const fastcorner::Options& o) {
                    return d.detect(view, o, reinterpret_cast<fastcorner::Keypoint*>(out), capacity);
                  });
}

fc_status fc_detect_rows(fc_detector* detector, const fc_image* image, const fc_options* options,
                         int y_begin, int y_end, fc_keypoint* out, size_t capacity,
                         fc_result* result) {
  return run_call(detector, image, options, result,
                  [&](fastcorner::Detector& d, const fastcorner::ImageView& view, const fastcorner::Options& o) {
                    return d.detect_rows(view, o, y_begin, y_end,
                                         reinterpret_cast<fastcorner::Keypoint*>(out), capacity);
                  });
}

int fc_pattern_radius(fc_pattern pattern) {
  return fastcorner::pattern_radius(enum_from_c<fc_pattern, fastcorner::Pattern>(pattern));
}

const char* fc_pattern_name(fc_pattern pattern) {
  return fastcorner::pattern_name(enum_from_c<fc_pattern, fastcorner::Pattern>(pattern));
}

const char* fc_status_string(fc_status status) {
  return fastcorner::status_name(enum_from_c<fc_status, fastcorner::Status>(status));
}

size_t fc_kernel_count(void) { return fastcorner::kernel_count(); }

fc_status fc_get_kernel_info(size_t index, fc_kernel_info* info) {
  if (info == nullptr || index >= fastcorner::kernel_count()) return FC_INVALID_ARGUMENT;
  const fastcorner::KernelInfo k = fastcorner::kernel_info(index);
  info->name = k.name;
  info->description = k.description;
  info->compiled = k.compiled;
  info->supported = k.supported;
  info->active = k.active;
  return FC_OK;
}

fc_dispatch_info fc_get_dispatch_info(void) {
  const fastcorner::DispatchInfo d = fastcorner::dispatch_info();
  return fc_dispatch_info{d.active_kernel, d.requested, d.fallback_reason, d.basis};
}

const char* fc_version(void) { return fastcorner::version(); }

}  // extern "C"
