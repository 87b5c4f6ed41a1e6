// RAII handles and conversions for the JavaScriptCore C API: strings, protected values, and
// turning C++ exceptions into JS ones at every native-function boundary.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <string>
#include <string_view>

namespace deco::js {

class String {
 public:
  explicit String(std::string_view text);
  explicit String(JSStringRef adopted) : s_(adopted) {}
  ~String() { if (s_) JSStringRelease(s_); }
  String(const String&) = delete;
  String& operator=(const String&) = delete;
  operator JSStringRef() const { return s_; }
  std::string utf8() const;

 private:
  JSStringRef s_;
};

// A value kept alive across garbage collections for as long as the handle lives.
class Protected {
 public:
  Protected() = default;
  Protected(JSContextRef ctx, JSValueRef v) : ctx_(ctx), v_(v) { if (v_) JSValueProtect(ctx_, v_); }
  ~Protected() { reset(); }
  Protected(const Protected&) = delete;
  Protected& operator=(const Protected&) = delete;
  Protected(Protected&& o) noexcept : ctx_(o.ctx_), v_(o.v_) { o.v_ = nullptr; }
  Protected& operator=(Protected&& o) noexcept;
  void reset();
  JSValueRef value() const { return v_; }
  JSObjectRef object() const { return const_cast<JSObjectRef>(reinterpret_cast<const OpaqueJSValue*>(v_)); }

 private:
  JSContextRef ctx_ = nullptr;
  JSValueRef v_ = nullptr;
};

// A JS array filled one value at a time, each value rooted by the array the moment it is added.
// Build every array of made values (strings, objects) this way, never from a std::vector of
// them: JavaScriptCore scans the stack for live values, not a vector's heap storage, so a
// collection triggered while the later values are made frees the earlier ones.
class ArrayBuilder {
 public:
  explicit ArrayBuilder(JSContextRef ctx) : ctx_(ctx), array_(JSObjectMakeArray(ctx, 0, nullptr, nullptr)) {}
  void push(JSValueRef v) { JSObjectSetPropertyAtIndex(ctx_, array_, size_++, v, nullptr); }
  unsigned size() const { return size_; }
  JSObjectRef array() const { return array_; }

 private:
  JSContextRef ctx_;
  JSObjectRef array_;
  unsigned size_ = 0;
};

std::string toString(JSContextRef ctx, JSValueRef v);
// The same, cut to at most maxBytes of UTF-8, with "… (N more characters)" in place of the
// rest (a long string is never copied out whole).
std::string toStringCapped(JSContextRef ctx, JSValueRef v, size_t maxBytes);
double toNumber(JSContextRef ctx, JSValueRef v);
JSValueRef makeString(JSContextRef ctx, std::string_view text);
JSObjectRef makeError(JSContextRef ctx, std::string_view message);
JSValueRef property(JSContextRef ctx, JSObjectRef object, const char* name);
void setProperty(JSContextRef ctx, JSObjectRef object, const char* name, JSValueRef value);

}  // namespace deco::js
