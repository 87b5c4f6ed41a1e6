// Counts the calls of the global operator new made on the calling thread, for tests that a hot
// path (a module added or removed) allocates nothing per call. The replacement operators are
// defined where a test file of the binary defines DECO_DEFINE_ALLOCATION_COUNTER before
// including this header: exactly one file per test binary (a replacement cannot be inline).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

namespace deco::test {

// Calls of operator new (any form) on this thread so far.
size_t allocationCount();

}  // namespace deco::test

#ifdef DECO_DEFINE_ALLOCATION_COUNTER
namespace deco::test {
namespace {
thread_local size_t allocations = 0;
void* counted(std::size_t size, std::size_t alignment) {
  ++allocations;
  if (size == 0) size = 1;
  void* p = alignment > alignof(std::max_align_t) ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                                                  : std::malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace
size_t allocationCount() { return allocations; }
}  // namespace deco::test

void* operator new(std::size_t size) { return deco::test::counted(size, 0); }
void* operator new[](std::size_t size) { return deco::test::counted(size, 0); }
void* operator new(std::size_t size, std::align_val_t a) { return deco::test::counted(size, static_cast<size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return deco::test::counted(size, static_cast<size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif
