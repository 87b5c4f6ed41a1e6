#include "render/command_data.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>

#include "render/page_populator.h"

namespace deco {

namespace {

// An array of kMappedBytes and more lives in a mapping of its own at a 2 MB boundary, a whole
// number of 2 MB pages long, marked for huge pages: moved by mremap to another boundary when it
// cannot grow where it is, it keeps them (glibc's realloc moves a block to wherever the kernel
// likes, and the pages of a block at an odd address are 4 KB ones: a fault each).
constexpr size_t kHugePage = size_t{2} << 20;
constexpr size_t kMappedBytes = 4 * kHugePage;

bool isMapped(size_t capacity) { return capacity * sizeof(double) >= kMappedBytes; }

// A free range of `bytes` (a multiple of kHugePage) at a 2 MB boundary, reserved; null if none.
void* reserveAligned(size_t bytes) {
  void* p = mmap(nullptr, bytes + kHugePage, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) return nullptr;
  auto start = reinterpret_cast<uintptr_t>(p), aligned = (start + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > start) munmap(p, aligned - start);
  if (start + kHugePage > aligned) munmap(reinterpret_cast<void*>(aligned + bytes), start + kHugePage - aligned);
  return reinterpret_cast<void*>(aligned);
}

}  // namespace

CommandData& CommandData::operator=(const CommandData& other) {
  if (this != &other) {
    clear();
    append(other);
  }
  return *this;
}

CommandData& CommandData::operator=(std::initializer_list<double> values) {
  clear();
  append(values);
  return *this;
}

CommandData::~CommandData() {
  if (watch_) {
    watch_->overwriting(*this, 0, SIZE_MAX);
    watch_->movedTo(nullptr);
  }
  populator_.reset();
  if (isMapped(capacity_)) munmap(data_, capacity_ * sizeof(double));
  else std::free(data_);
}

const double& CommandData::at(size_t i) const {
  if (i >= size_) throw std::out_of_range("CommandData::at: index " + std::to_string(i) + " past the end");
  return data_[i];
}

void CommandData::populateAhead(size_t size) {
  if (size <= size_ || !isMapped(size)) return;
  if (size > capacity_) {
    try {
      reallocate(std::max(size, 2 * capacity_));
    } catch (const std::bad_alloc&) {  // advice only: the writer's own growth will say if memory is short
      return;
    }
  }
  if (!populator_) populator_.reset(PagePopulator::start().release());
  if (!populator_) return;
  constexpr uintptr_t kPage = 4096;  // madvise takes whole pages: from the one the writer is in
  auto from = reinterpret_cast<uintptr_t>(data_ + size_) & ~(kPage - 1);
  auto to = (reinterpret_cast<uintptr_t>(data_ + size) + kPage - 1) & ~(kPage - 1);
  populator_->populate(reinterpret_cast<void*>(from), reinterpret_cast<void*>(to));
  populatedFrom_ = populatedTo_ ? std::min(populatedFrom_, size_) : size_;
  populatedTo_ = std::max(populatedTo_, size);
}

void CommandData::releaseUnreached() {
  if (!populator_) return;
  populator_->stop();
  constexpr size_t kPageDoubles = kHugePage / sizeof(double);
  auto pageEnd = [](size_t i) { return (i + kPageDoubles - 1) / kPageDoubles * kPageDoubles; };
  size_t from = pageEnd(std::max(size_, populatedFrom_)), to = std::min(pageEnd(populatedTo_), capacity_);
  if (to > from) {
    if (watch_) watch_->overwriting(*this, from, to);  // the doubles there go
    madvise(data_ + from, (to - from) * sizeof(double), MADV_DONTNEED);
  }
  populatedFrom_ = populatedTo_ = 0;
}

void CommandData::resize(size_t size) {
  if (size <= size_) {
    size_ = size;
    if (watch_) limit_ = std::min(limit_, size_);
    return;
  }
  size_t added = size - size_;
  std::fill_n(extend(added), added, 0.0);
}

void CommandData::append(std::span<const double> values) { insert(end(), values); }

double* CommandData::insert(const double* at, std::span<const double> values) {
  size_t where = static_cast<size_t>(at - data_), n = values.size();
  if (n == 0) return data_ + where;
  bool inside = values.data() >= data_ && values.data() < data_ + size_;
  if (inside && where != size_) {  // the values would move under the insertion: insert a copy
    CommandData copy(values);
    return insert(data_ + where, copy);
  }
  size_t from = inside ? static_cast<size_t>(values.data() - data_) : 0;  // found again after a reallocation
  if (limit_ - size_ < n || (watch_ && where < size_)) makeRoom(where, n);
  const double* source = inside ? data_ + from : values.data();
  std::memmove(data_ + where + n, data_ + where, (size_ - where) * sizeof(double));
  std::memcpy(data_ + where, source, n * sizeof(double));
  size_ += n;
  return data_ + where;
}

void CommandData::makeRoom(size_t from, size_t n) {
  size_t needed = size_ + n;
  if (needed < size_) throw std::bad_alloc();
  size_t watched = watch_ ? watch_->overwriting(*this, from, needed) : SIZE_MAX;
  if (needed > capacity_) grow(n);
  limit_ = std::min(capacity_, watched);
}

void CommandData::grow(size_t n) {
  size_t needed = size_ + n;
  if (needed < size_) throw std::bad_alloc();
  reallocate(std::max({needed, 2 * capacity_, size_t{16}}));
}

void CommandData::reallocate(size_t capacity) {
  if (watch_) watch_->overwriting(*this, size_, SIZE_MAX);  // a reallocation keeps the doubles up to the size only
  if (capacity > SIZE_MAX / sizeof(double) / 2) throw std::bad_alloc();
  if (!isMapped(capacity)) {
    auto* grown = static_cast<double*>(std::realloc(data_, capacity * sizeof(double)));
    if (!grown) throw std::bad_alloc();
    data_ = grown;
    capacity_ = capacity;
    if (!watch_) limit_ = capacity_;
    return;
  }
  size_t bytes = (capacity * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
  if (populator_) populator_->stop();  // nothing populates the mapping while it moves
  void* grown = MAP_FAILED;
  if (isMapped(capacity_)) {
    size_t old = capacity_ * sizeof(double);
    grown = mremap(data_, old, bytes, 0);  // where it is, when the range after it is free
    if (grown == MAP_FAILED) {
      void* target = reserveAligned(bytes);
      if (!target) throw std::bad_alloc();
      grown = mremap(data_, old, bytes, MREMAP_MAYMOVE | MREMAP_FIXED, target);
      if (grown == MAP_FAILED) {
        munmap(target, bytes);
        throw std::bad_alloc();
      }
    }
  } else {
    void* target = reserveAligned(bytes);
    if (!target) throw std::bad_alloc();
    grown = mmap(target, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
    if (grown == MAP_FAILED) {
      munmap(target, bytes);
      throw std::bad_alloc();
    }
    madvise(grown, bytes, MADV_HUGEPAGE);
    if (size_ > 0) std::memcpy(grown, data_, size_ * sizeof(double));
    std::free(data_);
  }
  data_ = static_cast<double*>(grown);
  capacity_ = bytes / sizeof(double);
  if (!watch_) limit_ = capacity_;
}

void CommandData::PopulatorRelease::operator()(PagePopulator* populator) const { delete populator; }

bool operator==(const CommandData& a, std::span<const double> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace deco
