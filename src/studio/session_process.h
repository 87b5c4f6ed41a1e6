// SessionProcess: one studio session (StudioSession) in a child process of the server
// (docs/studio-protocol.md, "Session processes"), so that what a scriptal does there — a native
// loop, an allocation without end, a crash — cannot hang, bloat or end the server. The server
// spawns the deco binary as `deco studio-session --fd 3 --parent PID` (a subcommand --help does
// not list) over a socket pair (session_frames.h), relays the client's messages to it and its
// messages back, and keeps what outlives the process: the session's work folder (dropped files)
// and its journal (the scriptal open, its menu presets, the recording as of the last input whose
// steps completed). It watches the process: when it dies, stops answering for longer than the
// step time budget and a grace, or its resident memory passes the cap, it is killed and a new
// one restores the journal (without the input that was running) and tells the user in a `log`.
// runSessionProcess is the child's side.
#pragma once

#include <sys/types.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/steady_timer.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/watchdog.h"
#include "studio/client_message.h"
#include "studio/session_frames.h"

namespace deco {

struct SessionProcessOptions {
  std::filesystem::path binary;  // the deco binary; empty: this process's own (/proc/self/exe)
  uint64_t id = 0;
  std::vector<std::filesystem::path> roots;
  std::vector<std::filesystem::path> environmentFolders;  // deco studio --env-path
  std::optional<std::pair<size_t, std::string>> initial;
  double stepTimeLimitSeconds = 2;
  size_t maxMemoryBytes = defaultMaxResidentBytes();  // --max-memory, per session
  bool strict = false;  // --strict (StudioSessionConfig::strict)
  // A process that sends nothing for stepTimeLimitSeconds + graceSeconds is stopped (an idle
  // one sends a sign of life at least every ~300 ms); not during a pattern fill or an export.
  double graceSeconds = 5;
  double watchSeconds = 0.1;  // how often the memory is looked at
  // The page hears `busy` (true) when the process has said nothing for this long (a slow step;
  // an idle one speaks every ~300 ms) or is in a pattern fill or an export, and false when that ends.
  double busyAfterSeconds = 0.75;
};

class SessionProcess : public std::enable_shared_from_this<SessionProcess> {
 public:
  // A message of the session for the client; `generation` counts the processes (from 1), for
  // written().
  using Deliver = std::function<void(bool binary, std::string data, uint64_t generation)>;

  SessionProcess(boost::asio::io_context& ioc, SessionProcessOptions options, Deliver deliver);
  ~SessionProcess();  // stop()
  SessionProcess(const SessionProcess&) = delete;
  SessionProcess& operator=(const SessionProcess&) = delete;

  // Everything on the io_context's thread. start() spawns the first process (throws
  // std::runtime_error when it cannot).
  void start();
  void post(const std::string& text);  // a client text message
  void postError(const MessageError& error);
  // The connection wrote `bytes` of a message that `generation` delivered (flow control: the
  // session does not tick while too much waits to be written).
  void written(uint64_t generation, size_t bytes);
  // Kills the process for good and removes the work folder.
  void stop();
  pid_t pid() const { return pid_; }

 private:
  void spawn(const std::optional<nlohmann::json>& restore, const std::string& reason);
  void send(FrameKind kind, std::string data);
  void writeNext();
  void readHeader();
  void received(FrameKind kind, std::string data);
  void mergeJournal(const nlohmann::json& change);
  void watch();
  void announceBusy();  // a `busy` message to the page when its value changed
  // Kills the process (if alive) and waits for it; its wait status.
  int end();
  void restart(const std::string& reason);

  boost::asio::io_context& ioc_;
  SessionProcessOptions options_;
  Deliver deliver_;
  std::filesystem::path workDir_;
  boost::asio::local::stream_protocol::socket socket_;
  boost::asio::steady_timer timer_;
  pid_t pid_ = -1;
  uint64_t generation_ = 0;
  uint64_t written_ = 0;  // bytes of this generation's messages written to the client
  std::array<char, kFrameHeaderBytes> header_{};
  std::string body_;
  std::deque<std::string> queue_;  // frames for the process, each header and data
  std::chrono::steady_clock::time_point lastHeard_;
  nlohmann::json journal_ = nlohmann::json::object();  // no "open": nothing was opened
  bool restoring_ = false;  // the process restores a journal and has not said it is done
  bool busy_ = false;       // in a fill or an export: only the memory cap applies
  bool announcedBusy_ = false;  // what the page was last told
  int failedRestores_ = 0;  // processes in a row that ended while restoring
  bool stopped_ = false;
};

// The child: reads the Start frame from `fd`, runs the StudioSession it describes, relays frames
// until the server closes the socket; dies with its parent (PR_SET_PDEATHSIG). Returns the exit
// code.
int runSessionProcess(int fd, pid_t parent);

}  // namespace deco
