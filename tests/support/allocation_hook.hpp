// The global operator new and delete of a test binary, replaced so that the test sees every
// allocation: each one first calls fctest::allocation_refused(size), which the test defines;
// true makes it fail (std::bad_alloc, or nullptr for the nothrow forms). Include this in
// exactly one file of a binary (a test binary is one file here); it defines the operators.
#ifndef FASTCORNER_TESTS_SUPPORT_ALLOCATION_HOOK_HPP
#define FASTCORNER_TESTS_SUPPORT_ALLOCATION_HOOK_HPP

#include <cstddef>
#include <cstdlib>
#include <new>

namespace fctest {
bool allocation_refused(std::size_t size);  // defined by the test
}  // namespace fctest

void* operator new(std::size_t size) {
  if (!fctest::allocation_refused(size))
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return fctest::allocation_refused(size) ? nullptr : std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif
