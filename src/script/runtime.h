// ScriptRuntime: the JavaScriptCore context in which scriptals run (docs/architecture.md "The
// layers"). It boots Debian's acorn, the operator rewrite and the JS prelude (all embedded in the
// binary), installs the system objects (Engine/System, RenderAPI, Vector2/3/4,
// Frame2/Frame2d/Frame3, the k* constants), loads scriptals through the rewrite, and implements the
// engine's hooks. It is the facade of its parts, which it owns: the engine's hooks
// (script/script_hooks.h), the batcher of its modules (script/script_batcher.h), the RenderAPI's
// command buffer and sinks (script/command_buffer.h), the prelude functions it calls
// (script/prelude_functions.h), the menus (script/script_menus.h) and the environments' host
// (script/environment_host.h). What stays here is the context and every call from C++ into JS,
// under the limits below.
//
// Crossing between JS and C++ costs ~0.2–1 µs (each C API entry takes JSC's lock), so the hot
// paths avoid it: the engine calls a run of modules in one call into JS (ModuleBatcher), with
// the batch described in shared typed arrays, and the modules a produce batch adds are queued
// there and added together (ScriptBatcher); Vector and Frame live in JS; RenderAPI calls fill
// a Float64Array over C++ memory whose calls go to the target and the saved lists by copy
// (src/render/command_list.h is the encoding); Math.random steps the engine's Prng through a
// Uint32Array over its state.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_policy.h"
#include "core/log_level.h"
#include "core/watchdog.h"
#include "engine/engine.h"
#include "engine/menu.h"
#include "render/image_library.h"
#include "render/view.h"
#include "script/command_buffer.h"
#include "script/environment_host.h"
#include "script/error_description.h"
#include "script/js_handles.h"
#include "script/runtime_index.h"
#include "script/script_batcher.h"
#include "script/script_error.h"
#include "script/script_hooks.h"
#include "script/script_module.h"

namespace deco {

class RewriteCache;
class ScriptMenus;
struct PreludeFunctions;

// What ScriptRuntime throws for an exception of scriptal code: the host catches the ScriptError
// or EngineError (the formatted message); a native function that it unwinds through on its way
// to an outer JS frame (a nested Engine.evalFile, Engine.produce, Engine.render) gives that frame
// the original JS exception back (ScriptRuntime::takeException), so it is reported once, at its
// own position, with its whole stack.
struct ThrownByScript {
  explicit ThrownByScript(uint64_t t) : token(t) {}
  virtual ~ThrownByScript() = default;
  uint64_t token;
};
// An EngineError that a scriptal's engine call raised (the module limit, a misused call), with
// the scriptal's position as a ScriptError has it (scriptPositionOf).
struct ScriptEngineError : EngineError, ScriptPosition {
  ScriptEngineError(const std::string& message, ScriptPosition where)
      : EngineError(message), ScriptPosition(std::move(where)) {}
};
template <class Base>
struct ScriptThrown : Base, ThrownByScript {
  ScriptThrown(const ScriptFailure& failure, uint64_t t) : Base(failure.text, failure.where), ThrownByScript(t) {}
};

struct RuntimeOptions {
  std::function<void(LogLevel, const std::string&)> log;
  // A step, a load or a host call running longer is stopped as a runaway; resident memory over
  // maxResidentBytes (0: no cap) stops the scriptal too. Both end any JS, eval'd or built-in,
  // with an error no try/catch of the scriptal catches (see "Limits" below).
  double stepTimeLimitSeconds = 20;
  size_t maxResidentBytes = 0;
  // When JavaScriptCore asks for those limits while one call into JS runs (CPU seconds of that
  // call). Each time it asks (a poll), it throws the optimised code of every function on the
  // stack away, and those run unoptimised until compiled again, each time later: so the poll
  // comes after half the budget left, at most maxPollSeconds apart (resident memory is read at
  // each poll too), and every pollSeconds once the budget is spent — the longest a runaway that
  // the operator rewrite never sees may overrun it.
  double pollSeconds = 0.05;
  double maxPollSeconds = 1;
  // The backstop for what the runtime cannot interrupt (a loop inside JavaScriptCore's native
  // code, a blocking call): armed while JS runs. Not owned; none: no backstop.
  Watchdog* watchdog = nullptr;
  // RenderAPI.command(which, option) of the scriptal (kCommandNewGroup, kCommandNextFrame
  // [, kEmptyFrame], …; option 0 when not given): the host's to act on; none ignores them.
  std::function<void(int command, double option)> command;
  // What the scriptal's file calls may read and write (core/file_policy.h); the default grants
  // nothing. The file load() is given is the host's choice and is not checked.
  FilePolicy files;
  // The folders chosen for environmental libraries (--env-path), searched before DECO_ENV_PATH
  // and the install folder (env/environment_loader.h).
  std::vector<std::filesystem::path> environmentFolders;
  // A NaN, infinite or missing coordinate in a render or Geometry call (a colour or transform
  // number too): strict, a TypeError at the scriptal's call; otherwise the call is dropped,
  // with one warning per run naming the first one's file:line (Flash's behaviour; errors.js).
  bool strict = false;
  // The JavaScriptCore context group (one VM: its heap and its cache of compiled code) that the
  // runtime's context is made in; not owned. None: a group of the runtime's own. Runtimes may
  // share a group one after another, not at the same time (the execution time limit is the
  // group's). Each still has a context of its own — its own global object and prelude, so
  // nothing one scriptal does reaches another's objects; a later runtime boots faster because
  // the group has compiled the prelude before.
  JSContextGroupRef contextGroup = nullptr;
  // Where the operator rewrite of each loaded file is looked up before acorn parses it, and kept
  // after (script/rewrite_cache.h); not owned. None: every file is rewritten.
  const RewriteCache* rewriteCache = nullptr;
  // The stage that RenderAPI.getParameter("BBoxScale") and kUpdatedBoundingBox measure
  // (docs/scriptal-api.md "Host semantics the shipped tools rely on"): an output image of this
  // width, height and margin (render/view.h: 0 derives a side, the longer one 800 pixels) onto
  // which the scene window is fitted.
  OutputOptions stage;
};

class ScriptRuntime {
 public:
  ScriptRuntime(Engine& engine, RuntimeOptions options = {});
  ~ScriptRuntime();
  ScriptRuntime(const ScriptRuntime&) = delete;
  ScriptRuntime& operator=(const ScriptRuntime&) = delete;

  // Reads, rewrites and runs a scriptal's top level (a top-level `return` ends it normally).
  // Throws ScriptError, InputError when the file cannot be read, and EngineError when the
  // scriptal hit an engine limit (EngineLimits::maxModules) or misused an engine call.
  void load(const std::filesystem::path& scriptal);
  // Runs JS source as if it were a file named `name` (tests, --eval). Throws as load() does.
  void evaluate(const std::string& source, const std::string& name);
  // Whether the scriptal set an initial object (Engine.setInitialObject, src/script/js/host.js).
  bool hasInitialObject();
  // Assigns a global variable the scriptal declared (--set); throws ScriptError naming the
  // variable if there is none. `value` is parsed as a number when it looks like one.
  void setVariable(const std::string& name, const std::string& value);
  // The globals setVariable can set: the scriptal's own variables (not the prelude's, not
  // functions or constants), sorted.
  std::vector<std::string> settableVariables();

  // Menus (Section 8.1; engine/menu.h, script/script_menus.h): the scriptal's panels
  // (Engine.makeMenu's, then decoMenu's), then one per environment with a menu(), with the
  // variables' current values.
  std::vector<MenuPanel> menus();
  // Checks `value` against the item (checkMenuValue), assigns the variable and calls the
  // owner's variableUpdated(name) — or an environment's setParamValue. Throws MenuError (no such
  // item, a value it does not take, an environment refusing it), ScriptError (variableUpdated
  // threw).
  void setMenuValue(const std::string& owner, const std::string& name, const Variant& value);
  // The same with the value as text (parseMenuValue: --set, a saved preset).
  void setMenuValueText(const std::string& owner, const std::string& name, const std::string& text);
  // Before load: values ("name" or "owner.name", text read by parseMenuValue) that a menu takes
  // instead of its initial values when it declares those names, so top-level code after the
  // makeMenu call sees them. takeUnusedPresets() returns those no menu took, in order.
  void presetMenuValues(std::vector<std::pair<std::string, std::string>> values);
  std::vector<std::pair<std::string, std::string>> takeUnusedPresets();
  ScriptMenus& menuModel() { return *menus_; }

  // The sink that the global RenderAPI streams to outside a module's render: calls made by
  // top-level code land here, and are drawn first in every frame.
  const CommandList& topLevelCalls() const { return commands_->topLevel(); }

  // Limits: every call from C++ into JS (load, evaluate, a step's batches and hooks, a host's
  // call) runs under JavaScriptCore's execution time limit, polled when its budget is due to
  // run out (RuntimeOptions::pollSeconds, maxPollSeconds). A step's calls share the budget
  // armed at its start (startEach, until endEach); any other call gets a fresh one. True, and
  // from then on every poll ends the scriptal, once the budget is spent or resident memory is
  // over the cap; the reason and the scriptal's position are kept until the outermost call
  // returns, which then throws a ScriptError with them, whether or not the scriptal caught what
  // was thrown at it. Also asked by rewritten loops
  // and functions (__decoRunaway) through __native.limitReached: `check` says who asks.
  enum class LimitCheck { Entry, Poll, Rewrite };
  bool limitReached(JSContextRef ctx, LimitCheck check = LimitCheck::Entry);
  // How many times JavaScriptCore has polled (asked for the limits) so far.
  size_t polls() const { return polls_; }
  // Text from a scriptal for the host (Engine.message, warning, error; an error's message) is
  // cut to this many bytes.
  static constexpr size_t kMaxMessageBytes = 64 * 1024;

  // The engine's hooks and the modules' batcher (the engine calls them).
  ScriptHooks& hooks() { return *hooks_; }
  ScriptBatcher& batcher() { return *batcher_; }

  // Called by the natives: a Topology was first used; modules removed from JS (ScriptHooks).
  void activateTopology();
  void removeModules(std::span<const ModuleId> ids) {
    batcher_->flushAdds();
    hooks_->removeModules(ids);
  }
  // The batch in progress stops after the current module; natives call syncBatch before
  // touching the engine, and pass arguments in shared memory (ScriptBatcher).
  void breakBatch() { batcher_->breakBatch(); }
  void syncBatch() { batcher_->syncBatch(); }
  int32_t callArgument(int i) const { return batcher_->callArgument(i); }
  void setCallOutput(int32_t v) { batcher_->setCallOutput(v); }

  // Called by ScriptModule.
  std::string moduleName(int slot);
  void releaseSlot(int slot) { hooks_->releaseSlot(slot); }
  ChunkedPool<ScriptModule>& modulePool() { return modulePool_; }
  uint16_t index() const { return index_.value(); }  // its RuntimeIndex, which its modules keep

  JSGlobalContextRef context() const { return ctx_; }
  // The engine, with the modules engine.js has queued added (ScriptBatcher::flushAdds).
  Engine& engine() {
    batcher_->flushAdds();
    return engine_;
  }
  const RuntimeOptions& options() const { return options_; }

  // Used by the native functions (src/script/natives.cpp): the command buffer (CommandBuffer).
  void flushCommands() { commands_->flush(); }
  // Where a native draws, after the calls in the buffer (CommandBuffer::drawingSink).
  RenderAPI& drawingSink() { return commands_->drawingSink(); }
  RenderAPI& sink() { return commands_->sink(); }
  // A sink of the command stream: 0 is sink(), k ≥ 1 the engine's environment k - 1.
  RenderAPI& sinkAt(int sink) { return commands_->sinkAt(sink); }
  ScriptEnvironmentHost& environmentHost() { return *environmentHost_; }
  // The images of this run (the Image object, a pattern fill's pattern): a host hands the same
  // library to the Scene it records (Scene::images) so that targets resolve Op::Image ids.
  ImageLibrary& images() { return *images_; }
  const std::shared_ptr<ImageLibrary>& imageLibrary() const { return images_; }
  // Calls a JS function with `self` as this; a JS exception is thrown as ScriptThrown.
  JSValueRef callMethod(JSObjectRef function, JSObjectRef self, std::span<const JSValueRef> args);
  // A file name of a scriptal's call resolved against the scriptal (resolve below) and checked
  // against options().files for reading or for writing; throws FileRefused naming `what` (the
  // call: "Image.save").
  std::filesystem::path resolveForReading(const std::string& name, std::string_view what) const;
  // resolveForReading of a file the call loads (a tool's art beside it, an OBJ, an image, a
  // script); one that does not exist is an InputError naming the call, the name and the path
  // it resolved to.
  std::filesystem::path resolveAsset(const std::string& name, std::string_view what) const;
  std::filesystem::path resolveForWriting(const std::string& name, std::string_view what) const;
  // Reads (a regular file of at most kScriptalFile's cap) and runs a file; checks nothing else
  // (Engine.evalFile resolves the name for reading first).
  void evalFile(const std::filesystem::path& file);
  // Evaluates a piece of the prelude that boot leaves for its first use, once: Debian's acorn
  // ("acorn.js"), the operator rewrite ("rewrite.js"), Topology with Symmetry ("topology.js":
  // topology.js, then symmetry.js, which makes a Topology), and the optional objects
  // ("generalized_cylinder.js", "mesh_loader.js", "image.js", "pattern_fill.js", "model_api.js").
  // The prelude defines their properties as getters that call this (lazy.js), so that a run
  // whose files all come from the rewrite cache, that formats no error and uses none of those
  // objects, never spends the time.
  void loadPiece(const std::string& name);
  // The properties of `holder` (the global object, the RenderAPI prototype, …) that a piece
  // defines: getters in their place among the holder's properties until it loads.
  void lazyProperties(JSObjectRef holder, const char* piece, std::initializer_list<const char*> names);
  void log(LogLevel level, const std::string& text);
  // The JS exception behind the ScriptThrown with this token, once; null when it is gone.
  JSValueRef takeException(uint64_t token);
  // True inside a module's produce or render or the render hooks: the engine's passes are not
  // reentrant, so Engine.produce() / Engine.render() refuse to start one there.
  bool inPass() const { return passDepth_ > 0; }

 private:
  friend class ScriptBatcher;
  friend class ScriptHooks;
  void boot();
  // A name relative to the file being evaluated, else to the first loaded scriptal.
  std::filesystem::path resolve(const std::string& name) const;
  // Every call from C++ into JS: `body` makes it, setting its exception; a JS exception, or a
  // limit reached meanwhile, is thrown as fail() does.
  template <class Body>
  JSValueRef enter(Body&& body);
  void armTimeLimit();  // the next poll: see RuntimeOptions::pollSeconds
  void armBudget();  // a fresh budget: stepTimeLimitSeconds from now
  static bool shouldTerminate(JSContextRef ctx, void* runtime);
  void evaluatePrelude(std::u16string_view source, const char* name);  // embedded text (cmake/EmbedFiles.cmake)
  // The operator rewrite of a file, from options_.rewriteCache or by rewrite.js (then kept there);
  // its position map is installed for the error reports.
  std::string rewritten(const std::string& source, const std::string& name);
  JSValueRef call(const js::Protected& function, std::initializer_list<JSValueRef> args);
  [[noreturn]] void fail(JSValueRef exception);

  Engine& engine_;
  RuntimeIndex index_{*this};
  ChunkedPool<ScriptModule> modulePool_;  // the engine's ScriptModules (gone before it goes)
  RuntimeOptions options_;
  JSGlobalContextRef ctx_ = nullptr;
  std::vector<std::filesystem::path> loading_;  // files being evaluated, innermost last
  std::filesystem::path mainFile_;              // the first file load() was given
  js::Protected pendingException_;              // the JS exception fail() threw last
  uint64_t pendingToken_ = 0, lastToken_ = 0;
  int passDepth_ = 0;
  std::set<std::string> loadedPieces_;  // by loadPiece
  // Limits (limitReached): calls from C++ into JS under way, whether a step is, the budget's
  // end, and why the scriptal is being stopped and where (the formatted error), once it is.
  int entryDepth_ = 0;
  bool inStep_ = false;
  bool rewriteChecked_ = false;  // a rewritten loop or function asked since the budget was armed
  std::optional<std::chrono::nanoseconds> graceFrom_;  // the thread's CPU time at the first poll past the budget
  std::chrono::steady_clock::time_point deadline_, memoryReadAt_;
  size_t polls_ = 0;
  std::optional<ScriptFailure> stop_;

  // The parts (see the top).
  std::unique_ptr<ScriptBatcher> batcher_;
  std::unique_ptr<CommandBuffer> commands_;
  std::unique_ptr<ScriptHooks> hooks_;
  std::unique_ptr<PreludeFunctions> prelude_;
  std::unique_ptr<ScriptEnvironmentHost> environmentHost_;
  std::unique_ptr<ScriptMenus> menus_;
  std::shared_ptr<ImageLibrary> images_ = std::make_shared<ImageLibrary>();
};

}  // namespace deco
