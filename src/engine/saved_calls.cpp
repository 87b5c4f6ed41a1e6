#include "engine/saved_calls.h"

#include <algorithm>

namespace deco {

SavedCalls::Chunk SavedCalls::newChunk(size_t capacity) {
  return Chunk{std::unique_ptr<double[]>(new double[capacity]), capacity, 0};
}

uint64_t SavedCalls::append(ModuleId owner, size_t room) {
  size_t need = kHeader + room;
  if (chunks_.empty() || chunks_.back().capacity - chunks_.back().used < need) {
    // The tail of the last chunk stays unused (less than one record); a chunk is as large as
    // the arena so far, within [kMinChunk, kMaxChunk], or as the record.
    chunks_.push_back(newChunk(std::max(std::clamp(size_, kMinChunk, kMaxChunk), need)));
  }
  Chunk& c = chunks_.back();
  double* record = c.data.get() + c.used;
  record[0] = static_cast<double>(owner);
  record[1] = static_cast<double>(room);
  uint64_t offset = (static_cast<uint64_t>(chunks_.size()) << kChunkShift) | (c.used + kHeader);
  c.used += need;
  size_ += need;
  return offset;
}

void SavedCalls::put(SavedSpan& span, ModuleId owner, std::span<const double> calls) {
  if (calls.empty()) return release(span);
  open(span);
  add(span, owner, calls);
}

std::span<double> SavedCalls::add(SavedSpan& span, ModuleId owner, std::span<const double> calls) {
  size_t length = span.length + calls.size();
  if (!span.empty() && length > static_cast<size_t>(at(span.at)[-1])) {
    // The arena's last record (a render arriving in pieces) grows where it is while its chunk has room.
    Chunk& last = chunks_.back();
    uint64_t place = span.at & ((uint64_t{1} << kChunkShift) - 1);
    double& room = at(span.at)[-1];
    if ((span.at >> kChunkShift) == chunks_.size() && place + static_cast<size_t>(room) == last.used &&
        place + length <= last.capacity) {
      size_t more = length - static_cast<size_t>(room);
      last.used += more;
      size_ += more;
      room = static_cast<double>(length);
    }
  }
  if (span.empty() || length > static_cast<size_t>(at(span.at)[-1])) {
    uint64_t moved = append(owner, length);
    if (!span.empty()) {
      std::copy(at(span.at), at(span.at) + span.length, at(moved));
      dead_ += kHeader + static_cast<size_t>(at(span.at)[-1]);
    }
    span.at = moved;
  }
  double* to = at(span.at) + span.length;
  std::copy(calls.begin(), calls.end(), to);
  span.length = static_cast<uint32_t>(length);
  return {to, calls.size()};
}

void SavedCalls::release(SavedSpan& span) {
  if (span.empty()) return;
  dead_ += kHeader + static_cast<size_t>(at(span.at)[-1]);
  span = {};
}

void SavedCalls::compact(const std::function<SavedSpan*(ModuleId)>& spanOf) {
  std::vector<Chunk> old = std::move(chunks_);
  chunks_.clear();
  size_ = dead_ = 0;
  for (size_t k = 0; k < old.size(); ++k) {
    const double* data = old[k].data.get();
    for (size_t i = 0; i < old[k].used;) {
      auto owner = static_cast<ModuleId>(data[i]);
      auto room = static_cast<size_t>(data[i + 1]);
      SavedSpan* span = spanOf(owner);
      uint64_t was = (static_cast<uint64_t>(k + 1) << kChunkShift) | (i + kHeader);
      if (span && span->at == was) {  // live: moves down, its room shrunk to its calls
        span->at = append(owner, span->length);
        std::copy(data + i + kHeader, data + i + kHeader + span->length, at(span->at));
      }
      i += kHeader + room;
    }
    old[k] = {};  // what this chunk held has moved: its memory goes now
  }
}

}  // namespace deco
