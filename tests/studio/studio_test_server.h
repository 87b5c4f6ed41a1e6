// Studio servers for tests: TestStudio runs a StudioServer of this process on a free port (its
// own thread, stopped at the end of the test); StudioProcess runs `deco studio --port 0` as a
// child process (optionally with few file descriptors or a fixed token) and reads the URL it
// prints.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "studio/http_server.h"

namespace deco::test {

class TestStudio {
 public:
  explicit TestStudio(std::vector<std::filesystem::path> roots) {
    StudioServerOptions options;
    options.port = 0;
    options.roots = std::move(roots);
    options.stepTimeLimitSeconds = 1;
    options.sessionBinary = DECO_BINARY;  // the sessions' processes run `deco studio-session`
    server_ = std::make_unique<StudioServer>(options);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~TestStudio() {
    server_->stop();
    thread_.join();
  }
  uint16_t port() const { return server_->port(); }
  const std::string& token() const { return server_->token(); }

 private:
  std::unique_ptr<StudioServer> server_;
  std::thread thread_;
};

struct StudioProcessOptions {
  rlim_t maxFiles = 0;   // > 0: the child's RLIMIT_NOFILE
  bool readUrl = true;   // wait for the URL line
  std::string token;     // DECO_STUDIO_TOKEN (unset when empty)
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
    const char* argv[] = {DECO_BINARY, "studio", "--port", "0", nullptr};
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
      execve(DECO_BINARY, const_cast<char* const*>(argv), envp.data());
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
  pid_t pid() const { return pid_; }
  const std::string& url() const { return url_; }
  uint16_t port() const { return port_; }
  const std::string& token() const { return token_; }
  // Waits for the exit; the status as waitpid gives it.
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return status;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  bool waited_ = false;
  std::string url_, token_;
  uint16_t port_ = 0;
};

}  // namespace deco::test
