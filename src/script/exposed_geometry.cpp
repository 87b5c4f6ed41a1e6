#include "script/exposed_geometry.h"

#include <nlohmann/json.hpp>

namespace deco {

std::vector<ExposedGeometryEntry> exposedGeometry(ScriptRuntime& runtime) {
  runtime.evaluate("__decoExposedJson = JSON.stringify(__decoExposedGeometry());", "exposed geometry");
  JSContextRef ctx = runtime.context();
  JSObjectRef global = JSContextGetGlobalObject(ctx);
  std::string text = js::toString(ctx, js::property(ctx, global, "__decoExposedJson"));
  JSObjectDeleteProperty(ctx, global, js::String("__decoExposedJson"), nullptr);
  std::vector<ExposedGeometryEntry> out;
  for (const auto& e : nlohmann::json::parse(text))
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
