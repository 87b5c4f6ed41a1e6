#include "host/undo_journal.h"

#include "core/constants.h"

namespace deco {

struct UndoJournal::Step {
  ModuleId begin = 0, end = 0;  // the ids of the modules it created: [begin, end)
  Snapshot before, after;
  DetachedModules detached;  // while undone
};

UndoJournal::UndoJournal(Engine& engine, Capture capture, Restore restore)
    : engine_(engine), capture_(std::move(capture)), restore_(std::move(restore)) {
  open();
}

UndoJournal::~UndoJournal() = default;

UndoJournal::Snapshot UndoJournal::snapshot() const {
  Snapshot s;
  s.prng = engine_.prng().state();
  if (capture_) s.script = capture_();
  return s;
}

void UndoJournal::restore(const Snapshot& s) {
  engine_.prng().state() = s.prng;
  if (restore_ && s.script) restore_(s.script);
}

bool UndoJournal::openStepChanged() const { return engine_.idEnd() > openBegin_; }

void UndoJournal::open() {
  openBegin_ = engine_.idEnd();
  openBefore_ = snapshot();
}

void UndoJournal::close() {
  if (!openStepChanged()) return;
  auto step = std::make_unique<Step>();
  step->begin = openBegin_;
  step->end = engine_.idEnd();
  step->before = std::move(openBefore_);
  step->after = snapshot();
  done_.push_back(std::move(step));
  dropRedo();
}

void UndoJournal::dropRedo() {
  for (auto& step : redo_) engine_.discardModules(std::move(step->detached));
  redo_.clear();
}

void UndoJournal::point() {
  close();
  open();
}

bool UndoJournal::undo() {
  close();
  // The last step with a module to take out: steps left with none (every module they created
  // is gone or kModuleDontUndo) are dropped on the way.
  while (!done_.empty()) {
    std::unique_ptr<Step> step = std::move(done_.back());
    done_.pop_back();
    std::vector<ModuleId> ids;
    for (ModuleId id = step->begin; id < step->end; ++id)
      if (engine_.undoable(id)) ids.push_back(id);  // live, or a drawing its removed module left
    if (ids.empty()) continue;
    step->detached = engine_.detachModules(ids);
    restore(step->before);
    redo_.push_back(std::move(step));
    open();
    return true;
  }
  open();
  return false;
}

bool UndoJournal::redo() {
  close();
  if (redo_.empty()) {
    open();
    return false;
  }
  std::unique_ptr<Step> step = std::move(redo_.back());
  redo_.pop_back();
  engine_.reattachModules(std::move(step->detached));
  restore(step->after);
  done_.push_back(std::move(step));
  open();
  return true;
}

bool UndoJournal::canUndo() const { return !done_.empty() || openStepChanged(); }
bool UndoJournal::canRedo() const { return !redo_.empty() && !openStepChanged(); }

void UndoJournal::clear() {
  dropRedo();
  done_.clear();
  open();
}

}  // namespace deco
