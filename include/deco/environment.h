// The environment SDK (paper Section 6, Appendix I, Listing 7): what an environmental library
// implements, and what the procedural engine offers it. An environment is a RenderAPI: modules
// render their (bounding) shapes into it (render(api, 1)), and it answers the scriptal's
// query / send / delayedQuery calls and any methods it registers, which become methods of the
// scriptal's `Environment<Name>` object.
//
// A library built against this header exports one C function, DECO_ENVIRONMENT_ENTRY (see the
// macro at the end), that returns its EnvironmentEntry; the loader refuses a library whose
// abiVersion differs from kEnvironmentAbiVersion. Built-in environments use the same entry.
//
// Conventions:
// - The transform stack is kept by this base class: primitives arrive in the coordinates of the
//   current frame (currentFrame() maps them to scene coordinates), as for every RenderAPI.
// - beginModule(id) / endModule() bracket what one module draws into the environment — in its
//   environment<Name> call (with the module's frame applied, under kApplyFrame), its produce or
//   its render; currentModule() says whose geometry is arriving (0: top-level code). beginModule
//   resets the transform, so one module's transform never leaks into the next's.
// - Values cross the boundary as Variants (core/variant.h); a query's result is a list of Variants in which a
//   string followed by a value names that value (Section 6.1): the scriptal receives an object
//   {name: value, …}, or the value itself when the list holds a single unnamed value.
// - Errors: throw EnvironmentError (or any std::exception); the scriptal gets a JS exception
//   naming the environment and the method.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/gui_event.h"
#include "core/log_level.h"
#include "core/menu_item.h"
#include "core/variant.h"
#include "core/vector.h"
#include "render/render_api.h"
#include "render/state_tracking_api.h"

namespace deco {

inline constexpr int kEnvironmentAbiVersion = 2;  // 2: MenuItem gained Choice, choices and precision; Environment gained suspendModule and resumeModule (undo)

class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Argument helpers for query implementations: each throws EnvironmentError naming `method`
// and the argument's position when the argument is missing or of another kind.
double numberArg(const Args& args, size_t i, const char* method);
const std::string& stringArg(const Args& args, size_t i, const char* method);
Vector3 vectorArg(const Args& args, size_t i, const char* method);
ModuleId moduleArg(const Args& args, size_t i, const char* method);

// Replays a Geometry's recorded calls into `api` (an environment renders a boundary into itself,
// say); an empty GeometryRef draws nothing.
void renderGeometry(const GeometryRef& geometry, RenderAPI& api);

// A pending delayedQuery: call `method` of `object` with `params` — or with the arguments the
// environment chooses (Listing 3's create(module, goalC, goalRadius)) — once the environment
// has its answer.
struct Callback {
  ObjectRef object;
  std::string method;
  Args params;
};

// What the engine offers an environment.
class EnvironmentHost {
 public:
  virtual ~EnvironmentHost() = default;
  // Calls callback.method on callback.object with `args` and returns its result.
  virtual Variant call(const Callback& callback, const Args& args) = 0;
  virtual void removeModule(ModuleId id) = 0;
  virtual bool containsModule(ModuleId id) const = 0;
  // The engine's seeded generator, in [0, 1): environments that randomise stay deterministic.
  virtual double random() = 0;
  // The scene window (Engine.setSceneBBox), if the scriptal declared one.
  virtual std::optional<std::pair<Vector3, Vector3>> sceneBounds() const = 0;
  virtual void log(LogLevel level, const std::string& text) = 0;
  // A file name as the scriptal gave it, resolved against the scriptal's folder, for reading:
  // throws std::runtime_error naming the path when the run's file policy does not let the
  // scriptal read it (README, "What a scriptal may read and write").
  virtual std::string resolve(const std::string& name) const = 0;
};

class Environment : public StateTrackingAPI {
 public:
  using Method = std::function<Args(const Args&)>;

  Environment(std::string objectName, EnvironmentHost& host) : objectName_(std::move(objectName)), host_(host) {}

  const std::string& objectName() const { return objectName_; }
  EnvironmentHost& host() const { return host_; }

  // Queries (Section 6.1). send() is a query whose answer is dropped.
  virtual Args query(const Args& input) = 0;
  virtual void send(const Args& input) { query(input); }
  // Section 6.2: keep `callback` and answer when all queries of the pass are in (by
  // host().call(...) from endEnvironmentPass, or later). The default answers at once.
  virtual void delayedQuery(const Args& input, const Callback& callback) {
    Args answer = query(input);
    host().call(callback, callback.params.empty() ? answer : callback.params);
  }

  // The environment pass (after each produce pass): begin, the modules' environment<Name>
  // calls, end — where delayed queries are usually answered.
  virtual void beginEnvironmentPass() {}
  virtual void endEnvironmentPass() {}

  // User input; false when the environment wants no events.
  virtual bool sendEvent(const GuiEvent& event) { (void)event; return false; }

  // Menus (Section 8.1).
  virtual std::vector<MenuItem> menu() const { return {}; }
  virtual bool setParamValue(const std::string& name, const Variant& value) { (void)name, (void)value; return false; }

  // The engine removed a module: drop what the environment keeps of it.
  virtual void removeModule(ModuleId id) { (void)id; }
  // Undo and redo (paper Section 10): undo suspends the modules of an undo step — the
  // environment sets aside what it keeps of them (the default drops it, as removeModule) —
  // and redo resumes them: what was set aside is back as it was. A suspended module that is
  // never resumed (a new interaction dropped the redo branch) gets removeModule.
  virtual void suspendModule(ModuleId id) { removeModule(id); }
  virtual void resumeModule(ModuleId id) { (void)id; }

  // The environment's own drawing into the scene, each frame; false: nothing to draw.
  virtual bool render(RenderAPI& api) { (void)api; return false; }

  // Extra methods of Environment<Name>, registered by the constructor.
  const std::vector<std::pair<std::string, Method>>& methods() const { return methods_; }

  // RenderAPI (StateTrackingAPI): the transform stack is kept; primitives do nothing unless
  // overridden.
  void beginModule(ModuleId id) override {
    module_ = id;
    state_.reset();
  }
  void endModule() override {
    module_ = 0;
    state_.reset();
  }
  ModuleId currentModule() const { return module_; }

 protected:
  void registerMethod(std::string name, Method method) { methods_.emplace_back(std::move(name), std::move(method)); }

 private:
  std::string objectName_;
  EnvironmentHost& host_;
  ModuleId module_ = 0;
  std::vector<std::pair<std::string, Method>> methods_;
};

// What a library (or a built-in) provides: its name, and a factory.
struct EnvironmentEntry {
  int abiVersion;
  const char* name;
  std::unique_ptr<Environment> (*create)(const std::string& objectName, EnvironmentHost& host);
};

// The factory of an Environment class constructed as Class(objectName, host): a built-in's row
// in src/env/builtin_environments.cpp is {kEnvironmentAbiVersion, "Name", &makeEnvironment<Class>}.
template <class Class>
std::unique_ptr<Environment> makeEnvironment(const std::string& objectName, EnvironmentHost& host) {
  return std::make_unique<Class>(objectName, host);
}

// The name of the C function a library exports (DECO_ENVIRONMENT_ENTRY).
inline constexpr const char* kEnvironmentEntrySymbol = "deco_environment_entry";

}  // namespace deco

// Defines the exported entry point of an environmental library:
//   DECO_ENVIRONMENT_ENTRY(MyEnvironment, "My")   // loaded by Engine.addEnvironment("My")
#define DECO_ENVIRONMENT_ENTRY(Class, Name)                                                          \
  extern "C" __attribute__((visibility("default"))) const deco::EnvironmentEntry* deco_environment_entry() { \
    static const deco::EnvironmentEntry entry{deco::kEnvironmentAbiVersion, Name,                    \
                                              &deco::makeEnvironment<Class>};                        \
    return &entry;                                                                                   \
  }
