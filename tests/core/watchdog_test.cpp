// The watchdog (core/watchdog.h), the backstop behind the runtime's limits, and resident memory
// (core/resident_memory.h) as it measures it. Its verdicts go to a test callback here, not to
// the default that ends the process.
#include "core/watchdog.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <future>

#include "core/resident_memory.h"

namespace deco {
namespace {

using namespace std::chrono_literals;

struct Verdicts {
  std::promise<std::string> first;
  Watchdog::Options options(size_t maxResidentBytes = 0) {
    Watchdog::Options o;
    o.maxResidentBytes = maxResidentBytes;
    o.graceSeconds = 0.2;
    o.memoryGraceSeconds = 0.2;
    o.onOverrun = [this](const std::string& verdict) { first.set_value(verdict); };
    return o;
  }
};

TEST(Watchdog, WorkPastItsDeadlineAndTheGraceIsAnOverrun) {
  Verdicts v;
  std::future<std::string> verdict = v.first.get_future();
  Watchdog watchdog(v.options());
  watchdog.arm(Watchdog::Clock::now() + 100ms, 1.5);
  ASSERT_EQ(verdict.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(verdict.get(),
            "runaway script: a step ran longer than 1.5 s (ended by the watchdog: it did not return to the script "
            "runtime)");
}

TEST(Watchdog, DisarmedWorkIsNeverAnOverrun) {
  Verdicts v;
  std::future<std::string> verdict = v.first.get_future();
  Watchdog watchdog(v.options());
  watchdog.arm(Watchdog::Clock::now(), 1);
  watchdog.disarm();
  EXPECT_EQ(verdict.wait_for(700ms), std::future_status::timeout);
}

TEST(Watchdog, ResidentMemoryOverTheCapIsAnOverrun) {
  Verdicts v;
  std::future<std::string> verdict = v.first.get_future();
  Watchdog watchdog(v.options(1 << 20));  // this test process holds more than 1 MB
  ASSERT_EQ(verdict.wait_for(10s), std::future_status::ready);
  std::string text = verdict.get();
  EXPECT_EQ(text.rfind("resident memory ", 0), 0u) << text;
  EXPECT_NE(text.find(" over the limit of 1 MB (--max-memory)"), std::string::npos) << text;
}

TEST(Watchdog, SizesAndTheDefaultCap) {
  EXPECT_EQ(memorySizeText(300u << 20), "300 MB");
  EXPECT_EQ(memorySizeText((size_t{12} << 30) / 10), "1.2 GB");
  EXPECT_EQ(memoryText(size_t{1288} << 20, size_t{1} << 30), "resident memory 1.26 GB over the limit of 1 GB (--max-memory)");
  EXPECT_GT(defaultMaxResidentBytes(), size_t{64} << 20);
  EXPECT_LE(defaultMaxResidentBytes(), size_t{8} << 30);
}

TEST(ResidentMemory, OfThisProcessAndOfNone) {
  std::optional<size_t> self = residentMemoryBytes(0);
  ASSERT_TRUE(self.has_value());
  EXPECT_GT(*self, size_t{1} << 20);
  std::optional<size_t> byPid = residentMemoryBytes(getpid());
  ASSERT_TRUE(byPid.has_value());
  EXPECT_GT(*byPid, *self / 2);
  EXPECT_FALSE(residentMemoryBytes(-5).has_value());
}

}  // namespace
}  // namespace deco
