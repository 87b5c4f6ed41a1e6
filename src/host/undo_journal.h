// UndoJournal: undo and redo as paper Section 10 describes them — "tracking modules created
// between predefined undo points". The host marks an undo point at each stroke, click, menu
// change and RenderAPI.command(kCommandNewGroup); the modules created from one point to the
// next (module ids are never reused, so they are an id range) make one undo step, together
// with a snapshot of the script's own state taken at both ends (GetUndoData's value and the
// engine's Prng state).
//
// - undo takes the live modules of the last step out of the engine (Engine::detachModules;
//   kModuleDontUndo ones stay), and the drawings that its removed modules left in the document
//   (kIncrementalRender, engine/engine.h) and restores the snapshot of the step's start; redo puts the
//   same modules back (Engine::reattachModules: same ids, state and saved render calls, same
//   place in the list) and restores the snapshot of its end. So undo after a step gives the
//   scene from before it, and redo the scene from before the undo.
// - A step that created no module is not kept (an undo point with nothing after it).
// - A new step after an undo — one that created modules — drops the redo branch
//   (Engine::discardModules): canRedo() is false from the first module created. An undo point
//   alone does not (a scriptal may send kCommandNewGroup in every render).
// - Topology connections (src/script/js/topology.js) of undone modules are dropped as for removed
//   ones and are not restored by redo.
// - Only module creation is tracked: a module from before the step that changes itself in the
//   step (it is still growing), or that the scriptal removes, is not restored by undo.
// Environments learn of undone and redone modules through Environment::suspendModule and
// resumeModule (include/deco/environment.h), of dropped ones through removeModule.
// Not during a pass (the engine refuses); point() may be called in one (kCommandNewGroup).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "engine/engine.h"

namespace deco {

class UndoJournal {
 public:
  // The script's own state at an undo point; `script` is the host's (opaque here).
  struct Snapshot {
    std::array<uint32_t, 4> prng{};
    std::shared_ptr<const void> script;
  };
  using Capture = std::function<std::shared_ptr<const void>()>;
  using Restore = std::function<void(const std::shared_ptr<const void>&)>;

  // The journal starts with an open step at the engine's current state.
  UndoJournal(Engine& engine, Capture capture, Restore restore);
  ~UndoJournal();
  UndoJournal(const UndoJournal&) = delete;
  UndoJournal& operator=(const UndoJournal&) = delete;

  // An undo point: the open step closes (kept if it created modules, which drops the redo
  // branch) and a new step opens.
  void point();
  // False when there is nothing to undo / redo.
  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;
  size_t undoDepth() const { return done_.size(); }
  // The steps undo can take: the kept ones, and the open one when it created modules.
  size_t steps() const { return done_.size() + (openStepChanged() ? 1 : 0); }
  // Forgets every step (the modules of the redo branch are discarded).
  void clear();

 private:
  struct Step;
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  bool openStepChanged() const;
  void close();  // the open step, into done_ when it created modules
  void open();
  void dropRedo();

  Engine& engine_;
  Capture capture_;
  Restore restore_;
  std::vector<std::unique_ptr<Step>> done_, redo_;
  ModuleId openBegin_ = 0;
  Snapshot openBefore_;
};

}  // namespace deco
