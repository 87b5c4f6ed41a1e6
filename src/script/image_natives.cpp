#include "script/image_natives.h"

#include <cmath>
#include <memory>
#include <string>

#include "image/image.h"
#include "render/image_library.h"
#include "script/native_function.h"

namespace deco {
namespace {

std::string nameArgument(JSContextRef ctx, size_t argc, const JSValueRef* argv, size_t i, const char* method) {
  if (i >= argc || !JSValueIsString(ctx, argv[i]))
    throw std::invalid_argument(std::string(method) + " takes a file name (a string)");
  return js::toString(ctx, argv[i]);
}

DECO_NATIVE(imageLoad) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    auto& rt = runtimeOf(self);
    std::string name = nameArgument(ctx, argc, argv, 0, "Image.load");
    auto image = std::make_shared<const Image>(Image::load(rt.resolveAsset(name, "Image.load")));
    uint32_t id = rt.images().add(image);
    JSValueRef result[] = {JSValueMakeNumber(ctx, id), JSValueMakeNumber(ctx, image->width()),
                           JSValueMakeNumber(ctx, image->height())};
    return JSObjectMakeArray(ctx, 3, result, nullptr);
  });
}

DECO_NATIVE(imageSave) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    auto& rt = runtimeOf(self);
    double id = argc > 0 ? js::toNumber(ctx, argv[0]) : NAN;
    if (!(id >= 0) || id != std::floor(id)) throw std::invalid_argument("Image.save: no image loaded");
    std::string name = nameArgument(ctx, argc, argv, 1, "Image.save");
    rt.images().get(static_cast<uint32_t>(id)).save(rt.resolveForWriting(name, "Image.save"));
    return JSValueMakeUndefined(ctx);
  });
}

}  // namespace

void installImageNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {
      {"imageLoad", imageLoad},
      {"imageSave", imageSave},
  };
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
