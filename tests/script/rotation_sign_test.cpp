// The rotation sign of the scriptal API as the shipped Flash tools expect it (docs/scriptal-api.md,
// "Host semantics the shipped tools rely on"): Frame2/Frame3.rotateDeg and RenderAPI.rotate turn
// the heading (0, 1) to (sin a, cos a), the tools' atan2(dir.x, dir.y) idiom heads along dir, a
// building's rotateDeg(-90) turns left, and what the RenderAPI draws under rotate(a) lies where
// the frame turned by rotateDeg(a) points, about z and about any other axis.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "render/state_tracking_api.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using RotationSign = ScriptTest;

// The scene-coordinate end of every line drawn, replayed through the transforms recorded with it.
struct LineEnds : StateTrackingAPI {
  std::vector<Vector3> ends;
  void line(Vector3, Vector3 b) override { ends.push_back(currentFrame().applyToPoint(b)); }
};

constexpr double kEps = 1e-12;

TEST_F(RotationSign, RotateDegTurnsTheHeadingFromPlusYTowardsPlusX) {
  for (const char* frame : {"Frame2", "Frame2d", "Frame3"}) {
    run(std::string("var f = new ") + frame + "(); f.rotateDeg(90);");
    EXPECT_NEAR(number("f.heading().x"), 1, kEps) << frame;
    EXPECT_NEAR(number("f.heading().y"), 0, kEps) << frame;
    EXPECT_NEAR(number("f.right().y"), -1, kEps) << frame;
  }
  run("var g = new Frame2(); g.rotateDeg(30);");
  EXPECT_NEAR(number("g.heading().x"), 0.5, kEps);
  EXPECT_NEAR(number("g.heading().y"), std::sqrt(3.0) / 2, kEps);
  run("var y = new Frame3(); y.rotateYaw(90);");
  EXPECT_NEAR(number("y.heading().x"), 1, kEps);
}

TEST_F(RotationSign, Atan2OfXAndYAlignsTheHeadingWithTheDirectionInEveryQuadrant) {
  run("var dirs = [new Vector2(3, 4), new Vector2(-3, 4), new Vector2(-3, -4), new Vector2(3, -4), new Vector2(0, -2)];\n"
      "var errors = dirs.map(function (dir) {\n"
      "  var f = new Frame2d;\n"
      "  f.rotateDeg(Math.atan2(dir.x, dir.y) * 180 / Math.PI);\n"
      "  var h = f.heading(), l = Math.hypot(dir.x, dir.y);\n"
      "  return Math.hypot(h.x - dir.x / l, h.y - dir.y / l);\n"
      "});");
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(number("errors[" + std::to_string(i) + "]"), 0, kEps) << "direction " << i;
}

TEST_F(RotationSign, ABuildingTurnsLeftWithMinus90AndWalksAlongItsNewHeading) {
  run("var f = new Frame2; f.advance(1); f.rotateDeg(-90); f.advance(2); var p = f.position();");
  EXPECT_NEAR(number("p.x"), -2, kEps);
  EXPECT_NEAR(number("p.y"), 1, kEps);
}

TEST_F(RotationSign, RenderAPIRotateAgreesWithTheFrame) {
  // Each pass draws the unit heading under api.rotate(a) (about z, spelled both ways) and under
  // a rotation about x; the frame turned by the same angle says where each must end.
  run("var angles = [30, 90, -45, 200];\n"
      "function Show() {}\n"
      "Show.prototype.produce = function () { return kDontCallAgain; };\n"
      "Show.prototype.render = function (api) {\n"
      "  angles.forEach(function (a) {\n"
      "    api.pushMatrix(); api.rotate(a); api.Line(0, 0, 0, 1); api.popMatrix();\n"
      "    api.pushMatrix(); api.rotate(a, 0, 0, 1); api.Line(0, 0, 0, 1); api.popMatrix();\n"
      "    api.pushMatrix(); api.rotate(a, 2, 0, 0); api.Line(0, 0, 0, 0, 1, 0); api.popMatrix();\n"
      "  });\n"
      "};\n"
      "Engine.addModule(new Show);\n"
      "function expected(a, axis) {\n"
      "  var f = new Frame3();\n"
      "  if (axis) f.rotateDeg(a, new Vector3(0, 0, 0), axis); else f.rotateDeg(a);\n"
      "  return f.heading();\n"
      "}");
  step();
  LineEnds ends;
  replay(scene_.frame, ends);
  ASSERT_EQ(ends.ends.size(), 12u);
  const double angles[] = {30, 90, -45, 200};
  for (int i = 0; i < 4; ++i) {
    std::string a = std::to_string(angles[i]);
    double r = angles[i] * std::numbers::pi / 180;
    for (int spelling = 0; spelling < 2; ++spelling) {
      Vector3 end = ends.ends[3 * i + spelling];
      EXPECT_NEAR(end.x, std::sin(r), kEps) << "rotate(" << a << ")";
      EXPECT_NEAR(end.y, std::cos(r), kEps) << "rotate(" << a << ")";
      EXPECT_NEAR(end.x, number("expected(" + a + ").x"), kEps);
      EXPECT_NEAR(end.y, number("expected(" + a + ").y"), kEps);
    }
    Vector3 aboutX = ends.ends[3 * i + 2];
    for (const char* c : {"x", "y", "z"}) {
      double want = number("expected(" + a + ", new Vector3(1, 0, 0))." + c);
      double got = *c == 'x' ? aboutX.x : *c == 'y' ? aboutX.y : aboutX.z;
      EXPECT_NEAR(got, want, kEps) << "rotate(" << a << ", 2, 0, 0)." << c;
    }
    // Clockwise seen from +x: the heading (0, 1, 0) goes down towards -z for a small positive a.
    EXPECT_NEAR(aboutX.z, -std::sin(r), kEps);
  }
}

}  // namespace
}  // namespace deco::test
