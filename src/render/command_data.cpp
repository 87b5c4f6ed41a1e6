#include "render/command_data.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>

namespace deco {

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

CommandData::~CommandData() { std::free(data_); }

const double& CommandData::at(size_t i) const {
  if (i >= size_) throw std::out_of_range("CommandData::at: index " + std::to_string(i) + " past the end");
  return data_[i];
}

void CommandData::resize(size_t size) {
  if (size <= size_) {
    size_ = size;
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
  if (capacity_ - size_ < n) grow(n);
  const double* source = inside ? data_ + from : values.data();
  std::memmove(data_ + where + n, data_ + where, (size_ - where) * sizeof(double));
  std::memcpy(data_ + where, source, n * sizeof(double));
  size_ += n;
  return data_ + where;
}

void CommandData::grow(size_t n) {
  size_t needed = size_ + n;
  if (needed < size_) throw std::bad_alloc();
  reallocate(std::max({needed, 2 * capacity_, size_t{16}}));
}

void CommandData::reallocate(size_t capacity) {
  if (capacity > SIZE_MAX / sizeof(double)) throw std::bad_alloc();
  auto* grown = static_cast<double*>(std::realloc(data_, capacity * sizeof(double)));
  if (!grown) throw std::bad_alloc();
  data_ = grown;
  capacity_ = capacity;
}

bool operator==(const CommandData& a, std::span<const double> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace deco
