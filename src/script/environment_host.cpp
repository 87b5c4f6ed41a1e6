#include "script/environment_host.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/command_list.h"
#include "script/geometry_natives.h"
#include "script/runtime.h"
#include "script/script_module.h"

namespace deco {
namespace {

constexpr const char* kFrameFields[12] = {"rx", "ry", "rz", "hx", "hy", "hz", "ux", "uy", "uz", "px", "py", "pz"};

double numberProperty(JSContextRef ctx, JSObjectRef o, const char* name) {
  JSValueRef v = js::property(ctx, o, name);
  return JSValueIsNumber(ctx, v) ? JSValueToNumber(ctx, v, nullptr) : 0;
}

bool isPlanar(const Frame& f) {
  return f.right.z == 0 && f.heading.z == 0 && f.up.x == 0 && f.up.y == 0 && f.up.z == 1 && f.position.z == 0;
}

}  // namespace

ScriptEnvironmentHost::ScriptEnvironmentHost(ScriptRuntime& runtime)
    : rt_(runtime), objects_(std::make_shared<Objects>()) {
  JSContextRef ctx = rt_.context();
  moduleIdKey_ = js::Protected(ctx, js::property(ctx, global("Engine"), "__idSymbol"));
  frame2_ = js::Protected(ctx, global("Frame2"));
  frame3_ = js::Protected(ctx, global("Frame3"));
  geometry_ = js::Protected(ctx, global("Geometry"));
  vectors_[0] = js::Protected(ctx, global("Vector2"));
  vectors_[1] = js::Protected(ctx, global("Vector3"));
  vectors_[2] = js::Protected(ctx, global("Vector4"));
  moduleAt_ = js::Protected(ctx, global("__decoModuleAt"));
}

ScriptEnvironmentHost::~ScriptEnvironmentHost() = default;

JSObjectRef ScriptEnvironmentHost::global(const char* name) {
  JSContextRef ctx = rt_.context();
  JSValueRef v = js::property(ctx, JSContextGetGlobalObject(ctx), name);
  if (!JSValueIsObject(ctx, v)) throw std::logic_error(std::string("internal error: the prelude lacks ") + name);
  return JSValueToObject(ctx, v, nullptr);
}

bool ScriptEnvironmentHost::isInstance(JSValueRef value, const js::Protected& constructor) {
  return JSValueIsInstanceOfConstructor(rt_.context(), value, constructor.object(), nullptr);
}

ObjectRef ScriptEnvironmentHost::objectRef(JSValueRef value) {
  uint64_t handle = ++objects_->last;
  objects_->table.emplace(handle, js::Protected(rt_.context(), value));
  // The last copy of the ObjectRef lets the JS object go (unless the runtime went first).
  std::weak_ptr<Objects> objects = objects_;
  std::shared_ptr<const void> keep(objects_.get(), [objects, handle](const void*) {
    if (auto o = objects.lock()) o->table.erase(handle);
  });
  return ObjectRef{handle, std::move(keep)};
}

Variant ScriptEnvironmentHost::fromJS(JSValueRef v, int depth) {
  JSContextRef ctx = rt_.context();
  switch (JSValueGetType(ctx, v)) {
    case kJSTypeUndefined:
    case kJSTypeNull: return {};
    case kJSTypeBoolean: return JSValueToBoolean(ctx, v);
    case kJSTypeNumber: return JSValueToNumber(ctx, v, nullptr);
    case kJSTypeString: return js::toString(ctx, v);
    case kJSTypeSymbol: throw EnvironmentError("a symbol cannot be passed to an environment");
    default: break;
  }
  if (depth > 64) throw EnvironmentError("a value nests more than 64 levels deep (or contains itself)");
  JSObjectRef o = JSValueToObject(ctx, v, nullptr);
  if (JSValueIsArray(ctx, v)) {
    auto n = static_cast<unsigned>(numberProperty(ctx, o, "length"));
    Args items;
    items.reserve(n);
    for (unsigned i = 0; i < n; ++i) items.push_back(fromJS(JSObjectGetPropertyAtIndex(ctx, o, i, nullptr), depth + 1));
    return items;
  }
  JSValueRef id = JSObjectGetPropertyForKey(ctx, o, moduleIdKey_.value(), nullptr);
  if (JSValueIsNumber(ctx, id)) return ModuleRef{static_cast<ModuleId>(JSValueToNumber(ctx, id, nullptr))};
  if (isInstance(v, frame2_)) {  // Frame3 shares Frame2's prototype
    double m[12];
    for (int i = 0; i < 12; ++i) m[i] = numberProperty(ctx, o, kFrameFields[i]);
    Frame f;
    f.right = {m[0], m[1], m[2]};
    f.heading = {m[3], m[4], m[5]};
    f.up = {m[6], m[7], m[8]};
    f.position = {m[9], m[10], m[11]};
    return f;
  }
  if (isInstance(v, geometry_)) {  // its primitives, as recorded calls (geometry.js)
    JSValueRef args[2] = {v, js::makeString(ctx, "Environment")};
    JSValueRef calls = JSObjectCallAsFunction(ctx, global("__decoGeometryCalls"), nullptr, 2, args, nullptr);
    std::span<const double> data = geometryCallsArgument(ctx, calls, "a Geometry");
    auto list = std::make_shared<CommandList>();
    list->data.assign(data.begin(), data.end());
    return GeometryRef{std::move(list)};
  }
  for (int size : {2, 3, 4}) {
    if (!isInstance(v, vectors_[size - 2])) continue;
    VectorValue vec;
    vec.size = size;
    vec.v = {numberProperty(ctx, o, "x"), numberProperty(ctx, o, "y"), size > 2 ? numberProperty(ctx, o, "z") : 0,
             size > 3 ? numberProperty(ctx, o, "w") : 0};
    return vec;
  }
  return objectRef(v);
}

JSValueRef ScriptEnvironmentHost::toJS(const Variant& value) {
  JSContextRef ctx = rt_.context();
  const auto& v = value.value;
  if (v.valueless_by_exception() || std::holds_alternative<std::monostate>(v)) return JSValueMakeNull(ctx);
  if (auto* d = std::get_if<double>(&v)) return JSValueMakeNumber(ctx, *d);
  if (auto* b = std::get_if<bool>(&v)) return JSValueMakeBoolean(ctx, *b);
  if (auto* s = std::get_if<std::string>(&v)) return js::makeString(ctx, *s);
  if (auto* vec = std::get_if<VectorValue>(&v)) {
    int size = std::clamp(vec->size, 2, 4);
    JSValueRef parts[4] = {JSValueMakeNumber(ctx, vec->v.x), JSValueMakeNumber(ctx, vec->v.y),
                           JSValueMakeNumber(ctx, vec->v.z), JSValueMakeNumber(ctx, vec->v.w)};
    return JSObjectCallAsConstructor(ctx, vectors_[size - 2].object(), static_cast<size_t>(size), parts, nullptr);
  }
  if (auto* f = std::get_if<Frame>(&v)) {
    JSObjectRef frame = JSObjectCallAsConstructor(ctx, (isPlanar(*f) ? frame2_ : frame3_).object(), 0, nullptr, nullptr);
    const double m[12] = {f->right.x, f->right.y, f->right.z, f->heading.x, f->heading.y, f->heading.z,
                          f->up.x,    f->up.y,    f->up.z,    f->position.x, f->position.y, f->position.z};
    for (int i = 0; i < 12; ++i) js::setProperty(ctx, frame, kFrameFields[i], JSValueMakeNumber(ctx, m[i]));
    return frame;
  }
  if (auto* m = std::get_if<ModuleRef>(&v)) {
    Engine& engine = rt_.engine();
    auto* module = engine.contains(m->id) ? dynamic_cast<ScriptModule*>(&engine.module(m->id)) : nullptr;
    if (!module) return JSValueMakeNull(ctx);
    JSValueRef slot = JSValueMakeNumber(ctx, module->slot());
    return JSObjectCallAsFunction(ctx, moduleAt_.object(), nullptr, 1, &slot, nullptr);
  }
  if (auto* o = std::get_if<ObjectRef>(&v)) {
    auto it = objects_->table.find(o->handle);
    return it == objects_->table.end() ? JSValueMakeUndefined(ctx) : it->second.value();
  }
  if (std::holds_alternative<GeometryRef>(v))
    throw EnvironmentError("an environment returned a Geometry, which this build cannot hand to the scriptal yet");
  js::ArrayBuilder values(ctx);
  for (const Variant& item : std::get<Args>(v)) values.push(toJS(item));
  return values.array();
}

JSValueRef ScriptEnvironmentHost::answer(const Args& result) {
  JSContextRef ctx = rt_.context();
  if (result.empty()) return JSValueMakeUndefined(ctx);
  if (result.size() == 1) return toJS(result[0]);
  bool named = false;
  for (size_t i = 0; i + 1 < result.size() && !named; ++i) named = result[i].is<std::string>();
  if (!named) return toJS(Variant(result));
  JSObjectRef object = JSObjectMake(ctx, nullptr, nullptr);
  for (size_t i = 0; i < result.size();) {
    if (const auto* name = result[i].get<std::string>(); name && i + 1 < result.size()) {
      js::setProperty(ctx, object, name->c_str(), toJS(result[i + 1]));
      i += 2;
    } else {
      JSObjectSetPropertyAtIndex(ctx, object, static_cast<unsigned>(i), toJS(result[i]), nullptr);
      ++i;
    }
  }
  return object;
}

Variant ScriptEnvironmentHost::call(const Callback& callback, const Args& args) {
  JSContextRef ctx = rt_.context();
  auto it = objects_->table.find(callback.object.handle);
  if (it == objects_->table.end())
    throw EnvironmentError("callback " + callback.method + ": its object is gone (an ObjectRef not from this host)");
  JSObjectRef object = JSValueToObject(ctx, it->second.value(), nullptr);
  JSValueRef method = js::property(ctx, object, callback.method.c_str());
  if (!JSValueIsObject(ctx, method) || !JSObjectIsFunction(ctx, JSValueToObject(ctx, method, nullptr)))
    throw EnvironmentError("callback " + callback.method + ": the object has no method " + callback.method);
  js::ArrayBuilder rooted(ctx);  // keeps the arguments alive while the later ones are made
  std::vector<JSValueRef> values;
  values.reserve(args.size());
  for (const Variant& a : args) {
    values.push_back(toJS(a));
    rooted.push(values.back());
  }
  JSValueRef r = rt_.callMethod(JSValueToObject(ctx, method, nullptr), object, values);
  return fromJS(r);
}

void ScriptEnvironmentHost::removeModule(ModuleId id) {
  rt_.breakBatch();
  rt_.engine().removeModule(id);
}

bool ScriptEnvironmentHost::containsModule(ModuleId id) const { return rt_.engine().contains(id); }

double ScriptEnvironmentHost::random() { return rt_.engine().prng().nextDouble(); }

std::optional<std::pair<Vector3, Vector3>> ScriptEnvironmentHost::sceneBounds() const {
  const auto& box = rt_.engine().sceneBBox();
  if (!box) return std::nullopt;
  return std::pair{box->min, box->max};
}

void ScriptEnvironmentHost::log(LogLevel level, const std::string& text) { rt_.log(level, text); }

std::string ScriptEnvironmentHost::resolve(const std::string& name) const { return rt_.resolveForReading(name, "").string(); }

}  // namespace deco
