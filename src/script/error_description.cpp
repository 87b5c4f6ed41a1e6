#include "script/error_description.h"

#include <limits>

#include "script/js_handles.h"

namespace deco {

namespace {

constexpr size_t kMaxNameBytes = 1024;

std::string name(JSContextRef ctx, JSObjectRef o, const char* key) {
  JSValueRef v = js::property(ctx, o, key);
  return JSValueIsString(ctx, v) ? js::toStringCapped(ctx, v, kMaxNameBytes) : "";
}

// A 1-based line or column; 0 for anything else.
int position(JSContextRef ctx, JSObjectRef o, const char* key) {
  JSValueRef v = js::property(ctx, o, key);
  double d = JSValueIsNumber(ctx, v) ? JSValueToNumber(ctx, v, nullptr) : 0;
  return d >= 1 && d <= std::numeric_limits<int>::max() ? static_cast<int>(d) : 0;
}

}  // namespace

ScriptFailure describedFailure(JSContextRef ctx, JSValueRef description, size_t maxTextBytes) {
  JSObjectRef d = JSValueIsObject(ctx, description) ? JSValueToObject(ctx, description, nullptr) : nullptr;
  if (!d) return {js::toStringCapped(ctx, description, maxTextBytes), {}};
  ScriptFailure failure{js::toStringCapped(ctx, js::property(ctx, d, "text"), maxTextBytes),
                        {name(ctx, d, "file"), position(ctx, d, "line"), position(ctx, d, "column"), {}}};
  JSValueRef stack = js::property(ctx, d, "stack");
  JSObjectRef frames = JSValueIsArray(ctx, stack) ? JSValueToObject(ctx, stack, nullptr) : nullptr;
  size_t count = frames ? static_cast<size_t>(position(ctx, frames, "length")) : 0;
  for (size_t i = 0; i < count; ++i) {
    JSValueRef f = JSObjectGetPropertyAtIndex(ctx, frames, static_cast<unsigned>(i), nullptr);
    if (!JSValueIsObject(ctx, f)) continue;
    JSObjectRef frame = JSValueToObject(ctx, f, nullptr);
    failure.where.stack.push_back(
        {name(ctx, frame, "function"), name(ctx, frame, "file"), position(ctx, frame, "line"), position(ctx, frame, "column")});
  }
  return failure;
}

}  // namespace deco
