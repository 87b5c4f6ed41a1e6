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

std::string toStringCapped(JSContextRef ctx, JSValueRef v, size_t maxBytes) {
  JSStringRef s = JSValueToStringCopy(ctx, v, nullptr);
  if (!s) return "<unprintable value>";
  String whole(s);
  size_t length = JSStringGetLength(whole);
  if (length <= maxBytes / 3) return whole.utf8();
  // Only the head is converted (an 8-bit string is never widened whole); JSC ends it on a whole
  // character.
  std::vector<char> buffer(maxBytes + 1);
  size_t written = JSStringGetUTF8CString(whole, buffer.data(), buffer.size());
  std::string head(buffer.data(), written > 0 ? written - 1 : 0);
  size_t kept = 0;  // UTF-16 units in head: one per character, two for a 4-byte one
  for (unsigned char c : head) kept += (c & 0xc0) == 0x80 ? 0 : (c & 0xf8) == 0xf0 ? 2 : 1;
  if (kept >= length) return head;
  return head + "… (" + std::to_string(length - kept) + " more characters)";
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
