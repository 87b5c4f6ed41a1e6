// Huge pages: an allocator for the big arrays a run fills once (a 3D scene's vertices, hundreds of
// megabytes for millions of triangles), so that the kernel maps them 2 MiB at a time instead of
// 4 KiB. First-touch page faults were a quarter of a shaded PNG's run (about 10 µs each on a
// virtual machine): 84 MB of vertices are 20 000 faults in small pages, 42 in huge ones. The
// system's transparent huge pages are usually "madvise" only, so the allocator asks for them
// (madvise MADV_HUGEPAGE) on its own mappings; where the kernel has none it gets small pages, as
// malloc does. Blocks under kHugePageSize come from operator new. The memory is not zeroed by the
// allocator (the kernel's fresh pages are); std::vector<T, HugePageAllocator<T>> with reserve()
// and push_back writes every byte once.
#pragma once

#include <cstddef>
#include <new>

namespace deco {

constexpr size_t kHugePageSize = size_t(2) << 20;

// `bytes` (rounded up to kHugePageSize) of anonymous memory aligned on a huge page and advised
// for huge pages; throws std::bad_alloc when there is none.
void* allocateHugePages(size_t bytes);
void releaseHugePages(void* block, size_t bytes);

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    size_t bytes = n * sizeof(T);
    if (bytes < kHugePageSize) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(allocateHugePages(bytes));
  }
  void deallocate(T* block, size_t n) {
    size_t bytes = n * sizeof(T);
    if (bytes < kHugePageSize) return ::operator delete(block);
    releaseHugePages(block, bytes);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace deco
