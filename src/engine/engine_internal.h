// What the engine's own files (engine.cpp, symmetry_render.cpp, detached_modules.cpp) share and
// nothing else includes: the engine's record of one module, and the rule for calls the engine
// makes into an environment on its own.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/engine.h"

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
  bool shown = true;  // its saved calls are in the document (clearDrawings hides them until it renders)
  // Removed: its drawing stays in the document (kIncrementalRender was on at its removal);
  // `retained` once the list dropped the module and kept the entry for its saved calls.
  bool keepDrawing = false;
  bool retained = false;
  SavedSpan saved;  // its saved calls in the engine's SavedCalls (valid while hasSaved)
  struct SavedTables {  // the string and mesh operands of its saved calls (CommandList's tables)
    std::vector<std::string> strings;
    std::vector<MeshRef> meshes;
  };
  std::unique_ptr<SavedTables> savedTables;  // null when they have none
  std::vector<Entry*> insertedAfter;  // kKeepInPlace children during a produce pass
  std::vector<uint8_t> environmentOff;  // [i]: environment i's calls stopped (DontCallAgain)
  ModuleId symmetry = 0;               // the symmetry it is a member of (valid while live)
  std::unique_ptr<Symmetry> group;     // set when it is a symmetry

  // Its drawing is in the document: it is live, or removed and retained (or to be, at the
  // list's next rebuild).
  bool inDocument() const { return !removed || (keepDrawing && hasSaved && shown); }
};

// A call the engine makes into an environment on its own (no scriptal call is running, so the
// error has no file:line): the environment's error becomes an EngineError naming it and the call.
template <class F>
void callEnvironment(const Environment& env, const char* call, F&& f) {
  try {
    f();
  } catch (const EnvironmentError& e) {
    throw EngineError(env.objectName() + " (" + call + "): " + e.what());
  }
}

}  // namespace deco
