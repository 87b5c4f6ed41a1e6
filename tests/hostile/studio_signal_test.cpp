// SIGTERM right after `deco studio` starts ends it cleanly (exit 0), not by the signal (issue:
// one in its first ~50 ms killed it, exit 143): deco blocks SIGINT/SIGTERM before its libraries'
// constructors run (.preinit_array) until the server's handler is in place. Before that, while
// the dynamic loader maps the libraries, no code of the program runs and a SIGTERM has its
// default effect: the test sends it from the moment the block is in place (the process's
// /proc status shows it). Other subcommands still end on SIGTERM.
#include <gtest/gtest.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../studio/studio_test_server.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

// True once the process blocks SIGTERM (its SigBlk mask in /proc/PID/status), false when it
// has not within 10 s or is gone.
bool blocksSigterm(pid_t pid) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
      if (line.starts_with("SigBlk:") && (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1) & 1)) return true;
    if (!status.eof()) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return false;
}

TEST(StudioSignals, SigtermAtStartUpIsACleanStop) {
  for (int i = 0; i < 20; ++i) {
    test::StudioProcess studio({.readUrl = false});
    ASSERT_TRUE(blocksSigterm(studio.pid())) << "deco does not block SIGTERM at start-up";
    // From at once to well after start-up (the server is listening after ~50 ms).
    std::this_thread::sleep_for(std::chrono::milliseconds(i * 4));
    kill(studio.pid(), SIGTERM);
    int status = studio.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "SIGTERM after " << i * 4 << " ms: "
        << (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                : "exit " + std::to_string(WEXITSTATUS(status)));
  }
}

TEST(StudioSignals, SigtermStillEndsDecoRun) {
  std::filesystem::path folder = test::makeTestFolder();
  std::string scriptal = (folder / "forever.js").string();
  std::ofstream(scriptal) << "function M() {}\nM.prototype.produce = function () { for (;;) {} }\n"
                             "M.prototype.render = function (api) {}\nEngine.addModule(new M())\n";
  pid_t pid = fork();
  if (pid == 0) {
    int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(DECO_BINARY, DECO_BINARY, "run", scriptal.c_str(), "-o", (folder / "out.svg").c_str(), "--step-timeout", "60",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace deco
