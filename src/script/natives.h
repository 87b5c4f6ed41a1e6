// The native functions behind the JS prelude's system objects, installed as the hidden global
// `__native`, an object whose private data is the ScriptRuntime (so they must be called as
// `__native.name(…)`). They take and return plain numbers and strings; the prelude
// (engine.js, render_api.js) turns scriptal-facing calls into them.
#pragma once

#include <JavaScriptCore/JavaScript.h>

namespace deco {

class ScriptRuntime;

void installNatives(JSContextRef ctx, ScriptRuntime* runtime);

}  // namespace deco
