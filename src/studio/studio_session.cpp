#include "core/base64.h"
#include "studio/studio_session.h"

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine/engine.h"
#include "engine/menu.h"
#include "image/image.h"
#include "render/export.h"
#include "render/obj_target.h"
#include "script/script_error.h"
#include "studio/studio_fill.h"

namespace deco {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

json logMessage(LogLevel level, const std::string& text, const ScriptPosition* where) {
  static const char* names[] = {"message", "warning", "error"};
  json m = {{"type", "log"}, {"level", names[static_cast<int>(level)]}, {"text", text}};
  if (!where || where->file.empty() || where->line <= 0) return m;
  m["file"] = where->file;
  m["line"] = where->line;
  if (where->column > 0) m["col"] = where->column;
  json stack = json::array();
  for (const ScriptFrame& f : where->stack) {
    json frame = {{"function", f.function}, {"file", f.file}, {"line", f.line}};
    if (f.column > 0) frame["col"] = f.column;
    stack.push_back(std::move(frame));
  }
  m["stack"] = std::move(stack);
  return m;
}

json menuValueJson(const Variant& v) {
  if (auto* d = std::get_if<double>(&v.value)) return *d;
  if (auto* b = std::get_if<bool>(&v.value)) return *b;
  if (auto* s = std::get_if<std::string>(&v.value)) return *s;
  if (auto* vec = std::get_if<VectorValue>(&v.value)) {
    json a = json::array({vec->v.x, vec->v.y, vec->v.z});
    if (vec->size == 4) a.push_back(vec->v.w);
    return a;
  }
  if (auto* list = std::get_if<Args>(&v.value)) {
    json a = json::array();
    for (const Variant& x : *list) a.push_back(menuValueJson(x));
    return a;
  }
  return nullptr;
}

json menusJson(const std::vector<MenuPanel>& panels) {
  static const char* kinds[] = {"scriptal", "modelParameters", "environment"};
  json out = json::array();
  for (const MenuPanel& p : panels) {
    json items = json::array();
    for (const MenuItem& item : p.items) {
      json j = {{"type", menuItemTypeName(item.type)}, {"name", item.name}, {"label", item.label}};
      if (item.type == MenuItem::Type::Divider) {
        items.push_back(j);
        continue;
      }
      j["value"] = menuValueJson(item.value);
      for (auto [key, value] : {std::pair{"min", &item.minimum}, {"max", &item.maximum}, {"step", &item.step}})
        if (!std::holds_alternative<std::monostate>(value->value)) j[key] = menuValueJson(*value);
      if (!item.unit.empty()) j["unit"] = item.unit;
      if (!item.choices.empty()) j["choices"] = item.choices;
      if (item.precision >= 0) j["precision"] = item.precision;
      items.push_back(j);
    }
    out.push_back({{"title", p.title}, {"owner", p.owner}, {"kind", kinds[static_cast<int>(p.kind)]}, {"items", items}});
  }
  return out;
}

StudioSession::StudioSession(StudioSessionConfig config, Outbox outbox)
    : config_(std::move(config)), outbox_(std::move(outbox)) {}

void StudioSession::start(std::function<void()> finished) {
  std::thread([self = shared_from_this(), finished = std::move(finished)]() mutable {
    self->run();
    self.reset();  // the session goes before the server hears it is finished
    finished();
  }).detach();
}

void StudioSession::post(std::string text) {
  {
    std::lock_guard lock(mutex_);
    inbox_.emplace_back(std::move(text));
  }
  wake_.notify_one();
}

void StudioSession::postError(MessageError error) {
  {
    std::lock_guard lock(mutex_);
    inbox_.emplace_back(std::move(error));
  }
  wake_.notify_one();
}

void StudioSession::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
}

bool StudioSession::flowing() const { return outbox_.pendingBytes() <= kMaxPendingBytes; }

void StudioSession::run() {
  SessionOptions options;
  options.stepTimeLimitSeconds = config_.stepTimeLimitSeconds;
  options.strict = config_.strict;
  options.log = [this](LogLevel level, const std::string& text) { log(level, text); };
  options.files = studioFilePolicy(*config_.roots, config_.workDir);
  options.environmentFolders = config_.environmentFolders;
  model_ = std::make_unique<Session>(options);
  if (config_.restore) {
    restore(*config_.restore, config_.restoreReason);
  } else {
    sendJson({{"type", "hello"}, {"version", 1}, {"session", config_.id}});
    if (config_.initial) handle(json{{"type", "open"}, {"root", config_.initial->first}, {"path", config_.initial->second}}.dump());
  }
  sendState();
  checkpoint();

  auto tick = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.tickSeconds));
  auto poll = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.reloadPollSeconds));
  // While the model runs, `state` goes out at most every kStateSeconds (the step count grows).
  auto stateEvery = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kStateSeconds));
  Clock::time_point nextTick = Clock::now(), nextPoll = Clock::now() + poll, nextState = Clock::now();
  bool stateStale = false;
  for (;;) {
    std::deque<std::variant<std::string, MessageError>> batch;
    {
      std::unique_lock lock(mutex_);
      bool ticking = !held_ && (model_->running() || model_->strokeInProgress());
      // Held back by a slow reader: look again shortly rather than spin.
      Clock::time_point next = flowing() ? nextTick : Clock::now() + std::chrono::milliseconds(5);
      Clock::time_point until = ticking ? std::min(next, nextPoll) : nextPoll;
      if (stateStale) until = std::min(until, nextState);
      wake_.wait_until(lock, until, [&] { return stopping_ || !inbox_.empty(); });
      if (stopping_) break;
      batch.swap(inbox_);
    }
    for (auto& item : batch) {
      if (auto* text = std::get_if<std::string>(&item)) {
        held_ = false;
        handle(*text);
        checkpoint();
      } else {
        sendJson(errorReply(std::get<MessageError>(item)));
      }
    }
    Clock::time_point now = Clock::now();
    if (!held_ && (model_->running() || model_->strokeInProgress()) && now >= nextTick && flowing()) {
      nextTick = now + tick;
      try {
        stateStale = model_->tick() || stateStale;
      } catch (const std::exception& e) {
        logFailure(e);
      }
    }
    if (stateStale && now >= nextState) {
      sendState();
      stateStale = false;
      nextState = now + stateEvery;
    }
    sendFrame(false);
    if (lastState_.value("timeline", size_t{0}) != model_->timelineSize() ||
        (!shownTimeline_ && !lastState_.value("timelineFrame", json()).is_null()))
      sendState();  // a timeline frame made, or the live scene back on the page
    if (now >= nextPoll) {
      nextPoll = now + poll;
      pollReload();
    }
    checkpoint();
  }
  model_.reset();  // its JavaScriptCore context goes on this thread
}

void StudioSession::handle(const std::string& text) {
  try {
    apply(parseClientMessage(text));
  } catch (const MessageError& e) {
    sendJson(errorReply(e));
  } catch (const std::exception& e) {  // ScriptError, EngineError, InputError, render errors
    logFailure(e);
  }
  sendFrame(false);
  sendState();
}

void StudioSession::logFailure(const std::exception& failure) {
  sendJson(logMessage(LogLevel::Error, failure.what(), scriptPositionOf(failure)));
  sendState();
}

void StudioSession::log(LogLevel level, const std::string& text) { sendJson(logMessage(level, text)); }

namespace {

// Outbox::busy(true) for its lifetime.
class Busy {
 public:
  explicit Busy(const Outbox& outbox) : outbox_(outbox) {
    if (outbox_.busy) outbox_.busy(true);
  }
  ~Busy() {
    if (outbox_.busy) outbox_.busy(false);
  }
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  const Outbox& outbox_;
};

}  // namespace

void StudioSession::apply(const ClientMessage& message) {
  using namespace msg;
  if (auto* m = std::get_if<OpenLibrary>(&message)) {
    if (m->root >= config_.roots->size())
      throw MessageError{"open: there is no library root " + std::to_string(m->root), "root", "open"};
    LookupResult found = config_.roots->resolve(m->root, m->path);
    if (found.status == Lookup::Refused)
      throw MessageError{"open: path \"" + m->path + "\" is refused (outside its root)", "path", "open"};
    if (found.status == Lookup::NotFound)
      throw MessageError{"open: no file \"" + m->path + "\" in root " + std::to_string(m->root), "path", "open"};
    openFile(found.file, m->root, m->path);
  } else if (auto* m = std::get_if<OpenSource>(&message)) {
    std::string name = fs::path(m->name).filename().string();
    if (name.empty() || name == "." || name == "..") name = "dropped.js";
    fs::path file = writeWorkFile(name, m->source);
    openFile(file, std::nullopt, file.filename().string());
  } else if (auto* m = std::get_if<Pointer>(&message)) {
    model_->pointer(m->event, m->t);
  } else if (auto* m = std::get_if<Key>(&message)) {
    model_->key(m->event);
  } else if (auto* m = std::get_if<Click>(&message)) {
    model_->clickInto({m->x, m->y, 0});
  } else if (auto* m = std::get_if<Shapes>(&message)) {
    // As text, so that the recording holds the shapes themselves (a journal to restore from).
    model_->loadShapesSvg(m->svg);
  } else if (auto* m = std::get_if<Symbol>(&message)) {
    if (m->svg) model_->replaceSymbolSvg(m->index, *m->svg, m->color);
    else model_->replaceSymbol(m->index, std::nullopt, m->color);
  } else if (auto* m = std::get_if<EnableSymbol>(&message)) {
    model_->enableSymbol(m->index, m->enabled);
  } else if (auto* m = std::get_if<Control>(&message)) {
    switch (m->kind) {
      case ControlKind::Play: model_->play(); break;
      case ControlKind::Pause: model_->pause(); break;
      case ControlKind::Step: model_->step(); break;
      case ControlKind::Reset: {
        Session::Presets presets = menuPresets(model_->menus());
        model_->reset();
        journalRestarted(journalStart_["open"], presets);
        diff_.forgetAll();
        break;
      }
      case ControlKind::Undo: model_->undo(); sendMenus(); break;  // a menu change undone: its value back
      case ControlKind::Redo: model_->redo(); sendMenus(); break;
    }
  } else if (auto* m = std::get_if<Export>(&message)) {
    Busy busy(outbox_);
    exportScene(*m);
  } else if (auto* m = std::get_if<Fill>(&message)) {
    Busy busy(outbox_);
    fillPattern(*m);
  } else if (auto* m = std::get_if<Timeline>(&message)) {
    if (m->index && *m->index >= model_->timelineSize())
      throw MessageError{"timeline: there is no frame " + std::to_string(*m->index) + " (the timeline has " +
                             std::to_string(model_->timelineSize()) + ")",
                         "index", "timeline"};
    shownTimeline_ = m->index;
  } else if (std::holds_alternative<Recording>(message)) {
    sendJson({{"type", "recording"}, {"events", json::parse(formatEvents(model_->recording()))}});
  } else if (auto* m = std::get_if<Menu>(&message)) {
    try {
      model_->setMenuValue(m->owner, m->name, m->value, 0, m->continues);
    } catch (const MenuError& e) {
      throw MessageError{std::string("menu: ") + e.what(), "value", "menu"};
    }
    sendMenus();
  }
}

void StudioSession::fillPattern(const msg::Fill& request) {
  StudioFillContext context{config_.roots, model_->options(),
                            [this](const std::string& name, const std::string& bytes) { return writeWorkFile(name, bytes); }};
  StudioFillResult fill = runStudioFill(request, context);
  sendJson({{"type", "fill"},
            {"path", request.path},
            {"root", request.root},
            {"width", fill.width},
            {"height", fill.height},
            {"png", base64(fill.png)},
            {"panels", menusJson(fill.menus)}});
}

void StudioSession::sendMenus() {
  json panels = menusJson(model_->menus());
  if (panels == lastMenus_) return;
  lastMenus_ = panels;
  sendJson({{"type", "menus"}, {"panels", panels}});
}

fs::path StudioSession::writeWorkFile(const std::string& name, const std::string& text) {
  // Only a dropped scriptal's name (open {source, name}) comes from the page; the rest are ours.
  // A plain base name with an extension the studio writes: nothing the session folder could
  // later offer as something else (a libdeco-env-*.so, a dot file).
  std::string ext = fs::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name.empty() || name.front() == '.' || name.find_first_of(std::string("/\\\0", 3)) != std::string::npos ||
      (ext != ".js" && ext != ".jsx" && ext != ".svg" && ext != ".png"))
    throw MessageError{"open: name \"" + name + "\" is refused: a dropped file's name must be a plain file name "
                       "(no /, \\, NUL or leading .) ending in .js, .jsx, .svg or .png", "name", "open"};
  fs::path file = config_.workDir / name;
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + file.string());
  return file;
}

void StudioSession::openFile(const fs::path& file, std::optional<size_t> root, const std::string& shownPath,
                             Session::Presets presets) {
  model_->load(file, presets);  // throws, keeping the previous model
  journalRestarted(root ? json{{"root", *root}, {"path", shownPath}} : json{{"source", shownPath}}, presets);
  openRoot_ = root;
  openPath_ = shownPath;
  std::error_code ec;
  watchedTime_ = root ? std::optional(fs::last_write_time(file, ec)) : std::nullopt;
  watchedSize_ = root ? fs::file_size(file, ec) : 0;
  diff_.forgetAll();
  sendOpened();
}

void StudioSession::sendOpened() {
  const auto& box = model_->scene().sceneBBox;
  json opened = {{"type", "opened"},
                 {"path", openPath_},
                 {"root", openRoot_ ? json(*openRoot_) : json(nullptr)},
                 {"name", model_->scriptal().filename().string()},
                 {"sceneBBox", box ? json::array({box->min.x, box->min.y, box->max.x, box->max.y}) : json(nullptr)},
                 {"yDown", model_->yDown()},
                 {"exposed", json::array()}};
  static const char* needs[] = {"none", "stroke", "click", "boundary"};
  Session::InputNeed need = model_->inputNeed();
  opened["input"] = needs[static_cast<int>(need)];
  opened["defaultShapes"] = nullptr;
  if (openRoot_ && (need == Session::InputNeed::Click || need == Session::InputNeed::Boundary))
    if (auto shapes = defaultShapes(*config_.roots, *openRoot_, openPath_))
      opened["defaultShapes"] = {{"root", shapes->first}, {"path", shapes->second}};
  size_t i = 0;
  for (const auto& e : model_->exposed())
    opened["exposed"].push_back({{"index", i++}, {"name", e.label}, {"kind", e.isCallback ? "callback" : "geometry"},
                                 {"optional", e.optional}});
  sendJson(opened);
  lastMenus_ = nullptr;
  sendMenus();
}

void StudioSession::sendFrame(bool force) {
  if (!model_->loaded()) return;
  bool drawn = model_->frameNumber() != sentFrame_;
  if (drawn) shownTimeline_.reset();  // the model drew: the page shows it live
  if (!force && !drawn && shownTimeline_ == sentTimeline_) return;
  sentFrame_ = model_->frameNumber();
  sentTimeline_ = shownTimeline_;
  if (shownTimeline_) model_->visitTimelineFrame(*shownTimeline_, [this](const Scene& scene) { sendScene(scene); });
  else sendScene(model_->scene());
}

void StudioSession::sendScene(const Scene& scene) {
  try {
    const std::vector<ModuleOps>& modules = flattener_.flatten(scene);
    for (auto [key, image] : flattener_.takeNewImages())
      sendJson({{"type", "image"},
                {"key", key},
                {"width", image->width()},
                {"height", image->height()},
                {"png", base64(image->encode(ImageFileFormat::kPng))}});
    std::string update =
        diff_.encode(modules, static_cast<uint32_t>(sentFrame_), scene.sceneBBox, model_->yDown(), flattener_.is3D());
    if (!update.empty()) outbox_.send(true, std::move(update));
  } catch (const std::exception& e) {  // a scene the flattener cannot draw: logged, the session goes on
    log(LogLevel::Error, std::string("scene update: ") + e.what());
  }
}

void StudioSession::sendState() {
  json state = {{"type", "state"},
                {"running", model_->running()},
                {"idle", model_->idle()},
                {"step", model_->stepCount()},
                {"modules", model_->moduleCount()},
                {"canUndo", model_->canUndo()},
                {"canRedo", model_->canRedo()},
                {"frame", model_->frameNumber()},
                {"timeline", model_->timelineSize()},
                {"timelineFrame", shownTimeline_ ? json(*shownTimeline_) : json(nullptr)}};
  if (state == lastState_) return;
  lastState_ = state;
  sendJson(state);
}

void StudioSession::sendJson(const json& message) { outbox_.send(false, message.dump()); }

void StudioSession::pollReload() {
  if (!model_->loaded() || !watchedTime_) return;
  std::error_code ec;
  auto time = fs::last_write_time(model_->scriptal(), ec);
  if (ec) return;  // being replaced: look again next time
  uintmax_t size = fs::file_size(model_->scriptal(), ec);
  if (ec || (time == *watchedTime_ && size == watchedSize_)) return;
  watchedTime_ = time;
  watchedSize_ = size;
  try {
    Session::Presets presets = menuPresets(model_->menus());
    bool running = model_->running();
    model_->reload();
    if (running) model_->play();  // it goes on growing, from the start
    journalRestarted(journalStart_["open"], presets);
    diff_.forgetAll();
    sendOpened();
    sendFrame(true);
    log(LogLevel::Message, "reloaded " + model_->scriptal().filename().string() + (running ? " (playing)" : ""));
  } catch (const std::exception& e) {
    logFailure(e);
  }
  sendState();
}

void StudioSession::exportScene(const msg::Export& request) {
  if (!model_->loaded()) throw MessageError{"export: no scriptal is open", "type", "export"};
  std::string stem = model_->scriptal().stem().string();
  auto sendFile = [this, &stem](std::string_view extension, ExportFormat f, const std::string& data) {
    sendJson({{"type", "file"},
              {"format", extension},
              {"name", stem + "." + std::string(extension)},
              {"mime", mimeTypeOf(f)},
              {"base64", base64(data)}});
  };
  ExportOptions options;
  options.output.yUp = !model_->yDown();
  options.output.width = request.width;
  options.output.height = request.height;
  if (std::optional<ExportFormat> animated = exportFormatNamed(request.format, ExportKind::Animation)) {
    sendFile(request.format, *animated, animation().encode(*animated, {options.output}));
    return;
  }
  ExportFormat f = exportFormatNamed(request.format).value();  // the message allows svg, png, pdf, glb and obj
  if (f == ExportFormat::Obj) {  // as `deco run -o NAME.obj --normals`: the .obj, then its .mtl if any
    ObjFiles files = renderObjFiles(model_->scene(), {.normals = true, .handles = false, .materialLibrary = stem + ".mtl"});
    sendFile(extensionOf(f), f, files.obj);
    if (!files.mtl.empty())
      sendJson({{"type", "file"}, {"format", "mtl"}, {"name", stem + ".mtl"}, {"mime", "text/plain"}, {"base64", base64(files.mtl)}});
    return;
  }
  sendFile(extensionOf(f), f, renderScene(model_->scene(), f, options));
}

Animation StudioSession::animation() {
  Animation frames;
  if (size_t timeline = model_->timelineSize()) {
    for (size_t i = 0; i < timeline; ++i) model_->visitTimelineFrame(i, [&](const Scene& frame) { frames.add(frame); });
    return frames;
  }
  SessionOptions options = model_->options();
  options.seed = model_->recording().seed;
  options.log = [](LogLevel, const std::string&) {};  // the page saw its messages the first time
  Session* replaying = nullptr;
  options.afterStep = [&](uint64_t, const Scene& scene) {
    if (replaying->timelineSize() == 0) frames.add(scene);
  };
  Session replay(options);
  replaying = &replay;
  replay.load(model_->scriptal(), journalStart_.at("presets").get<Session::Presets>());
  replay.replay(model_->recording(), config_.workDir);
  return frames;
}

void StudioSession::journalRestarted(json open, const Session::Presets& presets) {
  journalStart_ = {{"open", std::move(open)}, {"presets", presets}, {"seed", model_->recording().seed}};
  journalNew_ = true;
}

void StudioSession::checkpoint() {
  if (!outbox_.checkpoint) return;
  json change;
  if (model_->loaded()) {
    const std::vector<InputEvent>& events = model_->recording().events;
    uint64_t lastSteps = events.empty() ? 0 : events.back().steps;
    if (journalNew_ || events.size() != journalSent_ || lastSteps != journalLastSteps_) {
      // Only the last event's steps grow: the events from the last one sent on replace those sent.
      size_t base = journalNew_ || journalSent_ == 0 ? 0 : std::min(journalSent_ - 1, events.size());
      change = journalNew_ ? journalStart_ : json::object();
      change["base"] = base;
      EventLog tail{model_->recording().seed, {events.begin() + static_cast<std::ptrdiff_t>(base), events.end()}};
      change["events"] = std::move(json::parse(formatEvents(tail))["events"]);
      journalNew_ = false;
      journalSent_ = events.size();
      journalLastSteps_ = lastSteps;
    }
  }
  outbox_.checkpoint(change.is_null() ? nullptr : &change);
}

namespace {

// Runs `f`; the text of what it threw, nullopt when it did not.
template <class F>
std::optional<std::string> failureOf(F&& f) {
  try {
    f();
    return std::nullopt;
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace

void StudioSession::openJournal(const json& journal, bool fresh) {
  const json& open = journal.at("open");
  Session::Presets presets = fresh ? Session::Presets{} : journal.at("presets").get<Session::Presets>();
  if (open.contains("source")) {
    std::string name = open.at("source");
    openFile(config_.workDir / name, std::nullopt, name, presets);
  } else {
    size_t root = open.at("root");
    std::string path = open.at("path");
    if (root >= config_.roots->size() || config_.roots->resolve(root, path).status != Lookup::Found)
      throw std::runtime_error("its scriptal " + path + " is no longer there");
    openFile(config_.roots->resolve(root, path).file, root, path, presets);
  }
  if (fresh) return;
  json file = {{"deco-events", 1}, {"seed", journal.at("seed")}, {"events", journal.at("events")}};
  EventLog log = parseEvents(file.dump(), "the session's journal");
  // Session::replay, with a sign of life between steps: a long replay is no runaway.
  for (const InputEvent& event : log.events) {
    InputEvent input = event;
    input.steps = 0;
    model_->apply(input, config_.workDir);
    for (uint64_t i = 0; i < event.steps; ++i) {
      if (outbox_.alive) outbox_.alive();
      model_->step();
    }
  }
  model_->refresh();
}

void StudioSession::restore(const json& journal, const std::string& reason) {
  if (!journal.contains("open")) {
    log(LogLevel::Error, reason + "; no scriptal was open");
  } else if (journal.value("fresh", false)) {
    if (auto failure = failureOf([&] { openJournal(journal, true); }))
      log(LogLevel::Error, reason + "; its scriptal could not be opened again: " + *failure);
    else
      log(LogLevel::Error, reason + "; " + openPath_ + " was opened afresh");
  } else if (auto failure = failureOf([&] { openJournal(journal, false); })) {
    auto again = failureOf([&] { openJournal(journal, true); });
    log(LogLevel::Error, reason + "; replaying its journal failed (" + *failure + "); " +
                             (again ? "its scriptal could not be opened again: " + *again : openPath_ + " was opened afresh"));
  } else {
    log(LogLevel::Error, reason + "; restored the last good scene");
  }
  // What ran away may be what runs next: nothing runs until the user acts.
  model_->pause();
  held_ = true;
  if (model_->loaded()) sendMenus();
  sendFrame(false);
}

}  // namespace deco
