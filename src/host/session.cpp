#include "host/session.h"

#include <JavaScriptCore/JavaScript.h>

#include <span>

#include "core/constants.h"
#include "env/brush_environment.h"
#include "env/geometry_file.h"
#include "host/handle_picker.h"
#include "host/undo_journal.h"
#include "render/command_list.h"
#include "script/runtime.h"

namespace deco {

// Destroyed in reverse: the journal (detached modules, undo data) before the runner (its
// runtime, then its engine).
struct Session::Model {
  ModelRunner runner;
  std::unique_ptr<UndoJournal> journal;

  // RenderAPI.command(kCommandNewGroup) is an undo point (none while the scriptal loads).
  explicit Model(const ModelOptions& options)
      : runner(options, [this](int command, double) {
          if (command == k::CommandNewGroup && journal) journal->point();
        }) {}
  Engine& engine() { return runner.engine(); }
  ScriptRuntime& runtime() { return runner.runtime(); }
  JSContextRef ctx() { return runtime().context(); }
  // Calls a prelude function (host.js) and delivers the render calls it made.
  JSValueRef call(const char* function, std::span<const JSValueRef> args = {}) {
    JSObjectRef f = JSValueToObject(ctx(), js::property(ctx(), JSContextGetGlobalObject(ctx()), function), nullptr);
    JSValueRef result = runtime().callMethod(f, nullptr, args);
    runtime().flushCommands();
    return result;
  }
  // The scriptal's global function `name`, if it defines one (nullopt otherwise).
  std::optional<JSValueRef> hook(const char* name, std::initializer_list<JSValueRef> args = {}) {
    std::vector<JSValueRef> all{js::makeString(ctx(), name)};
    all.insert(all.end(), args.begin(), args.end());
    JSValueRef result = call("__decoHostHook", all);
    JSValueRef absent = js::property(ctx(), JSContextGetGlobalObject(ctx()), "__decoHostAbsent");
    if (JSValueIsStrictEqual(ctx(), result, absent)) return std::nullopt;
    return result;
  }
  BrushEnvironment* brush() {
    for (size_t i = 0; i < engine().environmentCount(); ++i)
      if (auto* b = dynamic_cast<BrushEnvironment*>(&engine().environment(i))) return b;
    return nullptr;
  }
};

Session::Session(SessionOptions options) : options_(std::move(options)) {}
Session::~Session() = default;

Session::Model& Session::model() const {
  if (!model_) throw InputError("no scriptal is loaded");
  return *model_;
}

const std::filesystem::path& Session::scriptal() const { return model().runner.scriptal(); }

std::unique_ptr<Session::Model> Session::makeModel(const std::filesystem::path& scriptal, Presets presets) {
  auto m = std::make_unique<Model>(options_);
  m->runner.load(scriptal, presets);
  Model* raw = m.get();
  // Undo data: GetUndoData's value, kept alive (protected) while a step holds it, and the
  // length of the timeline (undo drops the frames a step made).
  struct UndoData {
    std::optional<js::Protected> script;
    size_t timeline = 0;
  };
  UndoJournal::Capture capture = [raw]() -> std::shared_ptr<const void> {
    auto undo = std::make_shared<UndoData>();
    undo->timeline = raw->runner.timelineSize();
    if (std::optional<JSValueRef> data = raw->hook("GetUndoData")) undo->script.emplace(raw->ctx(), *data);
    return undo;
  };
  UndoJournal::Restore restore = [raw](const std::shared_ptr<const void>& data) {
    const auto& undo = *static_cast<const UndoData*>(data.get());
    raw->runner.truncateTimeline(undo.timeline == 0 ? 0 : undo.timeline - 1);
    if (undo.script) raw->hook("SetUndoData", {undo.script->value()});
  };
  m->journal = std::make_unique<UndoJournal>(m->engine(), std::move(capture), std::move(restore));
  return m;
}

void Session::load(const std::filesystem::path& scriptal, Presets presets) {
  install(makeModel(scriptal, presets), false);  // throws: the current model stays
  loadPresets_ = std::move(presets);
}

void Session::install(std::unique_ptr<Model> next, bool keepRecording) {
  if (model_) deactivate();
  model_ = std::move(next);
  stroke_ = false;
  running_ = model_->engine().getParameter(k::RunSimulation) != 0;
  front_ = back_ = Scene{};
  if (!keepRecording) {
    menuChanges_.clear();
    redoSteps_.clear();
    recording_ = EventLog{options_.seed, {}};
    if (shapesEvent_) recording_.events.push_back(*shapesEvent_);
  }
  render();
}

void Session::reload() { load(model().runner.scriptal(), menuPresets(menus())); }
void Session::reset() { reload(); }

void Session::deactivate() {
  if (!model_) return;
  std::optional<JSValueRef> result = model_->hook("Deactivate");
  if (result && JSValueIsNumber(model_->ctx(), *result) && JSValueToNumber(model_->ctx(), *result, nullptr) == 1) render();
}

void Session::frame(bool step) {
  // Drawn into the back scene, which borrows the instance library, and swapped in only when
  // the pass succeeded: a failed step keeps the last good scene (and gets the library back,
  // with any definitions the failed pass added — they are only ever added).
  Model& m = model();
  back_.instances = std::move(front_.instances);
  try {
    m.runner.frame(back_, step, front_.frame);
  } catch (...) {
    front_.instances = std::move(back_.instances);
    throw;
  }
  std::swap(front_, back_);
  back_.instances.clear();
  ++frame_;
  dirty_ = false;
}

void Session::refresh() {
  if (dirty_) render();
}

void Session::render() {
  frame(false);
}

void Session::runStep(bool recorded) {
  try {
    frame(true);
  } catch (...) {
    running_ = stroke_ = false;  // no step runs on its own until the user acts again
    throw;
  }
  if (options_.afterStep && !rebuilding_) options_.afterStep(stepCount(), front_);  // every step, the idle ones too
  if (!recorded) return;
  if (recording_.events.empty()) recording_.events.push_back(InputEvent{});  // a "step" event
  ++recording_.events.back().steps;
}

size_t Session::timelineSize() const { return model_ ? model_->runner.timelineSize() : 0; }

void Session::visitTimelineFrame(size_t index, const std::function<void(const Scene&)>& visit) {
  model().runner.visitTimelineFrame(front_, index, visit);
}

bool Session::tick() {
  if (!model_ || !(running_ || stroke_) || model_->runner.idle()) return false;
  runStep();
  return true;
}

void Session::step() { runStep(); }

void Session::record(InputEvent event) {
  dirty_ = true;
  event.steps = 0;  // counted as they run
  recording_.events.push_back(std::move(event));
}

void Session::idleSteps() {
  if (model().engine().stepCount() != 0) return;
  for (uint64_t i = 0; i < kIdleSteps; ++i) runStep(false);
}

void Session::interaction() {
  Model& m = model();
  m.call("__decoHostInteraction");
  if (m.engine().getParameter(k::RunSimulation) != 0) running_ = true;
}

double Session::pickRadius() const {
  if (options_.handlePickRadius > 0) return options_.handlePickRadius;
  auto box = sceneBBox();
  if (!box) return 0.05;
  return 0.01 * std::max(box->max.x - box->min.x, box->max.y - box->min.y);
}

void Session::pointer(const GuiEvent& event, double t) {
  using Type = GuiEvent::Type;
  if (event.type != Type::PointerDown && event.type != Type::PointerMove && event.type != Type::PointerUp)
    throw std::invalid_argument("Session::pointer: not a pointer event");
  Model& m = model();
  InputEvent e;
  e.type = event.type == Type::PointerDown ? InputEvent::Type::PointerDown
           : event.type == Type::PointerMove ? InputEvent::Type::PointerMove
                                             : InputEvent::Type::PointerUp;
  e.t = t;
  e.position = event.position;
  e.pointer = event.pointer;
  e.pressure = event.pressure, e.tiltX = event.tiltX, e.tiltY = event.tiltY;
  e.shift = event.shift, e.ctrl = event.control, e.alt = event.alt, e.meta = event.meta;
  if (event.type == Type::PointerDown) idleSteps();
  record(e);
  if (event.type == Type::PointerDown) {
    undoPoint();
    stroke_ = true;
    if (BrushEnvironment* brush = m.brush()) {
      auto picked = pickHandle(front_, {event.position.x, event.position.y}, pickRadius());
      brush->setHandle(picked ? std::optional<double>(picked->id()) : std::nullopt);
    }
    m.engine().sendEvent(event);
    std::vector<ExposedGeometryEntry> entries = exposedGeometry(m.runtime());
    if (!entries.empty() && entries[0].isCallback) {
      CommandList path;  // the path being started: its first point
      Recorder(path).line(event.position, event.position);
      handExposedShape(m.runtime(), 0, &path, "pointerdown");
    }
    interaction();
  } else {
    m.engine().sendEvent(event);
    if (event.type == Type::PointerUp) stroke_ = false;
  }
}

void Session::key(const GuiEvent& event, double t) {
  Model& m = model();
  if (event.type != GuiEvent::Type::KeyDown && event.type != GuiEvent::Type::KeyUp)
    throw std::invalid_argument("Session::key: not a key event");
  if (event.type == GuiEvent::Type::KeyDown) {
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.t = t;
    e.key = utf8(static_cast<uint32_t>(event.key));
    e.shift = event.shift, e.ctrl = event.control, e.alt = event.alt, e.meta = event.meta;
    record(e);
  }
  m.engine().sendEvent(event);
}

void Session::setShapes(ShapeSet shapes, InputEvent event) {
  model();
  shapes_ = std::move(shapes);
  event.type = InputEvent::Type::Shapes;
  event.steps = 0;
  shapesEvent_ = event;
  record(std::move(event));
}

void Session::loadShapes(const std::filesystem::path& svg, double t) {
  InputEvent e;
  e.t = t;
  e.file = svg.string();
  setShapes(ShapeSet::load(svg), std::move(e));
}

void Session::loadShapesSvg(const std::string& svgText, double t) {
  InputEvent e;
  e.t = t;
  e.svg = svgText;
  setShapes(ShapeSet::fromCalls(svgTextGeometry(svgText, "shapes")), std::move(e));
}

void Session::clickInto(Vector3 p, double t) {
  Model& m = model();
  InputEvent e;
  e.type = InputEvent::Type::Click;
  e.t = t;
  e.position = p;
  idleSteps();
  record(e);
  undoPoint();
  // The click presses the button at the point (the callback reads it from the Brush) and lets
  // it up when the initial object has run, also when the scriptal failed.
  GuiEvent press;
  press.type = GuiEvent::Type::PointerDown;
  press.position = p;
  m.engine().sendEvent(press);
  auto release = [&] {
    press.type = GuiEvent::Type::PointerUp;
    m.engine().sendEvent(press);
  };
  try {
    std::optional<CommandList> shape = shapes_.shapeAt({p.x, p.y});
    handExposedShape(m.runtime(), 0, shape ? &*shape : nullptr, "click");
    interaction();
  } catch (...) {
    release();
    throw;
  }
  release();
}

void Session::symbol(size_t index, std::optional<CommandList> shape, Color color, InputEvent event) {
  Model& m = model();
  event.type = InputEvent::Type::Symbol;
  event.index = index;
  event.color = color;
  record(std::move(event));
  undoPoint();
  replaceExposedSymbol(m.runtime(), index, shape ? &*shape : nullptr, color, "symbol");
  render();
}

void Session::replaceSymbol(size_t index, const std::optional<std::filesystem::path>& svg, Color color, double t) {
  InputEvent e;
  e.t = t;
  if (svg) e.file = svg->string();
  symbol(index, svg ? std::optional(loadGeometryFile(*svg)) : std::nullopt, color, std::move(e));
}

void Session::replaceSymbolSvg(size_t index, const std::string& svgText, Color color, double t) {
  InputEvent e;
  e.t = t;
  e.svg = svgText;
  symbol(index, svgTextGeometry(svgText, "symbol"), color, std::move(e));
}

void Session::enableSymbol(size_t index, bool enabled, double t) {
  Model& m = model();
  InputEvent e;
  e.type = InputEvent::Type::Enable;
  e.t = t;
  e.index = index;
  e.enabled = enabled;
  record(e);
  undoPoint();
  enableExposedSymbol(m.runtime(), index, enabled, "enable");
  render();
}

std::vector<MenuPanel> Session::menus() const { return model().runtime().menus(); }

void Session::setMenuValue(const std::string& owner, const std::string& name, const Variant& value, double t,
                           bool continues) {
  Model& m = model();
  std::vector<MenuPanel> panels = m.runtime().menus();
  bool rerun = false;
  for (const MenuPanel& panel : panels)
    if (panel.owner == owner && panel.kind == MenuPanel::Kind::ModelParameters) rerun = true;
  // Continues only the change of the same item that is the last input (else it is a change).
  const InputEvent* last = recording_.events.empty() ? nullptr : &recording_.events.back();
  continues = continues && !menuChanges_.empty() && last && last->type == InputEvent::Type::Menu &&
              last->owner == owner && last->name == name;
  if (!continues) undoPoint();
  MenuChange change{m.journal->steps(), recording_.events.size()};
  m.runtime().setMenuValue(owner, name, value);  // throws MenuError before any change
  InputEvent e;
  e.type = InputEvent::Type::Menu;
  e.t = t;
  e.owner = owner, e.name = name, e.value = value;
  e.continues = continues;
  record(e);
  if (rerun) {
    install(makeModel(m.runner.scriptal(), menuPresets(m.runtime().menus())), true);
    change.journalSteps = 0;
  }
  if (!continues) menuChanges_.push_back(change);
}

void Session::undoPoint() {
  model().journal->point();
  redoSteps_.clear();
}

bool Session::undo() {
  Model& m = model();
  if (menuChanges_.empty() || m.journal->steps() > menuChanges_.back().journalSteps + 1) {
    bool moved = moveInHistory(InputEvent::Type::Undo, &UndoJournal::undo);
    if (moved) redoSteps_.push_back(std::nullopt);
    return moved;
  }
  size_t undoAt = recording_.events.size();
  std::vector<std::optional<size_t>> redo = redoSteps_;
  rebuild(menuChanges_.back().event);
  redo.push_back(undoAt);
  redoSteps_ = std::move(redo);
  InputEvent e;
  e.type = InputEvent::Type::Undo;
  record(e);
  return true;
}

bool Session::redo() {
  if (redoSteps_.empty() || !redoSteps_.back()) {
    bool moved = moveInHistory(InputEvent::Type::Redo, &UndoJournal::redo);
    if (moved && !redoSteps_.empty()) redoSteps_.pop_back();
    return moved;
  }
  size_t undoAt = *redoSteps_.back();
  redoSteps_.pop_back();
  std::vector<std::optional<size_t>> redo = redoSteps_;
  rebuild(undoAt);
  redoSteps_ = std::move(redo);
  InputEvent e;
  e.type = InputEvent::Type::Redo;
  record(e);
  return true;
}

void Session::rebuild(size_t events) {
  EventLog recording = recording_;
  std::filesystem::path scriptal = model().runner.scriptal();
  bool running = running_, outer = rebuilding_;  // a replayed undo rebuilds within a rebuild
  shapes_ = ShapeSet{};
  shapesEvent_.reset();  // the recording's own shapes events bring the shapes back
  rebuilding_ = true;
  try {
    install(makeModel(scriptal, loadPresets_), false);
    for (size_t i = 0; i < events; ++i) apply(recording.events[i], eventsFolder_);
    refresh();
  } catch (...) {
    rebuilding_ = outer;
    throw;
  }
  rebuilding_ = outer;
  recording_ = std::move(recording);
  running_ = running;
}

bool Session::moveInHistory(InputEvent::Type type, bool (UndoJournal::*move)()) {
  Model& m = model();
  InputEvent e;
  e.type = type;
  record(e);
  if (!((*m.journal).*move)()) return false;
  render();
  return true;
}

bool Session::canUndo() const { return model_ && (model_->journal->canUndo() || !menuChanges_.empty()); }
bool Session::canRedo() const {
  return model_ && ((!redoSteps_.empty() && redoSteps_.back()) || model_->journal->canRedo());
}

bool Session::idle() const { return !model_ || model_->runner.idle(); }
uint64_t Session::stepCount() const { return model_ ? model_->engine().stepCount() : 0; }
size_t Session::moduleCount() const { return model_ ? model_->engine().moduleCount() : 0; }
std::optional<SceneBBox> Session::sceneBBox() const {
  return model_ ? model_->engine().sceneBBox() : std::nullopt;
}

bool Session::yDown() const {
  std::optional<bool> declared = model_ ? model_->engine().sceneYDown() : std::nullopt;
  return declared.value_or(options_.yDown);
}

ScriptRuntime& Session::runtime() const { return model().runtime(); }
Engine& Session::engine() const { return model().engine(); }

std::vector<ExposedGeometryEntry> Session::exposed() const { return exposedGeometry(model().runtime()); }

Session::InputNeed Session::inputNeed() const {
  Model& m = model();
  std::vector<ExposedGeometryEntry> entries = exposedGeometry(m.runtime());
  bool initial = m.runtime().hasInitialObject();
  bool callback = !entries.empty() && entries.front().isCallback;
  // A tool with a Brush takes strokes, unless its first exposed geometry is a shape to click
  // into (a callback with neither default art nor a checkbox: Vine Fill, Grid Fill).
  bool shapeFirst = callback && !entries.front().symbol && !entries.front().optional;
  if (m.brush() && !(initial && shapeFirst)) return InputNeed::Stroke;
  if (callback) return initial ? InputNeed::Click : InputNeed::Boundary;
  return initial ? InputNeed::Stroke : InputNeed::None;
}

void Session::apply(const InputEvent& event, const std::filesystem::path& folder) {
  using T = InputEvent::Type;
  eventsFolder_ = folder;
  auto gui = [&](GuiEvent::Type type) {
    GuiEvent g;
    g.type = type;
    g.position = event.position;
    g.pointer = event.pointer;
    g.pressure = event.pressure, g.tiltX = event.tiltX, g.tiltY = event.tiltY;
    g.shift = event.shift, g.control = event.ctrl, g.alt = event.alt, g.meta = event.meta;
    return g;
  };
  // A file an event names is read from the events file's folder, never outside it (an events
  // file is input from anywhere, like a scriptal): `../` and links out of the folder are refused.
  auto eventFile = [&]() {
    FilePolicy inFolder;
    inFolder.allowReadingFolder(folder.empty() ? std::filesystem::path(".") : folder);
    std::filesystem::path file = folder / *event.file;
    inFolder.checkRead(file, "the events file's \"file\"");
    return file;
  };
  switch (event.type) {
    case T::PointerDown: pointer(gui(GuiEvent::Type::PointerDown), event.t); break;
    case T::PointerMove: pointer(gui(GuiEvent::Type::PointerMove), event.t); break;
    case T::PointerUp: pointer(gui(GuiEvent::Type::PointerUp), event.t); break;
    case T::Click: clickInto(event.position, event.t); break;
    case T::Undo: undo(); break;
    case T::Redo: redo(); break;
    case T::Key: {
      GuiEvent g = gui(GuiEvent::Type::KeyDown);
      g.key = static_cast<int>(*singleCharacter(event.key));
      key(g, event.t);
      g.type = GuiEvent::Type::KeyUp;
      key(g, event.t);
      break;
    }
    case T::Symbol:
      if (event.svg) replaceSymbolSvg(event.index, *event.svg, event.color, event.t);
      else replaceSymbol(event.index, event.file ? std::optional(eventFile()) : std::nullopt, event.color, event.t);
      break;
    case T::Shapes:
      if (event.svg) loadShapesSvg(*event.svg, event.t);
      else loadShapes(eventFile(), event.t);
      break;
    case T::Enable: enableSymbol(event.index, event.enabled, event.t); break;
    case T::Menu: setMenuValue(event.owner, event.name, event.value, event.t, event.continues); break;
    case T::Step:
      record(event);
      break;
  }
  for (uint64_t i = 0; i < event.steps; ++i) step();
}

void Session::replay(const EventLog& log, const std::filesystem::path& folder) {
  for (size_t i = 0; i < log.events.size(); ++i) {
    // Errors of the host's own checks name the event; a scriptal's keep its file:line:col.
    try {
      apply(log.events[i], folder);
    } catch (const MenuError& e) {
      throw EventFileError("event " + std::to_string(i) + " (menu): " + e.what());
    } catch (const GeometryFileError& e) {
      throw EventFileError("event " + std::to_string(i) + " (" + eventTypeName(log.events[i].type) + "): " + e.what());
    }
  }
  refresh();
}

}  // namespace deco
