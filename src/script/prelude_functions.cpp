#include "script/prelude_functions.h"

#include <string>

#include "script/script_error.h"

namespace deco {

namespace {

js::Protected preludeFunction(JSContextRef ctx, const char* name) {
  JSValueRef v = js::property(ctx, JSContextGetGlobalObject(ctx), name);
  if (!JSValueIsObject(ctx, v)) throw ScriptError(std::string("internal error: the prelude lacks ") + name);
  return js::Protected(ctx, v);
}

}  // namespace

PreludeFunctions::PreludeFunctions(JSContextRef ctx)
    : moduleName(preludeFunction(ctx, "__decoModuleName")),
      release(preludeFunction(ctx, "__decoRelease")),
      formatError(preludeFunction(ctx, "__decoFormatError")),
      startEach(preludeFunction(ctx, "__decoStartEach")),
      startEachRender(preludeFunction(ctx, "__decoStartEachRender")),
      endEachRender(preludeFunction(ctx, "__decoEndEachRender")),
      compile(preludeFunction(ctx, "__decoCompile")),
      useRewrite(preludeFunction(ctx, "__decoUseRewrite")),
      setVariable(preludeFunction(ctx, "__decoSetVariable")),
      produceBatch(preludeFunction(ctx, "__decoProduceBatch")),
      renderBatch(preludeFunction(ctx, "__decoRenderBatch")),
      environmentBatch(preludeFunction(ctx, "__decoEnvironmentBatch")),
      topLevelReturn(preludeFunction(ctx, "__decoTopLevelReturn")) {}

void PreludeFunctions::findTopologyHooks(JSContextRef ctx) {
  topologyBeginPass = preludeFunction(ctx, "__decoTopologyBeginPass");
  topologyEndPass = preludeFunction(ctx, "__decoTopologyEndPass");
  topologyRemoved = preludeFunction(ctx, "__decoTopologyRemoved");
  topologyCleared = preludeFunction(ctx, "__decoTopologyCleared");
}

}  // namespace deco
