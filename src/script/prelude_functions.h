// PreludeFunctions: the prelude's functions (src/script/js) that the C++ half of ScriptRuntime
// calls — the JS half of each engine hook and batch, the rewrite, the error formatter — looked
// up once after boot and protected from JavaScriptCore's collector while the runtime lives.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include "script/js_handles.h"

namespace deco {

struct PreludeFunctions {
  // Throws ScriptError naming a function the prelude lacks.
  explicit PreludeFunctions(JSContextRef ctx);
  // topology.js's pass and removal hooks, looked up when a Topology is first used: the piece is
  // evaluated on first use (lazy.js), not at boot.
  void findTopologyHooks(JSContextRef ctx);

  js::Protected moduleName, release, formatError, startEach, startEachRender, endEachRender, compile, useRewrite,
      setVariable,
      produceBatch, renderBatch, environmentBatch, topLevelReturn, topologyBeginPass, topologyEndPass,
      topologyRemoved, topologyCleared;
};

}  // namespace deco
