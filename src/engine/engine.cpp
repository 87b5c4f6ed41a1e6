#include "engine/engine.h"

#include <limits>

#include "engine/constants.h"
#include "render/tee.h"

namespace deco {

struct Engine::Entry {
  std::unique_ptr<Module> module;
  ModuleId id = 0;
  bool removed = false;
  bool callProduce = true;
  bool callRender = true;     // its last render asked to be called again
  bool renderEnabled = true;  // setModuleParameter(m, kCall, kRender, 0|1)
  bool pending = false;  // created during a pass, waiting in insertedAfter / appended_
  uint64_t producedStep = std::numeric_limits<uint64_t>::max();
  int applyFrame = -1;  // -1: follow the engine's kApplyFrame
  bool saveRenderCalls = true;
  bool dontUndo = false;
  bool hasSaved = false;
  CommandList saved;
  std::vector<Entry*> insertedAfter;  // kKeepInPlace children during a produce pass
};

namespace {

// Runs `f` when the scope ends, also when a module's method threw.
template <class F>
struct AtScopeExit {
  F f;
  ~AtScopeExit() { f(); }
};
template <class F>
AtScopeExit(F) -> AtScopeExit<F>;

bool flag(double v) { return v != 0; }

}  // namespace

Engine::Engine(EngineLimits limits) : limits_(limits) { entries_.emplace_back(); }
Engine::~Engine() = default;

Engine::Entry* Engine::find(ModuleId id) const {
  if (id >= entries_.size() || !entries_[id] || entries_[id]->removed) return nullptr;
  return entries_[id].get();
}

Engine::Entry& Engine::entry(ModuleId id) const {
  Entry* e = find(id);
  if (!e) throw EngineError("module " + std::to_string(id) + " is not in the engine");
  return *e;
}

bool Engine::contains(ModuleId id) const { return find(id) != nullptr; }
Module& Engine::module(ModuleId id) { return *entry(id).module; }

ModuleId Engine::addModule(std::unique_ptr<Module> module) {
  if (live_ >= limits_.maxModules)
    throw EngineError("module limit of " + std::to_string(limits_.maxModules) +
                      " reached: the scriptal keeps adding modules (raise it with --max-modules)");
  auto e = std::make_unique<Entry>();
  e->id = entries_.size();
  e->callProduce = module->hasProduce();
  e->pending = inPass_;
  e->module = std::move(module);
  Entry* raw = e.get();
  entries_.push_back(std::move(e));
  ++live_;
  if (inProduce_ && keepInPlace_ && producing_)
    producing_->insertedAfter.push_back(raw);
  else if (inPass_)
    appended_.push_back(raw);
  else
    order_.push_back(raw);
  return raw->id;
}

void Engine::removeModule(ModuleId id) {
  if (id != 0 && id < entries_.size() && !find(id)) return;  // removed already: harmless
  Entry& e = entry(id);
  e.removed = true;
  --live_;
  if (!inPass_) rebuildOrder();
}

void Engine::clearModules() {
  for (Entry* e : order_) {
    e->removed = true;
    for (Entry* child : e->insertedAfter) child->removed = true;
  }
  for (Entry* e : appended_) e->removed = true;
  live_ = 0;
  if (!inPass_) rebuildOrder();
}

std::vector<ModuleId> Engine::moduleIds() const {
  std::vector<ModuleId> ids;
  ids.reserve(live_);
  for (Entry* e : order_)
    if (!e->removed) ids.push_back(e->id);
  return ids;
}

void Engine::rebuildOrder() {
  std::vector<Entry*> order;
  order.reserve(live_);
  std::vector<ModuleId> dead;
  auto keep = [&](Entry* e) {
    e->pending = false;
    (e->removed ? dead.push_back(e->id) : order.push_back(e));
  };
  for (Entry* e : order_) {
    keep(e);
    for (Entry* child : e->insertedAfter) keep(child);
    e->insertedAfter.clear();
  }
  for (Entry* e : appended_) keep(e);
  appended_.clear();
  order_ = std::move(order);
  for (ModuleId id : dead) entries_[id].reset();
}

void Engine::setParameter(int parameter, double value) {
  switch (parameter) {
    case k::ApplyFrame: applyFrame_ = flag(value); break;
    case k::InsertModule:
      if (value != k::KeepInPlace && value != k::InsertAtEnd)
        throw EngineError("kInsertModule takes kKeepInPlace or kInsertAtEnd");
      keepInPlace_ = value == k::KeepInPlace;
      break;
    case k::RandomEnvironment: randomEnvironment_ = flag(value); break;
    case k::IncrementalRender: incrementalRender_ = flag(value); break;
    case k::RunSimulation: runSimulation_ = flag(value); break;
    case k::NumSimulationSteps:
      if (!(value >= 0)) throw EngineError("kNumSimulationSteps must be a number of steps ≥ 0");
      numSimulationSteps_ = value;
      break;
    case k::Cancelled: cancelled_ = flag(value); break;
    default: throw EngineError("unknown engine parameter " + std::to_string(parameter));
  }
}

double Engine::getParameter(int parameter) const {
  switch (parameter) {
    case k::ApplyFrame: return applyFrame_;
    case k::InsertModule: return keepInPlace_ ? k::KeepInPlace : k::InsertAtEnd;
    case k::RandomEnvironment: return randomEnvironment_;
    case k::IncrementalRender: return incrementalRender_;
    case k::RunSimulation: return runSimulation_;
    case k::NumSimulationSteps: return numSimulationSteps_;
    case k::Cancelled: return cancelled_;
    default: throw EngineError("unknown engine parameter " + std::to_string(parameter));
  }
}

void Engine::setModuleParameter(ModuleId id, int parameter, double value) {
  Entry& e = entry(id);
  switch (parameter) {
    case k::ModuleProcessed:
      if (flag(value)) e.producedStep = step_;
      break;
    case k::ModuleApplyFrame: e.applyFrame = flag(value); break;
    case k::ModuleSaveRenderCalls:
      e.saveRenderCalls = flag(value);
      if (!e.saveRenderCalls) {
        e.saved.clear();
        e.hasSaved = false;
      }
      break;
    case k::ModuleDontUndo: e.dontUndo = flag(value); break;
    default: throw EngineError("unknown module parameter " + std::to_string(parameter));
  }
}

void Engine::setModuleCall(ModuleId id, int method, bool enabled) {
  Entry& e = entry(id);
  if (method == k::Produce)
    e.callProduce = enabled && e.module->hasProduce();
  else if (method == k::Render)
    e.renderEnabled = e.callRender = enabled;
  else
    throw EngineError("kCall takes kProduce or kRender");
}

double Engine::getModuleParameter(ModuleId id, int parameter) const {
  const Entry& e = entry(id);
  switch (parameter) {
    case k::ModuleProcessed: return moduleProcessed(id);
    case k::ModuleApplyFrame: return e.applyFrame < 0 ? applyFrame_ : e.applyFrame;
    case k::ModuleSaveRenderCalls: return e.saveRenderCalls;
    case k::ModuleDontUndo: return e.dontUndo;
    default: throw EngineError("unknown module parameter " + std::to_string(parameter));
  }
}

bool Engine::getModuleCall(ModuleId id, int method) const {
  const Entry& e = entry(id);
  if (method == k::Produce) return e.callProduce;
  if (method == k::Render) return e.renderEnabled && e.callRender;
  throw EngineError("kCall takes kProduce or kRender");
}

bool Engine::moduleProcessed(ModuleId id) const {
  const Entry& e = entry(id);
  return e.producedStep == step_ || (inProduce_ && e.pending);
}

bool Engine::active() const {
  for (Entry* e : order_)
    if (!e->removed && e->callProduce) return true;
  for (Entry* e : appended_)
    if (!e->removed && e->callProduce) return true;
  return false;
}

void Engine::step(RenderAPI& target) {
  ++step_;
  if (hooks_) hooks_->startEach();
  produceModules();
  renderPass(target);
}

void Engine::producePass() {
  if (inPass_) throw EngineError("Engine.produce() cannot run inside a produce or render pass");
  ++step_;  // a step of its own, without StartEach and render (a scriptal stepping itself)
  produceModules();
}

void Engine::produceModules() {
  inPass_ = inProduce_ = true;
  stopPass_ = false;
  AtScopeExit done{[this] {
    producing_ = nullptr;
    inPass_ = inProduce_ = false;
    rebuildOrder();
  }};
  // order_ does not change during the pass: new modules wait in insertedAfter / appended_.
  for (Entry* e : order_) {
    if (stopPass_) break;
    if (e->removed || !e->callProduce || e->producedStep == step_) continue;
    producing_ = e;
    e->producedStep = step_;
    CallResult r = e->module->produce(*this);
    // A module that switched its own produce off during the call stays off, whatever it returns.
    if (!e->removed && e->callProduce) e->callProduce = r == CallResult::CallAgain;
  }
}

void Engine::renderPass(RenderAPI& target) {
  // Engine.render(api) may run inside another pass: the list then changes after that one.
  bool outermost = !inPass_, outerStop = stopPass_;
  inPass_ = true;
  stopPass_ = false;
  AtScopeExit done{[this, outermost, outerStop] {
    stopPass_ = outerStop;
    if (!outermost) return;
    inPass_ = false;
    rebuildOrder();
  }};
  if (hooks_) hooks_->startEachRender(target);
  for (Entry* e : order_) {
    if (stopPass_) break;
    if (!e->removed && e->module->hasRender()) renderModule(*e, target);
  }
  if (hooks_) hooks_->endEachRender(target);
}

void Engine::renderModule(Entry& e, RenderAPI& target) {
  bool call = e.renderEnabled && (incrementalRender_ ? e.callRender
                                                     : e.callRender || e.producedStep == step_ || !e.hasSaved);
  // Incremental rendering draws a module once, so its calls are kept for the later frames of
  // a target that is redrawn every frame, whatever kModuleSaveRenderCalls says.
  bool save = e.saveRenderCalls || incrementalRender_;
  target.beginModule(e.id);
  if (call) {
    RenderCall rc{e.applyFrame < 0 ? applyFrame_ : e.applyFrame != 0, false};
    CallResult r;
    e.hasSaved = false;
    if (save) {
      e.saved.clear();
      Recorder recorder(e.saved);
      Tee tee(target, recorder);
      r = e.module->render(tee, rc);
      e.hasSaved = true;
    } else {
      r = e.module->render(target, rc);
    }
    e.callRender = !incrementalRender_ && r == CallResult::CallAgain;
  } else if (e.hasSaved) {
    replay(e.saved, target);
  }
  target.endModule();
}

}  // namespace deco
