// A `deco run` that keeps running while a test reads from /proc what the program became: started
// as a child of the test (`env ENVIRONMENT… deco run SCRIPTAL --step-timeout 30 -o OUT.svg` in a
// folder), waited for until its standard error says the scriptal's message (an Engine.message
// before a top-level loop that runs till its 30 s budget), ended and reaped with the object.
// Its mappings come from /proc/PID/smaps: each one's name, resident kilobytes and whether it was
// advised for huge pages (madvise MADV_HUGEPAGE: the "hg" of its VmFlags).
#pragma once

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "read_file.h"

namespace deco::test {

struct Mapping {
  std::string name;  // a path, [heap], [stack]…, or empty (anonymous)
  size_t residentKb = 0;
  bool hugePagesAdvised = false;
};

class RunningDeco {
 public:
  RunningDeco(const std::filesystem::path& folder, const std::string& scriptal,
              const std::vector<std::string>& environment, const std::string& message) {
    std::filesystem::path said = folder / ".said";
    std::filesystem::remove(said);  // what an earlier run said
    std::vector<std::string> args = {"env"};
    args.insert(args.end(), environment.begin(), environment.end());
    args.insert(args.end(), {DECO_BINARY, "run", scriptal, "--step-timeout", "30", "-o", "out.svg"});
    pid_ = fork();
    if (pid_ == 0) {
      int in = open("/dev/null", O_RDWR), err = open(said.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || err < 0 || chdir(folder.c_str()) != 0) _exit(127);
      dup2(in, 0);
      dup2(in, 1);
      dup2(err, 2);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execvp("env", argv.data());
      _exit(127);
    }
    EXPECT_GT(pid_, 0);
    for (int i = 0; i < 1200 && readFile(said).find(message) == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    EXPECT_NE(readFile(said).find(message), std::string::npos) << "the scriptal did not say it within 30 s";
  }
  ~RunningDeco() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  RunningDeco(const RunningDeco&) = delete;
  RunningDeco& operator=(const RunningDeco&) = delete;

  std::filesystem::path proc() const { return "/proc/" + std::to_string(pid_); }

  std::vector<Mapping> mappings() const {
    std::vector<Mapping> all;
    std::istringstream smaps(readFile(proc() / "smaps"));
    for (std::string line; std::getline(smaps, line);) {
      std::istringstream fields(line);
      std::string first;
      fields >> first;
      if (first.find('-') != std::string::npos && first.back() != ':') {  // "start-end perms offset dev inode [name]"
        std::string perms, offset, device, inode;
        Mapping m;
        fields >> perms >> offset >> device >> inode >> m.name;
        all.push_back(m);
      } else if (first == "Rss:" && !all.empty()) {
        fields >> all.back().residentKb;
      } else if (first == "VmFlags:" && !all.empty()) {
        all.back().hugePagesAdvised = (" " + line + " ").find(" hg ") != std::string::npos;
      }
    }
    return all;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace deco::test
