#include "script/model_natives.h"

#include <cmath>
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

// The most doubles of one chunk of the drawing handed back (render_api.js __appendCalls takes
// chunks of at most a quarter of its buffer), and so the most points of one polygon.
constexpr size_t kChunkDoubles = 8192;

// What a model draws with: its calls recorded in the subset of the encoding that a scriptal's
// RenderAPI takes as its own calls and a Geometry replays into any other (primitives,
// transforms, colours, lineWidth, parameters), finite, with every pushMatrix popped (finish()).
// A model that draws otherwise has a bug, reported as a ModelError naming the call.
class ModelCanvas : public Recorder {
 public:
  using Recorder::Recorder;
  void line(Vector3 a, Vector3 b) override { Recorder::line(finite(a, "line"), finite(b, "line")); }
  void circle(Vector3 c, double r) override { Recorder::circle(finite(c, "circle"), finite(r, "circle")); }
  void point(Vector3 p) override { Recorder::point(finite(p, "point")); }
  void polygon(std::span<const Vector3> points) override {
    if (2 + 3 * points.size() > kChunkDoubles) throw ModelError("a polygon of more than 2730 points");
    for (Vector3 p : points) finite(p, "polygon");
    Recorder::polygon(points);
  }
  void arc(double radius, double degrees) override { Recorder::arc(finite(radius, "arc"), finite(degrees, "arc")); }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override {
    Recorder::bezier(finite(p0, "bezier"), finite(p1, "bezier"), finite(p2, "bezier"), finite(p3, "bezier"),
                     finite(mint, "bezier"), finite(maxt, "bezier"));
  }
  void multMatrix(const Frame& f) override {
    for (Vector3 v : {f.right, f.heading, f.up, f.position}) finite(v, "multMatrix");
    Recorder::multMatrix(f);
  }
  void translate(Vector3 v) override { RenderAPI::translate(finite(v, "translate")); }  // as a MultMatrix
  void color(ColorKind kind, Color c) override {
    finite(Vector3{c.r, c.g, c.b}, "color");
    Recorder::color(kind, {c.r, c.g, c.b, finite(c.a, "color")});
  }
  void lineWidth(double width) override { Recorder::lineWidth(finite(width, "lineWidth")); }
  void pushMatrix() override {
    ++depth_;
    Recorder::pushMatrix();
  }
  void popMatrix() override {
    if (depth_ == 0) throw ModelError("popMatrix without a pushMatrix");
    --depth_;
    Recorder::popMatrix();
  }
  void loadIdentity() override { refuse("loadIdentity"); }
  void image(uint32_t) override { refuse("image"); }
  void mesh(const MeshView&) override { refuse("mesh"); }
  void beginInstance(const std::string&) override { refuse("beginInstance"); }
  void endInstance() override { refuse("endInstance"); }
  void drawInstance(const std::string&) override { refuse("drawInstance"); }
  // Pops what the model left pushed.
  void finish() {
    while (depth_ > 0) popMatrix();
  }

 private:
  [[noreturn]] static void refuse(const char* call) {
    throw ModelError(std::string("a model draws with primitives, transforms, colours and lineWidth, not ") + call);
  }
  static double finite(double v, const char* call) {
    if (!std::isfinite(v)) throw ModelError(std::string("drew a non-finite number in ") + call);
    return v;
  }
  static Vector3 finite(Vector3 v, const char* call) {
    finite(v.x + v.y + v.z, call);
    return v;
  }
  int depth_ = 0;
};

// The recorded calls as Float64Arrays of whole commands, each at most kChunkDoubles long. Each
// goes into the JS array as soon as it is made: a value held only by C++ memory is no root of
// the garbage collector.
JSValueRef chunks(JSContextRef ctx, const CommandList& drawn) {
  JSObjectRef out = JSObjectMakeArray(ctx, 0, nullptr, nullptr);
  std::span<const double> d = drawn.data;
  unsigned count = 0;
  for (size_t start = 0, i = 0; start < d.size(); start = i) {
    while (i < d.size() && i + commandLength(d, i) - start <= kChunkDoubles) i += commandLength(d, i);
    JSObjectSetPropertyAtIndex(ctx, out, count++, float64Array(ctx, d.subspan(start, i - start)),
                               nullptr);
  }
  return out;
}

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
      canvas.finish();
    } catch (const std::exception& e) {  // a ModelError names the parameter; anything else is the model's failure
      throw ModelError("ModelAPI.run (" + loaded.name + "): " + e.what());
    }
    return chunks(ctx, drawn);
  });
}

}  // namespace

void installModelNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {{"chooseModel", chooseModel}, {"runModel", runModel}};
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
