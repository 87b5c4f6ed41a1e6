// ScriptModule: a Module whose methods are a scriptal object's produce/render. The object
// lives in the prelude's module registry at `slot`; calls go through the runtime. A model holds
// millions, so they are made in the runtime's pool (make) and go back to it when the engine
// deletes them (the destroying operator delete), without a heap allocation each, and each is
// 16 bytes: it names its runtime by its RuntimeIndex.
#pragma once

#include <cstdint>
#include <memory>
#include <new>

#include "core/chunked_pool.h"
#include "engine/module.h"
#include "script/runtime_index.h"

namespace deco {

class ScriptRuntime;

class ScriptModule : public Module {
 public:
  // flags: bit 0 = has produce, bit 1 = has render (as the prelude found them at addModule).
  static std::unique_ptr<ScriptModule> make(ScriptRuntime& runtime, int slot, int flags);
  ~ScriptModule() override;
  static void operator delete(ScriptModule* module, std::destroying_delete_t);

  bool hasProduce() const override { return flags_ & 1; }
  bool hasRender() const override { return flags_ & 2; }
  CallResult produce(Engine& engine) override;
  CallResult render(RenderAPI& api, const RenderCall& call) override;
  CallResult environment(Engine& engine, size_t environment) override;
  std::string name() const override;
  ModuleBatcher* batcher() override;
  int slot() const { return slot_; }

 private:
  friend class ChunkedPool<ScriptModule>;
  ScriptModule(ScriptRuntime& runtime, int slot, int flags);
  ScriptRuntime& rt() const { return RuntimeIndex::runtime(runtime_); }

  int32_t slot_;
  uint16_t runtime_;  // its runtime's RuntimeIndex
  uint8_t flags_;
};
static_assert(sizeof(ScriptModule) == 16);

}  // namespace deco
