// Growing the standard containers the detector keeps, without letting std::bad_alloc out.
//
// The library is built with -fno-exceptions and its API is noexcept, so an allocation that
// throws inside it would end the caller's process (std::terminate). Every container that
// grows while a frame is detected grows through these functions instead: they are compiled
// with exceptions (growth.cpp), catch the failure and report it as `false`, with the
// container as it was (the standard's strong guarantee for these operations), so that the
// caller can return Status::out_of_memory.
#ifndef FASTCORNER_SRC_CORE_GROWTH_HPP
#define FASTCORNER_SRC_CORE_GROWTH_HPP

#include <cstddef>
#include <vector>

#include "detector_impl.hpp"
#include "fastcorner/fastcorner.hpp"

namespace fastcorner {
namespace detail {

bool append(std::vector<Keypoint>& v, const Keypoint* first, std::size_t n) noexcept;
bool append(std::vector<int>& v, int value) noexcept;
bool reserve(std::vector<Keypoint>& v, std::size_t n) noexcept;
// v becomes a copy of `from`, or (false) stays as it was.
bool replace(std::vector<Keypoint>& v, const std::vector<Keypoint>& from) noexcept;
bool grow_to(std::vector<Workspace>& v, std::size_t n) noexcept;
bool grow_to(std::vector<std::vector<Keypoint>>& v, std::size_t n) noexcept;
bool grow_to(std::vector<Result>& v, std::size_t n) noexcept;
bool grow_to(std::vector<int>& v, std::size_t n) noexcept;
bool grow_to(std::vector<std::size_t>& v, std::size_t n) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
