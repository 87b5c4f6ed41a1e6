// SavedCalls: the engine's store of its modules' saved render calls (kModuleSaveRenderCalls,
// engine.h) — one arena of doubles for every module instead of a list of its own per module.
// A module's calls are a span of the arena (SavedSpan, kept in the module's record). Each
// record in the arena starts with a header [owner id, room], so that the arena can be compacted
// in one sweep that asks the engine which records are still someone's.
//
// A module that draws no more doubles than the record it has is written over in place: a render
// pass that redraws the same model allocates nothing and moves nothing. Other calls go to the
// end of the arena; the record they leave is dead until compact() reclaims it. A render's calls
// are written here as they arrive (open/add), without a list of their own in between.
//
// The arena is a list of chunks that never move once allocated (each as large as the arena
// before it, from 8 KB up to 8 MB, or as one record that is larger): growing it copies nothing,
// and the pages of a chunk are touched only as records fill it. A record lies in one chunk.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/module_id.h"

namespace deco {

// Where a module's saved calls are: `length` doubles from arena offset `at` (0: none). The
// offset names the chunk (above kChunkShift, counted from 1) and the place in it. 12 bytes on
// 4-byte alignment, so that the engine's record of a module (Entry) packs its 32-bit fields
// beside it rather than after 4 bytes of padding.
#pragma pack(push, 4)
struct SavedSpan {
  uint64_t at = 0;
  uint32_t length = 0;
  bool empty() const { return at == 0; }
};
#pragma pack(pop)
static_assert(sizeof(SavedSpan) == 12 && alignof(SavedSpan) == 4);

class SavedCalls {
 public:
  static constexpr size_t kHeader = 2;  // owner id, room
  static constexpr int kChunkShift = 40;
  static constexpr size_t kMinChunk = size_t{1} << 10;  // doubles
  static constexpr size_t kMaxChunk = size_t{1} << 20;

  // Saves `calls` as `owner`'s, in the record of `span` when they fit, else in a new record
  // (the old one is dead from now on). Empty calls release the span.
  void put(SavedSpan& span, ModuleId owner, std::span<const double> calls);
  // The same in pieces, as a module's render arrives (one piece per flush of the command
  // buffer): open() empties `span` and keeps its record's room, add() appends `calls` to it.
  // When they do not fit, the arena's last record grows where it is (as a new module's first
  // render arrives); any other moves what it holds to a new record at the end of the arena (the
  // old one is dead from then on). Returns where `calls` now are, for re-indexing their operands.
  void open(SavedSpan& span) { span.length = 0; }
  std::span<double> add(SavedSpan& span, ModuleId owner, std::span<const double> calls);
  // The record of `span` is dead; the span is empty.
  void release(SavedSpan& span);
  std::span<const double> calls(const SavedSpan& span) const {
    return span.empty() ? std::span<const double>() : std::span<const double>(at(span.at), span.length);
  }

  // Moves the live records together, in arena order. `spanOf(owner)` is the owner's span now,
  // null for an id that no longer has one; a record is live when that span points at it. Every
  // span handed out (calls()) is invalid afterwards.
  void compact(const std::function<SavedSpan*(ModuleId)>& spanOf);
  // Whether dead records take more room than live ones (compact() pays off).
  bool wasteful() const { return dead_ > 0 && dead_ >= size_ - dead_; }

  // Doubles in the arena's records (headers and dead records included), and in its dead records.
  size_t size() const { return size_; }
  size_t deadSize() const { return dead_; }

 private:
  struct Chunk {
    std::unique_ptr<double[]> data;  // not initialised: a page is touched when a record fills it
    size_t capacity = 0, used = 0;
  };
  double* at(uint64_t offset) const {
    return chunks_[(offset >> kChunkShift) - 1].data.get() + (offset & ((uint64_t{1} << kChunkShift) - 1));
  }
  // A new record of `room` doubles for `owner` at the end of the arena; returns its calls' offset.
  uint64_t append(ModuleId owner, size_t room);
  static Chunk newChunk(size_t capacity);

  std::vector<Chunk> chunks_;
  size_t size_ = 0;
  size_t dead_ = 0;
};

}  // namespace deco
