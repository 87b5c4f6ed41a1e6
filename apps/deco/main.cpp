// deco: the command-line host (the headless plug-in layer). `deco run` loads a scriptal, runs
// the simulation (or replays recorded input, --events) and writes SVG, PNG, PDF or OBJ; `deco
// fill` fills an area with a pattern image placed by a scriptal (fill_command.h); `deco check`
// only parses, rewrites and loads it; `deco studio` serves the interactive page (src/studio/,
// docs/studio-protocol.md).
// Exit codes: 0 ok, 1 scriptal error, 2 usage or I/O error.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.h"
#include "core/option_range.h"
#include "core/shortest_number.h"
#include "core/subcommand_on_use.h"
#include "fill_command.h"
#include "run_manifest.h"
#include "host/animation.h"
#include "host/model_runner.h"
#include "host/session.h"
#include "render/bounds.h"
#include "render/cairo_target.h"
#include "render/camera.h"
#include "render/export.h"
#include "render/scene.h"
#include "render/scene3d.h"
#include "render/view.h"
#include "script/exposed_geometry.h"
#include "script/runtime.h"
#include "script/script_error.h"
#include "scriptal_access.h"
#include "studio/library_roots.h"
#include "studio/studio_command.h"
#include "studio/studio_session.h"

namespace {

using namespace deco;
using Clock = std::chrono::steady_clock;

constexpr int kExitScriptal = 1;
constexpr int kExitUsage = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string scriptal;
  std::string output;
  std::optional<uint64_t> steps;
  uint64_t maxSteps = 10000;
  size_t maxModules = 10'000'000;
  double stepTimeout = 20;
  uint32_t seed = 1;
  std::string size;
  std::vector<std::string> sets;
  std::string frames;
  std::string background;
  std::string view;
  std::string window;
  std::string boundary;
  std::string events;
  std::string manifest;
  double fps = kDefaultFps;
  bool seedGiven = false, fpsGiven = false;
  double margin = 0;
  bool yDown = false, yUp = false;
  bool quiet = false;
  bool strict = false;
  bool normals = false;
  bool handles = false;
  ScriptalAccess access;
  size_t maxMemory = 0;  // --max-memory, bytes; 0: the default
};


std::optional<Color> parseBackground(const std::string& text) {
  if (text.empty() || text == "none" || text == "transparent") return std::nullopt;
  if (text == "white") return Color{1, 1, 1, 1};
  if (text == "black") return Color{0, 0, 0, 1};
  std::optional<Color> c = parseHexColor(text);
  if (!c) throw UsageError("--background " + text + ": expected none, white, black or #rrggbb");
  return c;
}

// --window X0,Y0,X1,Y1: the part of a 2D scene the outputs show, in scene units.
Bounds2 parseWindow(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    double x = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(x)) break;
    v.push_back(x);
  }
  if (v.size() != 4 || in || v[0] >= v[2] || v[1] >= v[3])
    throw UsageError("--window " + text + ": expected X0,Y0,X1,Y1 in scene units with X0 < X1 and Y0 < Y1");
  Bounds2 window;
  window.add({v[0], v[1]});
  window.add({v[2], v[3]});
  return window;
}

// "frames/f%04d.png" → "frames/f0007.png" for step 7.
std::string framePath(const std::string& pattern, uint64_t step) {
  std::vector<char> buffer(pattern.size() + 32);
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), static_cast<unsigned long long>(step));
  return buffer.data();
}

void checkFramePattern(const std::string& pattern) {
  static const std::regex form(R"([^%]*%0?\d*(llu|d)[^%]*)");
  if (!std::regex_match(pattern, form))
    throw UsageError("--frames " + pattern + ": expected one %d (e.g. frames/f%04d.png)");
  exportFormatOf(pattern);
}

// Fails before the run, not after it, when an output file's folder does not exist.
void requireFolder(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    throw UsageError(path + ": cannot write: the folder " + folder.string() + " does not exist");
}

// --size and --margin are checked before the run, as the target writing `path` will check them
// (render/view.h, PNG and PDF: render/cairo_target.h), not after the simulation ran. A side
// --size leaves 0 is derived from the scene, known only then.
void checkOutputSize(const OutputOptions& out, const std::string& path) {
  ExportFormat format = isAnimationPath(path) ? ExportFormat::Png : exportFormatOf(path);  // frames are drawn as PNGs
  if (format == ExportFormat::Obj) return;
  View view = View::fit(DisplayList(Scene{}), out);
  if ((format == ExportFormat::Png || format == ExportFormat::Pdf) && out.width > 0 && out.height > 0)
    checkCairoSize(view.width(), view.height());
}

// The run's frames, for --frames (an image each) and an animation output (-o .webm, .mp4, .gif:
// host/animation.h): a frame per simulation step while the scriptal has made no timeline frame
// (kCommandNextFrame, host/model_runner.h); when it has made some, at the end, the timeline
// frames (images numbered from 1) in their place, and the step images past its last frame go.
class RunFrames {
 public:
  using Visit = std::function<void(size_t index, const std::function<void(const Scene&)>& write)>;
  RunFrames(std::string pattern, bool normals, bool animated)
      : pattern_(std::move(pattern)), normals_(normals), animated_(animated) {}

  void step(uint64_t step, const Scene& scene, size_t timeline, const OutputOptions& out) {
    if (timeline > 0) return;
    if (animated_) animation_.add(scene);
    if (pattern_.empty()) return;
    writeScene(scene, framePath(pattern_, step), {out, normals_});
    written_ = step;
  }
  // The images written, in order (for --manifest).
  std::vector<std::string> files() const {
    std::vector<std::string> paths;
    for (uint64_t k = 1; !pattern_.empty() && k <= (timeline_ > 0 ? timeline_ : written_); ++k) paths.push_back(framePath(pattern_, k));
    return paths;
  }
  void finish(size_t timeline, const Visit& visit, const OutputOptions& out) {
    timeline_ = timeline;
    if (timeline == 0) return;
    if (animated_) animation_ = Animation();
    for (size_t i = 0; i < timeline; ++i)
      visit(i, [&](const Scene& frame) {
        if (animated_) animation_.add(frame);
        if (!pattern_.empty()) writeScene(frame, framePath(pattern_, i + 1), {out, normals_});
      });
    if (pattern_.empty()) return;
    for (uint64_t k = timeline + 1; k <= written_; ++k) std::filesystem::remove(framePath(pattern_, k));
  }
  const Animation& animation() const { return animation_; }

 private:
  std::string pattern_;
  bool normals_, animated_;
  uint64_t written_ = 0;  // the step images 1…written_ exist
  size_t timeline_ = 0;   // …unless the timeline frames 1…timeline_ replaced them
  Animation animation_;
};

// An output that would hold nothing is refused (no file, exit 2) when the user can fix why: a
// scriptal that waits for input (an initial object: a Flash tool) run without --events, or a
// mesh format (.obj, .gltf, .glb: surfaces) for a scene without polygons or meshes. `shown` is
// what the output holds: the last scene, or an animation's frames. Only then is it looked
// through (a pass over each scene).
void checkSomethingDrawn(const std::vector<const Scene*>& shown, const std::string& output, const OutputOptions& out,
                         bool waitsForInput) {
  ExportFormat format = isAnimationPath(output) ? ExportFormat::Png : exportFormatOf(output);
  bool mesh = format == ExportFormat::Obj || format == ExportFormat::Gltf || format == ExportFormat::Glb;
  if (!waitsForInput && !mesh) return;
  bool surfaces = false, drawn = false;
  for (const Scene* scene : shown) {
    DisplayList list(*scene);
    surfaces = surfaces || !collectScene3D(list, {.handles = out.handles}).triangles.empty();
    drawn = surfaces || drawn || !geometryBounds(list, {.handles = out.handles}).empty();
  }
  if (waitsForInput && !drawn)
    throw UsageError(output + ": nothing was drawn, so no file was written: the scriptal waits for input (it sets an "
                     "initial object, as a Flash Deco tool does); give --events FILE.json with recorded strokes or "
                     "clicks (see \"Events files\" in the README; the studio records them)");
  if (mesh && !surfaces)
    throw UsageError(output + ": nothing to write, so no file was written: ." + std::string(extensionOf(format)) +
                     " holds polygons and meshes, and the scriptal drew none (only lines and outlines, or nothing: "
                     "write .svg, .png or .pdf)");
}

// -o FILE: the last frame in a scene format, or every frame as an animation; refused when it
// would hold nothing, as above.
void writeOutput(const Scene& last, const RunFrames& frames, const std::string& output, const OutputOptions& out,
                 const ObjOptions& obj, double fps, bool waitsForInput) {
  bool animated = isAnimationPath(output);
  std::vector<const Scene*> shown;
  if (animated)
    for (const Scene& frame : frames.animation().frames()) shown.push_back(&frame);
  else
    shown.push_back(&last);
  checkSomethingDrawn(shown, output, out, waitsForInput);
  if (animated) return frames.animation().write(output, {out, fps});
  writeScene(last, output, {out, obj.normals});
}

// The progress line on stderr, shown once a run takes longer than a second.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(Clock::now()), last_(start_), tty_(isatty(2)) {}
  void update(uint64_t step, size_t modules) {
    if (quiet_) return;
    auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(tty_ ? 200 : 1000)) return;
    last_ = now;
    shown_ = true;
    double seconds = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "%sstep %llu, %zu modules, %.1f s%s", tty_ ? "\r" : "",
                 static_cast<unsigned long long>(step), modules, seconds, tty_ ? "   " : "\n");
  }
  // Ends the progress line (before other output, and at the end); the next update starts a new one.
  void finish() {
    if (shown_ && tty_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  bool quiet_;
  Clock::time_point start_, last_;
  bool tty_;
  bool shown_ = false;
};

// The output's y direction: --y-down or --y-up when given, else the scriptal's kSceneYDown, else
// up (the paper's figures).
bool outputYUp(const RunOptions& o, std::optional<bool> declaredYDown) {
  if (o.yDown) return false;
  if (o.yUp) return true;
  return !declaredYDown.value_or(false);
}


// --events: replays an events file through a Session (src/host/session.h) and writes the final
// scene; --boundary holds the shapes its click events click into.
void replayEvents(const RunOptions& o, OutputOptions out, const ObjOptions& obj, const std::string& output,
                  Watchdog& watchdog, RunManifest* manifest) {
  if (o.steps) throw UsageError("--events cannot be combined with --steps");
  EventLog log = readEventFile(o.events, o.maxSteps);
  SessionOptions options{modelOptions(o.seedGiven ? o.seed : log.seed, o.stepTimeout, o.quiet, o.strict, watchdog, o.access,
                                       o.access.filePolicy(o.scriptal, {o.boundary, o.events}))};
  options.maxModules = o.maxModules;
  options.stage = out;
  options.yDown = o.yDown;
  RunFrames frames(o.frames, obj.normals, isAnimationPath(output));
  Session* running = nullptr;
  options.afterStep = [&](uint64_t step, const Scene& scene) {
    out.yUp = outputYUp(o, running->engine().sceneYDown());
    frames.step(step, scene, running->timelineSize(), out);
  };
  Session session(options);
  running = &session;
  session.load(o.scriptal, parseSets(o.sets));
  if (!o.boundary.empty()) session.loadShapes(o.boundary);
  session.replay(log, std::filesystem::path(o.events).parent_path());
  out.yUp = outputYUp(o, session.engine().sceneYDown());
  frames.finish(session.timelineSize(), [&](size_t i, const auto& write) { session.visitTimelineFrame(i, write); }, out);
  writeOutput(session.scene(), frames, output, out, obj, o.fps, false);
  if (!manifest) return;
  for (const std::string& file : frames.files()) manifest->addOutput(file);
  manifest->addOutput(output);
}

// Runs the scriptal and writes its output (and --manifest: started here, finished on success,
// or by main with the exit status of a failure); errors are thrown. On success it ends the
// process with exit code 0.
[[noreturn]] void run(const RunOptions& o, std::optional<RunManifest>& manifest) {
  OutputOptions out;
  if (!o.size.empty()) std::tie(out.width, out.height) = parseSize(o.size);
  out.background = parseBackground(o.background);
  out.margin = o.margin;
  out.handles = o.handles;
  if (!o.view.empty()) out.view = parseViewAngles(o.view);
  if (!o.window.empty()) out.window = parseWindow(o.window);
  if (o.yDown && o.yUp) throw UsageError("--y-down and --y-up contradict each other");
  ObjOptions obj;
  obj.normals = o.normals;
  std::string output = o.output.empty() ? std::filesystem::path(o.scriptal).stem().string() + ".svg" : o.output;
  checkOutputSize(out, output);
  requireFolder(output);
  if (isAnimationPath(output))
    requireEncoder();
  else if (o.fpsGiven)
    throw UsageError("--fps is for an animation output (-o FILE.webm, .mp4 or .gif), not " + output);
  if (!o.frames.empty()) {
    checkFramePattern(o.frames);
    checkOutputSize(out, o.frames);
    requireFolder(o.frames);
  }
  if (!o.manifest.empty()) {
    requireFolder(o.manifest);
    std::error_code ec;
    if (std::filesystem::is_directory(o.manifest, ec)) throw UsageError("--manifest " + o.manifest + ": is a folder, not a file");
    manifest.emplace(o.manifest, RunRecord{o.scriptal, o.seed, o.sets, o.events});
  }
  std::unique_ptr<Watchdog> watchdog = startWatchdog(o.scriptal, o.maxMemory);

  if (!o.events.empty()) {
    replayEvents(o, out, obj, output, *watchdog, manifest ? &*manifest : nullptr);
    if (manifest) manifest->finish(0);
    std::fflush(nullptr);
    std::_Exit(0);
  }

  Progress progress(o.quiet);
  ModelOptions options = modelOptions(o.seed, o.stepTimeout, o.quiet, o.strict, *watchdog, o.access,
                                      o.access.filePolicy(o.scriptal, {o.boundary}));
  options.maxModules = o.maxModules;
  options.stage = out;
  options.log = [&progress, log = std::move(options.log)](LogLevel level, const std::string& text) {
    progress.finish();
    log(level, text);
  };
  ModelRunner runner(options);
  // --set: host/presets.h — a menu item that declares the name takes the value (engine/menu.h
  // reads it: a drop-down's label or number, a colour #rrggbb or r,g,b); ENVIRONMENT.NAME goes
  // to that environment's menu; the rest become globals after the top level ran, each followed
  // by variableUpdated(NAME).
  runner.load(o.scriptal, parseSets(o.sets));
  // The shape "clicked into": the scriptal's first exposed geometry (Section 8.2).
  if (!o.boundary.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.boundary, ec)) throw UsageError("--boundary " + o.boundary + ": no such file");
    handExposedGeometry(runner.runtime(), 0, o.boundary, "--boundary");
  }

  Scene scene;
  RunFrames frames(o.frames, obj.normals, isAnimationPath(output));
  uint64_t steps = runner.run(scene, RunLength{o.steps, o.maxSteps, " (raise --max-steps, or give --steps)"},
             [&](uint64_t step, const Scene& frame) {
               progress.update(step, runner.engine().moduleCount());
               out.yUp = outputYUp(o, runner.engine().sceneYDown());
               frames.step(step, frame, runner.timelineSize(), out);
             });
  progress.finish();
  out.yUp = outputYUp(o, runner.engine().sceneYDown());
  frames.finish(runner.timelineSize(), [&](size_t i, const auto& write) { runner.visitTimelineFrame(scene, i, write); }, out);
  writeOutput(scene, frames, output, out, obj, o.fps, runner.runtime().hasInitialObject());
  if (manifest) {
    manifest->setSteps(steps);
    for (const std::string& file : frames.files()) manifest->addOutput(file);
    manifest->addOutput(output);
    manifest->finish(0);
  }
  // The output is committed: the process ends here rather than take apart every module, the
  // JS heap and the scene one by one (a tenth of a 100k-module run).
  std::fflush(nullptr);
  std::_Exit(0);
}

// `deco run`'s options.
void declareRunOptions(CLI::App& command, RunOptions& o) {
  command.add_option("scriptal", o.scriptal, "The scriptal (.js)")->required();
  command.add_option("-o,--output", o.output,
                     "Output file: .svg, .png, .pdf, .obj, .gltf or .glb (default: <scriptal>.svg); .webm, .mp4 or .gif: "
                     "an animation of the frames (those --frames writes), encoded by ffmpeg");
  command.add_option("--fps", o.fps, "Frames per second of an animation output")->capture_default_str()
      ->check(numberIn(kMinFps, kMaxFps));
  command.add_option("--steps", o.steps, "Number of simulation steps (default: until no module asks to be called again)")
      ->check(wholeNumberIn(0, kMaxStepsOption));
  command.add_option("--max-steps", o.maxSteps, "Upper bound on steps when --steps is not given")->capture_default_str()
      ->check(wholeNumberIn(1, kMaxStepsOption));
  command.add_option("--max-modules", o.maxModules, "Stop with an error when the scriptal exceeds this many modules")->capture_default_str()
      ->check(wholeNumberIn(1, kMaxModulesOption));
  command.add_option("--step-timeout", o.stepTimeout, "Seconds a step may run before it is stopped as a runaway")->capture_default_str()
      ->check(numberIn(kMinStepTimeout, kMaxStepTimeout));
  command.add_option("--seed", o.seed, "Seed of the engine's random generator (Math.random)")->capture_default_str()
      ->check(wholeNumberIn(0, kMaxSeedOption));
  command.add_option("--size", o.size, "Output size WIDTHxHEIGHT in pixels (default 800 on the longer side)");
  command.add_option("--set", o.sets,
                     "Set a menu item or scriptal variable: NAME=VALUE or OWNER.NAME=VALUE (repeatable)")
      ->allow_extra_args(false);  // one assignment each: `--set a=1 t.js` leaves t.js the scriptal
  command.add_option("--frames", o.frames,
                     "Also write an image sequence, e.g. frames/f%04d.png: the timeline frames the scriptal made "
                     "(kCommandNextFrame), else every step");
  command.add_option("--background", o.background, "none (default), white, black or #rrggbb");
  command.add_option("--view", o.view,
                     "A 3D scene's camera: AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, scene units; default " +
                         std::to_string(int(kDefaultAzimuth)) + "," + std::to_string(int(kDefaultElevation)) +
                         ", fitted), or plan (drawn as 2D, z projected away)");
  command.add_option("--window", o.window,
                     "The part of a 2D scene to draw, X0,Y0,X1,Y1 in scene units (default: the scriptal's "
                     "setSceneBBox, else the bounds of what it drew)");
  command.add_option("--margin", o.margin, "Margin around the drawing, in pixels")->capture_default_str()
      ->check(numberIn(0, kMaxOutputSide));
  command.add_option("--boundary", o.boundary,
                     "An SVG (or OBJ) shape handed to the scriptal's first exposed geometry: the shape to fill "
                     "(with --events: the shapes its click events click into)");
  command.add_option("--events", o.events,
                     "Replay an events file (recorded input: strokes, clicks, undo…; see the README) and write the final scene");
  command.add_flag("--y-down", o.yDown,
                   "Scene y points down (documents); the default is the scriptal's kSceneYDown, else y up, as in the paper");
  command.add_flag("--y-up", o.yUp, "Scene y points up, whatever the scriptal's kSceneYDown says");
  command.add_flag("--normals", o.normals, "OBJ output: also write a normal per face");
  command.add_flag("--handles", o.handles, "Also draw the scriptal's handles (kDecoHandleFlag) into the output");
  command.add_flag("-q,--quiet", o.quiet, "No progress line and no Engine.message output");
  command.add_flag("--strict", o.strict, kStrictHelp);
  o.access.addOptions(command);
  command.add_option("--max-memory", o.maxMemory, kMaxMemoryHelp)->transform(memorySize());
  command.add_option("--manifest", o.manifest,
                     "Write FILE.json at the end: the deco version, scriptal and its SHA-256, seed, --set values, "
                     "steps, each file written (path, bytes, SHA-256) and the exit status");
}

// `deco check` and `deco menu`: a scriptal loaded (its top level run), not stepped.
struct LoadOptions {
  std::string scriptal;
  size_t maxMemory = 0;  // --max-memory, bytes; 0: the default
  ScriptalAccess access;
};

// `more`: the subcommand's own options, declared after these.
CLI::App* addLoadCommand(CLI::App& app, const char* name, const char* help, LoadOptions& o,
                         std::function<void(CLI::App&)> more) {
  return addSubcommandOnUse(app, name, help, [&o, more = std::move(more)](CLI::App& command) {
    command.add_option("scriptal", o.scriptal, "The scriptal (.js)")->required();
    o.access.addOptions(command);
    command.add_option("--max-memory", o.maxMemory, kMaxMemoryHelp)->transform(memorySize());
    more(command);
  });
}

int check(const LoadOptions& o, bool strict) {
  std::unique_ptr<Watchdog> watchdog = startWatchdog(o.scriptal, o.maxMemory);
  ModelRunner runner(modelOptions(1, 20, false, strict, *watchdog, o.access, o.access.filePolicy(o.scriptal, {})));
  runner.load(o.scriptal);
  std::cout << terminalText(o.scriptal) << ": ok\n";
  return 0;
}

// deco menu: what a host needs to show the scriptal's dialog (its menus, as the studio's `menus`
// message gives them), whether it takes a shape (exposed geometry: --boundary) or strokes (an
// initial object: --events), and its scene window (setSceneBBox: [x0, y0, x1, y1] or null) and y
// direction after its top level ran. Text for a person, --json for a program (apps/inkscape).
int menu(const LoadOptions& o, bool asJson) {
  const std::string& scriptal = o.scriptal;
  std::unique_ptr<Watchdog> watchdog = startWatchdog(scriptal, o.maxMemory);
  ModelRunner runner(modelOptions(1, 20, true, false, *watchdog, o.access, o.access.filePolicy(scriptal, {})));
  runner.load(scriptal);
  nlohmann::json shapes = nlohmann::json::array();
  for (const ExposedGeometryEntry& e : exposedGeometry(runner.runtime()))
    shapes.push_back({{"label", e.label}, {"callback", e.isCallback}, {"optional", e.optional}});
  nlohmann::json panels = menusJson(runner.runtime().menus());
  bool tool = runner.runtime().hasInitialObject();
  if (asJson) {
    nlohmann::json out = {{"title", scriptalTitle(scriptal)}, {"panels", panels}, {"exposedGeometry", shapes},
                          {"initialObject", tool}, {"sceneBBox", nullptr},
                          {"sceneYDown", runner.engine().sceneYDown().value_or(false)}};
    if (const std::optional<SceneBBox>& box = runner.engine().sceneBBox())
      out["sceneBBox"] = {box->min.x, box->min.y, box->max.x, box->max.y};
    std::cout << out.dump(1) << "\n";
    return 0;
  }
  std::cout << terminalText(scriptalTitle(scriptal)) << "\n";
  if (panels.empty()) std::cout << "  (no menu)\n";
  // A value as --set takes it: numbers shortest, a colour r,g,b, a drop-down its 1-based number.
  auto setValue = [](const nlohmann::json& value) {
    std::string text;
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return std::string(value.get<bool>() ? "true" : "false");
    for (const nlohmann::json& v : value.is_array() ? value : nlohmann::json::array({value})) {
      if (!text.empty()) text += ",";
      appendShortest(text, v.get<double>());
    }
    return text;
  };
  for (const nlohmann::json& panel : panels) {
    std::cout << terminalText(panel["title"].get<std::string>()) << " (" << terminalText(panel["owner"].get<std::string>()) << ")\n";
    for (const nlohmann::json& item : panel["items"]) {
      if (item["type"] == "divider") continue;
      std::string range;
      if (item.contains("choices"))
        for (const nlohmann::json& choice : item["choices"]) range += (range.empty() ? ": " : ", ") + choice.get<std::string>();
      else if (item.contains("min") || item.contains("max"))
        range = " " + (item.contains("min") ? setValue(item["min"]) : "") + "…" + (item.contains("max") ? setValue(item["max"]) : "");
      std::string name = (panel["kind"] == "environment" ? panel["owner"].get<std::string>() + "." : "") + item["name"].get<std::string>();
      std::cout << "  --set " << terminalText(name + "=" + setValue(item["value"])) << "   "
                << terminalText(item["label"].get<std::string>() + " (" + item["type"].get<std::string>() + range + ")") << "\n";
    }
  }
  // A tool (an initial object) exposes its symbols: the first also gets the shape a click lands
  // in. Without an initial object, the first exposed geometry is the shape to fill.
  if (!shapes.empty() && !tool) std::cout << "takes a shape to fill: --boundary SHAPE.svg\n";
  if (tool) {
    std::cout << "an interactive tool: strokes and clicks come from --events FILE.json\n";
    std::string labels;
    for (const nlohmann::json& e : shapes) labels += (labels.empty() ? "" : ", ") + e["label"].get<std::string>();
    if (!labels.empty())
      std::cout << terminalText("exposed geometry: " + labels) << " (a \"symbol\" event replaces one; clicks into the shapes of "
                << "--boundary SHAPE.svg reach the first)\n";
  }
  return 0;
}

// SIGINT and SIGTERM wait (blocked) until `deco studio` has its handler in place, so that one
// sent at start-up stops the server cleanly; every other subcommand gets them back once its
// command line is read. Blocked from .preinit_array: before the shared libraries' constructors
// and any thread they start (a thread that does not block them would take the signal and die).
sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
void blockStopSignals(int, char**, char**) {
  sigset_t set = stopSignals();
  sigprocmask(SIG_BLOCK, &set, nullptr);
}
__attribute__((section(".preinit_array"), used)) void (*const kBlockStopSignals)(int, char**, char**) = blockStopSignals;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"OpenDeco: interactive procedural modeling with scriptals (the Deco framework)", "deco"};
  app.set_version_flag("--version", "deco " DECO_VERSION);
  app.require_subcommand(1);

  RunOptions o;
  CLI::App* runCmd = addSubcommandOnUse(app, "run", "Run a scriptal headless and write the result",
                                        [&o](CLI::App& command) { declareRunOptions(command, o); });

  FillOptions fillOptions;
  CLI::App* fillCmd = addFillCommand(app, fillOptions);

  LoadOptions checked;
  bool checkStrict = false;
  addLoadCommand(app, "check", "Parse, rewrite and load a scriptal without running it", checked,
                 [&checkStrict](CLI::App& command) { command.add_flag("--strict", checkStrict, kStrictHelp); });

  LoadOptions menuScriptal;
  bool menuJson = false;
  CLI::App* menuCmd = addLoadCommand(
      app, "menu", "List a scriptal's menu items (the names --set takes) and the input it takes", menuScriptal,
      [&menuJson](CLI::App& command) {
        command.add_flag("--json", menuJson,
                         "As JSON: {title, panels, exposedGeometry, initialObject, sceneBBox, sceneYDown}");
      });

  StudioCommand studio;
  CLI::App* studioCmd = addSubcommandOnUse(app, "studio", "Serve the interactive studio page (prints its URL)",
                                           [&studio](CLI::App& command) { addStudioOptions(command, studio); });
  StudioSessionCommand session;
  CLI::App* sessionCmd = addStudioSessionCommand(app, session);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  if (!*studioCmd) {
    sigset_t set = stopSignals();
    sigprocmask(SIG_UNBLOCK, &set, nullptr);
  }
  std::optional<RunManifest> manifest;
  // A failure after the run started is recorded in the manifest too (its exit status); a
  // manifest that cannot be written then changes nothing more.
  auto failed = [&manifest](int code) {
    try {
      if (manifest) manifest->finish(code);
    } catch (const std::exception& e) {
      std::cerr << "deco: " << terminalText(e.what()) << "\n";
    }
    return code;
  };
  try {
    if (*runCmd) {
      o.seedGiven = runCmd->count("--seed") > 0;
      o.fpsGiven = runCmd->count("--fps") > 0;
      run(o, manifest);
    }
    if (*fillCmd) {
      runFill(fillOptions);
      return 0;
    }
    if (*studioCmd) return runStudio(studio);
    if (*sessionCmd) return runStudioSession(session);
    if (*menuCmd) return menu(menuScriptal, menuJson);
    return check(checked, checkStrict);
  } catch (const ScriptError& e) {
    std::cerr << terminalText(e.what()) << "\n";
    return failed(kExitScriptal);
  } catch (const EngineError& e) {  // reaches here through the runtime, already file:line:col
    std::cerr << terminalText(e.what()) << "\n";
    return failed(kExitScriptal);
  } catch (const CommandStreamError& e) {  // a malformed render stream: ours, reported as the scriptal's run failing
    std::cerr << "deco: internal error: " << terminalText(e.what()) << "\n";
    return failed(kExitScriptal);
  } catch (const std::exception& e) {  // InputError, UsageError, output I/O
    std::cerr << "deco: " << terminalText(e.what()) << "\n";
    return failed(kExitUsage);
  }
}
