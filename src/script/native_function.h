// The frame of every native function behind `__native` (src/script/natives.cpp and the files
// that add natives of their own, such as environment_natives.cpp): finding the runtime, and
// turning C++ exceptions into JS ones so that none unwinds through JavaScriptCore's frames.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <span>
#include <stdexcept>
#include <string>

#include "engine/engine.h"
#include "render/command_list.h"
#include "script/js_handles.h"
#include "script/runtime.h"

namespace deco {

// The runtime behind `__native`: natives are called as its methods, so `self` is __native.
inline ScriptRuntime& runtimeOf(JSObjectRef self) {
  void* runtime = self ? JSObjectGetPrivate(self) : nullptr;
  if (!runtime) throw std::logic_error("internal function called without __native");
  return *static_cast<ScriptRuntime*>(runtime);
}

// The engine, for natives that use it: inside a batch of module calls, the engine first learns
// which module is running (ScriptRuntime::syncBatch).
inline Engine& engineOf(JSObjectRef self) {
  ScriptRuntime& rt = runtimeOf(self);
  rt.syncBatch();
  return rt.engine();
}

// Every native function body runs inside this.
template <class F>
JSValueRef guarded(JSContextRef ctx, JSObjectRef self, JSValueRef* exception, F&& body) {
  try {
    return body();
  } catch (const ThrownByScript& thrown) {
    // Scriptal code called through this native threw: rethrow its own exception rather than
    // wrap its formatted message in a new one at every level (see ScriptThrown).
    JSValueRef original = self && JSObjectGetPrivate(self) ? runtimeOf(self).takeException(thrown.token) : nullptr;
    *exception = original ? original : js::makeError(ctx, dynamic_cast<const std::exception&>(thrown).what());
  } catch (const EngineError& e) {
    JSObjectRef error = js::makeError(ctx, e.what());
    js::setProperty(ctx, error, "decoEngineError", JSValueMakeBoolean(ctx, true));  // see ScriptRuntime::fail
    *exception = error;
  } catch (const CommandStreamError& e) {  // a malformed call stream: ours, not the scriptal's
    *exception = js::makeError(ctx, std::string("internal error: ") + e.what());
  } catch (const std::exception& e) {
    *exception = js::makeError(ctx, e.what());
  }
  return JSValueMakeUndefined(ctx);
}

// A native function as `__native` lists it, and adding a table of them (read-only, undeletable).
struct NativeEntry {
  const char* name;
  JSObjectCallAsFunctionCallback fn;
};
inline void addNatives(JSContextRef ctx, JSObjectRef natives, std::span<const NativeEntry> entries) {
  for (const NativeEntry& n : entries) {
    js::String name(n.name);
    JSObjectSetProperty(ctx, natives, name, JSObjectMakeFunctionWithCallback(ctx, name, n.fn),
                        kJSPropertyAttributeReadOnly | kJSPropertyAttributeDontDelete, nullptr);
  }
}

#define DECO_NATIVE(name)                                                                           \
  JSValueRef name(JSContextRef ctx, JSObjectRef, JSObjectRef self, [[maybe_unused]] size_t argc,     \
                  [[maybe_unused]] const JSValueRef* argv, JSValueRef* exception)

}  // namespace deco
