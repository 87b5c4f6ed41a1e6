// core/zero_pages.h: an array that reads as zeros and takes a page of RAM only where written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>

#include "core/zero_pages.h"
#include "../support/resident_pages.h"

namespace deco::test {
namespace {

TEST(ZeroPages, AFreshArrayHoldsNoPageUntilOneIsWritten) {
  const size_t perPage = static_cast<size_t>(sysconf(_SC_PAGESIZE)) / sizeof(int32_t);
  ZeroPages<int32_t> values(8 * perPage);
  EXPECT_EQ(residentPages(values.data(), values.size() * sizeof(int32_t)), 0u);
  values[3 * perPage + 1] = 7;
  EXPECT_EQ(residentPages(values.data(), values.size() * sizeof(int32_t)), 1u);
  EXPECT_EQ(values[3 * perPage + 1], 7);
  EXPECT_EQ(values[3 * perPage], 0);
  EXPECT_EQ(values.span().size(), 8 * perPage);
}

TEST(ZeroPages, EveryElementReadsAsZero) {
  ZeroPages<int32_t> values(10000);
  int64_t sum = 0;
  for (int32_t v : values.span()) sum += v != 0;
  EXPECT_EQ(sum, 0);
}

}  // namespace
}  // namespace deco::test
