#include "script/runtime.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <regex>
#include <sstream>
#include <utility>

#include "core/at_scope_exit.h"
#include "core/constants.h"
#include "core/regular_file.h"
#include "core/resident_memory.h"
#include "script/javascript_core_options.h"
#include "script/jsc_private.h"
#include "script/natives.h"
#include "script/prelude_functions.h"
#include "script/rewrite_cache.h"
#include "script/script_menus.h"
#include "script/script_module.h"

namespace deco {

namespace embedded {
extern const std::u16string_view acorn, rewrite, lazy, operators, vector, frame, random, errors, render_api, generalized_cylinder, engine, topology,
    geometry, environment, user_objects, mesh_loader, symmetry, menu, image, pattern_fill,
    model_api, host;
}

namespace {

// How long past the budget's end a poll leaves the stop to rewritten code that checks its own
// budget (limitReached), in CPU time of the JS thread: on a busy machine the thread may wait
// longer than that for a core without running a line.
constexpr auto kRewriteGrace = std::chrono::milliseconds(100);
constexpr auto kMemoryReadInterval = std::chrono::milliseconds(10);

// The CPU time the calling thread has run.
std::chrono::nanoseconds threadCpuTime() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec);
}

JSObjectRef typedArray(JSContextRef ctx, JSTypedArrayType type, void* bytes, size_t size) {
  return JSObjectMakeTypedArrayWithBytesNoCopy(ctx, type, bytes, size, nullptr, nullptr, nullptr);
}

// The scriptal's part of the stack: the first frame in a scriptal file (eval'd code and prelude
// frames have none) as the position, and its frames. JSC's backtrace has no columns; lines are
// the user's own, which the rewrite keeps.
ScriptPosition scriptalPosition(JSContextRef ctx) {
  js::String trace(JSContextCreateBacktrace(ctx, 16));
  static const std::regex frame(R"(#\d+ (.*)\(\) at (.*):(\d+))");
  std::istringstream lines(trace.utf8());
  std::string line;
  ScriptPosition where;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, frame)) continue;
    std::string url = m[2];
    if (url.empty() || url == "[native code]" || url.rfind("deco:", 0) == 0) continue;
    ScriptFrame f{m[1] == "global code" ? "" : m[1].str(), url, std::stoi(m[3].str()), 0};
    if (where.file.empty()) {
      where.file = f.file;
      where.line = f.line;
    }
    where.stack.push_back(std::move(f));
  }
  return where;
}

// A stop's text: "file:line: reason" ("file: reason" without a line, "reason" without a file),
// then a "    at f (file:line)" line for each frame.
std::string stopText(const ScriptPosition& where, const std::string& reason) {
  auto at = [](const std::string& file, int line) { return file + ":" + std::to_string(line); };
  std::string text = where.file.empty() ? reason : (where.line ? at(where.file, where.line) : where.file) + ": " + reason;
  for (const ScriptFrame& f : where.stack)
    text += "\n    at " + (f.function.empty() ? at(f.file, f.line) : f.function + " (" + at(f.file, f.line) + ")");
  return text;
}

}  // namespace

ScriptRuntime::ScriptRuntime(Engine& engine, RuntimeOptions options)
    : engine_(engine), options_(std::move(options)) {
  // A plain global object: one with a JSClass would send every global lookup in scriptal code
  // through JSC's slow callback path. Natives find the runtime through `__native` instead.
  chooseJavaScriptCoreOptions();
  ctx_ = JSGlobalContextCreateInGroup(options_.contextGroup, nullptr);
  armTimeLimit();
  hooks_ = std::make_unique<ScriptHooks>(*this);
  engine_.setHooks(hooks_.get());
  engine_.setImages(images_);
  boot();
}

ScriptRuntime::~ScriptRuntime() {
  engine_.setHooks(nullptr);
  engine_.clearEnvironments();  // their host is this runtime
  engine_.clearModules();  // ScriptModules call back into this runtime as they go
  menus_.reset();
  environmentHost_.reset();
  hooks_.reset();
  prelude_.reset(), commands_.reset(), batcher_.reset(), pendingException_.reset();
  JSContextGroupClearExecutionTimeLimit(JSContextGetGroup(ctx_));
  JSGlobalContextRelease(ctx_);
}

void ScriptRuntime::armTimeLimit() {
  // Half the budget left: on a loaded machine the call's CPU time lags the clock, and the poll
  // must still come before the watchdog's grace past the budget's end runs out.
  double left = std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count();
  double seconds = std::clamp(left / 2, options_.pollSeconds, std::max(options_.pollSeconds, options_.maxPollSeconds));
  JSContextGroupSetExecutionTimeLimit(JSContextGetGroup(ctx_), seconds, &ScriptRuntime::shouldTerminate, this);
}

// Called by JavaScriptCore on the JS thread once one call into JS has run as long as armed.
bool ScriptRuntime::shouldTerminate(JSContextRef ctx, void* runtime) {
  auto* self = static_cast<ScriptRuntime*>(runtime);
  ++self->polls_;
  if (self->limitReached(ctx, LimitCheck::Poll)) return true;
  self->armTimeLimit();  // this JavaScriptCore asks once per limit set: ask again
  return false;
}

bool ScriptRuntime::limitReached(JSContextRef ctx, LimitCheck check) {
  if (stop_) return true;
  if (check == LimitCheck::Rewrite) rewriteChecked_ = true;
  std::string reason;
  auto now = std::chrono::steady_clock::now();
  // Outside a step and outside our calls the budget is stale (a call into JS that does not go
  // through enter(): a conversion's toString, say); memory counts everywhere, read at most
  // every kMemoryReadInterval (a read of /proc costs as much as a call into JS).
  if ((entryDepth_ > 0 || inStep_) && now > deadline_) {
    // A rewritten check is called from the line of its loop or function, so the backtrace names
    // that line; a poll interrupts optimised code, whose backtrace may name an older one (the
    // function's first line). While rewritten code checks its budget, the poll leaves the stop
    // to it for a grace period; code the rewrite never sees (eval) is stopped after it.
    if (check == LimitCheck::Poll && rewriteChecked_) {
      auto ran = threadCpuTime();
      if (!graceFrom_) graceFrom_ = ran;
      if (ran - *graceFrom_ < kRewriteGrace) return false;
    }
    reason = runawayText(options_.stepTimeLimitSeconds);
  } else if (options_.maxResidentBytes > 0 && now - memoryReadAt_ >= kMemoryReadInterval) {
    memoryReadAt_ = now;
    std::optional<size_t> resident = residentMemoryBytes(0);
    if (resident && *resident > options_.maxResidentBytes) reason = memoryText(*resident, options_.maxResidentBytes);
  }
  if (reason.empty()) return false;
  ScriptPosition where = scriptalPosition(ctx);
  if (where.file.empty()) where.file = mainFile_.string();
  stop_ = ScriptFailure{stopText(where, reason), std::move(where)};
  return true;
}

void ScriptRuntime::armBudget() {
  rewriteChecked_ = false;
  graceFrom_.reset();
  deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(options_.stepTimeLimitSeconds));
}

template <class Body>
JSValueRef ScriptRuntime::enter(Body&& body) {
  if (entryDepth_ == 0) {
    if (!inStep_) armBudget();
    armTimeLimit();
    if (options_.watchdog) options_.watchdog->arm(deadline_, options_.stepTimeLimitSeconds);
  }
  ++entryDepth_;
  AtScopeExit left{[this] {
    if (--entryDepth_ > 0) return;
    stop_.reset();  // reported by now
    if (options_.watchdog) options_.watchdog->disarm();
  }};
  if (limitReached(ctx_)) fail(nullptr);
  JSValueRef exception = nullptr;
  JSValueRef result = body(&exception);
  if (exception || stop_) fail(exception);
  return result;
}

void ScriptRuntime::evaluatePrelude(std::u16string_view source, const char* name) {
  // The embedded text is static: JavaScriptCore keeps it for the functions it compiles later.
  js::String code(JSStringCreateWithCharactersNoCopy(reinterpret_cast<const JSChar*>(source.data()), source.size()));
  js::String url(std::string("deco:") + name);
  JSValueRef exception = nullptr;
  JSEvaluateScript(ctx_, code, nullptr, url, 1, &exception);
  if (exception)
    throw ScriptError(std::string("internal error in the prelude (") + name + "): " + js::toString(ctx_, exception));
}

void ScriptRuntime::boot() {
  JSObjectRef g = JSContextGetGlobalObject(ctx_);
  // Scriptals have no use for WebAssembly, and a wasm loop is beyond the time limit's reach.
  js::String webAssembly("WebAssembly");
  JSObjectDeleteProperty(ctx_, g, webAssembly, nullptr);
  installNatives(ctx_, this);
  for (const auto& c : namedConstants())
    js::setProperty(ctx_, g, std::string(c.name).c_str(), JSValueMakeNumber(ctx_, c.value));
  JSObjectRef ops = JSObjectMake(ctx_, nullptr, nullptr);  // __decoOp: render/command_ops.h
  for (const OpInfo& op : kCommandOps)
    js::setProperty(ctx_, ops, std::string(op.name).c_str(), JSValueMakeNumber(ctx_, op.value));
  js::setProperty(ctx_, g, "__decoOp", ops);
  batcher_ = std::make_unique<ScriptBatcher>(*this);
  commands_ = std::make_unique<CommandBuffer>(ctx_, engine_, batcher_->results());
  auto& rng = engine_.prng().state();
  js::setProperty(ctx_, g, "__decoRng", typedArray(ctx_, kJSTypedArrayTypeUint32Array, rng.data(), sizeof(rng)));

  evaluatePrelude(embedded::lazy, "lazy.js");  // decoRewrite and decoOriginalPosition: rewrite.js on first use
  evaluatePrelude(embedded::operators, "operators.js");
  evaluatePrelude(embedded::vector, "vector.js");
  evaluatePrelude(embedded::frame, "frame.js");
  evaluatePrelude(embedded::random, "random.js");
  evaluatePrelude(embedded::errors, "errors.js");
  js::setProperty(ctx_, g, "__decoStrict", JSValueMakeBoolean(ctx_, options_.strict));
  evaluatePrelude(embedded::render_api, "render_api.js");
  JSObjectRef renderApi = JSValueToObject(ctx_, js::property(ctx_, g, "__decoRenderAPIPrototype"), nullptr);
  lazyProperties(renderApi, "generalized_cylinder.js", {"genCylinder", "setLight", "setMaterial"});
  lazyProperties(g, "generalized_cylinder.js", {"Curve", "GenCylPoint", "Light", "Material"});
  evaluatePrelude(embedded::engine, "engine.js");
  lazyProperties(g, "topology.js", {"__decoUpdateTopology", "__decoTopologyBeginPass", "__decoTopologyEndPass",
                                    "__decoTopologyRemoved", "__decoTopologyCleared", "Topology"});
  evaluatePrelude(embedded::geometry, "geometry.js");
  evaluatePrelude(embedded::environment, "environment.js");
  evaluatePrelude(embedded::user_objects, "user_objects.js");
  lazyProperties(JSValueToObject(ctx_, js::property(ctx_, g, "__decoUserObjects"), nullptr), "mesh_loader.js", {"MeshLoader"});
  lazyProperties(g, "topology.js", {"kFibonacciAngleInDegrees", "Symmetry", "SymmetryTopology"});  // symmetry.js
  evaluatePrelude(embedded::menu, "menu.js");
  lazyProperties(g, "image.js", {"__decoLibraryImage", "Image"});
  lazyProperties(g, "pattern_fill.js", {"__decoEnterPatternFill"});
  lazyProperties(g, "model_api.js", {"ModelAPI"});
  evaluatePrelude(embedded::host, "host.js");
  evaluatePrelude(u"__decoNotePreludeGlobals()", "globals");

  prelude_ = std::make_unique<PreludeFunctions>(ctx_);
  environmentHost_ = std::make_unique<ScriptEnvironmentHost>(*this);
  menus_ = std::make_unique<ScriptMenus>(*this);
}

void ScriptRuntime::loadPiece(const std::string& name) {
  struct File {
    const char *piece, *file;
    const std::u16string_view* source;
  };
  static const File files[] = {{"acorn.js", "acorn.js", &embedded::acorn},
                               {"rewrite.js", "rewrite.js", &embedded::rewrite},
                               {"topology.js", "topology.js", &embedded::topology},
                               {"topology.js", "symmetry.js", &embedded::symmetry},
                               {"generalized_cylinder.js", "generalized_cylinder.js", &embedded::generalized_cylinder},
                               {"mesh_loader.js", "mesh_loader.js", &embedded::mesh_loader},
                               {"image.js", "image.js", &embedded::image},
                               {"pattern_fill.js", "pattern_fill.js", &embedded::pattern_fill},
                               {"model_api.js", "model_api.js", &embedded::model_api}};
  bool known = false;
  for (const File& f : files) {
    if (name != f.piece) continue;
    if (!known && !loadedPieces_.insert(name).second) return;
    known = true;
    evaluatePrelude(*f.source, f.file);
  }
  if (!known) throw ScriptError("internal error: no lazy piece of the prelude is called " + name);
}

void ScriptRuntime::lazyProperties(JSObjectRef holder, const char* piece, std::initializer_list<const char*> names) {
  JSObjectRef native = JSValueToObject(ctx_, js::property(ctx_, JSContextGetGlobalObject(ctx_), "__native"), nullptr);
  JSObjectRef lazyProperty = JSValueToObject(ctx_, js::property(ctx_, native, "lazyProperty"), nullptr);
  for (const char* name : names) {
    JSValueRef args[] = {holder, js::makeString(ctx_, name), js::makeString(ctx_, piece)};
    JSValueRef exception = nullptr;
    JSObjectCallAsFunction(ctx_, lazyProperty, nullptr, 3, args, &exception);
    if (exception) throw ScriptError(std::string("internal error in the prelude (lazy ") + name + "): " + js::toString(ctx_, exception));
  }
}

void ScriptRuntime::activateTopology() {
  prelude_->findTopologyHooks(ctx_);
  hooks_->activateTopology();
}

JSValueRef ScriptRuntime::call(const js::Protected& function, std::initializer_list<JSValueRef> args) {
  return enter([&](JSValueRef* exception) {
    return JSObjectCallAsFunction(ctx_, function.object(), nullptr, args.size(), args.begin(), exception);
  });
}

JSValueRef ScriptRuntime::callMethod(JSObjectRef function, JSObjectRef self, std::span<const JSValueRef> args) {
  return enter([&](JSValueRef* exception) {
    return JSObjectCallAsFunction(ctx_, function, self, args.size(), args.data(), exception);
  });
}

void ScriptRuntime::fail(JSValueRef exception) {
  ScriptFailure failure;
  if (!stop_) {
    JSValueRef described = nullptr, inner = nullptr;
    JSValueRef thrown = exception ? exception : JSValueMakeUndefined(ctx_);
    described = JSObjectCallAsFunction(ctx_, prelude_->formatError.object(), nullptr, 1, &thrown, &inner);
    if (!stop_)
      failure = inner ? ScriptFailure{js::toStringCapped(ctx_, thrown, kMaxMessageBytes), {}}
                      : describedFailure(ctx_, described, kMaxMessageBytes);
  }
  if (stop_) failure = *stop_;  // a limit: whatever was thrown, and even when nothing was
  pendingException_ = js::Protected(ctx_, exception);  // for a native on the way out (ScriptThrown)
  pendingToken_ = ++lastToken_;
  // An EngineError that crossed the JS frames (natives.cpp marks it) keeps its type, so the
  // host can tell runaway growth (the module limit) from a bug in the scriptal.
  if (!stop_ && exception && JSValueIsObject(ctx_, exception) &&
      JSValueToBoolean(ctx_, js::property(ctx_, JSValueToObject(ctx_, exception, nullptr), "decoEngineError")))
    throw ScriptThrown<ScriptEngineError>(failure, pendingToken_);
  throw ScriptThrown<ScriptError>(failure, pendingToken_);
}

JSValueRef ScriptRuntime::takeException(uint64_t token) {
  if (token == 0 || token != pendingToken_) return nullptr;
  JSValueRef v = pendingException_.value();  // kept alive by the caller's stack from here on
  pendingException_.reset();
  pendingToken_ = 0;
  return v;
}

void ScriptRuntime::evaluate(const std::string& source, const std::string& name) {
  enter([&](JSValueRef* exception) -> JSValueRef {
    js::String code(rewritten(source, name)), url(name);
    JSEvaluateScript(ctx_, code, nullptr, url, 1, exception);
    // A top-level `return` (rewritten to throw the sentinel) ends the file normally.
    if (*exception && JSValueIsStrictEqual(ctx_, *exception, prelude_->topLevelReturn.value())) *exception = nullptr;
    return nullptr;
  });
}

std::string ScriptRuntime::rewritten(const std::string& source, const std::string& name) {
  const RewriteCache* cache = options_.rewriteCache;
  std::optional<RewrittenFile> file = cache ? cache->find(name, source) : std::nullopt;
  JSValueRef jsName = js::makeString(ctx_, name);
  if (!file) {
    JSObjectRef pair = JSValueToObject(ctx_, call(prelude_->compile, {js::makeString(ctx_, source), jsName}), nullptr);
    file = RewrittenFile{js::toString(ctx_, JSObjectGetPropertyAtIndex(ctx_, pair, 0, nullptr)),
                         js::toString(ctx_, JSObjectGetPropertyAtIndex(ctx_, pair, 1, nullptr))};
    if (cache) cache->store(name, source, *file);
  }
  call(prelude_->useRewrite, {jsName, js::makeString(ctx_, file->map)});
  return std::move(file->code);
}

void ScriptRuntime::evalFile(const std::filesystem::path& file) {
  std::string source = readRegularFile<InputError>(file, kScriptalFile);
  loading_.push_back(file);
  AtScopeExit popped{[this] { loading_.pop_back(); }};
  evaluate(source, file.string());
}

void ScriptRuntime::load(const std::filesystem::path& scriptal) {
  if (mainFile_.empty()) mainFile_ = scriptal;
  evalFile(scriptal);
}

std::filesystem::path ScriptRuntime::resolve(const std::string& name) const {
  std::filesystem::path p(name);
  if (p.is_absolute()) return p;
  // While a file is being evaluated, relative to it; later (a produce calling Engine.evalFile
  // or loadGeometry), relative to the scriptal that was loaded first.
  const std::filesystem::path& base = loading_.empty() ? mainFile_ : loading_.back();
  return base.parent_path() / p;
}

std::filesystem::path ScriptRuntime::resolveForReading(const std::string& name, std::string_view what) const {
  std::filesystem::path file = resolve(name);
  options_.files.checkRead(file, what);
  return file;
}

std::filesystem::path ScriptRuntime::resolveAsset(const std::string& name, std::string_view what) const {
  std::filesystem::path file = resolveForReading(name, what);
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw InputError(std::string(what) + "(\"" + name + "\"): " + file.string() + " does not exist" +
                     (std::filesystem::path(name).is_absolute() ? "" : " (a relative name is resolved against the scriptal's folder)"));
  return file;
}

std::filesystem::path ScriptRuntime::resolveForWriting(const std::string& name, std::string_view what) const {
  std::filesystem::path file = resolve(name);
  options_.files.checkWrite(file, what);
  return file;
}

bool ScriptRuntime::hasInitialObject() {
  JSObjectRef f = JSValueToObject(ctx_, js::property(ctx_, JSContextGetGlobalObject(ctx_), "__decoHostHasInitialObject"), nullptr);
  return JSValueToBoolean(ctx_, callMethod(f, nullptr, {}));
}

void ScriptRuntime::setVariable(const std::string& name, const std::string& value) {
  call(prelude_->setVariable, {js::makeString(ctx_, name), js::makeString(ctx_, value)});
}

std::vector<std::string> ScriptRuntime::settableVariables() {
  JSObjectRef f = JSValueToObject(ctx_, js::property(ctx_, JSContextGetGlobalObject(ctx_), "__decoSettableVariables"), nullptr);
  JSObjectRef names = JSValueToObject(ctx_, callMethod(f, nullptr, {}), nullptr);
  auto count = static_cast<unsigned>(js::toNumber(ctx_, js::property(ctx_, names, "length")));
  std::vector<std::string> out;
  for (unsigned i = 0; i < count; ++i) out.push_back(js::toString(ctx_, JSObjectGetPropertyAtIndex(ctx_, names, i, nullptr)));
  return out;
}

std::vector<MenuPanel> ScriptRuntime::menus() { return menus_->panels(); }

void ScriptRuntime::setMenuValue(const std::string& owner, const std::string& name, const Variant& value) {
  menus_->setValue(owner, name, value);
}

void ScriptRuntime::setMenuValueText(const std::string& owner, const std::string& name, const std::string& text) {
  menus_->setText(owner, name, text);
}

void ScriptRuntime::presetMenuValues(std::vector<std::pair<std::string, std::string>> values) {
  menus_->preset(std::move(values));
}

std::vector<std::pair<std::string, std::string>> ScriptRuntime::takeUnusedPresets() { return menus_->takeUnused(); }

void ScriptRuntime::log(LogLevel level, const std::string& text) {
  if (options_.log) options_.log(level, text);
}

std::string ScriptRuntime::moduleName(int slot) {
  return js::toString(ctx_, call(prelude_->moduleName, {JSValueMakeNumber(ctx_, slot)}));
}

}  // namespace deco
