#include "script/pattern_fill.h"

#include "script/runtime.h"

namespace deco {

void enterPatternFill(ScriptRuntime& runtime, const PatternFillArea& area, std::shared_ptr<const Image> pattern) {
  JSContextRef ctx = runtime.context();
  int width = pattern->width(), height = pattern->height();
  uint32_t id = runtime.images().add(std::move(pattern));
  auto numbers = [&](std::initializer_list<double> values) {
    std::vector<JSValueRef> items;
    for (double v : values) items.push_back(JSValueMakeNumber(ctx, v));
    return JSObjectMakeArray(ctx, items.size(), items.data(), nullptr);
  };
  js::ArrayBuilder paths(ctx);
  for (const auto& p : area.selectedPaths) paths.push(js::makeString(ctx, std::filesystem::absolute(p).string()));
  JSValueRef args[] = {
      numbers({double(area.width), double(area.height), area.originX, area.originY, area.foreground.r,
               area.foreground.g, area.foreground.b}),
      numbers({double(id), double(width), double(height)}),
      paths.array()};
  JSValueRef enter = js::property(ctx, JSContextGetGlobalObject(ctx), "__decoEnterPatternFill");
  runtime.callMethod(JSValueToObject(ctx, enter, nullptr), nullptr, args);
}

}  // namespace deco
