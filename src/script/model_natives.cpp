#include "script/model_natives.h"

#include <cstdlib>
#include <string>
#include <vector>

#include "env/environment_loader.h"
#include "env/geometry_outline.h"
#include "models/builtin_models.h"
#include "models/model_loader.h"
#include "script/environment_host.h"
#include "script/geometry_natives.h"
#include "script/native_function.h"

namespace deco {
namespace {

// The flattening tolerance of the selected paths, in scene units (pixels).
constexpr double kPathTolerance = 0.1;

// What a model draws with: its calls recorded in the subset of the encoding that a Geometry
// replays into any scriptal RenderAPI (primitives, transforms, colours, lineWidth, parameters).
class ModelCanvas : public Recorder {
 public:
  using Recorder::Recorder;
  void translate(Vector3 v) override { RenderAPI::translate(v); }  // as a MultMatrix
  void loadIdentity() override { refuse("loadIdentity"); }
  void image(uint32_t) override { refuse("image"); }
  void beginInstance(const std::string&) override { refuse("beginInstance"); }
  void endInstance() override { refuse("endInstance"); }
  void drawInstance(const std::string&) override { refuse("drawInstance"); }

 private:
  [[noreturn]] static void refuse(const char* call) {
    throw ModelError(std::string("a model draws with primitives, transforms, colours and lineWidth, not ") + call);
  }
};

JSClassRef modelClass() {
  static JSClassRef cls = [] {
    JSClassDefinition definition = kJSClassDefinitionEmpty;
    definition.className = "DecoModel";
    definition.finalize = [](JSObjectRef object) { delete static_cast<LoadedModel*>(JSObjectGetPrivate(object)); };
    return JSClassCreate(&definition);
  }();
  return cls;
}

LoadedModel& modelOf(JSContextRef ctx, JSValueRef handle) {
  if (!JSValueIsObjectOfClass(ctx, handle, modelClass()))
    throw std::logic_error("internal error: runModel without a model handle");
  return *static_cast<LoadedModel*>(JSObjectGetPrivate(JSValueToObject(ctx, handle, nullptr)));
}

std::vector<JSValueRef> arrayItems(JSContextRef ctx, JSValueRef array, const char* what) {
  if (!JSValueIsArray(ctx, array)) throw std::logic_error(std::string("internal error: runModel: ") + what + " is not an array");
  JSObjectRef object = JSValueToObject(ctx, array, nullptr);
  size_t n = static_cast<size_t>(js::toNumber(ctx, js::property(ctx, object, "length")));
  std::vector<JSValueRef> items;
  for (size_t i = 0; i < n; ++i) items.push_back(JSObjectGetPropertyAtIndex(ctx, object, static_cast<unsigned>(i), nullptr));
  return items;
}

std::vector<std::vector<Vector3>> polylines(JSContextRef ctx, JSValueRef paths) {
  std::vector<std::vector<Vector3>> out;
  for (JSValueRef path : arrayItems(ctx, paths, "paths")) {
    for (const OutlinePiece& piece : outlineOf(geometryCallsArgument(ctx, path, "ModelAPI.run"), kPathTolerance)) {
      std::vector<Vector3> line;
      for (Vector2 p : piece.points) line.push_back({p.x, p.y, 0});
      if (piece.kind == OutlinePiece::Kind::Closed && !line.empty()) line.push_back(line.front());
      out.push_back(std::move(line));
    }
  }
  return out;
}

// chooseModel(name) → handle | null
DECO_NATIVE(chooseModel) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    ScriptRuntime& rt = runtimeOf(self);
    std::string name = argc > 0 ? js::toString(ctx, argv[0]) : "";
    auto path = environmentSearchPath(rt.options().environmentFolders, std::getenv("DECO_ENV_PATH"));
    try {
      std::optional<LoadedModel> loaded = loadModel(name, path, builtinModels());
      if (!loaded) return JSValueMakeNull(ctx);
      return JSObjectMake(ctx, modelClass(), new LoadedModel(std::move(*loaded)));
    } catch (const ModelError& e) {
      throw ModelError(std::string("ModelAPI.chooseModel: ") + e.what());
    }
  });
}

// runModel(handle, paths, area, scale, isPreview, names, values) → Float64Array
DECO_NATIVE(runModel) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    if (argc < 7) throw std::logic_error("internal error: runModel takes 7 arguments");
    ScriptRuntime& rt = runtimeOf(self);
    LoadedModel& loaded = modelOf(ctx, argv[0]);
    ModelContext context;
    context.paths = polylines(ctx, argv[1]);
    std::vector<JSValueRef> area = arrayItems(ctx, argv[2], "area");
    if (area.size() != 4) throw std::logic_error("internal error: runModel: the area is [x, y, width, height]");
    context.origin = {js::toNumber(ctx, area[0]), js::toNumber(ctx, area[1]), 0};
    context.size = {js::toNumber(ctx, area[2]), js::toNumber(ctx, area[3]), 0};
    context.scale = js::toNumber(ctx, argv[3]);
    context.isPreview = JSValueToBoolean(ctx, argv[4]);
    ScriptEnvironmentHost& host = rt.environmentHost();
    context.random = [&host] { return host.random(); };
    std::vector<JSValueRef> names = arrayItems(ctx, argv[5], "names"), values = arrayItems(ctx, argv[6], "values");
    ModelParameters parameters;
    for (size_t i = 0; i < names.size() && i < values.size(); ++i)
      parameters[js::toString(ctx, names[i])] = host.fromJS(values[i]);
    CommandList drawn;
    ModelCanvas canvas(drawn);
    try {
      loaded.model->run(parameters, context, canvas);
    } catch (const std::exception& e) {  // a ModelError names the parameter; anything else is the model's failure
      throw ModelError("ModelAPI.run (" + loaded.name + "): " + e.what());
    }
    return float64Array(ctx, drawn.data);
  });
}

}  // namespace

void installModelNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {{"chooseModel", chooseModel}, {"runModel", runModel}};
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
