// The circles of docs/SPEC.md section 2, ring order k = 0 .. N-1, as compile-time (dx, dy):
// the one table every kernel and the pattern geometry read. Ring pixel k of the centre
// (x, y) is (x + dx[k], y + dy[k]), with y growing downwards.
//
// Plain constexpr data on purpose: ISA files include it without pulling in any inline
// function (docs/STYLE.md, pitfall 1), and a kernel's ring loads become
// [row pointer + x + dx] with the 2R + 1 row pointers in registers.
#ifndef FASTCORNER_SRC_CORE_CIRCLES_HPP
#define FASTCORNER_SRC_CORE_CIRCLES_HPP

namespace fastcorner {
namespace detail {

template <int N>
struct Circle;
template <>
struct Circle<16> {
  static constexpr int kRadius = 3;
  static constexpr signed char dx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
  static constexpr signed char dy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};
};
template <>
struct Circle<12> {
  static constexpr int kRadius = 2;
  static constexpr signed char dx[12] = {0, 1, 2, 2, 2, 1, 0, -1, -2, -2, -2, -1};
  static constexpr signed char dy[12] = {2, 2, 1, 0, -1, -2, -2, -2, -1, 0, 1, 2};
};
template <>
struct Circle<8> {
  static constexpr int kRadius = 1;
  static constexpr signed char dx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  static constexpr signed char dy[8] = {1, 1, 0, -1, -1, -1, 0, 1};
};

}  // namespace detail
}  // namespace fastcorner

#endif
