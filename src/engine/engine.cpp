#include "engine/engine.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "core/at_scope_exit.h"
#include "core/constants.h"
#include "engine/engine_internal.h"
#include "engine/symmetry_render.h"
#include "render/bounds.h"
#include "render/tee.h"

namespace deco {

namespace {

bool flag(double v) { return v != 0; }

}  // namespace

Engine::Engine(EngineLimits limits) : limits_(limits) {
  static_assert(sizeof(Entry) == 40, "a module's record stays compact (engine_internal.h)");
  entries_.emplace_back();
}

Engine::~Engine() {
  frameWatch_.reset();  // the frame may outlive the engine: it stops telling it of its writes
  for (Entry* e : entries_)
    if (e) entryPool_.destroy(e);
}

Engine::Entry* Engine::find(ModuleId id) const {
  if (id >= entries_.size() || !entries_[id] || entries_[id]->removed) return nullptr;
  return entries_[id];
}

Engine::Entry& Engine::entry(ModuleId id) const {
  Entry* e = find(id);
  if (!e) throw EngineError("module " + std::to_string(id) + " is not in the engine");
  return *e;
}

bool Engine::contains(ModuleId id) const { return find(id) != nullptr; }

Engine::Entry* Engine::findDrawing(ModuleId id) const {
  if (id >= entries_.size() || !entries_[id]) return nullptr;
  Entry* e = entries_[id];
  return !e->removed || e->retained ? e : nullptr;
}

bool Engine::undoable(ModuleId id) const {
  const Entry* e = findDrawing(id);
  return e && !e->dontUndo;
}
Module& Engine::module(ModuleId id) { return *entry(id).module; }

ModuleId Engine::addModule(std::unique_ptr<Module> module) {
  if (live_ >= limits_.maxModules)
    throw EngineError("module limit of " + std::to_string(limits_.maxModules) +
                      " reached: the scriptal keeps adding modules (raise it with --max-modules)");
  entries_.push_back(nullptr);  // the id's place, before the record that takes it
  Entry* raw = entries_.back() = entryPool_.make();
  raw->id = entries_.size() - 1;
  raw->callProduce = module->hasProduce();
  raw->pending = inPass_;
  raw->module = std::move(module);
  if (inProduce_ && producing_ && symmetryOf(*producing_)) setMemberOf(*raw, memberOf(*producing_));
  ++live_;
  if (!inPass_) {
    order_.push_back(raw);
  } else {
    if (inProduce_ && keepInPlace_ && producing_) insertedAfter_.push_back({producingAt_, raw});
    else appended_.push_back(raw);
    listChanged_ = true;
  }
  return raw->id;
}

void Engine::removeModule(ModuleId id) {
  if (id != 0 && id < entries_.size() && !find(id)) return;  // removed already: harmless
  Entry& e = entry(id);
  e.removed = true;
  e.keepDrawing = incrementalRender_;  // the document keeps what it drew (engine.h)
  --live_;
  listChanged_ = true;  // the list drops it before the next pass: passes pass over it till then
  if (hooks_) hooks_->moduleRemoved(id);
  for (auto& slot : environments_) slot.environment->removeModule(id);
}

void Engine::clearModules() {
  auto drop = [this](Entry* e) {
    e->keepDrawing = false;  // a clear takes the drawings too
    if (e->removed) return;
    e->removed = true;
    for (auto& slot : environments_) slot.environment->removeModule(e->id);
  };
  for (Entry* e : order_) drop(e);
  for (const InsertedChild& c : insertedAfter_) drop(c.child);
  for (Entry* e : appended_) drop(e);
  live_ = 0;
  listChanged_ = true;
  if (!inPass_) rebuildOrder();  // the modules go now, as their owners may be going too
  if (hooks_) hooks_->modulesCleared(idEnd());
}

std::vector<ModuleId> Engine::moduleIds() const {
  std::vector<ModuleId> ids;
  ids.reserve(live_);
  for (Entry* e : order_)
    if (!e->removed) ids.push_back(e->id);
  return ids;
}

void Engine::rebuildOrder() {
  if (!listChanged_) return;
  listChanged_ = false;
  std::vector<ModuleId> dead;
  auto keep = [&](Entry* e) {  // whether it stays in the list
    e->pending = false;
    if (!e->removed) return true;
    if (e->inDocument()) {  // the module goes, its drawing stays
      e->retained = true;
      e->module.reset();
      return true;
    }
    dead.push_back(e->id);
    return false;
  };
  if (insertedAfter_.empty()) {  // in place: the list only loses modules and gains some at its end
    size_t kept = 0;
    for (Entry* e : order_)
      if (keep(e)) order_[kept++] = e;
    order_.resize(kept);
  } else {
    // The produce pass went down the list, so the creators are in list order already.
    auto byCreator = [](const InsertedChild& a, const InsertedChild& b) { return a.at < b.at; };
    if (!std::is_sorted(insertedAfter_.begin(), insertedAfter_.end(), byCreator))
      std::stable_sort(insertedAfter_.begin(), insertedAfter_.end(), byCreator);
    EntryList order;
    order.reserve(live_);
    auto child = insertedAfter_.begin();
    for (size_t at = 0; at < order_.size(); ++at) {
      if (keep(order_[at])) order.push_back(order_[at]);
      for (; child != insertedAfter_.end() && child->at == at; ++child)
        if (keep(child->child)) order.push_back(child->child);
    }
    insertedAfter_ = {};
    order_ = std::move(order);
  }
  for (Entry* e : appended_)
    if (keep(e)) order_.push_back(e);
  appended_ = {};
  frameListChanged();
  for (ModuleId id : dead) {
    clearSaved(*entries_[id]);
    if (entries_[id]->hasRare) rare_.erase(id);
    entryPool_.destroy(std::exchange(entries_[id], nullptr));
  }
}

std::span<const double> Engine::savedCallsOf(const Entry& e) const { return savedCalls_.calls(e.saved); }

std::span<const std::string> Engine::savedStringsOf(const Entry& e) const {
  const Rare* rare = findRare(e);
  return rare ? std::span<const std::string>(rare->savedStrings) : std::span<const std::string>();
}

std::span<const MeshRef> Engine::savedMeshesOf(const Entry& e) const {
  const Rare* rare = findRare(e);
  return rare ? std::span<const MeshRef>(rare->savedMeshes) : std::span<const MeshRef>();
}

void Engine::openSaved(Entry& e) {
  if (e.inFrame) e.saved = {}, e.inFrame = false;
  savedCalls_.open(e.saved);
  if (Rare* rare = findRare(e)) {
    rare->savedStrings.clear();
    rare->savedMeshes.clear();
  }
}

void Engine::addSaved(Entry& e, std::span<const double> calls, std::span<const std::string> table,
                      std::span<const MeshRef> meshes) {
  std::span<double> written = savedCalls_.add(e.saved, e.id, calls);
  if (table.empty() && meshes.empty()) return;
  if (Rare* rare = findRare(e)) return reindexOperands(written, table, meshes, rare->savedStrings, rare->savedMeshes);
  std::vector<std::string> strings;  // the record grows its rare fields only for operands it names
  std::vector<MeshRef> named;
  reindexOperands(written, table, meshes, strings, named);
  if (strings.empty() && named.empty()) return;
  Rare& rare = rareOf(e);
  rare.savedStrings = std::move(strings);
  rare.savedMeshes = std::move(named);
}

void Engine::clearSaved(Entry& e) {
  if (e.inFrame) e.saved = {}, e.inFrame = false;
  else savedCalls_.release(e.saved);
  if (Rare* rare = findRare(e)) {
    rare->savedStrings.clear();
    rare->savedMeshes.clear();
  }
}

void Engine::dropSaved(Entry& e) {
  clearSaved(e);
  e.hasSaved = false;
}

void Engine::compactSaved() {
  savedCalls_.compact([this](ModuleId id) -> SavedSpan* {
    return id < entries_.size() && entries_[id] && !entries_[id]->inFrame ? &entries_[id]->saved : nullptr;
  });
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
    case k::IncrementalRender:
      incrementalRender_ = flag(value);
      incrementalRenderSet_ = true;
      break;
    case k::RunSimulation: runSimulation_ = flag(value); break;
    case k::NumSimulationSteps:
      if (!(value >= 0)) throw EngineError("kNumSimulationSteps must be a number of steps ≥ 0");
      numSimulationSteps_ = value;
      break;
    case k::Cancelled: cancelled_ = flag(value); break;
    case k::SceneYDown: sceneYDown_ = flag(value); break;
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
    case k::SceneYDown: return sceneYDown_.value_or(false);
    default: throw EngineError("unknown engine parameter " + std::to_string(parameter));
  }
}

void Engine::setModuleParameter(ModuleId id, int parameter, double value) {
  Entry& e = entry(id);
  switch (parameter) {
    case k::ModuleProcessed:
      if (flag(value)) e.producedStep = stepTag_;
      break;
    case k::ModuleApplyFrame: e.applyFrame = static_cast<int8_t>(flag(value)); break;
    case k::ModuleSaveRenderCalls:
      e.saveRenderCalls = flag(value);
      if (!e.saveRenderCalls) dropSaved(e);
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
  return e.producedStep == stepTag_ || (inProduce_ && e.pending);
}

void Engine::setIncrementalRenderDefault(bool on) {
  if (!incrementalRenderSet_) incrementalRender_ = on;
}

void Engine::clearDrawings() {
  for (Entry* e : order_) {
    e->shown = false;
    if (e->retained) listChanged_ = true;  // the list drops it before the next pass
  }
}

bool Engine::active() const {
  for (Entry* e : order_)
    if (!e->removed && e->callProduce) return true;
  for (Entry* e : appended_)
    if (!e->removed && e->callProduce) return true;
  return false;
}

void Engine::nextStep() {
  ++step_;
  if (++stepTag_ != 0) return;
  stepTag_ = 1;
  for (Entry* e : entries_)
    if (e) e->producedStep = 0;
}

void Engine::step(RenderAPI& target) {
  nextStep();
  AtScopeExit ended{[this] {
    if (hooks_) hooks_->endEach();
  }};
  if (hooks_) hooks_->startEach();
  produceModules();
  environmentPass();
  renderPass(target);
}

void Engine::producePass() {
  if (inPass_) throw EngineError("Engine.produce() cannot run inside a produce or render pass");
  nextStep();  // a step of its own, without StartEach and render (a scriptal stepping itself)
  produceModules();
  environmentPass();
}

bool Engine::wantsProduce(const Entry& e) const {
  return !e.removed && e.callProduce && e.producedStep != stepTag_;
}

void Engine::finishProduce(Entry& e, CallResult r) {
  // A module that switched its own produce off during the call stays off, whatever it returns.
  if (!e.removed && e.callProduce) e.callProduce = r == CallResult::CallAgain;
}

void Engine::produceModules() {
  rebuildOrder();
  inPass_ = inProduce_ = true;
  stopPass_ = false;
  AtScopeExit done{[this] {
    producing_ = nullptr;
    inPass_ = inProduce_ = false;
    rebuildOrder();
  }};
  if (hooks_) hooks_->beginProducePass();
  // order_ does not change during the pass: new modules wait in insertedAfter_ / appended_.
  for (size_t i = 0; i < order_.size() && !stopPass_;) {
    Entry* e = order_[i];
    if (!wantsProduce(*e)) {
      ++i;
    } else if (ModuleBatcher* batcher = e->module->batcher()) {
      i = produceRun(i, *batcher);
    } else {
      producing_ = e;
      producingAt_ = i;
      e->producedStep = stepTag_;
      finishProduce(*e, e->module->produce(*this));
      ++i;
    }
  }
  producing_ = nullptr;
  if (hooks_) hooks_->endProducePass();
}

struct Engine::Run {
  std::vector<Entry*> entries;
  std::vector<Module*> modules;
  std::vector<size_t> at;  // position in order_ of each entry
  size_t end = 0;          // position in order_ after the run
  std::vector<CallResult> results;
  size_t entered = 0;      // produce: entries whose produce has begun
  size_t called = 0;       // entries whose call completed

  // Where the pass goes on after the batcher returned.
  size_t next() const { return called < at.size() ? at[called] : end; }
};

template <class Skip, class Fits>
void Engine::collectRun(Run& run, std::span<Entry* const> sequence, size_t i, ModuleBatcher& batcher, Skip skip,
                        Fits fits) {
  size_t j = i;
  for (; j < sequence.size() && run.entries.size() < kMaxBatch; ++j) {
    Entry* e = sequence[j];
    if (skip(*e)) continue;
    if (!fits(*e) || e->module->batcher() != &batcher) break;
    run.entries.push_back(e);
    run.modules.push_back(e->module.get());
    run.at.push_back(j);
  }
  run.end = j;
  run.results.assign(run.entries.size(), CallResult::CallAgain);
}

void Engine::enterBatchItem(size_t k) {
  Run* run = producingRun_;
  if (!run || k >= run->entries.size()) return;
  for (; run->entered <= k; ++run->entered) run->entries[run->entered]->producedStep = stepTag_;
  producing_ = run->entries[k];
  producingAt_ = run->at[k];
}

size_t Engine::produceRun(size_t i, ModuleBatcher& batcher) {
  Run run;
  collectRun(
      run, order_, i, batcher, [this](const Entry& e) { return !wantsProduce(e); }, [](const Entry&) { return true; });
  Run* outer = std::exchange(producingRun_, &run);
  AtScopeExit finish{[&] {
    if (run.called > 0) enterBatchItem(run.called - 1);
    for (size_t k = 0; k < run.called; ++k) finishProduce(*run.entries[k], run.results[k]);
    producingRun_ = outer;
  }};
  batcher.produceBatch(*this, run.modules, run.results, run.called);
  return run.next();
}

// Opens and closes a module's drawing in the render pass: beginModule/endModule around it, and
// when its calls are kept, each piece of them written straight into its saved calls in the
// engine's SavedCalls as it arrives (what it draws through the RenderAPI itself, a C++ render
// or a native, is recorded through a tee into one list that every item of the session reuses,
// and written there before the next piece); then the call-again flag from its result.
class Engine::RenderSession : public RenderBatchSink {
 public:
  RenderSession(Engine& engine, std::span<Entry* const> entries, RenderAPI& target)
      : engine_(engine), entries_(entries), target_(target), tee_(target, recorder_) {}

  RenderAPI& beginItem(size_t k) override {
    Entry& e = *entries_[k];
    target_.beginModule(e.id);
    e.hasSaved = false;
    e.shown = true;
    saving_ = saves(e);
    // Its calls may stay in the frame as long as each piece goes there as it is (engine/frame_calls.cpp).
    framed_ = saving_ && engine_.framesCalls(e, target_);
    if (framed_) {
      engine_.clearSaved(e);
      itemStart_ = framedEnd_ = engine_.recordedData().size();
    } else if (saving_) {
      engine_.openSaved(e);
    }
    return saving_ ? tee_ : target_;
  }
  void itemCalls(size_t k, std::span<const double> calls, std::span<const std::string> table) override {
    Entry& e = *entries_[k];
    if (framed_ && (!table.empty() || !teed_.empty() || engine_.recordedData().size() != framedEnd_)) saveFramed(e);
    bool appended = target_.appendCalls(calls, table, {});
    if (!appended) replay(calls, table, target_);
    if (!saving_) return;
    if (framed_ && appended && engine_.recordedData().size() == framedEnd_ + calls.size()) {
      framedEnd_ += calls.size();
      return;
    }
    if (framed_) saveFramed(e);
    saveTeed(e);
    engine_.addSaved(e, calls, table, {});
  }
  void endItem(size_t k, CallResult r) override {
    Entry& e = *entries_[k];
    if (framed_ && (!teed_.empty() || engine_.recordedData().size() != framedEnd_)) saveFramed(e);
    if (saving_) saveTeed(e);
    e.hasSaved = saves(e);
    e.callRender = !engine_.incrementalRender_ && r == CallResult::CallAgain;
    if (framed_ && e.hasSaved && framedEnd_ > itemStart_) {
      engine_.clearSaved(e);  // what a render pass inside its render saved for it
      e.saved = {itemStart_, static_cast<uint32_t>(framedEnd_ - itemStart_)};
      e.inFrame = true;
      // Kept in the frame only while it is to be called again (its render may have changed that).
      if (!e.callRender || !engine_.framesCalls(e, target_)) engine_.keepSaved(e);
    } else if (!saving_ || !e.hasSaved || e.saved.length == 0) {
      // It keeps what it drew while its calls were kept; nothing when it stopped keeping them.
      engine_.clearSaved(e);
    }
    target_.endModule();
  }

 private:
  // Incremental rendering draws a module once, so its calls are kept for the later frames of
  // a target that is redrawn every frame, whatever kModuleSaveRenderCalls says.
  // A symmetry's members are drawn from their saved calls.
  bool saves(const Entry& e) const {
    return e.saveRenderCalls || engine_.incrementalRender_ || engine_.symmetryOf(e);
  }
  // What the item drew so far, all in the frame, goes into its saved calls, which take the rest
  // as it arrives.
  void saveFramed(Entry& e) {
    framed_ = false;
    engine_.openSaved(e);
    const CommandData& frame = engine_.recordedData();
    if (framedEnd_ > itemStart_) engine_.addSaved(e, {frame.data() + itemStart_, framedEnd_ - itemStart_}, {}, {});
  }
  // What the tee recorded since the last piece goes into `e`'s saved calls first.
  void saveTeed(Entry& e) {
    if (teed_.empty()) return;
    engine_.addSaved(e, teed_.data, teed_.strings, teed_.meshes);
    teed_.clear();
  }

  Engine& engine_;
  std::span<Entry* const> entries_;
  RenderAPI& target_;
  CommandList teed_;               // what the item being drawn drew through the tee, not yet saved
  Recorder recorder_{teed_};
  Tee tee_;                        // target_ and recorder_
  bool saving_ = false;            // the item being drawn saves its calls
  bool framed_ = false;            // ... and they are in the frame, from itemStart_ to framedEnd_
  size_t itemStart_ = 0, framedEnd_ = 0;
};

void Engine::renderPass(RenderAPI& target) {
  // Engine.render(api) may run inside another pass: the list then changes after that one.
  bool outermost = !inPass_, outerStop = stopPass_;
  if (outermost) rebuildOrder();
  if (outermost && savedCalls_.wasteful()) compactSaved();
  inPass_ = true;
  stopPass_ = false;
  AtScopeExit done{[this, outermost, outerStop] {
    stopPass_ = outerStop;
    if (!outermost) return;
    inPass_ = false;
    rebuildOrder();
  }};
  if (hooks_) hooks_->startEachRender(target);
  if (outermost && drawingStarts_) drawingStarts_(target);
  bool outerDrawing = std::exchange(drawingModules_, true);
  bool outerFraming = std::exchange(framing_, outermost && &target == recordingTarget_ && recordingFrame_);
  AtScopeExit drawn{[this, outerDrawing, outerFraming] {
    drawingModules_ = outerDrawing;
    framing_ = outerFraming;
  }};
  SymmetryPass symmetries;
  if (hasSymmetries_) renderSymmetryMembers(symmetries);
  for (size_t i = 0; i < order_.size() && !stopPass_;) {
    Entry* e = order_[i];
    if ((!e->removed || e->retained) && (groupOf(*e) || symmetryOf(*e))) {
      if (groupOf(*e) && !symmetryOf(*e)) {
        target.beginModule(e->id);
        drawSymmetry(*e, symmetries, target);
        target.endModule();
      }
      ++i;
      continue;
    }
    ModuleBatcher* batcher = e->removed || !e->module->hasRender() ? nullptr : e->module->batcher();
    if (batcher && wantsRenderCall(*e)) {
      i = renderRun(i, *batcher, target);
    } else {
      if (e->retained) replaySaved(*e, target);
      else if (!e->removed && e->module->hasRender()) renderModule(*e, target);
      ++i;
    }
  }
  for (auto& slot : environments_)
    callEnvironment(*slot.environment, "render", [&] { slot.environment->render(target); });
  if (hooks_) hooks_->endEachRender(target);
}

bool Engine::wantsRenderCall(const Entry& e) const {
  return e.renderEnabled && (incrementalRender_ ? e.callRender
                                                : e.callRender || e.producedStep == stepTag_ || !e.hasSaved);
}

RenderCall Engine::renderCallOf(const Entry& e) const {
  return RenderCall{e.applyFrame < 0 ? applyFrame_ : e.applyFrame != 0, false};
}

size_t Engine::renderRun(size_t i, ModuleBatcher& batcher, RenderAPI& target, bool members) {
  Run run;
  // Modules that draw nothing either way are passed over; one that replays its saved calls
  // ends the run, as its drawing comes between the others', and so does a symmetry.
  collectRun(
      run, order_, i, batcher,
      [this, members](const Entry& e) {
        if (e.removed) return !e.retained || members;  // a retained drawing ends a run of non-members
        if ((symmetryOf(e) != nullptr) != members) return true;
        return !e.module->hasRender() && !(groupOf(e) && !members);
      },
      [this](const Entry& e) { return !e.removed && wantsRenderCall(e) && !groupOf(e); });
  std::vector<RenderCall> calls;
  calls.reserve(run.entries.size());
  for (Entry* e : run.entries) calls.push_back(renderCallOf(*e));
  RenderSession session(*this, run.entries, target);
  batcher.renderBatch(run.modules, calls, session, run.results, run.called);
  return run.next();
}

void Engine::replaySaved(Entry& e, RenderAPI& target) {
  target.beginModule(e.id);
  drawSaved(e, target);
  target.endModule();
}

void Engine::drawSaved(Entry& e, RenderAPI& target) {
  if (!e.hasSaved || !e.shown) return;
  keepSaved(e);
  // A target that stores calls takes them as they are, without decoding; others are drawn them.
  if (!target.appendCalls(savedCallsOf(e), savedStringsOf(e), savedMeshesOf(e)))
    replay(savedCallsOf(e), savedStringsOf(e), savedMeshesOf(e), target);
}

void Engine::renderModule(Entry& e, RenderAPI& target) {
  if (!wantsRenderCall(e)) {
    replaySaved(e, target);
    return;
  }
  Entry* one[] = {&e};
  RenderSession session(*this, one, target);
  RenderAPI& api = session.beginItem(0);
  session.endItem(0, e.module->render(api, renderCallOf(e)));
}

size_t Engine::addEnvironment(std::unique_ptr<Environment> environment, std::shared_ptr<void> library,
                              bool processEvents) {
  if (!environment) throw EngineError("Engine.addEnvironment: no environment");
  if (findEnvironment(environment->objectName()))
    throw EngineError("Engine.addEnvironment: there is an environment named " + environment->objectName() +
                      " already (give another object name)");
  environments_.push_back({std::move(library), std::move(environment), processEvents});
  return environments_.size() - 1;
}

Environment& Engine::environment(size_t index) {
  if (index >= environments_.size()) throw EngineError("no environment number " + std::to_string(index));
  return *environments_[index].environment;
}

std::optional<size_t> Engine::findEnvironment(const std::string& objectName) const {
  for (size_t i = 0; i < environments_.size(); ++i)
    if (environments_[i].environment->objectName() == objectName) return i;
  return std::nullopt;
}

void Engine::clearEnvironments() {
  if (inPass_) throw EngineError("environments cannot be removed during a pass");
  environments_.clear();
}

bool Engine::sendEvent(const GuiEvent& event) {
  bool used = false;
  for (auto& slot : environments_)
    if (slot.processEvents) used = slot.environment->sendEvent(event) || used;
  return used;
}

void Engine::environmentPass() {
  if (environments_.empty()) return;
  rebuildOrder();
  inPass_ = true;
  stopPass_ = false;
  AtScopeExit done{[this] {
    inPass_ = false;
    rebuildOrder();
  }};
  for (size_t i = 0; i < environments_.size() && !stopPass_; ++i) environmentPassOf(i);
}

bool Engine::wantsEnvironment(const Entry& e, size_t index) const {
  return !e.removed && !environmentStopped(e, index);
}

void Engine::finishEnvironment(Entry& e, size_t index, CallResult r) {
  if (e.removed || r == CallResult::CallAgain) return;
  stopEnvironment(e, index);
}

void Engine::environmentPassOf(size_t index) {
  Environment& env = *environments_[index].environment;
  callEnvironment(env, "start of the environment pass", [&] { env.beginEnvironmentPass(); });
  // In list order the pass goes down order_ itself, not a copy as long as the model: the list
  // does not change during a pass, and a module that did not want the pass at its start does
  // not come to want it.
  std::span<Entry* const> sequence = order_;
  EntryList shuffled;
  if (randomEnvironment_) {  // Fisher–Yates with the engine's generator: the same seed, the same order
    for (Entry* e : order_)
      if (wantsEnvironment(*e, index)) shuffled.push_back(e);
    for (size_t k = shuffled.size(); k > 1; --k) std::swap(shuffled[k - 1], shuffled[prng_.below(static_cast<uint32_t>(k))]);
    sequence = shuffled;
  }
  for (size_t i = 0; i < sequence.size() && !stopPass_;) {
    Entry* e = sequence[i];
    if (!wantsEnvironment(*e, index)) {
      ++i;
    } else if (ModuleBatcher* batcher = e->module->batcher()) {
      i = environmentRun(sequence, i, *batcher, index);
    } else {
      finishEnvironment(*e, index, e->module->environment(*this, index));
      ++i;
    }
  }
  callEnvironment(env, "end of the environment pass", [&] { env.endEnvironmentPass(); });
}

size_t Engine::environmentRun(std::span<Entry* const> sequence, size_t i, ModuleBatcher& batcher, size_t index) {
  Run run;
  collectRun(
      run, sequence, i, batcher, [this, index](const Entry& e) { return !wantsEnvironment(e, index); },
      [](const Entry&) { return true; });
  std::vector<RenderCall> calls;
  calls.reserve(run.entries.size());
  for (Entry* e : run.entries) calls.push_back({renderCallOf(*e).applyFrame, true});
  AtScopeExit finish{[&] {
    for (size_t k = 0; k < run.called; ++k) finishEnvironment(*run.entries[k], index, run.results[k]);
  }};
  batcher.environmentBatch(*this, index, run.modules, calls, run.results, run.called);
  return run.next();
}

// Symmetry.

void Engine::setSymmetry(ModuleId id, const Symmetry& group) {
  Entry& e = entry(id);
  rareOf(e).group = std::make_unique<Symmetry>(group);
  hasSymmetries_ = true;
}

Engine::Rare* Engine::findRare(const Entry& e) const { return e.hasRare ? rare_.at(e.id).get() : nullptr; }

Engine::Rare& Engine::rareOf(Entry& e) {
  std::unique_ptr<Rare>& rare = rare_[e.id];
  if (!rare) rare = std::make_unique<Rare>();
  e.hasRare = true;
  return *rare;
}

const Symmetry* Engine::groupOf(const Entry& e) const {
  const Rare* rare = findRare(e);
  return rare ? rare->group.get() : nullptr;
}

bool Engine::environmentStopped(const Entry& e, size_t index) const {
  if (index < 32) return (e.environmentOff >> index) & 1;
  const Rare* rare = findRare(e);
  return rare && index - 32 < rare->environmentOff.size() && rare->environmentOff[index - 32];
}

void Engine::stopEnvironment(Entry& e, size_t index) {
  if (index < 32) {
    e.environmentOff |= uint32_t{1} << index;
    return;
  }
  std::vector<uint8_t>& off = rareOf(e).environmentOff;
  if (off.size() <= index - 32) off.resize(index - 31);
  off[index - 32] = 1;
}

ModuleId Engine::memberOf(const Entry& e) const { return e.id < memberOf_.size() ? memberOf_[e.id] : 0; }

void Engine::setMemberOf(const Entry& e, ModuleId symmetry) {
  if (memberOf_.size() <= e.id) {
    if (symmetry == 0) return;
    memberOf_.resize(e.id + 1);
  }
  memberOf_[e.id] = symmetry;
}

Engine::Entry* Engine::symmetryOf(const Entry& e) const {
  ModuleId symmetry = memberOf(e);
  if (symmetry == 0) return nullptr;
  Entry* s = find(symmetry);
  return s && groupOf(*s) ? s : nullptr;
}

void Engine::setModuleSymmetry(ModuleId member, ModuleId symmetry) {
  Entry& m = entry(member);
  if (symmetry == 0) {
    setMemberOf(m, 0);
    return;
  }
  Entry& s = entry(symmetry);
  if (!groupOf(s)) throw EngineError("module " + std::to_string(symmetry) + " (" + s.module->name() + ") is not a symmetry");
  for (const Entry* up = &s; up; up = symmetryOf(*up))
    if (up == &m)
      throw EngineError("symmetry " + std::to_string(symmetry) + " cannot take module " + std::to_string(member) +
                        ": the symmetry would contain itself");
  setMemberOf(m, symmetry);
}

ModuleId Engine::moduleSymmetry(ModuleId member) const {
  const Entry* s = symmetryOf(entry(member));
  return s ? s->id : 0;
}

}  // namespace deco
