// `deco` (apps/deco/launcher.cpp) starts deco-core beside it with glibc's malloc on 2 MiB pages
// (GLIBC_TUNABLES glibc.malloc.hugetlb=1), keeping the tunables a user set. What the running
// program became is read from /proc: its executable, its environment (as far as glibc leaves
// it: its loader cuts GLIBC_TUNABLES after the first tunable it parses), and whether malloc's
// heap asked for huge pages (the "hg" flag of the [heap] mapping in smaps). The launcher is
// linked statically, so a run pays for one dynamic loader, deco-core's (start-up, issue 16).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

class Launcher : public CliFolder {
 protected:
  struct Started {
    std::string exe, environment;  // /proc/PID/exe resolved; /proc/PID/environ, NUL-separated
    bool hugeHeap = false;          // the [heap] mapping is madvise(MADV_HUGEPAGE)d
  };

  // Starts `env <environment...> deco run spin.js` (a top-level loop that runs till its 30 s
  // budget, once it has said so) as a child of this test, reads what the program it became was
  // started with, and ends and reaps it.
  Started startSpinning(const std::vector<std::string>& environment) {
    write("spin.js", "Engine.message(\"spinning\");\nfor (;;) {}\n");
    fs::path said = root_ / "said";
    fs::remove(said);
    std::vector<std::string> args = {"env"};
    args.insert(args.end(), environment.begin(), environment.end());
    args.insert(args.end(), {DECO_BINARY, "run", "spin.js", "--step-timeout", "30", "-o", "spin.svg"});
    pid_t pid = fork();
    if (pid == 0) {
      int in = open("/dev/null", O_RDWR), err = open(said.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || err < 0 || chdir(work().c_str()) != 0) _exit(127);
      dup2(in, 0);
      dup2(in, 1);
      dup2(err, 2);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execvp("env", argv.data());
      _exit(127);
    }
    EXPECT_GT(pid, 0);
    for (int i = 0; i < 1200 && readFile(said).find("spinning") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    EXPECT_NE(readFile(said).find("spinning"), std::string::npos) << "the scriptal did not start within 30 s";
    Started started;
    fs::path proc = "/proc/" + std::to_string(pid);
    std::error_code ec;
    started.exe = fs::read_symlink(proc / "exe", ec).string();
    started.environment = readFile(proc / "environ");
    std::string maps = readFile(proc / "smaps");
    size_t heap = maps.find("[heap]");
    size_t flags = heap == std::string::npos ? heap : maps.find("VmFlags:", heap);
    if (flags != std::string::npos) started.hugeHeap = maps.substr(flags, maps.find('\n', flags) - flags).find(" hg") != std::string::npos;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    return started;
  }
};

TEST_F(Launcher, StartsTheProgramBesideItWithMallocOnHugePages) {
  Started s = startSpinning({"-u", "GLIBC_TUNABLES"});
  EXPECT_EQ(fs::path(s.exe).filename(), "deco-core");
  EXPECT_EQ(fs::path(s.exe).parent_path(), fs::canonical(DECO_BINARY).parent_path());
  EXPECT_NE(s.environment.find(std::string("GLIBC_TUNABLES=glibc.malloc.hugetlb=1") + '\0'), std::string::npos);
  EXPECT_TRUE(s.hugeHeap);
}

TEST_F(Launcher, KeepsTheTunablesTheUserSet) {
  Started s = startSpinning({"GLIBC_TUNABLES=glibc.malloc.tcache_count=0"});
  EXPECT_NE(s.environment.find("GLIBC_TUNABLES=glibc.malloc.tcache_count=0"), std::string::npos);
  EXPECT_TRUE(s.hugeHeap);
  s = startSpinning({"GLIBC_TUNABLES=glibc.malloc.hugetlb=0"});
  EXPECT_EQ(fs::path(s.exe).filename(), "deco-core");
  EXPECT_FALSE(s.hugeHeap) << "their own choice for huge pages stands";
}

// A dynamic loader says once how long it took to start (LD_DEBUG=statistics), each line under
// its process id: the launcher and deco-core share one (an exec), `timeout` around them has its
// own.
TEST_F(Launcher, NeedsNoDynamicLoaderOfItsOwn) {
  CliRun r = runDeco(work(), "--version", root_, 60, "LD_DEBUG=statistics");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  static const std::regex started(R"((\d+):\s+total startup time in dynamic loader)");
  std::map<std::string, int> loaders;  // process id → the loaders that started in it
  for (std::sregex_iterator m(r.err.begin(), r.err.end(), started), end; m != end; ++m) ++loaders[(*m)[1]];
  ASSERT_FALSE(loaders.empty()) << "deco-core is linked dynamically: " << r.err;
  for (const auto& [pid, count] : loaders) EXPECT_EQ(count, 1) << "process " << pid << ": " << r.err;
}

}  // namespace
}  // namespace deco::test
