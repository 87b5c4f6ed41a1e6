#include "script/script_hooks.h"

#include <utility>

#include "core/at_scope_exit.h"
#include "render/command_list.h"
#include "script/command_buffer.h"
#include "script/prelude_functions.h"
#include "script/runtime.h"

namespace deco {

void ScriptHooks::releasePendingSlots() {
  if (releasedSlots_.empty()) return;
  std::vector<JSValueRef> slots;
  slots.reserve(releasedSlots_.size());
  for (int s : releasedSlots_) slots.push_back(JSValueMakeNumber(rt_.ctx_, s));
  releasedSlots_.clear();
  JSObjectRef array = JSObjectMakeArray(rt_.ctx_, slots.size(), slots.data(), nullptr);
  rt_.call(rt_.prelude_->release, {array});
}

void ScriptHooks::startEach() {
  // The step's budget, shared by all its calls into JS (enter() arms none of its own).
  rt_.inStep_ = true;
  rt_.armBudget();
  releasePendingSlots();
  rt_.call(rt_.prelude_->startEach, {});
}

void ScriptHooks::endEach() { rt_.inStep_ = false; }

void ScriptHooks::startEachRender(RenderAPI& api) {
  CommandBuffer& commands = *rt_.commands_;
  commands.flush();
  if (!commands.topLevel().empty()) {
    api.beginModule(0);
    replay(commands.topLevel(), api);
    api.endModule();
  }
  RenderAPI* previous = commands.setSink(&api);
  ++rt_.passDepth_;
  AtScopeExit restore{[&] { commands.setSink(previous), --rt_.passDepth_; }};
  rt_.call(rt_.prelude_->startEachRender, {});
  commands.flush();
}

void ScriptHooks::beginProducePass() {
  if (topologyActive_) rt_.call(rt_.prelude_->topologyBeginPass, {});
}

void ScriptHooks::endProducePass() {
  if (topologyActive_) rt_.call(rt_.prelude_->topologyEndPass, {});
}

void ScriptHooks::moduleRemoved(ModuleId id) {
  if (topologyActive_ && !removingFromScript_)
    rt_.call(rt_.prelude_->topologyRemoved, {JSValueMakeNumber(rt_.ctx_, static_cast<double>(id))});
}

void ScriptHooks::modulesCleared(ModuleId end) {
  if (topologyActive_) rt_.call(rt_.prelude_->topologyCleared, {JSValueMakeNumber(rt_.ctx_, static_cast<double>(end))});
}

void ScriptHooks::removeModules(std::span<const ModuleId> ids) {
  bool outer = std::exchange(removingFromScript_, true);
  AtScopeExit restore{[&] { removingFromScript_ = outer; }};
  for (ModuleId id : ids) rt_.engine_.removeModule(id);
}

void ScriptHooks::endEachRender(RenderAPI& api) {
  CommandBuffer& commands = *rt_.commands_;
  RenderAPI* previous = commands.setSink(&api);
  ++rt_.passDepth_;
  AtScopeExit restore{[&] { commands.setSink(previous), --rt_.passDepth_; }};
  rt_.call(rt_.prelude_->endEachRender, {});
  commands.flush();
  releasePendingSlots();
}

}  // namespace deco
