// ZeroPages<T>: a fixed array of T in an anonymous mapping of its own: zeros that take no RAM
// until a page of it is touched, when the kernel gives that page (a std::vector of the same
// size writes every page at once). For arrays a run may use little or none of: the script
// batcher's batch description, results and add queue (96 kB, which a vector's zeroing made 24
// page faults at every start-up, ~0.2 ms on a virtual machine).
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <span>
#include <type_traits>

namespace deco {

template <class T>
  requires std::is_trivial_v<T>
class ZeroPages {
 public:
  // Throws std::bad_alloc when the mapping fails.
  explicit ZeroPages(size_t size) : size_(size) {
    void* p = mmap(nullptr, bytes(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
  }
  ~ZeroPages() { munmap(data_, bytes()); }
  ZeroPages(const ZeroPages&) = delete;
  ZeroPages& operator=(const ZeroPages&) = delete;

  T* data() { return data_; }
  const T* data() const { return data_; }
  size_t size() const { return size_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  std::span<const T> span() const { return {data_, size_}; }

 private:
  size_t bytes() const { return size_ == 0 ? 1 : size_ * sizeof(T); }  // mmap refuses 0 bytes

  T* data_ = nullptr;
  size_t size_;
};

}  // namespace deco
