// JavaScriptCore's execution time limit: exported by libjavascriptcoregtk-4.1 (`nm -D` lists
// the symbols) but declared only in WebKit's private API/JSContextRefPrivate.h (and
// JSStringRefPrivate.h), which Debian does not ship, so they are declared here. Once a limit is set on a context group, every entry
// into JS from C++ that runs longer than `limit` seconds of CPU time calls the callback on the
// JS thread; true ends the script with an exception that no try/catch of the script can catch,
// false lets it go on — and this version does not call the callback again unless it sets the
// limit anew (ScriptRuntime does, to poll). JSContextCreateBacktrace (same header) gives the
// stack at that point, one frame a line: "#0 f() at file.js:3".
#pragma once

#include <JavaScriptCore/JavaScript.h>

extern "C" {
typedef bool (*JSShouldTerminateCallback)(JSContextRef ctx, void* context);
JS_EXPORT void JSContextGroupSetExecutionTimeLimit(JSContextGroupRef group, double limit,
                                                   JSShouldTerminateCallback callback, void* context);
JS_EXPORT void JSContextGroupClearExecutionTimeLimit(JSContextGroupRef group);
JS_EXPORT JSStringRef JSContextCreateBacktrace(JSContextRef ctx, unsigned maxStackSize);
// API/JSStringRefPrivate.h: a string over `chars`, which must outlive it (not copied).
JS_EXPORT JSStringRef JSStringCreateWithCharactersNoCopy(const JSChar* chars, size_t numChars);
}
