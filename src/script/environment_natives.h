// The natives behind Environment<Name> objects and Engine.addEnvironment (the prelude's
// src/script/js/environment.js calls them): loading, query / send / delayedQuery, the
// environments' registered methods, menus. Each takes the environment's number first, flushes
// the pending render calls (so what a module drew into the environment arrives before the
// question), and reports an environment's error as "Environment<Name>.<method>: …".
#pragma once

#include <JavaScriptCore/JavaScript.h>

namespace deco {

void installEnvironmentNatives(JSContextRef ctx, JSObjectRef natives);

}  // namespace deco
