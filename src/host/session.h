// Session: one model being edited — the plug-in layer of paper Sections 4.3 and 8, shared by
// `deco run --events` and the studio. It sits on a ModelRunner (host/model_runner.h: the
// Engine and its ScriptRuntime) and adds the undo journal (host/undo_journal.h) and the
// recording of its input (host/event_file.h). One thread at a time uses a Session.
//
// The interaction model of the shipped tools (docs/scriptal-api.md "Host semantics the shipped
// tools rely on"):
// - Before the first interaction (PointerDown or click) of a loaded model, kIdleSteps
//   simulation steps run with the button up, unless steps have run already: the tools set their
//   state up in produce while !buttondown. They are the host's, not input: not recorded (a
//   replay runs them by the same rule).
// - Input is in scene units. PointerDown starts an interaction: an undo point, the pick of a
//   handle under the pointer (host/handle_picker.h: the Brush reports it as `handle` until
//   PointerUp), the event to every environment that takes events (the built-in Brush among
//   them), exposed geometry 0's callback (when it is a callback) with the path being started —
//   a Geometry of its first point —, then the initial object's produce (Engine.setInitialObject).
//   PointerMove and PointerUp go to the environments; PointerUp ends the stroke. Keys go to the
//   environments.
// - A click into a shape (clickInto, shapes from loadShapes) is an interaction: an undo point,
//   a PointerDown at the point to the environments (the Brush: mousepos, buttondown, read by the
//   callback), the shape containing the point (null when none) to exposed geometry 0's
//   callback, the initial object's produce, then a PointerUp at the point.
// - kRunSimulation auto-starts: after the load and after each interaction, a scriptal that set
//   it is running. tick() runs one simulation step while running or while a stroke is in
//   progress, when some module still wants its produce; step() runs one regardless.
// - RenderAPI.command(kCommandNewGroup) is an undo point where it is sent; kModuleDontUndo
//   modules are never undone. GetUndoData() is stored at each undo point and handed back to
//   SetUndoData(data) on undo and redo (the value is kept as it is, not copied: GetUndoData
//   should return a fresh value). Deactivate() is called on the model being replaced by load()
//   and by deactivate(); its return of 1 asks for a redraw (a render pass).
// - Failure is contained: load() throws and keeps the previous model, scene and undo history;
//   a step that throws (a runaway stopped by the time budget, a scriptal error) pauses the
//   session (and ends the stroke) and throws, keeping the last good scene and the undo
//   history; the scriptal's state is what the failed step left, and the recording does not
//   count the failed step.
// - reset() and reload() run the scriptal from scratch (re-read from disk) with the menus'
//   values kept; undo history and recording start anew (reset is not an undo point). The
//   shapes to click into stay, across load() too (a new recording starts with them).
// - The recording holds every input with the steps that ran after it; replay() of a recording
//   on a freshly loaded scriptal with the same seed gives the same scene, byte for byte.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/gui_event.h"
#include "core/log_level.h"
#include "core/variant.h"
#include "core/watchdog.h"
#include "engine/menu.h"
#include "host/event_file.h"
#include "host/model_runner.h"
#include "host/shape_picker.h"
#include "host/undo_journal.h"
#include "render/scene.h"
#include "script/exposed_geometry.h"

namespace deco {

class ScriptRuntime;

// The model's options (the seed, the step budget, the limits, the log, the file policy) and
// the session's own.
struct SessionOptions : ModelOptions {
  // The y direction of the host mode, for output, when the scriptal does not declare one
  // (kSceneYDown): the paper's scriptals are y up (the default); a document-style host (Flash
  // stage, pattern fill) is y down.
  bool yDown = false;
  // The pick radius of handles, in scene units; 0: 1% of the scene window's larger side (0.05
  // without a window).
  double handlePickRadius = 0;
  // Called after each simulation step with its scene (deco run --events --frames).
  std::function<void(uint64_t step, const Scene& scene)> afterStep;
};

class Session {
 public:
  // The steps with the button up before the first interaction (see the top).
  static constexpr uint64_t kIdleSteps = 1;

  explicit Session(SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Loads a scriptal (throws ScriptError / EngineError / InputError / MenuError and keeps the
  // previous model when it fails). `presets` ("name" or "owner.name" = text, as --set) are
  // applied by the one preset rule (host/presets.h). reload() re-reads the same file with the
  // menus' current values as presets.
  using Presets = deco::Presets;
  void load(const std::filesystem::path& scriptal, Presets presets = {});
  void reload();
  bool loaded() const { return model_ != nullptr; }
  const std::filesystem::path& scriptal() const;

  // Input (see the top). `t` is the time in ms, kept in the recording.
  void pointer(const GuiEvent& event, double t = 0);
  void key(const GuiEvent& event, double t = 0);
  // The shapes later clicks click into (host/shape_picker.h), from a file or SVG text; each is
  // recorded (a "shapes" event).
  void loadShapes(const std::filesystem::path& svg, double t = 0);
  void loadShapesSvg(const std::string& svgText, double t = 0);
  void clickInto(Vector3 p, double t = 0);
  // Exposed symbol `index` replaced by an SVG file's geometry (nullopt: back to the default,
  // recoloured with `color`): callbackName(newGeometry, changeType, newColor); and the enable
  // callback of an optional one. Each is an undo point.
  void replaceSymbol(size_t index, const std::optional<std::filesystem::path>& svg, Color color, double t = 0);
  void replaceSymbolSvg(size_t index, const std::string& svgText, Color color, double t = 0);
  void enableSymbol(size_t index, bool enabled, double t = 0);
  // Menus (engine/menu.h): the panels, and one value change — an undo point; the value is
  // checked (MenuError) and the owner's variableUpdated(name) runs (ScriptRuntime::
  // setMenuValue). A decoMenu panel (MenuPanel::Kind::ModelParameters) is read once by the
  // scriptal's run(): its change runs the scriptal again from scratch with every panel's
  // values preset, keeping the recording. Undo of a change gives the model from before it —
  // the modules its variableUpdated removed, every item's value — by running the scriptal
  // again and replaying the recording up to the change (a stroke after it is undone first, as
  // any); redo of that undo replays up to the undo.
  std::vector<MenuPanel> menus() const;
  // `continues`: the value continues the change of the same item just before it (a slider being
  // dragged): no undo point of its own, the drag is one undo step.
  void setMenuValue(const std::string& owner, const std::string& name, const Variant& value, double t = 0,
                    bool continues = false);
  // Calls the scriptal's Deactivate() (the tool is switched off).
  void deactivate();

  // Run control.
  void play() { running_ = true; }
  void pause() { running_ = false; }
  bool running() const { return running_; }
  bool strokeInProgress() const { return stroke_; }
  bool tick();
  void step();
  void reset();
  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;

  // Applies one recorded event (its steps included); `folder` resolves symbol files.
  void apply(const InputEvent& event, const std::filesystem::path& folder);
  // Replays a recording on the loaded model (the seed is the session's: load with the log's).
  void replay(const EventLog& log, const std::filesystem::path& folder);

  // Input changes the model without drawing it; the next step draws it, and refresh() draws
  // it now if anything changed since the last frame (replay() ends with it; a host calls it
  // before exporting the scene, so that an export and a replay give the same bytes).
  void refresh();
  // Output: the last rendered frame and a counter that increases with each render.
  const Scene& scene() const { return front_; }
  uint64_t frameNumber() const { return frame_; }
  // The timeline frames (kCommandNextFrame, host/model_runner.h: 0 when the scriptal made none);
  // frame `index` shown to `visit` as the scene with that frame. Undo drops the frames the undone
  // step made (redo does not bring them back).
  size_t timelineSize() const;
  void visitTimelineFrame(size_t index, const std::function<void(const Scene&)>& visit);
  uint64_t stepCount() const;
  bool idle() const;  // no module asks to be called again: a step would change nothing
  size_t moduleCount() const;
  std::optional<SceneBBox> sceneBBox() const;
  // The scene's y direction: the scriptal's kSceneYDown when it declared one, else options().yDown.
  bool yDown() const;
  const SessionOptions& options() const { return options_; }
  std::vector<ExposedGeometryEntry> exposed() const;
  // What the loaded model waits for before it draws on its own (a host's first-run hint):
  // nothing (it grows by itself), strokes (a Brush or an initial object: a brush tool), a click
  // into a shape (the first exposed geometry is a callback and an initial object starts the
  // fill, as click-to-fill.js; with a Brush only when that callback has neither default art nor
  // a checkbox, as tools/vine-fill.js: a brush's symbols are not shapes to click), or a boundary (a callback without an initial object: the shape
  // handed to it is filled, as flower-fill.js).
  enum class InputNeed { None, Stroke, Click, Boundary };
  InputNeed inputNeed() const;
  const EventLog& recording() const { return recording_; }
  // The loaded model's runtime and engine (for hosts that evaluate code in it, and tests).
  ScriptRuntime& runtime() const;
  Engine& engine() const;

 private:
  struct Model;
  Model& model() const;
  std::unique_ptr<Model> makeModel(const std::filesystem::path& scriptal, Presets presets);
  // The new model in place of the old one (Deactivate()d); the recording starts anew unless kept.
  void install(std::unique_ptr<Model> next, bool keepRecording);
  void record(InputEvent event);
  void undoPoint();  // the journal's, and the redo steps go
  void idleSteps();    // kIdleSteps before the first interaction, when no step has run
  void interaction();  // the initial object's produce, then the kRunSimulation auto-start
  void setShapes(ShapeSet shapes, InputEvent event);
  void symbol(size_t index, std::optional<CommandList> shape, Color color, InputEvent event);
  void runStep(bool recorded = true);
  void render();  // a render pass without a step (after undo, redo, a redraw)
  // Undo or redo (`move`), recorded as `type`; false when there was nothing to move to.
  bool moveInHistory(InputEvent::Type type, bool (UndoJournal::*move)());
  // The model as it was after the first `events` events of the recording: the scriptal loaded
  // again with the presets it was loaded with, those events replayed; the recording itself and
  // the run state stay.
  void rebuild(size_t events);
  void frame(bool step);  // a step (else a render pass) into the back scene, swapped in when it succeeded
  double pickRadius() const;

  SessionOptions options_;
  std::unique_ptr<Model> model_;
  Scene front_, back_;
  uint64_t frame_ = 0;
  bool running_ = false, stroke_ = false;
  bool dirty_ = false;  // input since the last frame
  ShapeSet shapes_;
  std::optional<InputEvent> shapesEvent_;  // how shapes_ came: a new recording starts with it
  EventLog recording_;
  Presets loadPresets_;  // what the recording starts from
  // Menu changes, newest last: the undo steps the journal held just after the change's undo
  // point, and the change's place in the recording. Undo goes back over the newest one by
  // rebuild() once the journal is back at it (its modules and removals are not the journal's).
  struct MenuChange {
    size_t journalSteps = 0;
    size_t event = 0;
  };
  std::vector<MenuChange> menuChanges_;
  // What each redo takes back, newest last: a journal step (nullopt) or a rebuilt undo (the
  // recording's length before that undo). Input that is an undo point clears it.
  std::vector<std::optional<size_t>> redoSteps_;
  bool rebuilding_ = false;  // no afterStep while a rebuild replays
  std::filesystem::path eventsFolder_;  // apply()'s last folder: a rebuild reads its files there
};

}  // namespace deco
