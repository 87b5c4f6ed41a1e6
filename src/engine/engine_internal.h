// What the engine's own files (engine.cpp, symmetry_render.cpp, detached_modules.cpp) share and
// nothing else includes: the engine's record of one module, and the rule for calls the engine
// makes into an environment on its own.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/engine.h"

namespace deco {

// Kept compact (40 bytes, asserted in Engine's constructor): a model holds millions, in the
// engine's ChunkedPool. What few modules need (saved string or mesh operands, environments past
// the 32nd, being a symmetry) is in the engine's rare_ (Engine::Rare); the symmetry a module is a
// member of is in its memberOf_.
struct Engine::Entry {
  std::unique_ptr<Module> module;
  ModuleId id = 0;
  SavedSpan saved;  // its saved calls in the engine's SavedCalls (valid while hasSaved)
  uint32_t producedStep = 0;  // the engine's stepTag_ of the step that produced it; 0: none
  uint32_t environmentOff = 0;  // bit i: environment i's calls stopped (DontCallAgain), i < 32
  int8_t applyFrame = -1;  // -1: follow the engine's kApplyFrame
  bool removed : 1 = false;
  bool callProduce : 1 = true;
  bool callRender : 1 = true;     // its last render asked to be called again
  bool renderEnabled : 1 = true;  // setModuleParameter(m, kCall, kRender, 0|1)
  bool pending : 1 = false;  // created during a pass, waiting in insertedAfter_ / appended_
  bool saveRenderCalls : 1 = true;
  bool dontUndo : 1 = false;
  bool hasSaved : 1 = false;
  bool shown : 1 = true;  // its saved calls are in the document (clearDrawings hides them until it renders)
  // Removed: its drawing stays in the document (kIncrementalRender was on at its removal);
  // `retained` once the list dropped the module and kept the entry for its saved calls.
  bool keepDrawing : 1 = false;
  bool retained : 1 = false;
  // `saved` is where its calls are in the array the engine's FrameWatch watches (a frame), not
  // in the engine's SavedCalls (engine/frame_calls.cpp).
  bool inFrame : 1 = false;
  bool hasRare : 1 = false;  // it has a record in the engine's rare_

  // Its drawing is in the document: it is live, or removed and retained (or to be, at the
  // list's next rebuild).
  bool inDocument() const { return !removed || (keepDrawing && hasSaved && shown); }
};

// What few modules need, by their id in the engine's rare_ while the module has an entry (and
// with it while it is detached).
struct Engine::Rare {
  std::vector<std::string> savedStrings;  // the string and mesh operands of its saved calls
  std::vector<MeshRef> savedMeshes;       // (CommandList's tables)
  std::vector<uint8_t> environmentOff;    // [i - 32]: environment i's calls stopped
  std::unique_ptr<Symmetry> group;        // set when it is a symmetry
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
