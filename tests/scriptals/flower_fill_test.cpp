// scriptals/fill/flower-fill.js run in-process on scriptals/shapes/blob.svg: what the Collision
// environment stored at the end is checked against the scriptal's promise, independently of
// the environment's grid — no two modules' shapes overlap (every pair whose boxes overlap is
// tested exactly; stem pieces may meet end to end at joints) and every shape lies inside the
// shape given with --boundary (flattened again here, finer).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "env/collision_environment.h"
#include "env/geometry_file.h"
#include "env/geometry_outline.h"
#include "script/exposed_geometry.h"
#include "../script/script_test_support.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = DECO_SOURCE_DIR;

struct Stored {
  Shape shape;
  uint64_t owner;
  Box box;
};

// Points of a shape that must lie inside the boundary: vertices and segment midpoints.
std::vector<Vector2> samples(const Shape& s) {
  if (auto* seg = std::get_if<Segment>(&s)) return {seg->a, seg->b, (seg->a + seg->b) * 0.5};
  if (auto* c = std::get_if<Circle>(&s)) return {c->center};
  std::vector<Vector2> out = std::get<Polygon>(s).points;
  return out;
}

class FlowerFill : public test::ScriptTest {};

TEST_F(FlowerFill, NoTwoModulesOverlapAndAllLiesInsideTheBoundary) {
  fs::path shape = kSource / "scriptals/shapes/blob.svg";
  runtime().load((kSource / "scriptals/fill/flower-fill.js").string());
  handExposedGeometry(runtime(), 0, shape, "--boundary");
  int steps = 0;
  while (engine().active()) {
    ASSERT_LT(++steps, 1000) << "the fill does not stop";
    step();
  }
  auto index = engine().findEnvironment("EnvironmentCollision");
  ASSERT_TRUE(index.has_value());
  auto* env = dynamic_cast<CollisionEnvironment*>(&engine().environment(*index));
  ASSERT_NE(env, nullptr);

  std::vector<Stored> stored;
  std::set<uint64_t> owners;
  env->index().forEach([&](const Shape& s, uint64_t owner, std::string_view) {
    stored.push_back({s, owner, bounds(s)});
    owners.insert(owner);
  });
  ASSERT_GT(owners.size(), 500u) << "the fill grew too little to be a fill";
  int circles = 0;
  for (const Stored& s : stored) circles += std::holds_alternative<Circle>(s.shape);
  EXPECT_GT(circles, 20) << "too few flowers";

  // Overlaps: sweep by box, test every pair of different owners whose boxes meet.
  std::sort(stored.begin(), stored.end(), [](const Stored& a, const Stored& b) { return a.box.min.x < b.box.min.x; });
  double eps = 1e-9 * 2000;
  int overlaps = 0, joints = 0;
  for (size_t i = 0; i < stored.size(); ++i)
    for (size_t j = i + 1; j < stored.size() && stored[j].box.min.x <= stored[i].box.max.x + eps; ++j) {
      const Stored &a = stored[i], &b = stored[j];
      if (a.owner == b.owner || a.owner == 0 || b.owner == 0 || !a.box.expanded(eps).overlaps(b.box)) continue;
      if (!intersects(a.shape, b.shape, eps)) continue;
      auto* s = std::get_if<Segment>(&a.shape);
      auto* t = std::get_if<Segment>(&b.shape);
      if (s && t && segmentsMeetAtJoint(*s, *t, eps)) {
        ++joints;
      } else if (++overlaps <= 5) {
        ADD_FAILURE() << "modules " << a.owner << " and " << b.owner << " overlap";
      }
    }
  EXPECT_EQ(overlaps, 0);
  EXPECT_GT(joints, 100);

  // Inside: the blob flattened finer than the environment did (it flattens to 1e-3 of each
  // curve's size), so a sample may be outside the fine outline by that much.
  CommandList calls = loadGeometryFile(shape);
  std::vector<Polygon> rings;
  for (const OutlinePiece& p : outlineOf(calls.data, 0.01))
    if (p.kind == OutlinePiece::Kind::Closed) rings.push_back({p.points});
  ASSERT_EQ(rings.size(), 1u);
  double slack = 1.0;  // px: above the environment's flattening error for the blob's curves
  int outside = 0;
  for (const Stored& s : stored) {
    for (Vector2 p : samples(s.shape)) {
      if (pointInPolygon(p, rings[0])) continue;
      bool near = false;
      const auto& r = rings[0].points;
      for (size_t k = 0, m = r.size() - 1; k < r.size() && !near; m = k++)
        near = pointSegmentDistanceSquared(p, {r[m], r[k]}) <= slack * slack;
      if (!near && ++outside <= 5) ADD_FAILURE() << "module " << s.owner << " reaches outside the boundary";
    }
    if (auto* c = std::get_if<Circle>(&s.shape)) {
      const auto& r = rings[0].points;
      for (size_t k = 0, m = r.size() - 1; k < r.size(); m = k++)
        EXPECT_GT(pointSegmentDistanceSquared(c->center, {r[m], r[k]}), (c->radius - slack) * (c->radius - slack))
            << "flower " << s.owner << " crosses the boundary";
    }
  }
  EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace deco
