// Tests of deco::Vector2/3/4 (src/core/vector.h) against hand-computed values.
#include "core/vector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace deco {
namespace {

TEST(Vector, DefaultsToZero) {
  EXPECT_EQ((Vector2{}), (Vector2{0, 0}));
  EXPECT_EQ((Vector3{}), (Vector3{0, 0, 0}));
  EXPECT_EQ((Vector4{}), (Vector4{0, 0, 0, 0}));
}

TEST(Vector, Arithmetic) {
  Vector3 a{1, 2, 3}, b{4, -5, 6};
  EXPECT_EQ(a + b, (Vector3{5, -3, 9}));
  EXPECT_EQ(a - b, (Vector3{-3, 7, -3}));
  EXPECT_EQ(-a, (Vector3{-1, -2, -3}));
  EXPECT_EQ(a * 2, (Vector3{2, 4, 6}));
  EXPECT_EQ(2 * a, (Vector3{2, 4, 6}));
  EXPECT_EQ(a / 2, (Vector3{0.5, 1, 1.5}));
  EXPECT_EQ((Vector2{1, 2}) + (Vector2{3, 4}), (Vector2{4, 6}));
  EXPECT_EQ(0.5 * (Vector2{4, 6}), (Vector2{2, 3}));
  EXPECT_EQ((Vector4{1, 2, 3, 4}) * 3 - (Vector4{1, 1, 1, 1}), (Vector4{2, 5, 8, 11}));
  EXPECT_EQ(-(Vector4{1, 0, -1, 2}) / 2, (Vector4{-0.5, -0.0, 0.5, -1}));
}

TEST(Vector, Equality) {
  EXPECT_TRUE((Vector3{1, 2, 3}) == (Vector3{1, 2, 3}));
  EXPECT_FALSE((Vector3{1, 2, 3}) == (Vector3{1, 2, 4}));
  EXPECT_TRUE((Vector2{0.0, 1}) == (Vector2{-0.0, 1}));
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE((Vector2{nan, 1}) == (Vector2{nan, 1}));
}

TEST(Vector, DotAndLength) {
  EXPECT_EQ((Vector3{1, 2, 3}).dot({4, -5, 6}), 4 - 10 + 18);
  EXPECT_EQ((Vector2{3, 4}).dot({-4, 3}), 0);
  EXPECT_EQ((Vector2{3, 4}).length(), 5);
  EXPECT_EQ((Vector3{2, 3, 6}).length(), 7);
  EXPECT_EQ((Vector3{2, 3, 6}).lengthSquared(), 49);
  EXPECT_EQ((Vector4{1, 1, 1, 1}).length(), 2);
}

TEST(Vector, Cross) {
  // Right-handed: x × y = z, y × z = x, z × x = y.
  EXPECT_EQ((Vector3{1, 0, 0}).cross({0, 1, 0}), (Vector3{0, 0, 1}));
  EXPECT_EQ((Vector3{0, 1, 0}).cross({0, 0, 1}), (Vector3{1, 0, 0}));
  EXPECT_EQ((Vector3{0, 0, 1}).cross({1, 0, 0}), (Vector3{0, 1, 0}));
  // (1,2,3) × (4,5,6) = (2*6-3*5, 3*4-1*6, 1*5-2*4).
  EXPECT_EQ((Vector3{1, 2, 3}).cross({4, 5, 6}), (Vector3{-3, 6, -3}));
  // Vector2: the z of the 3D cross product.
  EXPECT_EQ((Vector2{1, 0}).cross({0, 1}), 1);
  EXPECT_EQ((Vector2{0, 1}).cross({1, 0}), -1);
  EXPECT_EQ((Vector2{2, 3}).cross({4, 5}), 2 * 5 - 3 * 4);
  // Vector4: the cross product of the xyz parts, w = 0.
  EXPECT_EQ((Vector4{1, 2, 3, 9}).cross({4, 5, 6, 9}), (Vector4{-3, 6, -3, 0}));
}

TEST(Vector, Normalized) {
  EXPECT_EQ((Vector3{0, 3, 4}).normalized(), (Vector3{0, 0.6, 0.8}));
  EXPECT_EQ((Vector2{-2, 0}).normalized(), (Vector2{-1, 0}));
  EXPECT_EQ((Vector4{0, 0, 0, 5}).normalized(), (Vector4{0, 0, 0, 1}));
  EXPECT_EQ((Vector3{}).normalized(), (Vector3{}));
  EXPECT_EQ((Vector2{}).normalized(), (Vector2{}));
}

TEST(Vector, XyAndFinite) {
  EXPECT_EQ((Vector3{1, 2, 3}).xy(), (Vector2{1, 2}));
  EXPECT_TRUE(isFinite(Vector3{1, 2, 3}));
  EXPECT_FALSE(isFinite(Vector3{1, std::numeric_limits<double>::infinity(), 3}));
  EXPECT_FALSE(isFinite(Vector3{std::nan(""), 0, 0}));
}

}  // namespace
}  // namespace deco
