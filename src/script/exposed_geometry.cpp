#include "script/exposed_geometry.h"

#include <nlohmann/json.hpp>

#include "script/runtime.h"

namespace deco {

std::vector<ExposedGeometryEntry> exposedGeometry(ScriptRuntime& runtime) {
  JSContextRef ctx = runtime.context();
  JSValueRef list = js::property(ctx, JSContextGetGlobalObject(ctx), "__decoExposedGeometry");
  JSValueRef exception = nullptr;
  JSValueRef json = JSObjectCallAsFunction(ctx, JSValueToObject(ctx, list, nullptr), nullptr, 0, nullptr, &exception);
  if (exception) throw ScriptError("internal error: exposed geometry: " + js::toString(ctx, exception));
  std::vector<ExposedGeometryEntry> out;
  for (const auto& e : nlohmann::json::parse(js::toString(ctx, json)))
    out.push_back({e.at("label").get<std::string>(), e.at("kind") == "callback", e.at("optional").get<bool>(),
                   e.at("symbol").get<bool>()});
  return out;
}

namespace {

// Calls the prelude's host function `name` (geometry.js) and delivers what it drew.
void callPrelude(ScriptRuntime& runtime, const char* name, std::initializer_list<JSValueRef> args) {
  JSContextRef ctx = runtime.context();
  JSObjectRef f = JSValueToObject(ctx, js::property(ctx, JSContextGetGlobalObject(ctx), name), nullptr);
  runtime.callMethod(f, nullptr, {args.begin(), args.size()});
  runtime.flushCommands();
}

JSValueRef jsonValue(JSContextRef ctx, const nlohmann::json& value) {
  js::String text(value.dump());
  return JSValueMakeFromJSONString(ctx, text);
}

JSValueRef shapeValue(JSContextRef ctx, const CommandList* shape) {
  return shape ? jsonValue(ctx, shape->data) : JSValueMakeNull(ctx);
}

}  // namespace

// A call rather than evaluated source, so that errors name the scriptal's place or the file,
// not a line of made-up source named after the option.
void handExposedGeometry(ScriptRuntime& runtime, size_t index, const std::filesystem::path& file,
                         const std::string& option) {
  JSContextRef ctx = runtime.context();
  callPrelude(runtime, "__decoHandExposedGeometry",
              {JSValueMakeNumber(ctx, static_cast<double>(index)),
               js::makeString(ctx, std::filesystem::absolute(file).string()), js::makeString(ctx, option)});
}

void handExposedShape(ScriptRuntime& runtime, size_t index, const CommandList* shape, const std::string& option) {
  JSContextRef ctx = runtime.context();
  callPrelude(runtime, "__decoHandExposedShape",
              {JSValueMakeNumber(ctx, static_cast<double>(index)), shapeValue(ctx, shape), js::makeString(ctx, option)});
}

void replaceExposedSymbol(ScriptRuntime& runtime, size_t index, const CommandList* shape, Color color,
                          const std::string& option) {
  JSContextRef ctx = runtime.context();
  callPrelude(runtime, "__decoReplaceExposedSymbol",
              {JSValueMakeNumber(ctx, static_cast<double>(index)), shapeValue(ctx, shape),
               jsonValue(ctx, {color.r, color.g, color.b}), js::makeString(ctx, option)});
}

void enableExposedSymbol(ScriptRuntime& runtime, size_t index, bool enabled, const std::string& option) {
  JSContextRef ctx = runtime.context();
  callPrelude(runtime, "__decoEnableExposedSymbol",
              {JSValueMakeNumber(ctx, static_cast<double>(index)), JSValueMakeBoolean(ctx, enabled),
               js::makeString(ctx, option)});
}

}  // namespace deco
