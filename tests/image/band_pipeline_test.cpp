// Tests of image/band_pipeline.h: every row comes back as its band was drawn (each pixel naming
// its row and column), from transparent buffers, in a height the band size does not divide and
// over more bands than buffers; what the drawing throws is rethrown by row(); a pipeline left
// before its last band stops its thread.
#include "image/band_pipeline.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace deco {
namespace {

TEST(BandPipeline, RowsComeBackAsTheirBandsWereDrawn) {
  constexpr int kWidth = 5, kHeight = 23, kBandRows = 4;  // 6 bands, the last of 3 rows
  std::vector<int> tops, counts;
  bool cleared = true;
  BandPipeline pipeline(kWidth, kHeight, kBandRows, [&](int top, int count, Rgba* pixels) {
    tops.push_back(top), counts.push_back(count);
    for (int i = 0; i < count * kWidth; ++i) {
      if (!(pixels[i] == Rgba{})) cleared = false;
      pixels[i] = {static_cast<float>(top + i / kWidth), static_cast<float>(i % kWidth), 0, 1};
    }
  });
  for (int y = 0; y < kHeight; ++y) {
    const Rgba* row = pipeline.row(y);
    for (int x = 0; x < kWidth; ++x) ASSERT_EQ(row[x], (Rgba{static_cast<float>(y), static_cast<float>(x), 0, 1})) << x << ", " << y;
  }
  EXPECT_EQ(tops, (std::vector<int>{0, 4, 8, 12, 16, 20}));
  EXPECT_EQ(counts, (std::vector<int>{4, 4, 4, 4, 4, 3}));
  EXPECT_TRUE(cleared) << "each band is drawn onto transparent pixels";
}

TEST(BandPipeline, WhatTheDrawingThrowsReachesTheReader) {
  BandPipeline pipeline(3, 10, 2, [](int top, int, Rgba*) {
    if (top == 4) throw std::runtime_error("band at row 4");
  });
  EXPECT_NO_THROW(pipeline.row(0));
  EXPECT_NO_THROW(pipeline.row(3));
  try {
    pipeline.row(4);
    FAIL() << "row 4 did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "band at row 4");
  }
}

TEST(BandPipeline, LeftUnreadItStopsDrawing) {
  std::atomic<int> drawn = 0;
  {
    BandPipeline pipeline(2, 1000, 1, [&](int, int, Rgba*) { ++drawn; });
    pipeline.row(0);
  }  // returns: the thread stopped, though 999 bands were never read
  EXPECT_LT(drawn.load(), 10);
  EXPECT_THROW(BandPipeline(2, 10, 0, [](int, int, Rgba*) {}), std::invalid_argument);
  EXPECT_THROW(BandPipeline(0, 10, 4, [](int, int, Rgba*) {}), std::invalid_argument);
}

}  // namespace
}  // namespace deco
