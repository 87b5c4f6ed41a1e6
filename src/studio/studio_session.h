// StudioSession: the server side of one WebSocket (docs/studio-protocol.md) — its own thread,
// in which its model (JavaScriptCore context included) lives. The connection hands it client
// text messages (post); it validates them, applies them in order, ticks the simulation at most
// ~60 times a second while the model runs or a stroke is active (all input that arrived in
// between applied first), and sends one scene update per rendered frame, `state`, `log` and the
// replies through its Outbox. It polls the open scriptal file (~300 ms) and reloads it when it
// changes.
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
#include "host/session.h"

namespace deco {

// Where a session's messages go: the connection's write queue. pendingBytes() is what is queued
// and not yet written; the session stops ticking while it is over kMaxPendingBytes.
struct Outbox {
  std::function<void(bool binary, std::string data)> send;
  std::function<size_t()> pendingBytes;
};

struct StudioSessionConfig {
  uint64_t id = 0;
  const LibraryRoots* roots = nullptr;
  std::optional<std::pair<size_t, std::string>> initial;  // open this (root, path) at start
  double stepTimeLimitSeconds = 2;
  std::vector<std::filesystem::path> environmentFolders;  // deco studio --env-path
  double tickSeconds = 1.0 / 60;
  double reloadPollSeconds = 0.3;
};

class StudioSession : public std::enable_shared_from_this<StudioSession> {
 public:
  static constexpr size_t kMaxPendingBytes = 16 << 20;

  StudioSession(StudioSessionConfig config, Outbox outbox);
  ~StudioSession();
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
  void openFile(const std::filesystem::path& file, std::optional<size_t> root, const std::string& shownPath);
  void sendOpened();
  void sendFrame(bool force);
  void sendState();
  void sendMenus();  // when the panels differ from the last ones sent
  void sendJson(const nlohmann::json& message);
  void logFailure(const std::string& what);
  void log(LogLevel level, const std::string& text);
  void pollReload();
  void exportScene(const std::string& format);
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
  nlohmann::json lastState_, lastMenus_;
  std::optional<size_t> openRoot_;
  std::string openPath_;
  std::filesystem::path workDir_;  // dropped sources, shapes and symbols are written here
  std::optional<std::filesystem::file_time_type> watchedTime_;
  uintmax_t watchedSize_ = 0;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::variant<std::string, MessageError>> inbox_;
  bool stopping_ = false;
};

// Splits "file:line:col: message" (the first line of a ScriptError) into the log fields; the
// whole text stays in "text".
nlohmann::json logMessage(LogLevel level, const std::string& text);

// The `menus` message's panels (docs/studio-protocol.md).
nlohmann::json menusJson(const std::vector<MenuPanel>& panels);

}  // namespace deco
