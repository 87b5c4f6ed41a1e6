// Generalized cylinders (paper Appendix G): the sweep's shape, its strips, and properties every
// sweep has — a closed contour gives a watertight tube apart from its two end rings, normals are
// unit length and agree with the winding, triangles = N × M × 2 — and the bad input refused.
#include "geometry/generalized_cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace deco::test {
namespace {

GenCylPoint at(Vector3 position, Vector3 heading = {0, 1, 0}) {
  GenCylPoint p;
  p.frame.setPosition(position);
  p.frame.setHeading(heading);
  return p;
}

Curve circle(double r) {
  Curve c;
  c.addCircle(r);
  return c;
}

Curve line(Vector2 a, Vector2 b, int segments = 0) {
  Curve c;
  c.addLine(a, b);
  if (segments) c.setNumSegments(segments);
  return c;
}

// The undirected edges of the mesh with their triangle counts, and whether every directed edge
// appears once (a consistently oriented surface).
struct Edges {
  std::map<std::pair<uint32_t, uint32_t>, int> count;
  bool oriented = true;
};
Edges edgesOf(const TriangleMesh& m) {
  Edges e;
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < m.triangles.size(); t += 3)
    for (size_t c = 0; c < 3; ++c) {
      uint32_t a = m.triangles[t + c], b = m.triangles[t + (c + 1) % 3];
      ++e.count[{std::min(a, b), std::max(a, b)}];
      if (++directed[{a, b}] > 1) e.oriented = false;
    }
  return e;
}

void expectUnitNormalsAlongTheWinding(const TriangleMesh& m) {
  for (const Vector3& n : m.normals) ASSERT_NEAR(n.length(), 1, 1e-12);
  for (size_t t = 0; t < m.triangles.size(); t += 3) {
    Vector3 a = m.positions[m.triangles[t]], b = m.positions[m.triangles[t + 1]], c = m.positions[m.triangles[t + 2]];
    Vector3 face = (b - a).cross(c - a);
    if (face.length() < 1e-12) continue;  // collapsed
    for (size_t k = 0; k < 3; ++k) EXPECT_GT(face.dot(m.normals[m.triangles[t + k]]), 0) << "triangle " << t / 3;
  }
}

TEST(GeneralizedCylinder, StraightTubeOfTheDefaults) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 3, 0});
  p1.contour = circle(1);
  TriangleMesh m = generalizedCylinder(p1, p2);
  size_t n = kDefaultCurveSegments, ring = kDefaultCurveSegments;  // the default profile; a closed contour
  EXPECT_EQ(m.strips, n);
  EXPECT_EQ(m.positions.size(), (n + 1) * ring);
  EXPECT_EQ(m.triangles.size() / 3, n * ring * 2);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    Vector3 p = m.positions[i];
    EXPECT_NEAR(std::hypot(p.x, p.z), 1, 1e-12);
    EXPECT_NEAR(p.y, 3.0 * static_cast<double>(i / ring) / static_cast<double>(n), 1e-12);
    EXPECT_NEAR(m.normals[i].dot(Vector3{p.x, 0, p.z}), 1, 1e-9);  // outwards
  }
  // Contour (x, y) lies along right and up: (1, 0) on +x, a quarter round (0, 1) on +z.
  EXPECT_NEAR(m.positions[0].x, 1, 1e-12);
  EXPECT_NEAR(m.positions[4].z, 1, 1e-12);
  expectUnitNormalsAlongTheWinding(m);
}

TEST(GeneralizedCylinder, TheProfileIsStretchedAlongTheAxisLength) {
  // Unit headings and points 2 apart: the Bézier 3t - 3t² + 2t³ runs faster at its ends, but
  // rings of an even profile are evenly spaced along the axis.
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 2, 0});
  p1.profiles.push_back({line({1, 0}, {1, 1}, 4), 0});
  TriangleMesh m = generalizedCylinder(p1, p2);
  size_t ring = kDefaultCurveSegments;
  for (size_t j = 0; j <= 4; ++j) EXPECT_NEAR(m.positions[j * ring].y, 0.5 * static_cast<double>(j), 1e-3) << j;
}

TEST(GeneralizedCylinder, ClosedContourIsWatertightApartFromItsEnds) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({2, 2, 1}, {1, 0, 0.5});
  p1.contour = circle(0.5);
  p1.contour->setNumSegments(12);
  p2.contour = circle(0.25);
  p1.profiles.push_back({line({1, 0}, {0.5, 1}, 7), 0});
  TriangleMesh m = generalizedCylinder(p1, p2);
  Edges e = edgesOf(m);
  EXPECT_TRUE(e.oriented);
  size_t boundary = 0;
  for (auto& [edge, count] : e.count) {
    ASSERT_LE(count, 2);
    if (count == 1) ++boundary;
  }
  EXPECT_EQ(boundary, 2u * 12);  // the first and the last ring
  EXPECT_EQ(m.triangles.size() / 3, 7u * 12 * 2);
  expectUnitNormalsAlongTheWinding(m);
}

TEST(GeneralizedCylinder, OpenContourCountsItsSegments) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 1, 0});
  p1.contour = line({-1, 0}, {1, 0}, 5);
  p1.profiles.push_back({line({1, 0}, {1, 1}, 3), 0});
  TriangleMesh m = generalizedCylinder(p1, p2);
  EXPECT_EQ(m.positions.size(), 4u * 6);
  EXPECT_EQ(m.triangles.size() / 3, 3u * 5 * 2);
  EXPECT_EQ(m.stripTriangles, 10u);
  // The right-hand side of the contour's direction (+x), as outwards is for a counter-clockwise one: -up.
  for (const Vector3& n : m.normals) EXPECT_NEAR(n.z, -1, 1e-12);
}

TEST(GeneralizedCylinder, DifferentContoursAreInterpolatedAtOneCount) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 1, 0});
  p1.contour = line({-1, 0}, {1, 0}, 4);
  p2.contour = line({-2, 0}, {2, 0}, 9);  // re-tessellated to 4
  p1.profiles.push_back({line({1, 0}, {1, 1}, 2), 0});
  TriangleMesh m = generalizedCylinder(p1, p2);
  ASSERT_EQ(m.positions.size(), 3u * 5);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(m.positions[k].x, -1 + 0.5 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(m.positions[5 + k].x, -1.5 + 0.75 * static_cast<double>(k), 1e-12);  // halfway
    EXPECT_NEAR(m.positions[10 + k].x, -2 + 1.0 * static_cast<double>(k), 1e-12);
  }
}

TEST(GeneralizedCylinder, ProfilesAreInterpolatedAlongTheContour) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 1, 0});
  p1.contour = line({0, 1}, {4, 1}, 4);  // y = 1: the scale shows as the height along up
  p1.profiles.push_back({line({1, 0}, {1, 1}, 1), 0});
  p1.profiles.push_back({line({3, 0}, {3, 1}, 1), 1});
  TriangleMesh m = generalizedCylinder(p1, p2);
  for (size_t k = 0; k < 5; ++k) EXPECT_NEAR(m.positions[k].z, 1 + 0.5 * static_cast<double>(k), 1e-12) << k;
}

TEST(GeneralizedCylinder, ProfilesOfOtherRingSpacingsPlaceEachPointOnItsOwn) {
  // Two profiles whose middle rings lie at y = 0.5 and y = 0.2: between them each contour point's
  // middle ring lies at its own place along the (straight) axis, in a frame of its own.
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 1, 0});
  p1.contour = line({0, 1}, {4, 1}, 4);
  p1.profiles.push_back({line({1, 0}, {1, 1}, 2), 0});
  Curve bent;
  bent.addLine({1, 0}, {1, 0.2});
  bent.addLineTo({1, 1});
  bent.setNumSegments(0, 1), bent.setNumSegments(1, 1);
  p1.profiles.push_back({bent, 1});
  TriangleMesh m = generalizedCylinder(p1, p2);
  ASSERT_EQ(m.positions.size(), 3u * 5);
  for (size_t k = 0; k < 5; ++k) {
    double w = static_cast<double>(k) / 4;
    EXPECT_NEAR(m.positions[5 + k].y, 0.5 + (0.2 - 0.5) * w, 1e-3) << k;
    EXPECT_NEAR(m.positions[5 + k].x, static_cast<double>(k), 1e-12) << k;
  }
  expectUnitNormalsAlongTheWinding(m);
}

TEST(GeneralizedCylinder, AnEqualSecondContourSweepsAsTheFirstAlone) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({1, 2, 0}, {1, 1, 0});
  p1.contour = circle(0.5);
  p1.contour->setNumSegments(10);
  TriangleMesh alone = generalizedCylinder(p1, p2);
  p2.contour = p1.contour;
  TriangleMesh both = generalizedCylinder(p1, p2);
  EXPECT_EQ(both.positions, alone.positions);
  EXPECT_EQ(both.normals, alone.normals);
  p2.contour->setNumSegments(5);  // the same circle, other points: re-tessellated evenly into 10
  TriangleMesh other = generalizedCylinder(p1, p2);
  ASSERT_EQ(other.positions.size(), alone.positions.size());
  for (size_t i = 0; i < other.positions.size(); ++i)
    EXPECT_NEAR((other.positions[i] - alone.positions[i]).length(), 0, 1e-12) << i;
}

TEST(GeneralizedCylinder, ConeTipKeepsUnitNormals) {
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 2, 0});
  p1.contour = circle(1);
  p1.profiles.push_back({line({1, 0}, {0, 1}, 4), 0});  // down to a point
  TriangleMesh m = generalizedCylinder(p1, p2);
  for (const Vector3& n : m.normals) EXPECT_NEAR(n.length(), 1, 1e-12);
  expectUnitNormalsAlongTheWinding(m);
}

TEST(GeneralizedCylinder, BadInputIsNamed) {
  auto message = [](const GenCylPoint& a, const GenCylPoint& b) -> std::string {
    try {
      generalizedCylinder(a, b);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  GenCylPoint p1 = at({0, 0, 0}), p2 = at({0, 1, 0});
  GenCylPoint nan = p2;
  nan.frame.position.x = std::nan("");
  EXPECT_EQ(message(p1, nan), "the frame of the second control point is not finite");
  GenCylPoint flat = p1;
  flat.contour = line({1, 1}, {1, 1});
  EXPECT_EQ(message(flat, p2), "the contour of the first control point has zero length");
  GenCylPoint empty = p1;
  empty.contour = Curve();
  EXPECT_EQ(message(p1, empty), "the contour of the second control point has zero length");
  GenCylPoint counts = p1;
  counts.profiles.push_back({line({1, 0}, {1, 1}, 8), 0});
  counts.profiles.push_back({line({1, 0}, {1, 1}, 6), 1});
  EXPECT_EQ(message(counts, p2),
            "the profiles have 8 and 6 segments: all profiles of a GenCylPoint need the same number (setNumSegments)");
  GenCylPoint ground = p1;
  ground.profiles.push_back({line({1, 0}, {2, 0}), 0});
  EXPECT_NE(message(ground, p2).find("profile 0 ends at y = 0"), std::string::npos);
  GenCylPoint far = p1;
  far.profiles.push_back({line({1, 0}, {1, 1}), 1.5});
  EXPECT_EQ(message(far, p2), "profile 0: its distance along the contour must be in [0, 1]");
}

}  // namespace
}  // namespace deco::test
