#include "studio/session_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <future>
#include <mutex>

#include "core/child_signals.h"
#include "core/resident_memory.h"
#include "studio/library_roots.h"
#include "studio/studio_session.h"

extern char** environ;

namespace deco {

namespace fs = std::filesystem;
namespace net = boost::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kChildFd = 3;

std::string u64Bytes(uint64_t v) {
  std::string s(8, '\0');
  for (int i = 0; i < 8; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

uint64_t u64Of(const std::string& s) {
  uint64_t v = 0;
  for (size_t i = 0; i < 8 && i < s.size(); ++i) v |= uint64_t{static_cast<unsigned char>(s[i])} << (8 * i);
  return v;
}

std::string megabytes(size_t bytes) { return std::to_string((bytes + (1 << 19)) >> 20) + " MB"; }

std::string describeEnd(int status) {
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    return "its process was killed by signal " + std::to_string(sig) + (name ? std::string(" (SIG") + name + ")" : "");
  }
  if (WIFEXITED(status)) return "its process exited with code " + std::to_string(WEXITSTATUS(status));
  return "its process ended";
}

}  // namespace

SessionProcess::SessionProcess(net::io_context& ioc, SessionProcessOptions options, Deliver deliver)
    : ioc_(ioc), options_(std::move(options)), deliver_(std::move(deliver)), socket_(ioc), timer_(ioc) {
  // A fresh folder only this user can enter (mkdtemp: 0700, an unpredictable name), so nobody
  // can plant a file or a link in it before the session writes there.
  std::string pattern = (fs::temp_directory_path() / ("deco-studio-" + std::to_string(options_.id) + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error("cannot create the session folder " + pattern + ": " + std::strerror(errno));
  workDir_ = pattern;
}

SessionProcess::~SessionProcess() { stop(); }

void SessionProcess::start() {
  spawn(std::nullopt, "");
  watch();
}

void SessionProcess::spawn(const std::optional<json>& restore, const std::string& reason) {
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error(std::string("cannot start a session process: socketpair: ") + std::strerror(errno));
  int childEnd = sv[1];
  if (childEnd == kChildFd) {  // dup2 onto itself would keep close-on-exec
    childEnd = fcntl(sv[1], F_DUPFD_CLOEXEC, kChildFd + 1);
    close(sv[1]);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, childEnd, kChildFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group: a terminal's Ctrl-C reaches the server, which ends its sessions.
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, static_cast<short>(POSIX_SPAWN_SETPGROUP | defaultChildSignals(attr)));
  std::string binary = options_.binary.empty() ? "/proc/self/exe" : options_.binary.string();
  std::string fd = std::to_string(kChildFd), parent = std::to_string(getpid());
  std::vector<char*> argv = {binary.data(), const_cast<char*>("studio-session"), const_cast<char*>("--fd"), fd.data(),
                             const_cast<char*>("--parent"), parent.data(), nullptr};
  pid_t pid = -1;
  int error = posix_spawn(&pid, binary.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(childEnd);
  if (error != 0) {
    close(sv[0]);
    throw std::runtime_error("cannot start a session process (" + binary + "): " + std::strerror(error));
  }
  pid_ = pid;
  ++generation_;
  written_ = 0;
  lastHeard_ = Clock::now();
  socket_ = net::local::stream_protocol::socket(ioc_, net::local::stream_protocol(), sv[0]);
  queue_.clear();
  json start = {{"id", options_.id},
                {"roots", json::array()},
                {"initial", options_.initial ? json::array({options_.initial->first, options_.initial->second}) : json(nullptr)},
                {"stepTimeLimitSeconds", options_.stepTimeLimitSeconds},
                {"strict", options_.strict},
                {"workDir", workDir_.string()},
                {"restore", restore ? *restore : json(nullptr)},
                {"restoreReason", reason}};
  for (const fs::path& root : options_.roots) start["roots"].push_back(root.string());
  for (const fs::path& folder : options_.environmentFolders) start["environmentFolders"].push_back(folder.string());
  restoring_ = restore.has_value();
  busy_ = false;
  send(FrameKind::Start, start.dump());
  readHeader();
}

void SessionProcess::send(FrameKind kind, std::string data) {
  if (stopped_ || pid_ < 0) return;
  auto header = frameHeader(kind, data.size());
  data.insert(0, header.data(), header.size());
  queue_.push_back(std::move(data));
  if (queue_.size() == 1) writeNext();
}

void SessionProcess::writeNext() {
  net::async_write(socket_, net::buffer(queue_.front()),
                   [self = shared_from_this(), generation = generation_](boost::system::error_code ec, size_t) {
                     if (generation != self->generation_ || self->stopped_) return;
                     if (ec) return;  // the read side sees the end and restarts
                     self->queue_.pop_front();
                     if (!self->queue_.empty()) self->writeNext();
                   });
}

void SessionProcess::post(const std::string& text) { send(FrameKind::Text, text); }

void SessionProcess::postError(const MessageError& error) {
  send(FrameKind::Error, json{{"message", error.message}, {"field", error.field}, {"request", error.request}}.dump());
}

void SessionProcess::written(uint64_t generation, size_t bytes) {
  if (generation != generation_) return;
  written_ += bytes;
  send(FrameKind::Written, u64Bytes(written_));
}

void SessionProcess::readHeader() {
  net::async_read(socket_, net::buffer(header_), [self = shared_from_this(), generation = generation_](boost::system::error_code ec, size_t) {
    if (generation != self->generation_ || self->stopped_) return;
    if (ec) return self->restart(describeEnd(self->end()));
    auto parsed = parseFrameHeader(self->header_.data());
    if (!parsed) return self->restart("its process sent a malformed frame");
    self->body_.assign(parsed->second, '\0');
    net::async_read(self->socket_, net::buffer(self->body_), [self, generation, kind = parsed->first](boost::system::error_code ec, size_t) {
      if (generation != self->generation_ || self->stopped_) return;
      if (ec) return self->restart(describeEnd(self->end()));
      self->received(kind, std::move(self->body_));
      if (generation == self->generation_ && !self->stopped_) self->readHeader();
    });
  });
}

void SessionProcess::received(FrameKind kind, std::string data) {
  lastHeard_ = Clock::now();
  switch (kind) {
    case FrameKind::Text: deliver_(false, std::move(data), generation_); break;
    case FrameKind::Binary: deliver_(true, std::move(data), generation_); break;
    case FrameKind::Journal: {
      json change = json::parse(data, nullptr, false);
      if (change.is_object()) mergeJournal(change);
      break;
    }
    case FrameKind::Busy: busy_ = data == "1"; break;
    case FrameKind::Restored:
      restoring_ = false;
      failedRestores_ = 0;
      break;
    default: break;  // Alive: heard
  }
  announceBusy();
}

void SessionProcess::announceBusy() {
  double silent = std::chrono::duration<double>(Clock::now() - lastHeard_).count();
  bool busy = pid_ > 0 && (busy_ || silent > options_.busyAfterSeconds);
  if (busy == announcedBusy_) return;
  announcedBusy_ = busy;
  // Generation 0 is no process's: the process did not send it, so it is not in its flow control.
  deliver_(false, json{{"type", "busy"}, {"busy", busy}}.dump(), 0);
}

void SessionProcess::mergeJournal(const json& change) {
  const json* events = change.contains("events") && change["events"].is_array() ? &change["events"] : nullptr;
  if (!events || !change.contains("base") || !change["base"].is_number_unsigned()) return;
  size_t base = change["base"];
  if (change.contains("open")) {
    journal_ = change;
    journal_.erase("base");
    return;
  }
  if (!journal_.contains("open") || base > journal_["events"].size()) return;
  json& held = journal_["events"];
  held.erase(held.begin() + static_cast<std::ptrdiff_t>(base), held.end());
  for (const json& e : *events) held.push_back(e);
}

void SessionProcess::watch() {
  timer_.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.watchSeconds)));
  timer_.async_wait([weak = weak_from_this()](boost::system::error_code ec) {
    auto self = weak.lock();
    if (ec || !self || self->stopped_) return;
    if (self->pid_ > 0) {
      std::optional<size_t> resident = residentMemoryBytes(self->pid_);
      double silent = std::chrono::duration<double>(Clock::now() - self->lastHeard_).count();
      if (resident && *resident > self->options_.maxMemoryBytes)
        self->restart("it used " + megabytes(*resident) + ", over the limit of " + megabytes(self->options_.maxMemoryBytes) +
                      " (deco studio --max-memory)");
      else if (!self->busy_ && silent > self->options_.stepTimeLimitSeconds + self->options_.graceSeconds)
        self->restart("it ran " + std::to_string(static_cast<int>(std::lround(silent))) + " s without answering");
    }
    if (!self->stopped_) {
      self->announceBusy();
      self->watch();
    }
  });
}

int SessionProcess::end() {
  int status = 0;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  boost::system::error_code ec;
  socket_.close(ec);
  return status;
}

void SessionProcess::restart(const std::string& reason) {
  end();
  std::string why = "the session was stopped: " + reason;
  // A process that ends while it restores: the journal, then the scriptal afresh, then nothing.
  failedRestores_ = restoring_ ? failedRestores_ + 1 : 0;
  json restore = journal_;
  if (failedRestores_ == 1 && restore.contains("open")) restore["fresh"] = true;
  if (failedRestores_ >= 2) restore = json::object();
  if (failedRestores_ >= 3) {
    deliver_(false, logMessage(LogLevel::Error, why + "; it could not be restarted: reload the page").dump(), generation_);
    return;
  }
  try {
    spawn(restore, why);
  } catch (const std::exception& e) {
    deliver_(false, logMessage(LogLevel::Error, why + "; " + e.what()).dump(), generation_);
  }
}

void SessionProcess::stop() {
  if (stopped_) return;
  stopped_ = true;
  end();
  timer_.cancel();
  std::error_code fec;
  fs::remove_all(workDir_, fec);
}

int runSessionProcess(int fd, pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) return 0;  // the server is gone already
  close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);  // nothing of the server's but this socket
  std::optional<SessionFrame> startFrame = readFrame(fd);
  if (!startFrame || startFrame->kind != FrameKind::Start) return 2;
  json start = json::parse(startFrame->data);
  LibraryRoots roots(start.at("roots").get<std::vector<fs::path>>());
  StudioSessionConfig config;
  config.id = start.at("id");
  config.roots = &roots;
  if (!start.at("initial").is_null()) config.initial = start["initial"].get<std::pair<size_t, std::string>>();
  config.stepTimeLimitSeconds = start.at("stepTimeLimitSeconds");
  config.strict = start.at("strict");
  config.workDir = start.at("workDir").get<std::string>();
  if (start.contains("environmentFolders"))
    config.environmentFolders = start["environmentFolders"].get<std::vector<fs::path>>();
  if (!start.at("restore").is_null()) config.restore = start["restore"];
  config.restoreReason = start.at("restoreReason");

  // Written by the session's thread only; `written` by the reader (this thread).
  std::atomic<uint64_t> sent{0}, written{0};
  Clock::time_point lastFrame = Clock::now();
  bool restoring = config.restore.has_value();
  auto frame = [&](FrameKind kind, std::string_view data) {
    writeFrame(fd, kind, data);
    lastFrame = Clock::now();
  };
  auto alive = [&] {
    if (Clock::now() - lastFrame > std::chrono::milliseconds(100)) frame(FrameKind::Alive, {});
  };
  Outbox outbox{[&](bool binary, std::string data) {
                  sent += data.size();
                  frame(binary ? FrameKind::Binary : FrameKind::Text, data);
                },
                [&] { return static_cast<size_t>(sent - written); },
                [&](const json* change) {
                  if (change) frame(FrameKind::Journal, change->dump());
                  if (restoring) frame(FrameKind::Restored, {});  // the first checkpoint follows the restore
                  restoring = false;
                  alive();
                },
                alive,
                [&](bool busy) { frame(FrameKind::Busy, busy ? "1" : "0"); }};
  auto session = std::make_shared<StudioSession>(config, std::move(outbox));
  std::promise<void> finished;
  session->start([&finished] { finished.set_value(); });
  while (std::optional<SessionFrame> f = readFrame(fd)) {
    if (f->kind == FrameKind::Text) {
      session->post(std::move(f->data));
    } else if (f->kind == FrameKind::Error) {
      json e = json::parse(f->data, nullptr, false);
      if (e.is_object()) session->postError({e.value("message", ""), e.value("field", ""), e.value("request", "")});
    } else if (f->kind == FrameKind::Written) {
      written = u64Of(f->data);
    }
  }
  session->stop();
  session.reset();
  finished.get_future().wait();
  return 0;
}

}  // namespace deco
