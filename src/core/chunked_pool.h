// ChunkedPool: storage for many objects of one type without a heap allocation per object, for
// the records a model holds millions of (the engine's module entries, the script layer's
// modules). Objects live in chunks of kChunk places that are allocated once, never move and are
// kept until the pool goes, so an object's address is stable; the place of a destroyed object
// is reused by the next one made (the last freed first). A chunk's pages are touched only as
// its places are first used. The pool does not destroy objects still alive when it goes: their
// owner destroys them first.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace deco {

template <class T, size_t kChunk = 4096>
class ChunkedPool {
 public:
  ChunkedPool() = default;
  ChunkedPool(const ChunkedPool&) = delete;
  ChunkedPool& operator=(const ChunkedPool&) = delete;

  template <class... Args>
  T* make(Args&&... args) {
    Place* place = take();
    try {
      return ::new (static_cast<void*>(place->bytes)) T(std::forward<Args>(args)...);
    } catch (...) {
      give(place);
      throw;
    }
  }
  // Destroys an object made by this pool; its place is the next one made.
  void destroy(T* object) {
    object->~T();
    give(reinterpret_cast<Place*>(object));
  }
  // Objects alive.
  size_t size() const { return live_; }
  // Places in the chunks allocated so far.
  size_t capacity() const { return chunks_.size() * kChunk; }

 private:
  union Place {
    Place* next;  // while free
    alignas(T) std::byte bytes[sizeof(T)];
  };
  Place* take() {
    Place* place = free_;
    if (place) {
      free_ = place->next;
    } else {
      if (chunks_.empty() || used_ == kChunk) {
        chunks_.push_back(std::make_unique_for_overwrite<Place[]>(kChunk));
        used_ = 0;
      }
      place = &chunks_.back()[used_++];
    }
    ++live_;
    return place;
  }
  void give(Place* place) {
    place->next = free_;
    free_ = place;
    --live_;
  }

  std::vector<std::unique_ptr<Place[]>> chunks_;
  size_t used_ = 0;  // places of the last chunk handed out at least once
  Place* free_ = nullptr;
  size_t live_ = 0;
};

}  // namespace deco
