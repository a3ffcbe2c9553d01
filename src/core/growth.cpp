// Container growth that reports running out of memory instead of throwing (growth.hpp).
// With thread_pool.cpp, the only file of the core library compiled with exceptions.
#include "growth.hpp"

namespace fastcorner {
namespace detail {

namespace {
// Runs `grow` and tells whether it completed; whatever it throws (std::bad_alloc, or
// std::length_error past max_size) means memory for it could not be had.
template <class Grow>
bool completed(Grow grow) noexcept {
  try {
    grow();
    return true;
  } catch (...) {
    return false;
  }
}
}  // namespace

bool append(std::vector<Keypoint>& v, const Keypoint* first, std::size_t n) noexcept {
  return completed([&] { v.insert(v.end(), first, first + n); });
}
bool append(std::vector<int>& v, int value) noexcept {
  return completed([&] { v.push_back(value); });
}
bool reserve(std::vector<Keypoint>& v, std::size_t n) noexcept {
  return completed([&] { v.reserve(n); });
}
bool replace(std::vector<Keypoint>& v, const std::vector<Keypoint>& from) noexcept {
  // reserve has no effect if it throws; assign within the capacity allocates nothing
  return completed([&] {
    v.reserve(from.size());
    v.assign(from.begin(), from.end());
  });
}
bool grow_to(std::vector<Workspace>& v, std::size_t n) noexcept {
  return v.size() >= n || completed([&] { v.resize(n); });
}
bool grow_to(std::vector<std::vector<Keypoint>>& v, std::size_t n) noexcept {
  return v.size() >= n || completed([&] { v.resize(n); });
}
bool grow_to(std::vector<Result>& v, std::size_t n) noexcept {
  return v.size() >= n || completed([&] { v.resize(n); });
}
bool grow_to(std::vector<int>& v, std::size_t n) noexcept {
  return v.size() >= n || completed([&] { v.resize(n); });
}
bool grow_to(std::vector<std::size_t>& v, std::size_t n) noexcept {
  return v.size() >= n || completed([&] { v.resize(n); });
}

}  // namespace detail
}  // namespace fastcorner
