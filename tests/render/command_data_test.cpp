// Tests of CommandData (src/render/command_data.h), the doubles of a CommandList: the vector API
// its readers and writers use (append, insert anywhere, also of its own elements, resize with
// zeros, at, copies and moves, equality with a vector), clear keeping the capacity, and a large
// array staying at a 2 MB boundary (its huge pages) as it grows.
#include "render/command_data.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace deco {
namespace {

std::vector<double> asVector(const CommandData& d) { return {d.begin(), d.end()}; }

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
  constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
  CommandData d;
  for (int growth = 0; growth < 3; ++growth) {
    while (d.size() < (size_t{1} << 20) || d.size() < d.capacity()) d.push_back(1);  // full, 8 MB and more
    d.push_back(2);  // grows it
    EXPECT_EQ(reinterpret_cast<uintptr_t>(d.data()) % kHugePage, 0u) << "at " << d.size() << " doubles";
  }
  EXPECT_EQ(d[0], 1);
  EXPECT_EQ(d.back(), 2);
}

}  // namespace
}  // namespace deco
