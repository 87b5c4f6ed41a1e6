#include "script/script_module.h"

#include "script/runtime.h"

namespace deco {

ScriptModule::~ScriptModule() { rt_.releaseSlot(slot_); }

CallResult ScriptModule::produce(Engine&) { return rt_.callProduce(slot_); }

CallResult ScriptModule::render(RenderAPI& api, const RenderCall& call) { return rt_.callRender(slot_, api, call); }

std::string ScriptModule::name() const { return rt_.moduleName(slot_); }

ModuleBatcher* ScriptModule::batcher() { return &rt_; }

}  // namespace deco
