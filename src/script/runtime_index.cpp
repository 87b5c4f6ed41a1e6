#include "script/runtime_index.h"

#include <array>
#include <mutex>
#include <stdexcept>

namespace deco {

namespace {

constexpr size_t kRuntimes = size_t{1} << 16;

// Written under the mutex as a runtime starts and goes; read without it, by the runtime's own
// modules, which exist only while it does.
std::array<ScriptRuntime*, kRuntimes> runtimes;
std::mutex taking;

}  // namespace

RuntimeIndex::RuntimeIndex(ScriptRuntime& runtime) {
  std::lock_guard lock(taking);
  size_t free = 0;
  while (free < kRuntimes && runtimes[free]) ++free;
  if (free == kRuntimes) throw std::runtime_error("more than 65536 script runtimes alive at once");
  runtimes[free] = &runtime;
  value_ = static_cast<uint16_t>(free);
}

RuntimeIndex::~RuntimeIndex() {
  std::lock_guard lock(taking);
  runtimes[value_] = nullptr;
}

ScriptRuntime& RuntimeIndex::runtime(uint16_t value) { return *runtimes[value]; }

}  // namespace deco
