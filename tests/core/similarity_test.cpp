// Tests of the one similarity test (src/core/similarity.h).
#include "core/similarity.h"

#include <gtest/gtest.h>

#include <cmath>

namespace deco {
namespace {

TEST(Similarity, RotationsScalesAndReflectionsAre) {
  for (double degrees : {0.0, 17.0, 90.0, 213.0})
    for (double scale : {1e-6, 1.0, 3.5, 1e6}) {
      double a = degrees * 3.141592653589793 / 180;
      Vector2 x{scale * std::cos(a), scale * std::sin(a)}, y{-x.y, x.x};
      EXPECT_TRUE(isSimilarity(x, y));
      EXPECT_TRUE(isSimilarity(x, -y));  // a reflection
    }
  EXPECT_TRUE(isSimilarity({0, 0}, {0, 0}));
}

TEST(Similarity, ManyComposedRotationsStaySimilar) {
  Vector2 x{1, 0}, y{0, 1};
  double c = std::cos(0.01), s = std::sin(0.01);
  for (int i = 0; i < 100000; ++i) {
    x = {c * x.x - s * x.y, s * x.x + c * x.y};
    y = {c * y.x - s * y.y, s * y.x + c * y.y};
  }
  EXPECT_TRUE(isSimilarity(x, y));
}

TEST(Similarity, StretchesAndShearsAreNot) {
  EXPECT_FALSE(isSimilarity({1, 0}, {0, 1 + 1e-8}));
  EXPECT_FALSE(isSimilarity({1, 0}, {1e-8, 1}));
  EXPECT_FALSE(isSimilarity({2, 0}, {0, 1}));
  // Within the tolerance: axes that differ by 1e-10 relative.
  EXPECT_TRUE(isSimilarity({1, 0}, {0, 1 + 1e-10}));
}

}  // namespace
}  // namespace deco
