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

// Where the process is with SIGTERM (its /proc/PID/status): Blocked while deco waits for the
// server's handler (from .preinit_array on), Caught once the handler is in place; Default before
// deco's own code runs (the dynamic loader), or Gone.
enum class Sigterm { Default, Blocked, Caught, Gone };
Sigterm sigtermState(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  bool blocked = false, caught = false, read = false;
  while (std::getline(status, line)) {
    auto bit = [&](const char* field) {
      return line.starts_with(field) && (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1) & 1);
    };
    read = true;
    blocked = blocked || bit("SigBlk:");
    caught = caught || bit("SigCgt:");
  }
  if (!read) return Sigterm::Gone;
  return blocked ? Sigterm::Blocked : caught ? Sigterm::Caught : Sigterm::Default;
}

// Waits (10 s at most) until deco's own code has SIGTERM in hand: blocked or caught.
Sigterm waitUntilInHand(pid_t pid) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  Sigterm state = Sigterm::Default;
  while (std::chrono::steady_clock::now() < deadline) {
    state = sigtermState(pid);
    if (state != Sigterm::Default) return state;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return state;
}

TEST(StudioSignals, SigtermAtStartUpIsACleanStop) {
  int blockedSeen = 0;
  for (int i = 0; i < 20; ++i) {
    test::StudioProcess studio({.readUrl = false});
    Sigterm state = waitUntilInHand(studio.pid());
    ASSERT_TRUE(state == Sigterm::Blocked || state == Sigterm::Caught) << "deco never took SIGTERM in hand";
    blockedSeen += state == Sigterm::Blocked;
    // From at once to well after start-up (the server is listening after ~50 ms).
    std::this_thread::sleep_for(std::chrono::milliseconds(i * 4));
    kill(studio.pid(), SIGTERM);
    int status = studio.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "SIGTERM after " << i * 4 << " ms: "
        << (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                : "exit " + std::to_string(WEXITSTATUS(status)));
  }
  // The blocked window lasts a few ms (until the server's handler is in place): a loaded machine
  // may step over it now and then, never in all twenty starts unless deco does not block.
  EXPECT_GT(blockedSeen, 0) << "deco does not block SIGTERM at start-up";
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
