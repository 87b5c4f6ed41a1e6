// CommandData: the doubles of a CommandList (render/command_list.h), one contiguous array with
// the std::vector API its readers and writers use, that grows without copying what it holds. A
// large one (8 MB and more) is a mapping of its own, at a 2 MB boundary and marked for huge
// pages, that grows by mremap — in place, or moved to another 2 MB boundary — so a recorded
// frame of hundreds of megabytes grows by moving its page tables: no memmove into fresh pages,
// never two copies resident at once (a std::vector copies it into a new block at every
// doubling), and its huge pages stay huge. Small arrays grow by realloc, as a vector's do.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <span>
#include <utility>

namespace deco {

class CommandData {
 public:
  using value_type = double;
  using size_type = size_t;
  using difference_type = std::ptrdiff_t;
  using reference = double&;
  using const_reference = const double&;
  using pointer = double*;
  using const_pointer = const double*;
  using iterator = double*;
  using const_iterator = const double*;

  CommandData() = default;
  CommandData(std::initializer_list<double> values) { append(values); }
  explicit CommandData(std::span<const double> values) { append(values); }
  CommandData(const CommandData& other) : CommandData(std::span<const double>(other)) {}
  CommandData(CommandData&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)),
        size_(std::exchange(other.size_, 0)),
        capacity_(std::exchange(other.capacity_, 0)) {}
  CommandData& operator=(const CommandData& other);
  CommandData& operator=(CommandData&& other) noexcept {
    CommandData taken(std::move(other));
    swap(taken);
    return *this;
  }
  CommandData& operator=(std::initializer_list<double> values);
  ~CommandData();

  double* data() { return data_; }
  const double* data() const { return data_; }
  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  double* begin() { return data_; }
  double* end() { return data_ + size_; }
  const double* begin() const { return data_; }
  const double* end() const { return data_ + size_; }
  double& operator[](size_t i) { return data_[i]; }
  const double& operator[](size_t i) const { return data_[i]; }
  // Throws std::out_of_range past the end.
  const double& at(size_t i) const;
  double& back() { return data_[size_ - 1]; }
  const double& back() const { return data_[size_ - 1]; }

  void clear() { size_ = 0; }  // the capacity (and its touched pages) stays, for the next frame
  void reserve(size_t capacity) {
    if (capacity > capacity_) reallocate(capacity);
  }
  // New elements are 0, as a vector's.
  void resize(size_t size);
  // `n` more elements, not initialised: the writer fills them. Returns the first.
  double* extend(size_t n) {
    if (capacity_ - size_ < n) grow(n);
    size_ += n;
    return data_ + size_ - n;
  }
  void push_back(double value) { *extend(1) = value; }
  // Appends `values` (which may lie in this array).
  void append(std::span<const double> values);
  void append(std::initializer_list<double> values) { append(std::span<const double>(values.begin(), values.size())); }
  // Inserts `values` (which may lie in this array) before `at`; returns where they begin.
  double* insert(const double* at, std::span<const double> values);
  double* insert(const double* at, std::initializer_list<double> values) {
    return insert(at, std::span<const double>(values.begin(), values.size()));
  }
  template <std::contiguous_iterator It>
  double* insert(const double* at, It first, It last) {
    return insert(at, std::span<const double>(std::to_address(first), static_cast<size_t>(last - first)));
  }
  template <std::contiguous_iterator It>
  void assign(It first, It last) {
    CommandData copy(std::span<const double>(std::to_address(first), static_cast<size_t>(last - first)));
    swap(copy);
  }
  void swap(CommandData& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
  }

  friend bool operator==(const CommandData& a, std::span<const double> b);

 private:
  // Room for `n` more elements: the capacity doubles, or becomes what is needed.
  void grow(size_t n);
  void reallocate(size_t capacity);

  double* data_ = nullptr;
  size_t size_ = 0;
  size_t capacity_ = 0;
};

}  // namespace deco
