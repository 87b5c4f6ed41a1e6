// Engine: the procedural engine of paper Section 4.1 — the module list and the simulation
// loop of produce and render passes, with the parameters of Appendix A. It knows nothing of
// JavaScript: modules are Module objects, and the script layer's global hooks (StartEach,
// StartEachRender, EndEachRender) arrive through EngineHooks.
//
// Pass semantics:
// - produce: each module whose produce is enabled is called once, in list order; modules
//   created during the pass are not produced in it (moduleProcessed is true for them) and go
//   to the end of the list, or right after their creator under kInsertModule = kKeepInPlace;
//   a removed module is never called again; stopPass ends the pass.
// - render: each module is drawn in list order between beginModule/endModule. Its render is
//   called when it asked to be called again, when its produce ran in this step, or when it
//   has no saved calls; otherwise its saved calls (kModuleSaveRenderCalls, on by default)
//   are replayed. Under kIncrementalRender a module's render is called once (its calls are
//   then always saved), and again only after setModuleParameter(m, kCall, kRender, 1).
//   setModuleParameter(m, kCall, kRender, 0) stops the calls until it is set to 1 again; the
//   saved calls are still drawn. The frame is applied per kApplyFrame, overridden per module
//   by kModuleApplyFrame.
// - The document (paper Section 7.3; a Flash document keeps what was added to it): a module
//   removed while kIncrementalRender is on leaves its drawing (its saved calls, also those of
//   the render it removed itself in) in the list at its place, drawn in every later render
//   pass until clearDrawings() or clearModules(); undo detaches such drawings with their
//   modules' (detachModules takes their ids). With kIncrementalRender off a removed module's
//   drawing goes with it. A retained member of a symmetry is still drawn in its copies.
//   kIncrementalRender is off until the scriptal sets it or the host gives a default
//   (setIncrementalRenderDefault; host/model_runner.h says which).
// - A module that sets kCall, kProduce to 0 on itself inside its produce stays off, whatever
//   the produce returns.
// - environment (paper Section 6, after each produce pass, also Engine.produce()'s): for each
//   environment in the order they were added: beginEnvironmentPass; each module's
//   environment(engine, index) — in list order, or under kRandomEnvironment in an order drawn
//   from the engine's Prng — until it returns DontCallAgain for that environment; then
//   endEnvironmentPass (where delayed queries are answered). Modules created in the pass wait
//   for the next one. stopPass ends the module calls of the pass: the current environment
//   still ends its pass, the later ones skip this one.
// - Removing a module tells every environment (Environment::removeModule) at once; each
//   environment's render(target) draws after the modules in every render pass.
// - Symmetry (paper Section 5.2, engine/symmetry.h): setSymmetry makes a module a symmetry;
//   setModuleSymmetry makes modules (or other symmetries) its members. Members render first in
//   the render pass, into their saved calls only (always kept for them). Then, at its own place
//   in the list and between its beginModule/endModule, a symmetry draws its members' calls in
//   list order as one instance "deco-symmetry-ID": defined under its first matrix and drawn
//   under each other one, each wrapped in pushMatrix / multMatrix / popMatrix (in SVG, one
//   <use> per copy). A member symmetry adds its own copies inside (outer × inner). A member
//   removed in its render thus loses every copy. Tilings keep the copies of the members'
//   bounds (measured from their saved calls, in scene coordinates) that can touch the
//   sceneBBox, which they require. A module added during a member's produce joins its
//   parent's symmetry (the engine does it; the prelude's SymmetryTopology mirrors it with
//   kUpdateTopology and kSymmetryLabel).
// - Consecutive modules with the same ModuleBatcher are called through it, in runs of up to
//   kMaxBatch, with the same semantics as one by one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/chunked_pool.h"
#include "core/huge_pages.h"
#include "core/prng.h"
#include "deco/environment.h"
#include "engine/detached_modules.h"
#include "engine/module.h"
#include "engine/saved_calls.h"
#include "engine/symmetry.h"
#include "render/command_list.h"
#include "render/scene.h"

namespace deco {

// Thrown for misuse that the scriptal can cause: an unknown module, a parameter out of range,
// the module limit. Script errors (exceptions in JS) use their own type in the script layer.
class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EngineHooks {
 public:
  virtual ~EngineHooks() = default;
  virtual void startEach() {}
  virtual void endEach() {}  // after a step's render pass, also when the step threw
  virtual void startEachRender(RenderAPI&) {}
  virtual void endEachRender(RenderAPI&) {}
  // Around every produce pass (a step's, or producePass()): begin before the first module is
  // produced, end after the last, still inside the pass (not when a produce threw).
  virtual void beginProducePass() {}
  virtual void endProducePass() {}
  // A module left the engine (removeModule), or all did (clearModules: every id below `end`).
  virtual void moduleRemoved(ModuleId) {}
  virtual void modulesCleared(ModuleId end) { (void)end; }
};

struct EngineLimits {
  size_t maxModules = 10'000'000;
};

class Engine {
 public:
  static constexpr size_t kMaxBatch = 4096;

  explicit Engine(EngineLimits limits = {});
  ~Engine();

  void setHooks(EngineHooks* hooks) { hooks_ = hooks; }
  // Called in every render pass not inside another, once StartEachRender is done and before
  // the first module draws into `target`: the host learns that the pass no longer needs the
  // frame drawn before it (ModelRunner::run lets the new frame take that frame's memory).
  void setDrawingStarts(std::function<void(RenderAPI& target)> drawingStarts) {
    drawingStarts_ = std::move(drawingStarts);
  }
  void setLimits(EngineLimits limits) { limits_ = limits; }
  // In the render passes not inside another that draw into `target` (null: none), the calls go
  // into `frame` as the engine hands them to the target. A module whose render asks to be called
  // again then keeps its calls there, not in a copy of its own: the engine watches the frame's
  // array (CommandWatch) and copies them out before they are written over or go, or when they
  // are needed (engine/frame_calls.cpp). Set by the host around each pass (ModelRunner::run).
  void setRecording(RenderAPI* target, CommandList* frame) {
    recordingTarget_ = target;
    recordingFrame_ = frame;
  }

  // The module list.
  ModuleId addModule(std::unique_ptr<Module> module);
  void removeModule(ModuleId id);
  void clearModules();
  bool contains(ModuleId id) const;
  Module& module(ModuleId id);
  size_t moduleCount() const { return live_; }
  // How many more modules addModule takes before the module limit.
  size_t moduleRoom() const { return live_ < limits_.maxModules ? limits_.maxModules - live_ : 0; }
  // Undo (paper Section 10; the journal is src/host/undo_journal.h). detachModules takes the
  // live modules among `ids` out of the list as removeModule would (the hooks' moduleRemoved,
  // each environment's suspendModule), but keeps them; reattachModules puts them back with
  // their ids, state and saved calls, each right after the module that preceded it in the list
  // when it was detached (at the front when none did, at the end when that one is gone), and
  // tells each environment (resumeModule); discardModules destroys them for good and tells
  // each environment (removeModule). Not during a pass (EngineError).
  DetachedModules detachModules(std::span<const ModuleId> ids);
  void reattachModules(DetachedModules&& detached);
  void discardModules(DetachedModules&& detached);
  // Live modules in list order.
  std::vector<ModuleId> moduleIds() const;
  // Every id given out so far is below this one (ids are never reused).
  ModuleId idEnd() const { return entries_.size(); }
  // Doubles the modules' saved calls take in the engine's own store (engine/saved_calls.h),
  // headers and dead records included; calls kept in the frame are not there.
  size_t savedCallsSize() const { return savedCalls_.size(); }

  // Appendix A.
  void setParameter(int parameter, double value);
  double getParameter(int parameter) const;
  void setModuleParameter(ModuleId id, int parameter, double value);
  void setModuleCall(ModuleId id, int method, bool enabled);  // kCall, kProduce|kRender, 0|1
  double getModuleParameter(ModuleId id, int parameter) const;
  bool getModuleCall(ModuleId id, int method) const;
  bool moduleProcessed(ModuleId id) const;
  void stopPass() { stopPass_ = true; }
  // kIncrementalRender's value while the scriptal has not set it (the host's choice).
  void setIncrementalRenderDefault(bool on);
  // Empties the document (a timeline frame that starts empty): the retained drawings go, and
  // the live modules' saved calls are not drawn until each renders again.
  void clearDrawings();
  // Undo may take module `id` (or its retained drawing) away: it is live or retained, and not
  // kModuleDontUndo.
  bool undoable(ModuleId id) const;

  // Symmetry (see the top): makes module `id` a symmetry with `group`, or changes its group.
  void setSymmetry(ModuleId id, const Symmetry& group);
  // `symmetry` 0 takes the member out of its symmetry. Throws EngineError for a module that is
  // not a symmetry, and for membership that would make a symmetry contain itself.
  void setModuleSymmetry(ModuleId member, ModuleId symmetry);
  // The symmetry the module belongs to, 0 if none.
  ModuleId moduleSymmetry(ModuleId member) const;

  // For a ModuleBatcher, during its produceBatch: module k of the batch is being produced
  // (those before it are done). The engine needs it before it answers anything.
  void enterBatchItem(size_t k);
  void setSceneBBox(SceneBBox box) { sceneBBox_ = box; }
  const std::optional<SceneBBox>& sceneBBox() const { return sceneBBox_; }
  // The images the modules draw (RenderAPI::image ids), for measuring a symmetry's motif; the
  // script runtime hands its library over. Without one a motif that draws an image is an error.
  void setImages(std::shared_ptr<const ImageLibrary> images) { images_ = std::move(images); }

  // The simulation loop: StartEach, produce pass, render pass into `target`.
  void step(RenderAPI& target);
  // A produce pass on its own (Engine.produce()) is a step of its own, without StartEach and
  // render; it cannot run inside another pass. A render pass can (Engine.render(api)).
  void producePass();
  void renderPass(RenderAPI& target);
  // True while some module still wants its produce called.
  bool active() const;
  // kSceneYDown as the scriptal declared it; nullopt when it did not (the host decides).
  std::optional<bool> sceneYDown() const { return sceneYDown_; }
  // True from the start of a produce pass to its end (its endProducePass hook included).
  bool inProducePass() const { return inProduce_; }
  // True while a render pass draws (from after StartEachRender to its end): what a host is
  // told then belongs to this pass's drawing.
  bool drawingModules() const { return drawingModules_; }
  uint64_t stepCount() const { return step_; }

  Prng& prng() { return prng_; }

  // Environments, numbered in the order they were added. `library` (a dlopen handle, say) is
  // kept until the environment is destroyed. Object names are unique.
  size_t addEnvironment(std::unique_ptr<Environment> environment, std::shared_ptr<void> library = nullptr,
                        bool processEvents = true);
  size_t environmentCount() const { return environments_.size(); }
  Environment& environment(size_t index);
  std::optional<size_t> findEnvironment(const std::string& objectName) const;
  // Destroys the environments (before their host goes).
  void clearEnvironments();
  // The environment pass on its own; step() and producePass() run it after their produce.
  void environmentPass();
  // Hands a user-input event to each environment that takes events; true if one used it.
  bool sendEvent(const GuiEvent& event);

 private:
  struct EnvironmentSlot {
    std::shared_ptr<void> library;  // declared first: it goes after the environment
    std::unique_ptr<Environment> environment;
    bool processEvents = true;
  };
  friend class DetachedModules;
  struct Entry;
  struct Rare;
  struct Run;  // a run of modules handed to a ModuleBatcher
  Entry* find(ModuleId id) const;
  Entry& entry(ModuleId id) const;
  class RenderSession;
  void rebuildOrder();
  void produceModules();  // the produce pass of the current step
  bool wantsProduce(const Entry& e) const;
  void finishProduce(Entry& e, CallResult r);
  // Produces the batchable run starting at order_[i]; returns the index to continue at.
  size_t produceRun(size_t i, ModuleBatcher& batcher);
  // Collects the run from order_[i] on: modules that share `batcher` and fit, passing over
  // those to skip, ending at any other.
  template <class Skip, class Fits>
  void collectRun(Run& run, std::span<Entry* const> sequence, size_t i, ModuleBatcher& batcher, Skip skip,
                  Fits fits);
  void environmentPassOf(size_t index);
  bool wantsEnvironment(const Entry& e, size_t index) const;
  void finishEnvironment(Entry& e, size_t index, CallResult r);
  size_t environmentRun(std::span<Entry* const> sequence, size_t i, ModuleBatcher& batcher, size_t index);
  bool wantsRenderCall(const Entry& e) const;
  RenderCall renderCallOf(const Entry& e) const;
  // A run of members (of a symmetry) or of non-members, as `members` says.
  size_t renderRun(size_t i, ModuleBatcher& batcher, RenderAPI& target, bool members = false);
  void renderModule(Entry& e, RenderAPI& target);
  void replaySaved(Entry& e, RenderAPI& target);  // its saved calls, between beginModule and endModule
  void drawSaved(Entry& e, RenderAPI& target);  // its saved calls if it has them and they are shown
  // A module's saved calls (kept in savedCalls_), and their string and mesh operands.
  std::span<const double> savedCallsOf(const Entry& e) const;
  std::span<const std::string> savedStringsOf(const Entry& e) const;
  std::span<const MeshRef> savedMeshesOf(const Entry& e) const;
  // A module's render writes its saved calls as they arrive: openSaved empties them, addSaved
  // appends calls whose string and mesh operands index `table` and `meshes`, clearSaved
  // releases them (hasSaved is the caller's).
  void openSaved(Entry& e);
  void addSaved(Entry& e, std::span<const double> calls, std::span<const std::string> table,
                std::span<const MeshRef> meshes);
  void clearSaved(Entry& e);
  void dropSaved(Entry& e);
  void compactSaved();  // when the dead records of savedCalls_ outweigh the live ones
  // Calls kept in the frame (engine/frame_calls.cpp). framesCalls(e, target) says whether a
  // render of `e` into `target` may leave its calls there, watching the frame's array from then
  // on; keepSaved copies `e`'s calls out of the frame into savedCalls_ (when they are there).
  class FrameWatch;
  bool framesCalls(const Entry& e, const RenderAPI& target);
  void keepSaved(Entry& e);
  void frameListChanged();   // order_ changed other than at its end
  struct FrameWatchRelease {
    void operator()(FrameWatch* watch) const;
  };
  const CommandData& recordedData() const { return recordingFrame_->data; }
  Entry* findDrawing(ModuleId id) const;  // live or retained
  struct SymmetryPass;
  struct SymmetryCopies;
  Entry* symmetryOf(const Entry& e) const;
  ModuleId memberOf(const Entry& e) const;  // the symmetry it was made a member of, or 0
  Rare* findRare(const Entry& e) const;  // null while it needs none of it
  Rare& rareOf(Entry& e);                // made when it first needs it
  const Symmetry* groupOf(const Entry& e) const;  // set when it is a symmetry
  bool environmentStopped(const Entry& e, size_t index) const;
  void stopEnvironment(Entry& e, size_t index);
  void setMemberOf(const Entry& e, ModuleId symmetry);
  void renderSymmetryMembers(SymmetryPass& pass);
  const std::vector<Frame>& symmetryMatrices(const Entry& s, SymmetryPass& pass);
  Bounds2 symmetryMotif(const Entry& s, SymmetryPass& pass);
  void drawSymmetry(const Entry& s, SymmetryPass& pass, RenderAPI& api);

  EngineLimits limits_;
  EngineHooks* hooks_ = nullptr;
  std::function<void(RenderAPI&)> drawingStarts_;
  RenderAPI* recordingTarget_ = nullptr;
  CommandList* recordingFrame_ = nullptr;
  std::unique_ptr<FrameWatch, FrameWatchRelease> frameWatch_;  // watches the array that holds modules' calls
  bool framing_ = false;  // the render pass (not one inside another) draws into recordingTarget_
  Prng prng_;
  ChunkedPool<Entry> entryPool_;  // every module record, made and destroyed by the engine
  // The engine's lists of modules, as long as the model: on huge pages of their own once they
  // are 2 MiB, so that the array a list leaves as it grows goes back to the kernel instead of
  // staying resident in the heap, a hole as large as the list, until something reuses it.
  using EntryList = std::vector<Entry*, HugePageAllocator<Entry*>>;
  EntryList entries_;  // indexed by ModuleId; null once removed
  EntryList order_;    // list order, may hold removed entries
  // Indexed by ModuleId: the symmetry the module is a member of (0: none, also past its end),
  // empty until a module joins one; valid while the module is live.
  std::vector<ModuleId, HugePageAllocator<ModuleId>> memberOf_;
  std::unordered_map<ModuleId, std::unique_ptr<Rare>> rare_;  // by the entries with hasRare
  SavedCalls savedCalls_;                        // every module's saved render calls
  size_t live_ = 0;
  uint64_t step_ = 0;
  // step_ as the records keep it (Entry::producedStep): 1 at step 0, counting up; when it would
  // wrap, every record forgets its step and it starts at 1 again (nextStep).
  uint32_t stepTag_ = 1;
  void nextStep();
  bool inPass_ = false;     // a pass is iterating order_
  bool listChanged_ = false;  // modules were removed, or wait to join order_
  bool inProduce_ = false;
  bool drawingModules_ = false;
  bool stopPass_ = false;
  Entry* producing_ = nullptr;  // module whose produce is running
  size_t producingAt_ = 0;      // its place in order_
  // Modules made in the produce pass under kKeepInPlace, in the order made: each joins the list
  // right after its creator, the module at `at` in order_.
  struct InsertedChild {
    size_t at;
    Entry* child;
  };
  std::vector<InsertedChild, HugePageAllocator<InsertedChild>> insertedAfter_;
  EntryList appended_;  // created during the pass, for the end of the list (emptied after it)
  Run* producingRun_ = nullptr;  // the produce run in progress, for enterBatchItem
  std::optional<SceneBBox> sceneBBox_;
  std::shared_ptr<const ImageLibrary> images_;
  std::vector<EnvironmentSlot> environments_;
  bool hasSymmetries_ = false;  // setSymmetry was called: the render pass looks for members

  // Engine parameters.
  bool applyFrame_ = true;
  bool keepInPlace_ = false;
  bool randomEnvironment_ = false;
  bool incrementalRender_ = false;
  bool incrementalRenderSet_ = false;  // by the scriptal
  bool runSimulation_ = false;
  double numSimulationSteps_ = 0;
  bool cancelled_ = false;
  std::optional<bool> sceneYDown_;  // kSceneYDown, unset until the scriptal declares it
};

}  // namespace deco
