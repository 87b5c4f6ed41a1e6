// Studio servers for tests and the studio bench: TestStudio runs a StudioServer of this process
// on a free port (its own thread, stopped when it goes); StudioProcess runs `deco studio --port 0`
// as a child process (optionally with more arguments, few file descriptors or a fixed token) and
// reads the URL it prints.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "studio/http_server.h"

namespace deco::test {

class TestStudio {
 public:
  // Serves `roots` with a step budget of 1 s, its sessions run by DECO_BINARY (`deco
  // studio-session`); `adjust` changes any option before the server starts.
  explicit TestStudio(std::vector<std::filesystem::path> roots,
                      const std::function<void(StudioServerOptions&)>& adjust = {}) {
    StudioServerOptions options;
    options.port = 0;
    options.roots = std::move(roots);
    options.stepTimeLimitSeconds = 1;
    options.sessionBinary = DECO_BINARY;
    if (adjust) adjust(options);
    server_ = std::make_unique<StudioServer>(options);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~TestStudio() {
    server_->stop();
    thread_.join();
  }
  TestStudio(const TestStudio&) = delete;
  TestStudio& operator=(const TestStudio&) = delete;
  uint16_t port() const { return server_->port(); }
  const std::string& token() const { return server_->token(); }

 private:
  std::unique_ptr<StudioServer> server_;
  std::thread thread_;
};

struct StudioProcessOptions {
  std::vector<std::string> args = {};  // after `deco studio --port 0`
  rlim_t maxFiles = 0;                 // > 0: the child's RLIMIT_NOFILE
  bool readUrl = true;                 // wait for the URL line
  std::string token = {};              // DECO_STUDIO_TOKEN (unset when empty)
};

class StudioProcess {
 public:
  explicit StudioProcess(const StudioProcessOptions& o = {}) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
      if (!std::string_view(*e).starts_with("DECO_STUDIO_TOKEN=")) env.emplace_back(*e);
    if (!o.token.empty()) env.push_back("DECO_STUDIO_TOKEN=" + o.token);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> args = {DECO_BINARY, "studio", "--port", "0"};
    args.insert(args.end(), o.args.begin(), o.args.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      close_range(3, ~0u, 0);  // none of the test's own descriptors
      if (o.maxFiles > 0) {
        rlimit limit{o.maxFiles, o.maxFiles};
        setrlimit(RLIMIT_NOFILE, &limit);
      }
      execve(DECO_BINARY, argv.data(), envp.data());
      _exit(127);
    }
    close(out[1]);
    out_ = out[0];
    if (!o.readUrl) return;
    char c;
    while (read(out_, &c, 1) == 1 && c != '\n') url_ += c;
    if (url_.starts_with("http://127.0.0.1:")) port_ = static_cast<uint16_t>(std::stoi(url_.substr(17)));
    size_t at = url_.find("?token=");
    if (at != std::string::npos) token_ = url_.substr(at + 7);
  }
  ~StudioProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
  }
  StudioProcess(const StudioProcess&) = delete;
  StudioProcess& operator=(const StudioProcess&) = delete;
  pid_t pid() const { return pid_; }
  const std::string& url() const { return url_; }  // empty, or not a URL, when it failed to start
  uint16_t port() const { return port_; }
  const std::string& token() const { return token_; }
  // The exit status (as waitpid gives it) within `seconds`, or nullopt: still running then.
  std::optional<int> waitFor(double seconds) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    waited_ = true;
    return status;
  }
  // Waits for the exit, however long it takes.
  int wait() { return *waitFor(std::numeric_limits<double>::infinity()); }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  bool waited_ = false;
  std::string url_, token_;
  uint16_t port_ = 0;
};

}  // namespace deco::test
