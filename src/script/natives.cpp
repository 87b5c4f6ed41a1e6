#include "script/natives.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <vector>

#include "core/constants.h"
#include "script/environment_natives.h"
#include "script/geometry_natives.h"
#include "script/mesh_natives.h"
#include "script/image_natives.h"
#include "script/model_natives.h"
#include "script/mesh_loader.h"
#include "script/native_function.h"
#include "script/runtime.h"
#include "script/script_menus.h"
#include "script/script_module.h"

namespace deco {
namespace {

using Args = const JSValueRef*;

double number(JSContextRef ctx, size_t argc, Args argv, size_t i) {
  return i < argc ? js::toNumber(ctx, argv[i]) : NAN;
}

ModuleId moduleId(JSContextRef ctx, size_t argc, Args argv, size_t i = 0) {
  double id = number(ctx, argc, argv, i);
  if (!(id >= 1)) throw EngineError("not a module of the engine");
  return static_cast<ModuleId>(id);
}

// A module added straight (outside a produce batch, or when the batch's queue is full; see
// ScriptBatcher): its arguments (slot, flags) and result (the id) travel in shared memory,
// since every JSC API call inside a native takes the VM lock again.
DECO_NATIVE(addModule) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    auto& rt = runtimeOf(self);
    rt.syncBatch();
    ModuleId id = rt.engine().addModule(ScriptModule::make(rt, rt.callArgument(0), rt.callArgument(1)));
    rt.setCallOutput(static_cast<int32_t>(id));
    rt.batcher().publishQueueState();
    return nullptr;  // undefined
  });
}

DECO_NATIVE(removeModule) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    rt.syncBatch();
    ModuleId id = moduleId(ctx, argc, argv);
    rt.removeModules({&id, 1});
    return JSValueMakeUndefined(ctx);
  });
}

// The removals kDelayedUpdates held back (topology.js), as an Int32Array of ids.
DECO_NATIVE(removeModules) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    JSObjectRef array = argc > 0 && JSValueIsObject(ctx, argv[0]) ? JSValueToObject(ctx, argv[0], nullptr) : nullptr;
    if (!array || JSValueGetTypedArrayType(ctx, array, nullptr) != kJSTypedArrayTypeInt32Array)
      throw std::logic_error("internal error: removeModules takes an Int32Array");
    auto* data = static_cast<const int32_t*>(JSObjectGetTypedArrayBytesPtr(ctx, array, nullptr));
    size_t n = JSObjectGetTypedArrayLength(ctx, array, nullptr);
    std::vector<ModuleId> ids(data, data + n);
    rt.removeModules(ids);
    return JSValueMakeUndefined(ctx);
  });
}

// The first use of a Topology: from now on the runtime reports produce passes and removals to
// topology.js, which learns here { dead: the ids of the modules removed before, inPass: whether
// a produce pass is running }.
DECO_NATIVE(topologyActivate) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    rt.activateTopology();
    std::vector<JSValueRef> dead;
    for (ModuleId id = 1; id < rt.engine().idEnd(); ++id)
      if (!rt.engine().contains(id)) dead.push_back(JSValueMakeNumber(ctx, static_cast<double>(id)));
    JSObjectRef result = JSObjectMake(ctx, nullptr, nullptr);
    js::setProperty(ctx, result, "dead", JSObjectMakeArray(ctx, dead.size(), dead.data(), nullptr));
    js::setProperty(ctx, result, "inPass", JSValueMakeBoolean(ctx, rt.engine().inProducePass()));
    return static_cast<JSValueRef>(result);
  });
}

DECO_NATIVE(clearModules) {
  return guarded(ctx, self, exception, [&] {
    engineOf(self).clearModules();
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(moduleProcessed) {
  return guarded(ctx, self, exception, [&] {
    return JSValueMakeBoolean(ctx, engineOf(self).moduleProcessed(moduleId(ctx, argc, argv)));
  });
}

DECO_NATIVE(containsModule) {
  return guarded(ctx, self, exception, [&] {
    double id = number(ctx, argc, argv, 0);
    return JSValueMakeBoolean(ctx, id >= 1 && engineOf(self).contains(static_cast<ModuleId>(id)));
  });
}

// setSymmetry(id, type, local, 12 frame numbers, parameters…): makes module `id` a symmetry
// (id 0: only checks the arguments). local: 0 for "", else kTransformToLocal or
// kFirstMatrixIsIdentity. Errors name the type (SymmetryError).
DECO_NATIVE(setSymmetry) {
  return guarded(ctx, self, exception, [&] {
    double v[15];
    for (size_t i = 0; i < 15; ++i) v[i] = number(ctx, argc, argv, i);
    std::vector<double> numbers;
    for (size_t i = 15; i < argc; ++i) numbers.push_back(number(ctx, argc, argv, i));
    Frame f{{v[3], v[4], v[5]}, {v[6], v[7], v[8]}, {v[9], v[10], v[11]}, {v[12], v[13], v[14]}};
    std::optional<SymmetryPlacement> placement;
    if (v[2] == k::TransformToLocal) placement = SymmetryPlacement::TransformToLocal;
    else if (v[2] == k::FirstMatrixIsIdentity) placement = SymmetryPlacement::FirstMatrixIsIdentity;
    Symmetry group(static_cast<int>(v[1]) == v[1] ? static_cast<int>(v[1]) : -1, std::move(numbers), f, placement);
    if (v[0] != 0) engineOf(self).setSymmetry(moduleId(ctx, argc, argv), group);
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(setModuleSymmetry) {
  return guarded(ctx, self, exception, [&] {
    double symmetry = number(ctx, argc, argv, 1);
    engineOf(self).setModuleSymmetry(moduleId(ctx, argc, argv), symmetry >= 1 ? static_cast<ModuleId>(symmetry) : 0);
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(moduleSymmetry) {
  return guarded(ctx, self, exception, [&] {
    return JSValueMakeNumber(ctx, static_cast<double>(engineOf(self).moduleSymmetry(moduleId(ctx, argc, argv))));
  });
}

DECO_NATIVE(stopPass) {
  return guarded(ctx, self, exception, [&] {
    engineOf(self).stopPass();
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(setParameter) {
  return guarded(ctx, self, exception, [&] {
    engineOf(self).setParameter(static_cast<int>(number(ctx, argc, argv, 0)), number(ctx, argc, argv, 1));
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(getParameter) {
  return guarded(ctx, self, exception, [&] {
    return JSValueMakeNumber(ctx, engineOf(self).getParameter(static_cast<int>(number(ctx, argc, argv, 0))));
  });
}

DECO_NATIVE(setModuleParameter) {
  return guarded(ctx, self, exception, [&] {
    engineOf(self).setModuleParameter(moduleId(ctx, argc, argv), static_cast<int>(number(ctx, argc, argv, 1)),
                                               number(ctx, argc, argv, 2));
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(setModuleCall) {
  return guarded(ctx, self, exception, [&] {
    engineOf(self).setModuleCall(moduleId(ctx, argc, argv), static_cast<int>(number(ctx, argc, argv, 1)),
                                          number(ctx, argc, argv, 2) != 0);
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(getModuleParameter) {
  return guarded(ctx, self, exception, [&] {
    return JSValueMakeNumber(ctx, engineOf(self).getModuleParameter(
                                      moduleId(ctx, argc, argv), static_cast<int>(number(ctx, argc, argv, 1))));
  });
}

DECO_NATIVE(getModuleCall) {
  return guarded(ctx, self, exception, [&] {
    return JSValueMakeBoolean(ctx, engineOf(self).getModuleCall(
                                       moduleId(ctx, argc, argv), static_cast<int>(number(ctx, argc, argv, 1))));
  });
}

DECO_NATIVE(setSceneBBox) {
  return guarded(ctx, self, exception, [&] {
    SceneBBox box;
    box.min = {number(ctx, argc, argv, 0), number(ctx, argc, argv, 2), argc > 4 ? number(ctx, argc, argv, 4) : 0};
    box.max = {number(ctx, argc, argv, 1), number(ctx, argc, argv, 3), argc > 5 ? number(ctx, argc, argv, 5) : 0};
    if (!isFinite(box.min) || !isFinite(box.max))
      throw EngineError("Engine.setSceneBBox needs finite minx, maxx, miny, maxy[, minz, maxz]");
    if (box.min.x >= box.max.x || box.min.y >= box.max.y)
      throw EngineError("Engine.setSceneBBox: minx must be below maxx and miny below maxy");
    engineOf(self).setSceneBBox(box);
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(constant) {
  return guarded(ctx, self, exception, [&] {
    auto value = constantFromName(argc > 0 ? js::toString(ctx, argv[0]) : "");
    return value ? JSValueMakeNumber(ctx, *value) : JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(log) {
  return guarded(ctx, self, exception, [&] {
    int level = static_cast<int>(number(ctx, argc, argv, 0));
    runtimeOf(self).log(static_cast<LogLevel>(std::clamp(level, 0, 2)),
                        argc > 1 ? js::toStringCapped(ctx, argv[1], ScriptRuntime::kMaxMessageBytes) : "");
    return JSValueMakeUndefined(ctx);
  });
}

// Asked by rewritten loops and function entries every million iterations (__decoRunaway).
DECO_NATIVE(limitReached) {
  return guarded(ctx, self, exception, [&] { return JSValueMakeBoolean(ctx, runtimeOf(self).limitReached(ctx, ScriptRuntime::LimitCheck::Rewrite)); });
}

// The first read or assignment of a global of a piece evaluated on first use (lazy.js).
DECO_NATIVE(loadPiece) {
  return guarded(ctx, self, exception, [&] {
    runtimeOf(self).loadPiece(argc > 0 ? js::toString(ctx, argv[0]) : "");
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(evalFile) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    std::filesystem::path file = rt.resolveAsset(argc > 0 ? js::toString(ctx, argv[0]) : "", "Engine.evalFile");
    rt.evalFile(file);
    return js::makeString(ctx, file.stem().string());
  });
}

// MeshLoader.load: the OBJ file (relative to the scriptal) as a vertex-vertex mesh, parsed from
// the JSON text of script/mesh_loader.h in one crossing.
DECO_NATIVE(loadMesh) {
  return guarded(ctx, self, exception, [&] {
    std::filesystem::path file =
        runtimeOf(self).resolveAsset(argc > 0 ? js::toString(ctx, argv[0]) : "", "MeshLoader.load");
    js::String json(meshLoaderJson(file, number(ctx, argc, argv, 1)));
    JSValueRef mesh = JSValueMakeFromJSONString(ctx, json);
    if (!mesh) throw std::logic_error("MeshLoader: the mesh description is not valid JSON");
    return mesh;
  });
}

DECO_NATIVE(flush) {
  return guarded(ctx, self, exception, [&] {
    runtimeOf(self).flushCommands();
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(currentFrame) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    rt.flushCommands();
    Frame f = rt.sinkAt(argc > 0 ? static_cast<int>(number(ctx, argc, argv, 0)) : 0).currentFrame();
    const double values[12] = {f.right.x,   f.right.y,   f.right.z,   f.heading.x, f.heading.y, f.heading.z,
                               f.up.x,      f.up.y,      f.up.z,      f.position.x, f.position.y, f.position.z};
    JSValueRef items[12];
    for (int i = 0; i < 12; ++i) items[i] = JSValueMakeNumber(ctx, values[i]);
    return static_cast<JSValueRef>(JSObjectMakeArray(ctx, 12, items, nullptr));
  });
}

DECO_NATIVE(producePass) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    if (rt.inPass()) throw std::logic_error("Engine.produce() cannot run inside a module's produce or render");
    rt.engine().producePass();
    return JSValueMakeUndefined(ctx);
  });
}

DECO_NATIVE(renderPass) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    if (rt.inPass()) throw std::logic_error("Engine.render() cannot run inside a module's produce or render");
    rt.flushCommands();
    rt.engine().renderPass(rt.sink());
    return JSValueMakeUndefined(ctx);
  });
}

// RenderAPI.command(which, option): to the host (RuntimeOptions::command).
DECO_NATIVE(hostCommand) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    int which = static_cast<int>(number(ctx, argc, argv, 0));
    double option = number(ctx, argc, argv, 1);
    if (rt.options().command) {
      rt.syncBatch();
      rt.options().command(which, option);
    }
    return JSValueMakeUndefined(ctx);
  });
}

// RenderAPI.getParameter("BBoxScale" | kUpdatedBoundingBox): the scene window fitted onto the
// stage (RuntimeOptions::stage) as the outputs fit it (render/view.h) — [scene units per stage
// pixel, the stage's corners in scene units: minx, miny, minz, maxx, maxy, maxz] — or
// undefined without a scene window.
DECO_NATIVE(stageMeasures) {
  return guarded(ctx, self, exception, [&] {
    auto& rt = runtimeOf(self);
    const std::optional<SceneBBox>& box = rt.engine().sceneBBox();
    if (!box) return JSValueMakeUndefined(ctx);
    Bounds2 window;
    window.add(box->min.xy());
    window.add(box->max.xy());
    View view(window, rt.options().stage);
    double unit = 1 / view.scale();
    Vector2 center = (box->min.xy() + box->max.xy()) / 2;
    Vector2 half{view.width() * unit / 2, view.height() * unit / 2};
    double values[] = {unit, center.x - half.x, center.y - half.y, box->min.z, center.x + half.x, center.y + half.y,
                       box->max.z};
    std::vector<JSValueRef> items;
    for (double v : values) items.push_back(JSValueMakeNumber(ctx, v));
    return static_cast<JSValueRef>(JSObjectMakeArray(ctx, items.size(), items.data(), nullptr));
  });
}

}  // namespace

void installNatives(JSContextRef ctx, ScriptRuntime* runtime) {
  static constexpr NativeEntry kNatives[] = {
      {"addModule", addModule},
      {"removeModule", removeModule},
      {"removeModules", removeModules},
      {"topologyActivate", topologyActivate},
      {"clearModules", clearModules},
      {"moduleProcessed", moduleProcessed},
      {"containsModule", containsModule},
      {"stopPass", stopPass},
      {"setSymmetry", setSymmetry},
      {"setModuleSymmetry", setModuleSymmetry},
      {"moduleSymmetry", moduleSymmetry},
      {"setParameter", setParameter},
      {"getParameter", getParameter},
      {"setModuleParameter", setModuleParameter},
      {"setModuleCall", setModuleCall},
      {"getModuleParameter", getModuleParameter},
      {"getModuleCall", getModuleCall},
      {"setSceneBBox", setSceneBBox},
      {"constant", constant},
      {"log", log},
      {"limitReached", limitReached},
      {"evalFile", evalFile},
      {"loadPiece", loadPiece},
      {"loadMesh", loadMesh},
      {"flush", flush},
      {"currentFrame", currentFrame},
      {"producePass", producePass},
      {"renderPass", renderPass},
      {"hostCommand", hostCommand},
      {"stageMeasures", stageMeasures},
  };
  JSClassDefinition definition = kJSClassDefinitionEmpty;
  definition.className = "DecoNatives";
  JSClassRef nativesClass = JSClassCreate(&definition);
  JSObjectRef natives = JSObjectMake(ctx, nativesClass, runtime);
  JSClassRelease(nativesClass);
  addNatives(ctx, natives, kNatives);
  installGeometryNatives(ctx, natives);
  installEnvironmentNatives(ctx, natives);
  installMenuNatives(ctx, natives);
  installImageNatives(ctx, natives);
  installModelNatives(ctx, natives);
  installMeshNatives(ctx, natives);
  js::setProperty(ctx, JSContextGetGlobalObject(ctx), "__native", natives);
}

}  // namespace deco
