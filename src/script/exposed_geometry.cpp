#include "script/exposed_geometry.h"

#include <nlohmann/json.hpp>

namespace deco {

std::vector<ExposedGeometryEntry> exposedGeometry(ScriptRuntime& runtime) {
  JSContextRef ctx = runtime.context();
  JSValueRef list = js::property(ctx, JSContextGetGlobalObject(ctx), "__decoExposedGeometry");
  JSValueRef exception = nullptr;
  JSValueRef json = JSObjectCallAsFunction(ctx, JSValueToObject(ctx, list, nullptr), nullptr, 0, nullptr, &exception);
  if (exception) throw ScriptError("internal error: exposed geometry: " + js::toString(ctx, exception));
  std::vector<ExposedGeometryEntry> out;
  for (const auto& e : nlohmann::json::parse(js::toString(ctx, json)))
    out.push_back({e.at("label").get<std::string>(), e.at("kind") == "callback", e.at("optional").get<bool>()});
  return out;
}

void handExposedGeometry(ScriptRuntime& runtime, size_t index, const std::filesystem::path& file,
                         const std::string& option) {
  runtime.evaluate("__decoHandExposedGeometry(" + std::to_string(index) + ", " +
                       nlohmann::json(std::filesystem::absolute(file).string()).dump() + ", " +
                       nlohmann::json(option).dump() + ");",
                   option);
}

}  // namespace deco
