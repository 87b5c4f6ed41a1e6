// StudioSession: the server side of one WebSocket (docs/studio-protocol.md) — its own thread,
// in which its model (JavaScriptCore context included) lives, in a session process of its own
// (session_process.h). The connection hands it client
// text messages (post); it validates them, applies them in order, ticks the simulation at most
// ~60 times a second while the model runs or a stroke is active (all input that arrived in
// between applied first), and sends one scene update per rendered frame, `state`, `log` and the
// replies through its Outbox. It polls the open scriptal file (~300 ms) and reloads it when it
// changes. Its journal (what its scene is made of: the scriptal opened, the menu presets it was
// opened with, the recording since) goes out through the Outbox after every input and step that
// completed, so that a new session process can restore the scene (StudioSessionConfig::restore).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "studio/client_message.h"
#include "studio/library_roots.h"
#include "studio/scene_diff.h"
#include "engine/menu.h"
#include "host/animation.h"
#include "host/session.h"
#include "script/script_error.h"

namespace deco {

// Where a session's messages go: the connection's write queue. pendingBytes() is what is queued
// and not yet written; the session stops ticking while it is over kMaxPendingBytes.
// checkpoint(change) runs on the session's thread after every input and step that completed and
// at every turn of its loop (at least every reloadPollSeconds): `change` is how the journal
// changed since the last call (nullptr: it did not), as
//   {"open": {"root", "path"} or {"source": NAME}, "presets": [[name, text]…], "seed", "base": 0,
//    "events": [...]}      the recording started anew (a load, reload or reset)
//   {"base": N, "events": [...]}   the events from index N on replace those held
// with events as in an events file (README "Events files").
struct Outbox {
  std::function<void(bool binary, std::string data)> send;
  std::function<size_t()> pendingBytes;
  std::function<void(const nlohmann::json* change)> checkpoint;
  std::function<void()> alive;  // between the steps of a restore: the thread is working
  // A pattern fill or an export begins (true) or ends (false): many steps, no turn of the loop.
  std::function<void(bool)> busy;
};

struct StudioSessionConfig {
  uint64_t id = 0;
  const LibraryRoots* roots = nullptr;
  std::optional<std::pair<size_t, std::string>> initial;  // open this (root, path) at start
  double stepTimeLimitSeconds = 2;
  bool strict = false;  // deco studio --strict: a NaN coordinate is a scriptal error (ModelOptions::strict)
  std::vector<std::filesystem::path> environmentFolders;  // deco studio --env-path
  double tickSeconds = 1.0 / 60;
  double reloadPollSeconds = 0.3;
  // Dropped sources and patterns are written here (created when first needed; its owner, the
  // server, removes it).
  std::filesystem::path workDir;
  // A journal to restore at start instead of the `hello` and `initial` ({"open", "presets",
  // "seed", "events"}: the checkpoint changes applied in turn), and why, for the log.
  std::optional<nlohmann::json> restore;
  std::string restoreReason;
};

class StudioSession : public std::enable_shared_from_this<StudioSession> {
 public:
  static constexpr size_t kMaxPendingBytes = 16 << 20;
  static constexpr double kStateSeconds = 0.1;  // `state` while the model runs: at most 10 a second

  StudioSession(StudioSessionConfig config, Outbox outbox);
  StudioSession(const StudioSession&) = delete;
  StudioSession& operator=(const StudioSession&) = delete;

  // Starts the session's thread; `finished` runs on it at its very end.
  void start(std::function<void()> finished);
  // Thread-safe: a client text message; an error reply for a message refused before parsing.
  void post(std::string text);
  void postError(MessageError error);
  // Thread-safe: the thread ends after the message it is handling.
  void stop();

 private:
  void run();
  void handle(const std::string& text);
  void apply(const ClientMessage& message);
  void openFile(const std::filesystem::path& file, std::optional<size_t> root, const std::string& shownPath,
                Session::Presets presets = {});
  // The recording started anew, from `open` with the menus' values `presets`.
  void journalRestarted(nlohmann::json open, const Session::Presets& presets);
  void checkpoint();
  // Opens journal["open"]; then replays its events unless `fresh`.
  void openJournal(const nlohmann::json& journal, bool fresh);
  void restore(const nlohmann::json& journal, const std::string& reason);
  void sendOpened();
  void sendFrame(bool force);
  void sendScene(const Scene& scene);  // the update that brings the page to `scene`
  void sendState();
  void sendMenus();  // when the panels differ from the last ones sent
  void sendJson(const nlohmann::json& message);
  void logFailure(const std::exception& failure);  // a `log` error, with the position it carries
  void log(LogLevel level, const std::string& text);
  void pollReload();
  void exportScene(const msg::Export& request);
  // The frames of an animation export (host/animation.h): the timeline frames, else a frame per
  // step of the recording replayed from the start in a fresh Session, as `deco run --events` does.
  Animation animation();
  void fillPattern(const msg::Fill& request);  // replies with a `fill` message
  bool flowing() const;
  // Writes `text` as `name` into the session's own folder; returns its path.
  std::filesystem::path writeWorkFile(const std::string& name, const std::string& text);

  StudioSessionConfig config_;
  Outbox outbox_;
  std::unique_ptr<Session> model_;
  SceneFlattener flattener_;
  SceneDiff diff_;
  uint64_t sentFrame_ = ~uint64_t{0};
  // The timeline frame the page asked to see (a `timeline` message), until the model draws
  // again; and the one last sent (nullopt: the live scene).
  std::optional<size_t> shownTimeline_, sentTimeline_;
  nlohmann::json lastState_, lastMenus_;
  std::optional<size_t> openRoot_;
  std::string openPath_;
  nlohmann::json journalStart_;  // the "open" form of checkpoint's change, without events
  bool journalNew_ = false;       // the recording started anew since the last checkpoint
  size_t journalSent_ = 0;        // events of the recording already in a checkpoint
  uint64_t journalLastSteps_ = 0; // and the steps of the last of them
  bool held_ = false;             // restored: no tick until the client sends something
  std::optional<std::filesystem::file_time_type> watchedTime_;
  uintmax_t watchedSize_ = 0;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::variant<std::string, MessageError>> inbox_;
  bool stopping_ = false;
};

// A `log` message: `text` as it is, and for a scriptal's failure its position and stack as
// fields (docs/studio-protocol.md).
nlohmann::json logMessage(LogLevel level, const std::string& text, const ScriptPosition* where = nullptr);

// The `menus` message's panels (docs/studio-protocol.md).
nlohmann::json menusJson(const std::vector<MenuPanel>& panels);

}  // namespace deco
