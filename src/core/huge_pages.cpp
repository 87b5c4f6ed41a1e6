#include "core/huge_pages.h"

#include <sys/mman.h>

#include <cstdint>

namespace deco {
namespace {

size_t rounded(size_t bytes) { return (bytes + kHugePageSize - 1) / kHugePageSize * kHugePageSize; }

}  // namespace

void* allocateHugePages(size_t bytes) {
  size_t size = rounded(bytes);
  // One huge page more than asked, so that an aligned start lies inside; the ends are given back.
  void* mapped = mmap(nullptr, size + kHugePageSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  auto start = reinterpret_cast<uintptr_t>(mapped);
  uintptr_t aligned = (start + kHugePageSize - 1) / kHugePageSize * kHugePageSize;
  if (aligned > start) munmap(mapped, aligned - start);
  if (size_t tail = start + size + kHugePageSize - (aligned + size); tail > 0)
    munmap(reinterpret_cast<void*>(aligned + size), tail);
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // a kernel without them: small pages
  return reinterpret_cast<void*>(aligned);
}

void releaseHugePages(void* block, size_t bytes) { munmap(block, rounded(bytes)); }

}  // namespace deco
