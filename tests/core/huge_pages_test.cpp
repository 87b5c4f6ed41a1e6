// core/huge_pages.h: big blocks are mappings of their own, aligned on a huge page and usable
// through std::vector; small ones come from operator new.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/huge_pages.h"

namespace deco::test {
namespace {

TEST(HugePages, ABigBlockIsAlignedOnAHugePageAndHoldsWhatIsWritten) {
  size_t count = 3 * kHugePageSize / sizeof(double) + 5;  // not a whole number of huge pages
  std::vector<double, HugePageAllocator<double>> values;
  values.reserve(count);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(values.data()) % kHugePageSize, 0u);
  for (size_t i = 0; i < count; ++i) values.push_back(static_cast<double>(i));
  EXPECT_EQ(values.front(), 0);
  EXPECT_EQ(values.back(), static_cast<double>(count - 1));
  values.push_back(-1);  // grows into a new block, the values moved over
  EXPECT_EQ(values[count / 2], static_cast<double>(count / 2));
  EXPECT_EQ(reinterpret_cast<uintptr_t>(values.data()) % kHugePageSize, 0u);
}

TEST(HugePages, FreshPagesReadAsZeroAndSmallBlocksAreOrdinary) {
  HugePageAllocator<uint64_t> allocator;
  size_t count = kHugePageSize / sizeof(uint64_t) + 1;
  uint64_t* block = allocator.allocate(count);
  EXPECT_EQ(block[0], 0u);
  EXPECT_EQ(block[count - 1], 0u);
  allocator.deallocate(block, count);
  std::vector<int, HugePageAllocator<int>> small = {1, 2, 3};
  EXPECT_EQ(small[2], 3);
}

}  // namespace
}  // namespace deco::test
