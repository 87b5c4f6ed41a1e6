#include "script/runtime.h"

#include <cerrno>
#include <cstring>
#include <regex>
#include <sstream>
#include <utility>

#include "core/regular_file.h"
#include "core/resident_memory.h"
#include "engine/constants.h"
#include "script/jsc_private.h"
#include "script/natives.h"
#include "script/script_menus.h"
#include "script/script_module.h"

namespace deco {

namespace embedded {
extern const std::string_view acorn, rewrite, operators, vector, frame, random, errors, render_api, engine, topology,
    geometry, environment, user_objects, mesh_loader, symmetry, menu, image, pattern_fill,
    host;
}

namespace {

constexpr size_t kCommandBufferDoubles = 1 << 16;
// How often JavaScriptCore asks shouldTerminate while one call into JS runs (CPU time).
constexpr double kPollSeconds = 0.05;
constexpr auto kMemoryReadInterval = std::chrono::milliseconds(10);

JSObjectRef typedArray(JSContextRef ctx, JSTypedArrayType type, void* bytes, size_t size) {
  return JSObjectMakeTypedArrayWithBytesNoCopy(ctx, type, bytes, size, nullptr, nullptr, nullptr);
}

// Runs `f` at scope exit.
template <class F>
struct Finally {
  F f;
  ~Finally() { f(); }
};
template <class F>
Finally(F) -> Finally<F>;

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
    : engine_(engine),
      options_(std::move(options)),
      commands_(kCommandBufferDoubles),
      batch_(2 * Engine::kMaxBatch),
      batchResults_(Engine::kMaxBatch) {
  // A plain global object: one with a JSClass would send every global lookup in scriptal code
  // through JSC's slow callback path. Natives find the runtime through `__native` instead.
  ctx_ = JSGlobalContextCreate(nullptr);
  armTimeLimit();
  sink_ = &topLevelRecorder_;
  engine_.setHooks(this);
  engine_.setImages(images_);
  boot();
}

ScriptRuntime::~ScriptRuntime() {
  engine_.setHooks(nullptr);
  engine_.clearEnvironments();  // their host is this runtime
  engine_.clearModules();  // ScriptModules call back into this runtime as they go
  menus_.reset();
  environmentHost_.reset();
  releasedSlots_.clear();
  nameFn_.reset(), releaseFn_.reset(), formatErrorFn_.reset();
  startEachFn_.reset(), startEachRenderFn_.reset(), endEachRenderFn_.reset(), rewriteFn_.reset();
  setVariableFn_.reset(), topLevelReturn_.reset(), commandStrings_.reset(), pendingException_.reset();
  produceBatchFn_.reset(), renderBatchFn_.reset(), environmentBatchFn_.reset();
  topologyBeginFn_.reset(), topologyEndFn_.reset(), topologyRemovedFn_.reset(), topologyClearedFn_.reset();
  JSContextGroupClearExecutionTimeLimit(JSContextGetGroup(ctx_));
  JSGlobalContextRelease(ctx_);
}

void ScriptRuntime::armTimeLimit() {
  JSContextGroupSetExecutionTimeLimit(JSContextGetGroup(ctx_), kPollSeconds, &ScriptRuntime::shouldTerminate, this);
}

// Called by JavaScriptCore on the JS thread after each kPollSeconds of one call into JS.
bool ScriptRuntime::shouldTerminate(JSContextRef ctx, void* runtime) {
  auto* self = static_cast<ScriptRuntime*>(runtime);
  if (self->limitReached(ctx)) return true;
  self->armTimeLimit();  // this JavaScriptCore asks once per limit set: ask again
  return false;
}

bool ScriptRuntime::limitReached(JSContextRef ctx) {
  if (stop_) return true;
  std::string reason;
  auto now = std::chrono::steady_clock::now();
  // Outside a step and outside our calls the budget is stale (a call into JS that does not go
  // through enter(): a conversion's toString, say); memory counts everywhere, read at most
  // every kMemoryReadInterval (a read of /proc costs as much as a call into JS).
  if ((entryDepth_ > 0 || inStep_) && now > deadline_) {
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
  deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(options_.stepTimeLimitSeconds));
}

template <class Body>
JSValueRef ScriptRuntime::enter(Body&& body) {
  if (entryDepth_ == 0) {
    if (!inStep_) armBudget();
    if (options_.watchdog) options_.watchdog->arm(deadline_, options_.stepTimeLimitSeconds);
  }
  ++entryDepth_;
  Finally left{[this] {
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

void ScriptRuntime::evaluatePrelude(std::string_view source, const char* name) {
  js::String code(source), url(std::string("deco:") + name);
  JSValueRef exception = nullptr;
  JSEvaluateScript(ctx_, code, nullptr, url, 1, &exception);
  if (exception)
    throw ScriptError(std::string("internal error in the prelude (") + name + "): " + js::toString(ctx_, exception));
}

js::Protected ScriptRuntime::preludeFunction(const char* name) {
  JSValueRef v = js::property(ctx_, JSContextGetGlobalObject(ctx_), name);
  if (!JSValueIsObject(ctx_, v)) throw ScriptError(std::string("internal error: the prelude lacks ") + name);
  return js::Protected(ctx_, v);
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
  js::setProperty(ctx_, g, "__decoCmd",
                  typedArray(ctx_, kJSTypedArrayTypeFloat64Array, commands_.data(), commands_.size() * sizeof(double)));
  js::setProperty(ctx_, g, "__decoCmdHead",
                  typedArray(ctx_, kJSTypedArrayTypeInt32Array, commandHeader_, sizeof(commandHeader_)));
  js::setProperty(ctx_, g, "__decoCallFrame",
                  typedArray(ctx_, kJSTypedArrayTypeInt32Array, callFrame_, sizeof(callFrame_)));
  js::setProperty(ctx_, g, "__decoBatch",
                  typedArray(ctx_, kJSTypedArrayTypeInt32Array, batch_.data(), batch_.size() * sizeof(int32_t)));
  js::setProperty(ctx_, g, "__decoBatchResults",
                  typedArray(ctx_, kJSTypedArrayTypeInt32Array, batchResults_.data(),
                             batchResults_.size() * sizeof(int32_t)));
  auto& rng = engine_.prng().state();
  js::setProperty(ctx_, g, "__decoRng", typedArray(ctx_, kJSTypedArrayTypeUint32Array, rng.data(), sizeof(rng)));
  JSObjectRef strings = JSObjectMakeArray(ctx_, 0, nullptr, nullptr);
  js::setProperty(ctx_, g, "__decoCmdStrings", strings);
  commandStrings_ = js::Protected(ctx_, strings);

  evaluatePrelude(embedded::acorn, "acorn.js");
  evaluatePrelude(embedded::rewrite, "rewrite.js");
  evaluatePrelude(embedded::operators, "operators.js");
  evaluatePrelude(embedded::vector, "vector.js");
  evaluatePrelude(embedded::frame, "frame.js");
  evaluatePrelude(embedded::random, "random.js");
  evaluatePrelude(embedded::errors, "errors.js");
  evaluatePrelude(embedded::render_api, "render_api.js");
  evaluatePrelude(embedded::engine, "engine.js");
  evaluatePrelude(embedded::topology, "topology.js");
  evaluatePrelude(embedded::geometry, "geometry.js");
  evaluatePrelude(embedded::environment, "environment.js");
  evaluatePrelude(embedded::user_objects, "user_objects.js");
  evaluatePrelude(embedded::mesh_loader, "mesh_loader.js");
  evaluatePrelude(embedded::symmetry, "symmetry.js");
  evaluatePrelude(embedded::menu, "menu.js");
  evaluatePrelude(embedded::image, "image.js");
  evaluatePrelude(embedded::pattern_fill, "pattern_fill.js");
  evaluatePrelude(embedded::host, "host.js");

  nameFn_ = preludeFunction("__decoModuleName");
  releaseFn_ = preludeFunction("__decoRelease");
  formatErrorFn_ = preludeFunction("__decoFormatError");
  startEachFn_ = preludeFunction("__decoStartEach");
  startEachRenderFn_ = preludeFunction("__decoStartEachRender");
  endEachRenderFn_ = preludeFunction("__decoEndEachRender");
  rewriteFn_ = preludeFunction("__decoCompile");
  setVariableFn_ = preludeFunction("__decoSetVariable");
  produceBatchFn_ = preludeFunction("__decoProduceBatch");
  renderBatchFn_ = preludeFunction("__decoRenderBatch");
  environmentBatchFn_ = preludeFunction("__decoEnvironmentBatch");
  environmentHost_ = std::make_unique<ScriptEnvironmentHost>(*this);
  topLevelReturn_ = preludeFunction("__decoTopLevelReturn");
  topologyBeginFn_ = preludeFunction("__decoTopologyBeginPass");
  topologyEndFn_ = preludeFunction("__decoTopologyEndPass");
  topologyRemovedFn_ = preludeFunction("__decoTopologyRemoved");
  topologyClearedFn_ = preludeFunction("__decoTopologyCleared");
  menus_ = std::make_unique<ScriptMenus>(*this);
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
    described = JSObjectCallAsFunction(ctx_, formatErrorFn_.object(), nullptr, 1, &thrown, &inner);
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
    JSValueRef compiled = call(rewriteFn_, {js::makeString(ctx_, source), js::makeString(ctx_, name)});
    js::String code(js::toString(ctx_, compiled)), url(name);
    JSEvaluateScript(ctx_, code, nullptr, url, 1, exception);
    // A top-level `return` (rewritten to throw the sentinel) ends the file normally.
    if (*exception && JSValueIsStrictEqual(ctx_, *exception, topLevelReturn_.value())) *exception = nullptr;
    return nullptr;
  });
}

void ScriptRuntime::evalFile(const std::filesystem::path& file) {
  std::string source = readRegularFile<InputError>(file, kScriptalFile);
  loading_.push_back(file);
  Finally popped{[this] { loading_.pop_back(); }};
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

std::filesystem::path ScriptRuntime::resolveForWriting(const std::string& name, std::string_view what) const {
  std::filesystem::path file = resolve(name);
  options_.files.checkWrite(file, what);
  return file;
}

void ScriptRuntime::setVariable(const std::string& name, const std::string& value) {
  call(setVariableFn_, {js::makeString(ctx_, name), js::makeString(ctx_, value)});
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

void ScriptRuntime::endEach() { inStep_ = false; }

void ScriptRuntime::flushCommands() {
  size_t n = static_cast<size_t>(commandHeader_[0]);
  size_t stringCount = static_cast<size_t>(commandHeader_[1]);
  bool routed = bufferSink_ != 0 || commandHeader_[3] != 0;
  commandHeader_[0] = commandHeader_[1] = commandHeader_[3] = 0;
  if (n == 0) return;
  std::vector<std::string> strings;
  strings.reserve(stringCount);
  for (size_t i = 0; i < stringCount; ++i)
    strings.push_back(js::toString(ctx_, JSObjectGetPropertyAtIndex(ctx_, commandStrings_.object(), i, nullptr)));
  std::span<const double> data(commands_.data(), std::min(n, commands_.size()));
  try {
    if (routed)
      routeBySink(data, strings);
    else
      deliver(data, strings);
  } catch (const CommandStreamError& e) {
    throw ScriptError(std::string("internal error: ") + e.what());
  }
}

void ScriptRuntime::deliver(std::span<const double> calls, std::span<const std::string> strings) {
  if (calls.empty()) return;
  if (renderBatch_)
    replayRenderBatch(calls, strings);
  else
    replay(calls, strings, *sink_);
}

RenderAPI& ScriptRuntime::sinkAt(int sink) {
  if (sink == 0) return *sink_;
  if (sink < 0 || static_cast<size_t>(sink) > engine_.environmentCount())
    throw ScriptError("internal error: the command stream names sink " + std::to_string(sink));
  return engine_.environment(static_cast<size_t>(sink - 1));
}

void ScriptRuntime::routeBySink(std::span<const double> data, std::span<const std::string> strings) {
  size_t from = 0;
  auto flushPart = [&](size_t to) {
    auto part = data.subspan(from, to - from);
    if (bufferSink_ == 0)
      deliver(part, strings);
    else if (!part.empty())
      replay(part, strings, sinkAt(bufferSink_));
  };
  for (size_t i = 0; i < data.size(); i += commandLength(data, i)) {
    if (static_cast<Op>(static_cast<int>(data[i])) != Op::Sink) continue;
    flushPart(i);
    bufferSink_ = static_cast<int>(data[i + 1]);
    from = i + 2;
  }
  flushPart(data.size());
}

void ScriptRuntime::dropCommands() {
  commandHeader_[0] = commandHeader_[1] = commandHeader_[2] = commandHeader_[3] = 0;
  bufferSink_ = 0;
}

std::string ScriptRuntime::moduleName(int slot) {
  return js::toString(ctx_, call(nameFn_, {JSValueMakeNumber(ctx_, slot)}));
}

void ScriptRuntime::releaseSlot(int slot) { releasedSlots_.push_back(slot); }

void ScriptRuntime::describeBatch(std::span<Module* const> modules, std::span<const RenderCall> calls) {
  size_t n = std::min(modules.size(), Engine::kMaxBatch);
  for (size_t k = 0; k < n; ++k) {
    batch_[2 * k] = static_cast<ScriptModule*>(modules[k])->slot();  // batcher() is ours only
    batch_[2 * k + 1] = calls.empty() ? 0 : (calls[k].applyFrame ? 1 : 0) | (calls[k].byEnvironment ? 2 : 0);
  }
  callFrame_[kCallCount] = static_cast<int32_t>(n);
  callFrame_[kCallDone] = callFrame_[kCallBreak] = callFrame_[kCallCurrent] = 0;
}

void ScriptRuntime::collectBatchResults(std::span<CallResult> results, size_t& called) const {
  called = static_cast<size_t>(callFrame_[kCallDone]);
  for (size_t k = 0; k < called; ++k)
    results[k] = batchResults_[k] != 0 ? CallResult::CallAgain : CallResult::DontCallAgain;
}

void ScriptRuntime::produceBatch(Engine& engine, std::span<Module* const> modules, std::span<CallResult> results,
                                 size_t& called) {
  (void)engine;
  describeBatch(modules, {});
  ++passDepth_;
  inProduceBatch_ = true;
  Finally left{[&] {
    --passDepth_;
    inProduceBatch_ = false;
    collectBatchResults(results, called);
  }};
  call(produceBatchFn_, {});
}

void ScriptRuntime::environmentBatch(Engine& engine, size_t environment, std::span<Module* const> modules,
                                     std::span<const RenderCall> calls, std::span<CallResult> results,
                                     size_t& called) {
  (void)engine;
  flushCommands();
  describeBatch(modules, calls);
  ++passDepth_;
  Finally left{[&] {
    --passDepth_;
    collectBatchResults(results, called);
  }};
  call(environmentBatchFn_, {JSValueMakeNumber(ctx_, static_cast<double>(environment))});
  flushCommands();
}

void ScriptRuntime::syncBatch() {
  if (inProduceBatch_) engine_.enterBatchItem(static_cast<size_t>(callFrame_[kCallCurrent]));
}

void ScriptRuntime::renderBatch(std::span<Module* const> modules, std::span<const RenderCall> calls,
                                RenderBatchSink& sink, std::span<CallResult> results, size_t& called) {
  flushCommands();
  describeBatch(modules, calls);
  ++passDepth_;
  RenderAPI* previous = sink_;
  RenderBatchSink* outer = std::exchange(renderBatch_, &sink);
  size_t outerItem = renderItem_;
  bool outerInItem = std::exchange(inRenderItem_, false);
  Finally restore{[&] {
    dropCommands();  // drop what a failed render left behind
    renderBatch_ = outer;
    renderItem_ = outerItem;
    inRenderItem_ = outerInItem;
    sink_ = previous;
    --passDepth_;
    collectBatchResults(results, called);
  }};
  call(renderBatchFn_, {});
  flushCommands();
}

// Splits a render batch's stream at its BeginModule(k)/EndModule markers, sending each
// module's calls where the engine's sink says.
void ScriptRuntime::replayRenderBatch(std::span<const double> data, std::span<const std::string> strings) {
  size_t from = 0;
  for (size_t i = 0; i < data.size(); i += commandLength(data, i)) {
    auto op = static_cast<Op>(static_cast<int>(data[i]));
    if (op != Op::BeginModule && op != Op::EndModule) continue;
    flushBatchSegment(data.subspan(from, i - from), strings);
    if (op == Op::BeginModule) {
      renderItem_ = static_cast<size_t>(data[i + 1]);
      sink_ = &renderBatch_->beginItem(renderItem_);
      inRenderItem_ = true;
    } else {
      inRenderItem_ = false;
      renderBatch_->endItem(renderItem_, batchResults_[renderItem_] != 0 ? CallResult::CallAgain
                                                                          : CallResult::DontCallAgain);
    }
    from = i + commandLength(data, i);
  }
  flushBatchSegment(data.subspan(from), strings);
}

void ScriptRuntime::flushBatchSegment(std::span<const double> calls, std::span<const std::string> strings) {
  if (calls.empty()) return;
  if (inRenderItem_)
    renderBatch_->itemCalls(renderItem_, calls, strings);
  else
    replay(calls, strings, *sink_);
}

void ScriptRuntime::releasePendingSlots() {
  if (releasedSlots_.empty()) return;
  std::vector<JSValueRef> slots;
  slots.reserve(releasedSlots_.size());
  for (int s : releasedSlots_) slots.push_back(JSValueMakeNumber(ctx_, s));
  releasedSlots_.clear();
  JSObjectRef array = JSObjectMakeArray(ctx_, slots.size(), slots.data(), nullptr);
  call(releaseFn_, {array});
}

void ScriptRuntime::startEach() {
  // The step's budget, shared by all its calls into JS (enter() arms none of its own).
  inStep_ = true;
  armBudget();
  releasePendingSlots();
  call(startEachFn_, {});
}

void ScriptRuntime::startEachRender(RenderAPI& api) {
  flushCommands();
  if (!topLevel_.empty()) {
    api.beginModule(0);
    replay(topLevel_, api);
    api.endModule();
  }
  RenderAPI* previous = sink_;
  sink_ = &api;
  ++passDepth_;
  Finally restore{[&] { sink_ = previous, --passDepth_; }};
  call(startEachRenderFn_, {});
  flushCommands();
}

void ScriptRuntime::beginProducePass() {
  if (topologyActive_) call(topologyBeginFn_, {});
}

void ScriptRuntime::endProducePass() {
  if (topologyActive_) call(topologyEndFn_, {});
}

void ScriptRuntime::moduleRemoved(ModuleId id) {
  if (topologyActive_ && !removingFromScript_) call(topologyRemovedFn_, {JSValueMakeNumber(ctx_, static_cast<double>(id))});
}

void ScriptRuntime::modulesCleared(ModuleId end) {
  if (topologyActive_) call(topologyClearedFn_, {JSValueMakeNumber(ctx_, static_cast<double>(end))});
}

void ScriptRuntime::removeModules(std::span<const ModuleId> ids) {
  bool outer = std::exchange(removingFromScript_, true);
  Finally restore{[&] { removingFromScript_ = outer; }};
  for (ModuleId id : ids) engine_.removeModule(id);
}

void ScriptRuntime::endEachRender(RenderAPI& api) {
  RenderAPI* previous = sink_;
  sink_ = &api;
  ++passDepth_;
  Finally restore{[&] { sink_ = previous, --passDepth_; }};
  call(endEachRenderFn_, {});
  flushCommands();
  releasePendingSlots();
}

}  // namespace deco
