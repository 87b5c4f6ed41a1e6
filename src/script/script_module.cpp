#include "script/script_module.h"

#include "core/constants.h"
#include "render/command_list.h"
#include "script/runtime.h"

namespace deco {

std::unique_ptr<ScriptModule> ScriptModule::make(ScriptRuntime& runtime, int slot, int flags) {
  return std::unique_ptr<ScriptModule>(runtime.modulePool().make(runtime, slot, flags));
}

ScriptModule::ScriptModule(ScriptRuntime& runtime, int slot, int flags)
    : slot_(slot), runtime_(runtime.index()), flags_(static_cast<uint8_t>(flags)) {}

ScriptModule::~ScriptModule() { rt().releaseSlot(slot_); }

void ScriptModule::operator delete(ScriptModule* module, std::destroying_delete_t) {
  module->rt().modulePool().destroy(module);
}

// A module called on its own is a batch of one.
CallResult ScriptModule::produce(Engine& engine) {
  Module* self = this;
  CallResult result = CallResult::CallAgain;
  size_t called = 0;
  rt().batcher().produceBatch(engine, {&self, 1}, {&result, 1}, called);
  return result;
}

namespace {

// Sends the one module's recorded calls straight to the RenderAPI it was given.
class DirectSink : public RenderBatchSink {
 public:
  explicit DirectSink(RenderAPI& api) : api_(api) {}
  RenderAPI& beginItem(size_t) override { return api_; }
  void itemCalls(size_t, std::span<const double> calls, std::span<const std::string> table) override {
    if (!api_.appendCalls(calls, table, {})) replay(calls, table, api_);
  }
  void endItem(size_t, CallResult) override {}

 private:
  RenderAPI& api_;
};

}  // namespace

CallResult ScriptModule::render(RenderAPI& api, const RenderCall& call) {
  Module* self = this;
  CallResult result = CallResult::CallAgain;
  size_t called = 0;
  DirectSink sink(api);
  rt().batcher().renderBatch({&self, 1}, {&call, 1}, sink, {&result, 1}, called);
  return result;
}

CallResult ScriptModule::environment(Engine& engine, size_t environment) {
  Module* self = this;
  CallResult result = CallResult::CallAgain;
  size_t called = 0;
  RenderCall call{engine.getParameter(k::ApplyFrame) != 0, true};  // the engine's batches know the module's own
  rt().batcher().environmentBatch(engine, environment, {&self, 1}, {&call, 1}, {&result, 1}, called);
  return result;
}

std::string ScriptModule::name() const { return rt().moduleName(slot_); }

ModuleBatcher* ScriptModule::batcher() { return &rt().batcher(); }

}  // namespace deco
