#include "script/geometry_natives.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "env/geometry_file.h"
#include "env/geometry_outline.h"
#include "script/native_function.h"
#include "script/runtime.h"

namespace deco {

JSValueRef float64Array(JSContextRef ctx, std::span<const double> values) {
  JSValueRef exception = nullptr;
  JSObjectRef array = JSObjectMakeTypedArray(ctx, kJSTypedArrayTypeFloat64Array, values.size(), &exception);
  if (exception || !array) throw std::runtime_error("Geometry: cannot allocate an array of " + std::to_string(values.size()));
  if (!values.empty()) std::memcpy(JSObjectGetTypedArrayBytesPtr(ctx, array, nullptr), values.data(), values.size() * sizeof(double));
  return array;
}

namespace {

DECO_NATIVE(loadGeometry) {
  return guarded(ctx, self, exception, [&] {
    std::string name = argc > 0 ? js::toString(ctx, argv[0]) : "";
    return float64Array(ctx, loadGeometryFile(runtimeOf(self).resolveAsset(name, "Geometry.load")).data);
  });
}

DECO_NATIVE(geometryOutline) {
  return guarded(ctx, self, exception, [&] {
    if (argc < 1) throw std::invalid_argument("geometryOutline: expected the calls");
    std::span<const double> calls = geometryCallsArgument(ctx, argv[0], "geometryOutline");
    double tolerance = argc > 1 && !JSValueIsUndefined(ctx, argv[1]) ? js::toNumber(ctx, argv[1]) : measuringTolerance(calls);
    std::vector<OutlinePiece> pieces = outlineOf(calls, tolerance);
    std::vector<double> out{static_cast<double>(pieces.size())};
    for (const auto& p : pieces) {
      out.insert(out.end(), {p.kind == OutlinePiece::Kind::Closed ? 1.0 : 0.0, static_cast<double>(p.geometryId),
                             p.isCircle ? 1.0 : 0.0, p.center.x, p.center.y, p.radius,
                             static_cast<double>(p.points.size())});
      for (Vector2 q : p.points) out.insert(out.end(), {q.x, q.y});
    }
    return float64Array(ctx, out);
  });
}

}  // namespace

std::span<const double> geometryCallsArgument(JSContextRef ctx, JSValueRef v, const char* what) {
  if (JSValueGetTypedArrayType(ctx, v, nullptr) != kJSTypedArrayTypeFloat64Array)
    throw std::invalid_argument(std::string(what) + ": expected a Float64Array");
  JSObjectRef object = JSValueToObject(ctx, v, nullptr);
  auto* bytes = static_cast<const char*>(JSObjectGetTypedArrayBytesPtr(ctx, object, nullptr));
  size_t offset = JSObjectGetTypedArrayByteOffset(ctx, object, nullptr);
  size_t length = JSObjectGetTypedArrayLength(ctx, object, nullptr);
  return {reinterpret_cast<const double*>(bytes + offset), length};
}

void installGeometryNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {{"loadGeometry", loadGeometry}, {"geometryOutline", geometryOutline}};
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
