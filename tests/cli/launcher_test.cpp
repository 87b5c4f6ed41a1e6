// `deco` (apps/deco/launcher.cpp) starts deco-core beside it with glibc's malloc on 2 MiB pages
// (GLIBC_TUNABLES glibc.malloc.hugetlb=1), keeping the tunables a user set. What the running
// program became is read from /proc: its executable, its environment (as far as glibc leaves
// it: its loader cuts GLIBC_TUNABLES after the first tunable it parses), and whether malloc's
// heap asked for huge pages (the "hg" flag of the [heap] mapping in smaps). The launcher is
// linked statically, so a run pays for one dynamic loader, deco-core's (start-up, issue 16).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "../support/cli_folder.h"
#include "../support/running_deco.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

class Launcher : public CliFolder {
 protected:
  struct Started {
    std::string exe, environment;  // /proc/PID/exe resolved; /proc/PID/environ, NUL-separated
    bool hugeHeap = false;          // the [heap] mapping is madvise(MADV_HUGEPAGE)d
  };

  // What `env <environment...> deco run spin.js` (a top-level loop that runs till its 30 s
  // budget, once it has said so) became.
  Started startSpinning(const std::vector<std::string>& environment) {
    write("spin.js", "Engine.message(\"spinning\");\nfor (;;) {}\n");
    RunningDeco running(work(), "spin.js", environment, "spinning");
    Started started;
    std::error_code ec;
    started.exe = fs::read_symlink(running.proc() / "exe", ec).string();
    started.environment = readFile(running.proc() / "environ");
    std::vector<Mapping> mappings = running.mappings();
    auto heap = std::find_if(mappings.begin(), mappings.end(), [](const Mapping& m) { return m.name == "[heap]"; });
    started.hugeHeap = heap != mappings.end() && heap->hugePagesAdvised;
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
