// CommandData: the doubles of a CommandList (render/command_list.h), one contiguous array with
// the std::vector API its readers and writers use, that grows without copying what it holds. A
// large one (8 MB and more) is a mapping of its own, at a 2 MB boundary and marked for huge
// pages, that grows by mremap — in place, or moved to another 2 MB boundary — so a recorded
// frame of hundreds of megabytes grows by moving its page tables: no memmove into fresh pages,
// never two copies resident at once (a std::vector copies it into a new block at every
// doubling), and its huge pages stay huge. Small arrays grow by realloc, as a vector's do.
// A large one can be told the size it is about to reach (populateAhead): a thread then makes
// the pages up to there resident (render/page_populator.h) while the caller still does other
// work, so its writer seldom waits for the kernel to zero a fresh page.
// An array can be watched (CommandWatch): the watch hears of every write over what it holds or
// past its end, and of its going, before they happen, and of its moving to another CommandData.
#pragma once

#include <cstdint>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <span>
#include <utility>

namespace deco {

class CommandData;
class PagePopulator;

// Someone else reads what a CommandData holds (the engine, modules' calls that are still only in
// the frame: engine/frame_calls.cpp). The array calls overwriting() before it writes doubles at
// or past the limit the watch last gave, and before it lets doubles go (reallocation, its end);
// writes through data(), begin() or operator[] are not watched.
class CommandWatch {
 public:
  virtual ~CommandWatch() = default;
  // The doubles [from, to) of `data` are about to be written over or to go (to = SIZE_MAX: all
  // from `from` on). Returns the position below which the array may write without asking.
  virtual size_t overwriting(const CommandData& data, size_t from, size_t to) = 0;
  // The watched doubles are in `data` now (the array they were in was moved or swapped); null:
  // the array is gone.
  virtual void movedTo(CommandData* data) = 0;
};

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
        capacity_(std::exchange(other.capacity_, 0)),
        limit_(std::exchange(other.limit_, 0)),
        watch_(std::exchange(other.watch_, nullptr)),
        populator_(std::move(other.populator_)),
        populatedFrom_(std::exchange(other.populatedFrom_, 0)),
        populatedTo_(std::exchange(other.populatedTo_, 0)) {
    if (watch_) watch_->movedTo(this);
  }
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

  void clear() {  // the capacity (and its touched pages) stays, for the next frame
    size_ = 0;
    if (watch_) limit_ = 0;  // the next write is over what the watch may read
  }
  void reserve(size_t capacity) {
    if (capacity > capacity_) reallocate(capacity);
  }
  // The array is about to hold `size` doubles, written a little at a time: its capacity becomes
  // at least that (as its growth would make it), and from 8 MB on another thread makes its
  // pages from the size up to `size` resident, as writing them would, while the caller goes on
  // (what it populated before and did not reach is not asked again). Nothing past `size`.
  void populateAhead(size_t size);
  // Gives back what populateAhead made resident past the size (whole huge pages the writer did
  // not reach): a guess of its growth that came out too large keeps no memory.
  void releaseUnreached();
  // New elements are 0, as a vector's.
  void resize(size_t size);
  // `n` more elements, not initialised: the writer fills them. Returns the first.
  double* extend(size_t n) {
    if (limit_ - size_ < n) makeRoom(size_, n);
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
    std::swap(limit_, other.limit_);
    std::swap(watch_, other.watch_);
    std::swap(populator_, other.populator_);
    std::swap(populatedFrom_, other.populatedFrom_);
    std::swap(populatedTo_, other.populatedTo_);
    if (watch_) watch_->movedTo(this);
    if (other.watch_) other.watch_->movedTo(&other);
  }
  // Tells `watch` of the writes from now on (null: no one); the next write asks it.
  void watch(CommandWatch* watch) {
    watch_ = watch;
    limit_ = watch ? size_ : capacity_;
  }
  const CommandWatch* watcher() const { return watch_; }

  friend bool operator==(const CommandData& a, std::span<const double> b);

 private:
  // Before `n` more elements, written from `from` on: the watch is told, and the capacity
  // doubles or becomes what is needed when it is short.
  void makeRoom(size_t from, size_t n);
  void grow(size_t n);
  void reallocate(size_t capacity);

  double* data_ = nullptr;
  size_t size_ = 0;
  size_t capacity_ = 0;
  size_t limit_ = 0;  // writes below it need no call: the capacity, or less for a watch (never below the size)
  CommandWatch* watch_ = nullptr;
  struct PopulatorRelease {
    void operator()(PagePopulator* populator) const;
  };
  // The mapping's, once populateAhead asked for pages (stopped before the mapping moves or goes).
  std::unique_ptr<PagePopulator, PopulatorRelease> populator_;
  size_t populatedFrom_ = 0, populatedTo_ = 0;  // what populateAhead asked for since the last release, in doubles
};

}  // namespace deco
