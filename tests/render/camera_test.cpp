// The camera of 3D scenes (render/camera.h): the default three-quarter view fits the box, --view
// angles move the eye where they say, ±90° elevation has a defined picture, bad angles are named.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace deco::test {
namespace {

constexpr Box3 kCube{{-1, -1, -1}, {1, 1, 1}};

OutputOptions square(int side) {
  OutputOptions o;
  o.width = o.height = side;
  return o;
}

TEST(Camera, DefaultViewIsAThreeQuarterViewFromTheFrontRightAbove) {
  Camera camera(kCube, ViewAngles{}, square(400));
  Vector3 eye = camera.eye();
  EXPECT_GT(eye.x, 0);
  EXPECT_GT(eye.y, 0);
  EXPECT_GT(eye.z, 0);
  EXPECT_NEAR(camera.up().dot(Vector3{0, 1, 0}), std::cos(kDefaultElevation * M_PI / 180), 1e-12);  // y up
  // The eye looks at the box's centre.
  Projected centre = camera.project({0, 0, 0});
  EXPECT_NEAR(centre.depth, eye.length(), 1e-9);
}

TEST(Camera, FitsTheBoxIntoThePicture) {
  Camera camera(kCube, ViewAngles{}, square(400));
  double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
  for (int i = 0; i < 8; ++i) {
    Vector3 corner{i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0};
    Projected p = camera.project(corner);
    EXPECT_GT(p.depth, camera.nearPlane());
    EXPECT_LT(p.depth, camera.farPlane());
    minX = std::min(minX, p.pixel.x), maxX = std::max(maxX, p.pixel.x);
    minY = std::min(minY, p.pixel.y), maxY = std::max(maxY, p.pixel.y);
  }
  EXPECT_GE(minX, -1e-9);
  EXPECT_LE(maxX, 400 + 1e-9);
  EXPECT_GE(minY, -1e-9);
  EXPECT_LE(maxY, 400 + 1e-9);
  // Tight on one axis at least, as the 2D view fits its window.
  EXPECT_TRUE(std::abs(maxX - minX - 400) < 1e-6 || std::abs(maxY - minY - 400) < 1e-6);
}

TEST(Camera, FrontViewLooksAlongMinusZWithYUp) {
  ViewAngles front;
  front.azimuth = 0;
  front.elevation = 0;
  Camera camera(kCube, front, square(400));
  EXPECT_NEAR(camera.forward().z, -1, 1e-12);
  Projected top = camera.project({0, 1, 0}), right = camera.project({1, 0, 0});
  EXPECT_LT(top.pixel.y, 200);   // +y is up the picture
  EXPECT_GT(right.pixel.x, 200);  // +x to the right
}

TEST(Camera, AzimuthTurnsTheEyeAboutY) {
  ViewAngles side;
  side.azimuth = 90;
  side.elevation = 0;
  Camera camera(kCube, side, square(400));
  EXPECT_NEAR(camera.eye().z, 0, 1e-9);
  EXPECT_GT(camera.eye().x, 1);
  EXPECT_GT(camera.project({0, 0, -1}).pixel.x, 200);  // seen from +x, -z is to the right
}

TEST(Camera, StraightDownHasAPictureRightAndUp) {
  for (double elevation : {90.0, -90.0}) {
    ViewAngles down;
    down.azimuth = 0;
    down.elevation = elevation;
    Camera camera(kCube, down, square(400));
    EXPECT_NEAR(camera.right().x, 1, 1e-12);
    EXPECT_NEAR(std::abs(camera.up().z), 1, 1e-12);
    EXPECT_NEAR(camera.right().dot(camera.up()), 0, 1e-12);
    Projected p = camera.project({0.5, 0, 0.5});
    EXPECT_TRUE(std::isfinite(p.pixel.x) && std::isfinite(p.pixel.y));
  }
}

TEST(Camera, ADistanceDollies) {
  ViewAngles nearer, farther;
  nearer.distance = 5;
  farther.distance = 20;
  Camera a(kCube, nearer, square(400)), b(kCube, farther, square(400));
  auto spread = [](const Camera& c) { return c.project({1, 0, 0}).pixel.x - c.project({-1, 0, 0}).pixel.x; };
  EXPECT_GT(spread(a), 2 * spread(b));
}

TEST(Camera, AnEyeInsideTheBoxKeepsAPositiveNearPlane) {
  ViewAngles inside;
  inside.distance = 0.1;
  Camera camera(kCube, inside, square(400));
  EXPECT_GT(camera.nearPlane(), 0);
  EXPECT_LT(camera.project(camera.eye() - camera.forward()).depth, 0);  // behind the eye
}

TEST(Camera, TheClipMatrixPutsPointsWhereProjectDoes) {
  Camera camera(kCube, ViewAngles{}, square(300));
  std::array<float, 16> m = camera.clipMatrix();
  for (Vector3 p : {Vector3{0.3, -0.2, 0.9}, Vector3{-1, 1, -1}}) {
    double clip[4];
    for (int row = 0; row < 4; ++row) clip[row] = m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row];
    double px = (clip[0] / clip[3] + 1) / 2 * 300, py = (1 - clip[1] / clip[3]) / 2 * 300;
    Projected want = camera.project(p);
    EXPECT_NEAR(px, want.pixel.x, 1e-3);
    EXPECT_NEAR(py, want.pixel.y, 1e-3);
    EXPECT_GT(clip[2] / clip[3], -1);
    EXPECT_LT(clip[2] / clip[3], 1);
  }
}

TEST(Camera, AnEmptyOrNonFiniteBoxIsTheUnitCube) {
  Box3 bad{{NAN, 0, 0}, {1, 1, 1}};
  Camera camera(bad, ViewAngles{}, square(100));
  EXPECT_TRUE(std::isfinite(camera.eye().x));
  EXPECT_TRUE(std::isfinite(camera.project({0, 0, 0}).pixel.x));
}

TEST(ViewAngles, ParsesAnglesDistanceAndPlan) {
  ViewAngles a = parseViewAngles("30,-15");
  EXPECT_EQ(a.azimuth, 30);
  EXPECT_EQ(a.elevation, -15);
  EXPECT_FALSE(a.distance);
  EXPECT_EQ(parseViewAngles("0,90,12.5").distance, 12.5);
  EXPECT_TRUE(parseViewAngles("plan").plan);
}

TEST(ViewAngles, RejectsBadTextNamingTheOptionAndTheRule) {
  for (const char* bad : {"", "30", "30,", "a,b", "1,2,3,4", "30,91", "30,-90.5", "nan,0", "0,0,0", "0,0,-2", "0,0,inf"}) {
    try {
      parseViewAngles(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--view ") + bad + ":", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace deco::test
