// Tests of deco::Frame (src/core/frame.h) against hand-computed geometry, and the shared case
// table tests/fixtures/frame_cases.json that the JS twin (src/script/js/frame.js) also runs.
#include "core/frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

namespace deco {
namespace {

constexpr double kEps = 1e-12;
const double kHalfSqrt2 = std::sqrt(2.0) / 2;
const double kHalfSqrt3 = std::sqrt(3.0) / 2;

#define EXPECT_VEC3_NEAR(actual, ex, ey, ez)          \
  do {                                                \
    Vector3 v_ = (actual);                            \
    EXPECT_NEAR(v_.x, (ex), kEps) << "x of " #actual; \
    EXPECT_NEAR(v_.y, (ey), kEps) << "y of " #actual; \
    EXPECT_NEAR(v_.z, (ez), kEps) << "z of " #actual; \
  } while (0)

// The frame's axes are orthogonal, right-handed (right × heading = up) and of the given sizes.
void expectOrthogonalBasis(const Frame& f, Vector3 size) {
  Vector3 r = f.right.normalized(), h = f.heading.normalized(), u = f.up.normalized();
  EXPECT_NEAR(r.dot(h), 0, kEps);
  EXPECT_NEAR(h.dot(u), 0, kEps);
  EXPECT_NEAR(u.dot(r), 0, kEps);
  EXPECT_VEC3_NEAR(r.cross(h), u.x, u.y, u.z);
  EXPECT_VEC3_NEAR(f.size(), size.x, size.y, size.z);
}

TEST(Frame, Identity) {
  Frame f;
  EXPECT_EQ(f.right, (Vector3{1, 0, 0}));
  EXPECT_EQ(f.heading, (Vector3{0, 1, 0}));
  EXPECT_EQ(f.up, (Vector3{0, 0, 1}));
  EXPECT_EQ(f.position, (Vector3{0, 0, 0}));
  EXPECT_EQ(f.size(), (Vector3{1, 1, 1}));
  EXPECT_EQ(f.determinant(), 1);
  EXPECT_EQ(f, Frame::identity());
}

TEST(Frame, AdvanceAndTranslate) {
  Frame f;
  f.advance(2.5);
  EXPECT_EQ(f.position, (Vector3{0, 2.5, 0}));
  f.translate({1, 0, 3});
  EXPECT_EQ(f.position, (Vector3{1, 2.5, 3}));
  f.setSize({2, 2, 2});
  f.advance(1);  // the heading column has length 2
  EXPECT_EQ(f.position, (Vector3{1, 4.5, 3}));
}

TEST(Frame, RotateDegTurnsFromPlusYTowardsPlusX) {
  // Deco's sign, as the shipped Flash tools expect: the heading (0, 1) turns to (sin a, cos a).
  Frame f;
  f.rotateDeg(90);
  EXPECT_VEC3_NEAR(f.heading, 1, 0, 0);
  EXPECT_VEC3_NEAR(f.right, 0, -1, 0);
  EXPECT_VEC3_NEAR(f.up, 0, 0, 1);
  f.advance(3);
  EXPECT_VEC3_NEAR(f.position, 3, 0, 0);
  f.rotateDeg(-30);  // now 60° from +y
  EXPECT_VEC3_NEAR(f.heading, kHalfSqrt3, 0.5, 0);
  for (double a : {-170.0, -45.0, 10.0, 30.0, 135.0, 400.0}) {
    SCOPED_TRACE(a);
    Frame g;
    g.rotateDeg(a);
    double r = a * std::numbers::pi / 180;
    EXPECT_VEC3_NEAR(g.heading, std::sin(r), std::cos(r), 0);
  }
}

TEST(Frame, RotateDegByAtan2OfXAndYHeadsAlongTheDirection) {
  // The shipped tools' idiom: rotateDeg(atan2(dir.x, dir.y) in degrees) turns the heading (0, 1)
  // onto dir, in every quadrant.
  for (Vector3 dir : {Vector3{3, 4, 0}, Vector3{-3, 4, 0}, Vector3{-3, -4, 0}, Vector3{3, -4, 0}, Vector3{0, -2, 0}}) {
    SCOPED_TRACE(std::to_string(dir.x) + ", " + std::to_string(dir.y));
    Frame f;
    f.rotateDeg(std::atan2(dir.x, dir.y) * 180 / std::numbers::pi);
    Vector3 d = dir.normalized();
    EXPECT_VEC3_NEAR(f.heading, d.x, d.y, 0);
  }
}

TEST(Frame, RotateDegAboutAPointIsInParentCoordinates) {
  Frame f;
  f.setPosition({3, 1, 0});
  f.rotateDeg(90);  // local: heading (1, 0, 0)
  // A quarter turn about (1, 1), clockwise: the offset (2, 0) becomes (0, -2).
  f.rotateDeg(90, {1, 1, 0});
  EXPECT_VEC3_NEAR(f.position, 1, -1, 0);
  EXPECT_VEC3_NEAR(f.heading, 0, -1, 0);
  EXPECT_VEC3_NEAR(f.right, -1, 0, 0);
  // About the x axis through (0, 0, 1), clockwise seen from +x: (1, -1, 0) has offset
  // (0, -1, -1), which becomes (0, -1, 1).
  f.rotateDeg(90, {0, 0, 1}, {2, 0, 0});
  EXPECT_VEC3_NEAR(f.position, 1, -1, 2);
  EXPECT_VEC3_NEAR(f.heading, 0, 0, 1);
  EXPECT_VEC3_NEAR(f.up, 0, 1, 0);
}

TEST(Frame, RotateDegAboutAPointAgreesWithTheTwoDimensionalTurn) {
  // rotateDeg(a, own position) and rotateDeg(a, own position, z) turn a frame whose up is z and
  // whose right and heading are equally long as rotateDeg(a) does.
  Frame local;
  local.setPosition({2, -1, 0});
  local.setSize({2, 2, 3});
  Frame aboutPoint = local, aboutAxis = local;
  local.rotateDeg(40);
  aboutPoint.rotateDeg(40, {2, -1, 0});
  aboutAxis.rotateDeg(40, {2, -1, 0}, {0, 0, 1});
  for (const Frame* g : {&aboutPoint, &aboutAxis}) {
    EXPECT_VEC3_NEAR(g->heading, local.heading.x, local.heading.y, local.heading.z);
    EXPECT_VEC3_NEAR(g->right, local.right.x, local.right.y, local.right.z);
    EXPECT_VEC3_NEAR(g->position, 2, -1, 0);
  }
}

TEST(Frame, TurnIsClockwiseSeenFromTheAxisTipAndRotationCounterClockwise) {
  EXPECT_VEC3_NEAR(Frame::turn(90).applyToVector({0, 1, 0}), 1, 0, 0);
  EXPECT_VEC3_NEAR(Frame::turn(90, {1, 0, 0}).applyToVector({0, 1, 0}), 0, 0, -1);
  EXPECT_VEC3_NEAR(Frame::rotation(90, {0, 0, 1}).applyToVector({0, 1, 0}), -1, 0, 0);
  EXPECT_VEC3_NEAR(Frame::rotation(90, {1, 0, 0}).applyToVector({0, 1, 0}), 0, 0, 1);
}

TEST(Frame, PitchYawRollAxes) {
  // The aviation turns: yaw to the right, pitch the heading up, roll the right axis down.
  Frame pitch, yaw, roll;
  pitch.rotatePitch(90);  // about local x: heading y → z, up z → -y
  EXPECT_VEC3_NEAR(pitch.right, 1, 0, 0);
  EXPECT_VEC3_NEAR(pitch.heading, 0, 0, 1);
  EXPECT_VEC3_NEAR(pitch.up, 0, -1, 0);
  yaw.rotateYaw(90);  // about local z, as rotateDeg
  EXPECT_VEC3_NEAR(yaw.heading, 1, 0, 0);
  EXPECT_VEC3_NEAR(yaw.up, 0, 0, 1);
  roll.rotateRoll(90);  // about local y: up z → x, right x → -z
  EXPECT_VEC3_NEAR(roll.heading, 0, 1, 0);
  EXPECT_VEC3_NEAR(roll.up, 1, 0, 0);
  EXPECT_VEC3_NEAR(roll.right, 0, 0, -1);
  // Local: after the pitch, yawing turns about the new up (0, -1, 0).
  pitch.rotateYaw(90);
  EXPECT_VEC3_NEAR(pitch.heading, 1, 0, 0);
  EXPECT_VEC3_NEAR(pitch.right, 0, 0, -1);
  EXPECT_VEC3_NEAR(pitch.up, 0, -1, 0);
}

TEST(Frame, SetHeadingUpRightKeepAnOrthonormalRightHandedBasis) {
  const Vector3 directions[] = {{1, 0, 0}, {0, 0, 1}, {0, 0, -2}, {1, 2, 3}, {-3, 0.5, 1}, {0, -1, 0}};
  for (Vector3 d : directions) {
    for (int which = 0; which < 3; ++which) {
      Frame f;
      f.rotateDeg(20);
      f.rotatePitch(35);
      f.setSize({2, 3, 4});
      f.setPosition({1, 2, 3});
      if (which == 0) f.setHeading(d);
      if (which == 1) f.setUp(d);
      if (which == 2) f.setRight(d);
      Vector3 axis = which == 0 ? f.heading : which == 1 ? f.up : f.right;
      Vector3 n = d.normalized();
      EXPECT_VEC3_NEAR(axis.normalized(), n.x, n.y, n.z);
      expectOrthogonalBasis(f, {2, 3, 4});
      EXPECT_EQ(f.position, (Vector3{1, 2, 3}));
    }
  }
}

TEST(Frame, SetHeadingWorkedExamples) {
  Frame f;
  f.setHeading({1, 0, 0});  // in the plane: a quarter turn clockwise (rotateDeg(90)), up stays
  EXPECT_VEC3_NEAR(f.right, 0, -1, 0);
  EXPECT_VEC3_NEAR(f.up, 0, 0, 1);
  Frame g;
  g.setHeading({0, 0, 5});  // parallel to up: keeps right, up becomes -y
  EXPECT_VEC3_NEAR(g.heading, 0, 0, 1);
  EXPECT_VEC3_NEAR(g.right, 1, 0, 0);
  EXPECT_VEC3_NEAR(g.up, 0, -1, 0);
  Frame h;
  h.setUp({0, 1, 0});  // parallel to heading: keeps right, heading becomes -z
  EXPECT_VEC3_NEAR(h.heading, 0, 0, -1);
  EXPECT_VEC3_NEAR(h.right, 1, 0, 0);
  Frame r;
  r.setRight({0, 1, 0});  // in the plane: the same as rotateDeg(-90)
  EXPECT_VEC3_NEAR(r.heading, -1, 0, 0);
  EXPECT_VEC3_NEAR(r.up, 0, 0, 1);
}

TEST(Frame, ZeroDirectionLeavesTheFrameUnchanged) {
  Frame f;
  f.rotateDeg(30);
  f.setSize({2, 3, 4});
  Frame before = f;
  f.setHeading({});
  EXPECT_EQ(f, before);
  f.setUp({});
  EXPECT_EQ(f, before);
  f.setRight({});
  EXPECT_EQ(f, before);
}

TEST(Frame, SetSize) {
  Frame f;
  f.rotateDeg(90);
  f.setSize({2, 3, 4});
  EXPECT_VEC3_NEAR(f.right, 0, -2, 0);
  EXPECT_VEC3_NEAR(f.heading, 3, 0, 0);
  EXPECT_VEC3_NEAR(f.up, 0, 0, 4);
  f.setSize({0, 0, 0});
  EXPECT_EQ(f.determinant(), 0);
  f.setSize({1, 2, 3});  // zero columns come back along the axes
  EXPECT_EQ(f.right, (Vector3{1, 0, 0}));
  EXPECT_EQ(f.heading, (Vector3{0, 2, 0}));
  EXPECT_EQ(f.up, (Vector3{0, 0, 3}));
  EXPECT_EQ(f.planarScale(), std::sqrt(2.0));
}

TEST(Frame, ToLocalCoordsInvertsApplyToPoint) {
  Frame f;
  f.translate({1, -2, 0.5});
  f.rotateDeg(37);
  f.rotatePitch(-12);
  f.setSize({2, 0.5, 3});
  const Vector3 points[] = {{0, 0, 0}, {1, 2, 3}, {-4, 0.25, 9}};
  for (Vector3 p : points) {
    Vector3 q = f.toLocalCoords(f.applyToPoint(p));
    EXPECT_VEC3_NEAR(q, p.x, p.y, p.z);
  }
  // By hand: position (1, 1, 0), sizes (2, 4, 1).
  Frame g;
  g.setPosition({1, 1, 0});
  g.setSize({2, 4, 1});
  EXPECT_VEC3_NEAR(g.toLocalCoords({3, 5, 0}), 1, 1, 0);
  EXPECT_VEC3_NEAR(g.applyToVector({1, 1, 0}), 2, 4, 0);
}

TEST(Frame, ProductAppliesTheRightFactorFirst) {
  Frame a = Frame::translation({1, 0, 0});
  Frame b = Frame::rotation(90, {0, 0, 1});
  Frame ab = a * b, ba = b * a;
  EXPECT_VEC3_NEAR(ab.position, 1, 0, 0);
  EXPECT_VEC3_NEAR(ba.position, 0, 1, 0);
  EXPECT_VEC3_NEAR(ab.applyToPoint({1, 0, 0}), 1, 1, 0);
  EXPECT_VEC3_NEAR(ba.applyToPoint({1, 0, 0}), 0, 2, 0);
  Vector3 p{0.5, -1, 2};
  Vector3 twice = a.applyToPoint(b.applyToPoint(p));
  EXPECT_VEC3_NEAR(ab.applyToPoint(p), twice.x, twice.y, twice.z);
}

TEST(Frame, Inverse) {
  Frame f;
  f.translate({1, 2, 3});
  f.rotateDeg(90);
  Frame i = f.inverse();
  EXPECT_VEC3_NEAR(i.right, 0, 1, 0);
  EXPECT_VEC3_NEAR(i.heading, -1, 0, 0);
  EXPECT_VEC3_NEAR(i.up, 0, 0, 1);
  EXPECT_VEC3_NEAR(i.position, 2, -1, -3);
  Frame one = f * i;
  EXPECT_VEC3_NEAR(one.right, 1, 0, 0);
  EXPECT_VEC3_NEAR(one.heading, 0, 1, 0);
  EXPECT_VEC3_NEAR(one.position, 0, 0, 0);
}

TEST(Frame, InverseOfASingularFrameIsZero) {
  Frame f;
  f.translate({1, 2, 3});
  f.setSize({1, 0, 1});
  Frame i = f.inverse();
  EXPECT_EQ(i.right, (Vector3{}));
  EXPECT_EQ(i.heading, (Vector3{}));
  EXPECT_EQ(i.up, (Vector3{}));
  EXPECT_EQ(i.position, (Vector3{}));
  EXPECT_EQ(f.toLocalCoords({5, 6, 7}), (Vector3{}));
}

TEST(Frame, RotateTowardsClampsToMaxAngle) {
  Frame f;
  f.rotateTowards({1, 0, 0}, 30);  // the target is 90° clockwise
  EXPECT_VEC3_NEAR(f.heading, 0.5, kHalfSqrt3, 0);
  EXPECT_VEC3_NEAR(f.right, kHalfSqrt3, -0.5, 0);
  f.rotateTowards({1, 0, 0}, -30);  // the magnitude is what counts
  EXPECT_VEC3_NEAR(f.heading, kHalfSqrt3, 0.5, 0);
  f.rotateTowards({1, 0, 0}, 45);  // 30° left: stops exactly there
  EXPECT_VEC3_NEAR(f.heading, 1, 0, 0);
  EXPECT_VEC3_NEAR(f.position, 0, 0, 0);
  f.rotateTowards({1, 0, 0}, 45);  // already there
  EXPECT_VEC3_NEAR(f.heading, 1, 0, 0);
}

TEST(Frame, RotateTowardsStopsAtTheTargetDirectionFromAnyPosition) {
  Frame f;
  f.setPosition({2, 1, 0});
  f.setSize({1, 3, 1});
  f.rotateTowards({-1, 4, 0}, 90);  // 45° to the left
  EXPECT_VEC3_NEAR(f.heading.normalized(), -kHalfSqrt2, kHalfSqrt2, 0);
  EXPECT_VEC3_NEAR(f.size(), 1, 3, 1);
  EXPECT_VEC3_NEAR(f.position, 2, 1, 0);
  f.rotateTowards({2, 1, 0}, 90);  // the frame's own position: nothing to turn to
  EXPECT_VEC3_NEAR(f.heading.normalized(), -kHalfSqrt2, kHalfSqrt2, 0);
}

TEST(Frame, RotateTowardsTurnsIn3DAboutHeadingCrossTarget) {
  Frame f;
  f.setPosition({1, 2, 3});
  f.rotateTowards({1, 4, 5}, 30);  // 45° up, ahead: pitches up about the right axis
  EXPECT_VEC3_NEAR(f.heading, 0, kHalfSqrt3, 0.5);
  EXPECT_VEC3_NEAR(f.right, 1, 0, 0);
  EXPECT_VEC3_NEAR(f.position, 1, 2, 3);
  f.rotateTowards({1, 4, 5}, 30);  // 15° left: stops there
  EXPECT_VEC3_NEAR(f.heading, 0, kHalfSqrt2, kHalfSqrt2);
  EXPECT_VEC3_NEAR(f.up, 0, -kHalfSqrt2, kHalfSqrt2);
}

// The plane case keeps the numbers the paper's 2D rule gave, bit for bit: a signed angle about
// the parent's z axis (the goldens of the 2D scriptals depend on it).
TEST(Frame, RotateTowardsInThePlaneIsThePlanarTurnExactly) {
  struct Case {
    Vector3 position, target;
    double size, maxDegrees;
  };
  for (Case c : {Case{{0, 0, 0}, {1, 0, 0}, 1, 30}, Case{{2, 1, 0}, {-1, 4, 0}, 3, 90},
                 Case{{0.3, -0.7, 2}, {-5, -1, 2}, 0.5, 170}, Case{{0, 0, 0}, {0, -3, 0}, 1, 180}}) {
    Frame f;
    f.setPosition(c.position);
    f.setSize({c.size, c.size, 1});
    f.rotateDeg(17);
    Frame expected = f;
    Vector2 h = f.heading.xy(), d = (c.target - c.position).xy();
    double angle = std::atan2(h.cross(d), h.dot(d)) / (std::numbers::pi / 180);
    expected = Frame::rotation(std::clamp(angle, -c.maxDegrees, c.maxDegrees), {0, 0, 1}) * expected;
    expected.position = c.position;
    f.rotateTowards(c.target, c.maxDegrees);
    EXPECT_EQ(f, expected);
  }
}

TEST(Frame, RotateTowardsAPointStraightBehindTurnsAboutUp) {
  Frame f;
  f.setHeading({0, 0, 1});  // up becomes (0, -1, 0)
  f.rotateTowards({0, 0, -1}, 90);
  EXPECT_VEC3_NEAR(f.heading, -1, 0, 0);
  EXPECT_VEC3_NEAR(f.up, 0, -1, 0);
  f.rotateTowards({0, 0, -1}, 90);
  EXPECT_VEC3_NEAR(f.heading, 0, 0, -1);
  f.rotateTowards({0, 0, -1}, 90);  // there
  EXPECT_VEC3_NEAR(f.heading, 0, 0, -1);
}

TEST(Frame, AddToHeadingKeepsLengths) {
  Frame f;
  f.setSize({2, 3, 1});
  f.addToHeading({3, -3});  // (0, 3) + (3, -3) = (3, 0)
  EXPECT_VEC3_NEAR(f.heading, 3, 0, 0);
  EXPECT_VEC3_NEAR(f.right, 0, -2, 0);
  EXPECT_VEC3_NEAR(f.up, 0, 0, 1);
  f.addToHeading({0, 3});  // (3, 3): 45°, length still 3
  EXPECT_VEC3_NEAR(f.heading, 3 * kHalfSqrt2, 3 * kHalfSqrt2, 0);
  EXPECT_VEC3_NEAR(f.right, 2 * kHalfSqrt2, -2 * kHalfSqrt2, 0);
  Frame g;
  g.addToHeading({0, -1});  // cancels the heading: ignored
  EXPECT_EQ(g, Frame{});
}

TEST(Frame, RotationFormula) {
  Frame r = Frame::rotation(120, {1, 1, 1});  // permutes the axes: x → y → z → x
  EXPECT_VEC3_NEAR(r.right, 0, 1, 0);
  EXPECT_VEC3_NEAR(r.heading, 0, 0, 1);
  EXPECT_VEC3_NEAR(r.up, 1, 0, 0);
  Frame s = Frame::scaling({2, 3, 4});
  EXPECT_EQ(s.determinant(), 24);
  EXPECT_EQ(s.applyToPoint({1, 1, 1}), (Vector3{2, 3, 4}));
}

// ---- The shared case table ------------------------------------------------------------------

using nlohmann::json;

Vector3 vec(const json& a) {
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.size() > 2 ? a.at(2).get<double>() : 0.0};
}

Frame build(const json& ops);

// The fixture's ops: op = [name, args...].
using Op = std::function<void(Frame&, const json&)>;
const std::map<std::string, Op>& opTable() {
  static const std::map<std::string, Op> table = {
      {"translate", [](Frame& f, const json& op) { f.translate(vec(op.at(1))); }},
      {"advance", [](Frame& f, const json& op) { f.advance(op.at(1)); }},
      {"setPosition", [](Frame& f, const json& op) { f.setPosition(vec(op.at(1))); }},
      {"setHeading", [](Frame& f, const json& op) { f.setHeading(vec(op.at(1))); }},
      {"setUp", [](Frame& f, const json& op) { f.setUp(vec(op.at(1))); }},
      {"setRight", [](Frame& f, const json& op) { f.setRight(vec(op.at(1))); }},
      {"setSize",
       [](Frame& f, const json& op) {
         const json& s = op.at(1);
         double k = s.is_number() ? s.get<double>() : 0;
         f.setSize(s.is_number() ? Vector3{k, k, k} : vec(s));
       }},
      {"rotateDeg",
       [](Frame& f, const json& op) {
         if (op.size() == 2) return f.rotateDeg(op.at(1));
         f.rotateDeg(op.at(1), vec(op.at(2)), op.size() > 3 ? vec(op.at(3)) : Vector3{0, 0, 1});
       }},
      {"rotatePitch", [](Frame& f, const json& op) { f.rotatePitch(op.at(1)); }},
      {"rotateYaw", [](Frame& f, const json& op) { f.rotateYaw(op.at(1)); }},
      {"rotateRoll", [](Frame& f, const json& op) { f.rotateRoll(op.at(1)); }},
      {"rotateTowards", [](Frame& f, const json& op) { f.rotateTowards(vec(op.at(1)), op.at(2)); }},
      {"addToHeading", [](Frame& f, const json& op) { f.addToHeading(vec(op.at(1)).xy()); }},
      {"reset", [](Frame& f, const json&) { f = Frame::identity(); }},
      {"inverse", [](Frame& f, const json&) { f = f.inverse(); }},
      {"multiply", [](Frame& f, const json& op) { f = f * build(op.at(1)); }},
  };
  return table;
}

Frame build(const json& ops) {
  Frame f;
  for (const json& op : ops) {
    auto it = opTable().find(op.at(0).get<std::string>());
    if (it == opTable().end()) {
      ADD_FAILURE() << "unknown op " << op.at(0);
      continue;
    }
    it->second(f, op);
  }
  return f;
}

void expectNear(Vector3 actual, const json& expected, double tolerance, const std::string& what) {
  Vector3 e = vec(expected);
  EXPECT_NEAR(actual.x, e.x, tolerance) << what;
  EXPECT_NEAR(actual.y, e.y, tolerance) << what;
  EXPECT_NEAR(actual.z, e.z, tolerance) << what;
}

TEST(FrameCases, TheSharedTableHolds) {
  std::ifstream in(DECO_SOURCE_DIR "/tests/fixtures/frame_cases.json");
  ASSERT_TRUE(in) << "cannot read tests/fixtures/frame_cases.json";
  json cases = json::parse(in);
  double tolerance = cases.at("tolerance");
  ASSERT_GT(cases.at("frames").size(), 40u);
  for (const json& c : cases.at("frames")) {
    const std::string name = c.at("name");
    SCOPED_TRACE(name);
    Frame f = build(c.at("ops"));
    json expect = c.value("expect", json::object());
    if (expect.contains("position")) expectNear(f.position, expect["position"], tolerance, "position");
    if (expect.contains("heading")) expectNear(f.heading.normalized(), expect["heading"], tolerance, "heading");
    if (expect.contains("up")) expectNear(f.up.normalized(), expect["up"], tolerance, "up");
    if (expect.contains("right")) expectNear(f.right.normalized(), expect["right"], tolerance, "right");
    if (expect.contains("size")) expectNear(f.size(), expect["size"], tolerance, "size");
    if (expect.contains("matrix")) {
      const json& m = expect["matrix"];
      ASSERT_EQ(m.size(), 12u);
      const Vector3 columns[] = {f.right, f.heading, f.up, f.position};
      for (int i = 0; i < 4; ++i) {
        json column = {m[3 * i], m[3 * i + 1], m[3 * i + 2]};
        expectNear(columns[i], column, tolerance, "matrix column " + std::to_string(i));
      }
    }
    for (const json& call : c.value("calls", json::array())) {
      const std::string method = call.at(0);
      Vector3 p = vec(call.at(1)), result;
      if (method == "applyToPoint")
        result = f.applyToPoint(p);
      else if (method == "applyToVector")
        result = f.applyToVector(p);
      else if (method == "toLocalCoords")
        result = f.toLocalCoords(p);
      else
        FAIL() << "unknown call " << method;
      expectNear(result, call.at(2), tolerance, method);
    }
  }
}

}  // namespace
}  // namespace deco
