#include "script/js_handles.h"

#include <vector>

namespace deco::js {

String::String(std::string_view text) : s_(JSStringCreateWithUTF8CString(std::string(text).c_str())) {}

std::string String::utf8() const {
  size_t max = JSStringGetMaximumUTF8CStringSize(s_);
  std::vector<char> buffer(max);
  size_t written = JSStringGetUTF8CString(s_, buffer.data(), max);
  return std::string(buffer.data(), written > 0 ? written - 1 : 0);
}

Protected& Protected::operator=(Protected&& o) noexcept {
  if (this != &o) {
    reset();
    ctx_ = o.ctx_;
    v_ = o.v_;
    o.v_ = nullptr;
  }
  return *this;
}

void Protected::reset() {
  if (v_) JSValueUnprotect(ctx_, v_);
  v_ = nullptr;
}

std::string toString(JSContextRef ctx, JSValueRef v) {
  JSValueRef exception = nullptr;
  JSStringRef s = JSValueToStringCopy(ctx, v, &exception);
  if (!s) return "<unprintable value>";
  return String(s).utf8();
}

double toNumber(JSContextRef ctx, JSValueRef v) { return JSValueToNumber(ctx, v, nullptr); }

JSValueRef makeString(JSContextRef ctx, std::string_view text) {
  String s(text);
  return JSValueMakeString(ctx, s);
}

JSObjectRef makeError(JSContextRef ctx, std::string_view message) {
  JSValueRef arg = makeString(ctx, message);
  return JSObjectMakeError(ctx, 1, &arg, nullptr);
}

JSValueRef property(JSContextRef ctx, JSObjectRef object, const char* name) {
  String n(name);
  return JSObjectGetProperty(ctx, object, n, nullptr);
}

void setProperty(JSContextRef ctx, JSObjectRef object, const char* name, JSValueRef value) {
  String n(name);
  JSObjectSetProperty(ctx, object, n, value, kJSPropertyAttributeNone, nullptr);
}

}  // namespace deco::js
