// The patterns of docs/SPEC.md section 2 (the circles' tables: circles.hpp).
#ifndef FASTCORNER_SRC_CORE_PATTERNS_HPP
#define FASTCORNER_SRC_CORE_PATTERNS_HPP

#include <cstddef>

#include "fastcorner/fastcorner.hpp"
#include "kernel.hpp"

namespace fastcorner {
namespace detail {

struct PatternShape {
  int ring_size;  // N
  int arc;        // n
  int radius;
  const signed char* dx;  // per ring index: Circle<ring_size>::dx
  const signed char* dy;
};

bool valid_pattern(Pattern p) noexcept;
const PatternShape& pattern_shape(Pattern p) noexcept;  // p must be valid

// Fills the geometry fields of a job (ring offsets for `stride`: radius * stride must fit,
// as it does for an image of at least 2 radius + 1 rows that passed validation).
void set_job_geometry(Pattern p, std::ptrdiff_t stride, BandJob& job) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
