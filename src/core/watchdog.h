// Watchdog: the backstop behind a run's time and memory limits. ScriptRuntime stops scriptal
// code itself (JavaScriptCore's execution time limit, polled; script/runtime.h), but not a loop
// inside JavaScriptCore's native code or a call that blocks: this thread looks ten times a
// second whether the work it was armed for has run past its deadline, or the process's resident
// memory past its cap, by more than a grace, and then reports the overrun — by default on
// stderr, ending the process with exit code 1 (a scriptal's fault; outputs are written
// atomically, so none is left half-written). Reusable by any process that runs scriptals: the
// CLI, a studio session's process.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace deco {

// The verdicts, as the runtime and the watchdog word them: "runaway script: a step ran longer
// than 20 s", "resident memory 1.2 GB over the limit of 1 GB (--max-memory)".
std::string runawayText(double limitSeconds);
std::string memoryText(size_t residentBytes, size_t limitBytes);
// A byte count as those messages show it: "512 MB", "1.2 GB" (units of 1024).
std::string memorySizeText(size_t bytes);
// The default --max-memory: 3/4 of the physical memory, at most 8 GiB.
size_t defaultMaxResidentBytes();

class Watchdog {
 public:
  using Clock = std::chrono::steady_clock;
  struct Options {
    size_t maxResidentBytes = 0;  // 0: no memory cap
    double graceSeconds = 2;      // how long past a deadline before the watchdog acts
    double memoryGraceSeconds = 0.5;  // how long over the memory cap
    // Called once, on the watchdog's thread, with the verdict; the default prints it on stderr,
    // removes unfinished outputs (removeUnfinishedOutputs) and ends the process with exit code 1.
    std::function<void(const std::string& verdict)> onOverrun;
  };
  explicit Watchdog(Options options);
  ~Watchdog();  // stops the thread
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Work with a deadline is under way (ScriptRuntime: a call into the scriptal during a step,
  // a load or a host call; `limitSeconds` is the limit the verdict names), until disarm().
  void arm(Clock::time_point deadline, double limitSeconds);
  void disarm();
  size_t maxResidentBytes() const { return options_.maxResidentBytes; }

 private:
  void watch();

  Options options_;
  std::atomic<Clock::rep> deadline_{0};  // since the clock's epoch; 0: disarmed
  std::atomic<double> limitSeconds_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace deco
