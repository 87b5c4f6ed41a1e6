// Tests of CommandData (src/render/command_data.h), the doubles of a CommandList: the vector API
// its readers and writers use (append, insert anywhere, also of its own elements, resize with
// zeros, at, copies and moves, equality with a vector), clear keeping the capacity, a large
// array staying at a 2 MB boundary (its huge pages) as it grows, and a CommandWatch hearing of
// every write over what it reads, of reallocations, moves and the array's end, and a large
// array told the size it is about to reach (populateAhead) having its pages up to there made
// resident by another thread, none further, and growing intact meanwhile (or, with no thread to
// be had, left to its writer).
#include "render/command_data.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../support/resident_pages.h"

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif

namespace deco {
namespace {

constexpr size_t kHugePage = size_t{2} << 20, kDoublesPerPage = kHugePage / sizeof(double);

std::vector<double> asVector(const CommandData& d) { return {d.begin(), d.end()}; }

// The process's mapped address space (VmSize), in bytes.
size_t mappedBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmSize:", 0) == 0) return std::stoul(line.substr(7)) * 1024;
  throw std::runtime_error("no VmSize in /proc/self/status");
}

TEST(CommandData, AppendsAndInsertsLikeAVector) {
  CommandData d{1, 2, 3};
  d.push_back(4);
  d.append({5, 6});
  d.insert(d.begin() + 1, {10, 11});
  EXPECT_EQ(asVector(d), (std::vector<double>{1, 10, 11, 2, 3, 4, 5, 6}));
  double* extended = d.extend(2);
  extended[0] = 7, extended[1] = 8;
  EXPECT_EQ(d.size(), 10u);
  EXPECT_EQ(d.back(), 8);
}

TEST(CommandData, TakesItsOwnElementsAtTheEndAndInTheMiddle) {
  CommandData d;
  for (double v = 0; v < 100; ++v) d.push_back(v);
  d.append(std::span<const double>(d.data(), 100));  // grows while reading itself
  ASSERT_EQ(d.size(), 200u);
  for (size_t i = 0; i < 200; ++i) ASSERT_EQ(d[i], static_cast<double>(i % 100)) << i;
  CommandData m{1, 2, 3, 4};
  m.insert(m.begin() + 2, m.begin(), m.end());
  EXPECT_EQ(asVector(m), (std::vector<double>{1, 2, 1, 2, 3, 4, 3, 4}));
}

TEST(CommandData, ResizeFillsZerosAndShrinks) {
  CommandData d{1, 2};
  d.resize(4);
  EXPECT_EQ(asVector(d), (std::vector<double>{1, 2, 0, 0}));
  d.resize(1);
  EXPECT_EQ(asVector(d), (std::vector<double>{1}));
}

TEST(CommandData, AtRefusesAnIndexPastTheEnd) {
  CommandData d{1, 2};
  EXPECT_EQ(d.at(1), 2);
  EXPECT_THROW((void)d.at(2), std::out_of_range);
}

TEST(CommandData, CopiesAreIndependentAndMovesTakeTheBuffer) {
  CommandData a{1, 2, 3};
  CommandData b = a;
  b[0] = 9;
  EXPECT_EQ(a, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(b, (std::vector<double>{9, 2, 3}));
  const double* buffer = b.data();
  CommandData c = std::move(b);
  EXPECT_EQ(c.data(), buffer);
  EXPECT_TRUE(b.empty());
  a = c;
  EXPECT_EQ(a, c);
  a = {5};
  EXPECT_EQ(a, (std::vector<double>{5}));
  EXPECT_FALSE(a == c);
}

TEST(CommandData, ClearKeepsTheCapacityForTheNextRecording) {
  CommandData d;
  for (int i = 0; i < 1000; ++i) d.push_back(i);
  const double* buffer = d.data();
  size_t capacity = d.capacity();
  d.clear();
  EXPECT_TRUE(d.empty());
  for (int i = 0; i < 1000; ++i) d.push_back(i);
  EXPECT_EQ(d.data(), buffer);
  EXPECT_EQ(d.capacity(), capacity);
}

TEST(CommandData, ALargeArrayStaysAtA2MBBoundaryAsItGrows) {
  CommandData d;
  for (int growth = 0; growth < 3; ++growth) {
    while (d.size() < (size_t{1} << 20) || d.size() < d.capacity()) d.push_back(1);  // full, 8 MB and more
    d.push_back(2);  // grows it
    EXPECT_EQ(reinterpret_cast<uintptr_t>(d.data()) % kHugePage, 0u) << "at " << d.size() << " doubles";
  }
  EXPECT_EQ(d[0], 1);
  EXPECT_EQ(d.back(), 2);
}

// Whether this kernel populates pages on advice (Linux 5.14 and later).
bool populatesOnAdvice(void* mapped) { return madvise(mapped, 0, MADV_POPULATE_WRITE) == 0 || errno != EINVAL; }

// Whether the huge page `page` of `d` becomes resident (the other thread populates it).
bool becomesResident(const CommandData& d, size_t page) {
  return test::becomeResident(d.data() + page * kDoublesPerPage, kHugePage);
}

// The resident 4 KB pages of `d` from its huge page `page` to the end of its capacity.
size_t residentFrom(const CommandData& d, size_t page) {
  return test::residentPages(d.data() + page * kDoublesPerPage, (d.capacity() - page * kDoublesPerPage) * sizeof(double));
}

TEST(CommandData, PopulateAheadMakesThePagesUpToTheSizeAskedResidentAndNoneFurther) {
  CommandData d;
  d.reserve(64 * kDoublesPerPage);
  d.resize(4 * kDoublesPerPage + kDoublesPerPage / 2);  // 9 MB: into its page 4
  if (!populatesOnAdvice(d.data())) GTEST_SKIP() << "the kernel does not populate pages on advice";
  ASSERT_EQ(residentFrom(d, 5), 0u);
  d.populateAhead(20 * kDoublesPerPage);  // 40 MB: up to the end of page 19
  ASSERT_EQ(d.capacity(), 64 * kDoublesPerPage);
  EXPECT_TRUE(becomesResident(d, 19)) << "the last page asked for";
  EXPECT_EQ(test::residentPages(d.data() + 5 * kDoublesPerPage, 15 * kHugePage), 15 * kHugePage / 4096)
      << "the pages between the size and the size asked for";
  EXPECT_EQ(residentFrom(d, 20), 0u) << "pages further on";
  EXPECT_EQ(d.size(), 4 * kDoublesPerPage + kDoublesPerPage / 2);
}

TEST(CommandData, ALargeArrayGrowsIntactWhileItsPagesArePopulatedAhead) {
  CommandData d;
  size_t n = 34 * kDoublesPerPage + kDoublesPerPage / 2;  // into page 34: past the 64 MB asked for, so it grows while they are populated
  for (size_t i = 0; i < 5 * kDoublesPerPage; ++i) d.push_back(static_cast<double>(i));
  d.populateAhead(32 * kDoublesPerPage);
  for (size_t i = d.size(); i < n; ++i) d.push_back(static_cast<double>(i));
  ASSERT_EQ(d.size(), n);
  size_t wrong = 0;
  for (size_t i = 0; i < n; ++i) wrong += d[i] != static_cast<double>(i);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(residentFrom(d, 35), 0u) << "pages past the writer's and the size asked for";
}

TEST(CommandData, ALargeArrayGivesBackThePagesPopulatedAheadThatItsWriterDidNotReach) {
  CommandData d;
  d.reserve(64 * kDoublesPerPage);
  d.resize(4 * kDoublesPerPage + kDoublesPerPage / 2);
  if (!populatesOnAdvice(d.data())) GTEST_SKIP() << "the kernel does not populate pages on advice";
  d.populateAhead(30 * kDoublesPerPage);
  d.populateAhead(20 * kDoublesPerPage);  // a second guess, smaller: the first one's pages go too
  ASSERT_TRUE(becomesResident(d, 19));
  for (size_t i = d.size(); i < 10 * kDoublesPerPage + kDoublesPerPage / 2; ++i) d.push_back(static_cast<double>(i));
  d.releaseUnreached();
  EXPECT_EQ(residentFrom(d, 11), 0u) << "pages past the writer's";
  EXPECT_EQ(test::residentPages(d.data() + 5 * kDoublesPerPage, 6 * kHugePage), 6 * kHugePage / 4096)
      << "the pages written";
  EXPECT_EQ(d.back(), static_cast<double>(10 * kDoublesPerPage + kDoublesPerPage / 2 - 1));
}

TEST(CommandData, PopulateAheadGrowsALargeArrayAsWritingWouldAndLeavesASmallOneAlone) {
  CommandData d;
  d.resize(5 * kDoublesPerPage);  // 10 MB
  size_t capacity = d.capacity();
  d.populateAhead(2 * kDoublesPerPage);  // less than it holds
  EXPECT_EQ(d.capacity(), capacity);
  d.populateAhead(capacity + 1);  // one more: it doubles, as a write would make it
  EXPECT_EQ(d.capacity(), 2 * capacity);
  EXPECT_EQ(d.size(), 5 * kDoublesPerPage);
  CommandData small{1, 2, 3};
  size_t smallCapacity = small.capacity();
  small.populateAhead(1000);  // 8 KB: nothing
  EXPECT_EQ(small.capacity(), smallCapacity);
  EXPECT_EQ(small.size(), 3u);
}

// No thread to be had (here: an address-space limit leaves no room for a thread's stack): the
// array is not populated ahead, and its writer goes on, faulting the pages in itself. Exits 0
// when it did, 1 when populateAhead threw.
[[noreturn]] void populateAheadWithoutRoomForAThread() {
  CommandData d;
  d.reserve(64 * kDoublesPerPage);
  d.resize(4 * kDoublesPerPage);
  rlimit limit{};
  limit.rlim_cur = mappedBytes() + (size_t{1} << 20);
  limit.rlim_max = RLIM_INFINITY;
  if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(3);
  try {
    d.populateAhead(20 * kDoublesPerPage);
    for (size_t i = 0; i < kDoublesPerPage; ++i) d.push_back(1);
  } catch (...) {
    std::_Exit(1);
  }
  std::_Exit(d.size() == 5 * kDoublesPerPage ? 0 : 2);
}

TEST(CommandData, PopulateAheadWithoutAThreadToBeHadLeavesTheWritingToItsWriter) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // a fresh process: no thread stacks cached
  EXPECT_EXIT(populateAheadWithoutRoomForAThread(), ::testing::ExitedWithCode(0), "");
}

// A watch that reads the doubles from `guard` on: once a write reaches them it has them, as the
// engine's copy of a module's calls out of the frame does, and needs no more warnings.
struct LoggingWatch : CommandWatch {
  size_t guard = SIZE_MAX;
  std::vector<std::pair<size_t, size_t>> asked;
  std::vector<const CommandData*> moves;
  size_t overwriting(const CommandData&, size_t from, size_t to) override {
    asked.emplace_back(from, to);
    if (to <= guard) return guard;
    guard = SIZE_MAX;
    return SIZE_MAX;
  }
  void movedTo(CommandData* data) override { moves.push_back(data); }
};

// The watch outlives the array in these tests: the array's end tells it so.
TEST(CommandWatch, IsAskedOnlyBeforeAWriteReachesTheLimitItGave) {
  LoggingWatch w;
  w.guard = 5;
  CommandData d;
  d.reserve(64);
  d.append({1, 2, 3});
  d.watch(&w);
  d.push_back(4);  // past the size it watched from: asked, answers 5
  d.push_back(5);  // below 5: not asked
  d.push_back(6);  // reaches 5: asked
  d.push_back(7);
  EXPECT_EQ(w.asked, (std::vector<std::pair<size_t, size_t>>{{3, 4}, {5, 6}}));
  EXPECT_EQ(asVector(d), (std::vector<double>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(CommandWatch, IsAskedBeforeAnInsertOrAWriteAfterClearGoesOverWhatTheArrayHeld) {
  LoggingWatch w;
  CommandData d;
  d.reserve(64);
  d.append({1, 2, 3, 4});
  d.watch(&w);
  d.insert(d.begin() + 1, {9});  // moves 2, 3, 4 up: from 1 to the new size
  d.clear();
  d.push_back(7);  // over what the array held
  d.resize(0);
  d.resize(2);  // zeros are writes too
  EXPECT_EQ(w.asked, (std::vector<std::pair<size_t, size_t>>{{1, 5}, {0, 1}, {0, 2}}));
}

TEST(CommandWatch, HearsOfAReallocationOfAMoveOfASwapAndOfTheEnd) {
  LoggingWatch w;
  {
    CommandData d{1, 2};
    d.watch(&w);
    std::vector<double> many(100, 3.0);
    d.append(many);  // past the capacity: asked for the new doubles, then before the reallocation
    ASSERT_GE(w.asked.size(), 2u);
    EXPECT_EQ(w.asked[0], (std::pair<size_t, size_t>{2, 102}));
    EXPECT_EQ(w.asked[1], (std::pair<size_t, size_t>{2, SIZE_MAX}));
    CommandData moved(std::move(d));
    CommandData other;
    other.swap(moved);
    EXPECT_EQ(w.moves, (std::vector<const CommandData*>{&moved, &other}));
    EXPECT_EQ(other.watcher(), &w);
    EXPECT_EQ(moved.watcher(), nullptr);
    w.asked.clear();
  }
  // `other` went: the watch was asked for everything and told the array is gone.
  EXPECT_EQ(w.asked, (std::vector<std::pair<size_t, size_t>>{{0, SIZE_MAX}}));
  ASSERT_EQ(w.moves.size(), 3u);
  EXPECT_EQ(w.moves[2], nullptr);
}

}  // namespace
}  // namespace deco
