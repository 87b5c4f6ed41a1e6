// RuntimeIndex: a live ScriptRuntime's number among the process's runtimes, so that a record a
// model holds millions of (ScriptModule) names its runtime in 2 bytes instead of an 8-byte
// reference. A runtime takes the lowest free number as it starts (its member RuntimeIndex) and
// gives it back as it goes; at most 65,536 runtimes are alive at once.
#pragma once

#include <cstdint>

namespace deco {

class ScriptRuntime;

class RuntimeIndex {
 public:
  explicit RuntimeIndex(ScriptRuntime& runtime);
  ~RuntimeIndex();
  RuntimeIndex(const RuntimeIndex&) = delete;
  RuntimeIndex& operator=(const RuntimeIndex&) = delete;

  uint16_t value() const { return value_; }
  // The runtime alive under `value`.
  static ScriptRuntime& runtime(uint16_t value);

 private:
  uint16_t value_;
};

}  // namespace deco
