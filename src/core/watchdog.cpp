#include "core/watchdog.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/atomic_file.h"
#include "core/resident_memory.h"

namespace deco {

std::string memorySizeText(size_t bytes) {
  const char* units[] = {"bytes", "KB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024 && unit < 4) value /= 1024, ++unit;
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", value, units[unit]);
  return text;
}

std::string runawayText(double limitSeconds) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", limitSeconds);
  return std::string("runaway script: a step ran longer than ") + seconds + " s";
}

std::string memoryText(size_t residentBytes, size_t limitBytes) {
  return "resident memory " + memorySizeText(residentBytes) + " over the limit of " + memorySizeText(limitBytes) +
         " (--max-memory)";
}

size_t defaultMaxResidentBytes() {
  constexpr size_t kCap = size_t{8} << 30;
  long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return kCap;
  return std::min(kCap, static_cast<size_t>(pages) / 4 * 3 * static_cast<size_t>(page));
}

Watchdog::Watchdog(Options options) : options_(std::move(options)) {
  if (!options_.onOverrun)
    options_.onOverrun = [](const std::string& verdict) {
      std::fprintf(stderr, "%s\n", verdict.c_str());
      std::fflush(stderr);
      removeUnfinishedOutputs();  // as the CLI's handler: no <out>.tmp-* is left behind
      _exit(1);
    };
  thread_ = std::thread([this] { watch(); });
}

Watchdog::~Watchdog() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Watchdog::arm(Clock::time_point deadline, double limitSeconds) {
  limitSeconds_.store(limitSeconds, std::memory_order_relaxed);
  deadline_.store(std::max<Clock::rep>(deadline.time_since_epoch().count(), 1), std::memory_order_release);
}

void Watchdog::disarm() { deadline_.store(0, std::memory_order_release); }

void Watchdog::watch() {
  auto grace = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.graceSeconds));
  auto memoryGrace =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.memoryGraceSeconds));
  std::optional<Clock::time_point> overSince;  // when resident memory went over the cap
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stopping_; })) {
    auto now = Clock::now();
    Clock::rep deadline = deadline_.load(std::memory_order_acquire);
    if (deadline != 0 && now > Clock::time_point(Clock::duration(deadline)) + grace) {
      options_.onOverrun(runawayText(limitSeconds_.load(std::memory_order_relaxed)) +
                         " (ended by the watchdog: it did not return to the script runtime)");
      return;
    }
    if (options_.maxResidentBytes == 0) continue;
    std::optional<size_t> resident = residentMemoryBytes(0);
    if (!resident || *resident <= options_.maxResidentBytes) {
      overSince.reset();
      continue;
    }
    if (!overSince) overSince = now;
    if (now - *overSince >= memoryGrace) {
      options_.onOverrun(memoryText(*resident, options_.maxResidentBytes));
      return;
    }
  }
}

}  // namespace deco
