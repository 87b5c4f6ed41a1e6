#include "engine/saved_calls.h"

#include <algorithm>

namespace deco {

void SavedCalls::put(SavedSpan& span, ModuleId owner, std::span<const double> calls) {
  if (calls.empty()) return release(span);
  if (!span.empty() && calls.size() <= static_cast<size_t>(arena_[span.at - 1])) {
    std::copy(calls.begin(), calls.end(), arena_.begin() + static_cast<std::ptrdiff_t>(span.at));
    span.length = static_cast<uint32_t>(calls.size());
    return;
  }
  release(span);
  arena_.push_back(static_cast<double>(owner));
  arena_.push_back(static_cast<double>(calls.size()));
  span.at = arena_.size();
  span.length = static_cast<uint32_t>(calls.size());
  arena_.insert(arena_.end(), calls.begin(), calls.end());
}

void SavedCalls::release(SavedSpan& span) {
  if (span.empty()) return;
  dead_ += kHeader + static_cast<size_t>(arena_[span.at - 1]);
  span = {};
}

void SavedCalls::compact(const std::function<SavedSpan*(ModuleId)>& spanOf) {
  size_t out = 1;
  for (size_t i = 1; i < arena_.size();) {
    auto owner = static_cast<ModuleId>(arena_[i]);
    auto room = static_cast<size_t>(arena_[i + 1]);
    SavedSpan* span = spanOf(owner);
    if (span && span->at == i + kHeader) {  // live: moves down, its room shrunk to its calls
      arena_[out] = arena_[i];
      arena_[out + 1] = static_cast<double>(span->length);
      std::copy(arena_.begin() + static_cast<std::ptrdiff_t>(i + kHeader),
                arena_.begin() + static_cast<std::ptrdiff_t>(i + kHeader + span->length),
                arena_.begin() + static_cast<std::ptrdiff_t>(out + kHeader));
      span->at = out + kHeader;
      out += kHeader + span->length;
    }
    i += kHeader + room;
  }
  arena_.resize(out);
  if (arena_.capacity() > 2 * arena_.size()) arena_.shrink_to_fit();
  dead_ = 0;
}

}  // namespace deco
