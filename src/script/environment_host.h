// ScriptEnvironmentHost: what the engine offers an environment (EnvironmentHost) when the
// modules are a scriptal's, and the conversion of values between JS and Variant.
//
// JS → Variant: undefined/null → null; numbers, booleans, strings as they are; Vector2/3/4 →
// VectorValue of that size; Frame2/Frame3 → Frame; a module added with Engine.addModule →
// ModuleRef (its engine id); arrays → Args; any other object → ObjectRef, which keeps the JS
// object alive while a copy of it lives (a pending Callback, say).
// Variant → JS: the inverse (a null Variant is null); a ModuleRef of a module that is gone (or not a scriptal's) is
// null. A query's answer (Section 6.1): nothing → undefined; one value → that value; a list in
// which strings name the values after them → an object {name: value} (an unnamed value under
// its position); a list without names → an array.
// Geometry objects are not converted yet (the Geometry system object is another branch); a
// GeometryRef coming back is an error that says so.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <memory>
#include <unordered_map>

#include "deco/environment.h"
#include "script/js_handles.h"

namespace deco {

class ScriptRuntime;

class ScriptEnvironmentHost : public EnvironmentHost {
 public:
  explicit ScriptEnvironmentHost(ScriptRuntime& runtime);
  ~ScriptEnvironmentHost() override;

  Variant call(const Callback& callback, const Args& args) override;
  void removeModule(ModuleId id) override;
  bool containsModule(ModuleId id) const override;
  double random() override;
  std::optional<std::pair<Vector3, Vector3>> sceneBounds() const override;
  void log(LogLevel level, const std::string& text) override;
  std::string resolve(const std::string& name) const override;

  Variant fromJS(JSValueRef value, int depth = 0);
  // `value` as an ObjectRef whatever its kind (delayedQuery's object).
  ObjectRef objectRef(JSValueRef value);
  JSValueRef toJS(const Variant& value);
  JSValueRef answer(const Args& result);

 private:
  struct Objects {
    std::unordered_map<uint64_t, js::Protected> table;
    uint64_t last = 0;
  };
  JSObjectRef global(const char* name);
  bool isInstance(JSValueRef value, const js::Protected& constructor);

  ScriptRuntime& rt_;
  std::shared_ptr<Objects> objects_;
  // Looked up once: the module-id symbol, the prelude's constructors, __decoModuleAt.
  js::Protected moduleIdKey_, frame2_, frame3_, geometry_, vectors_[3], moduleAt_;
};

}  // namespace deco
