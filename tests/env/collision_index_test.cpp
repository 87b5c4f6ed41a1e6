#include "env/collision_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace deco {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {{ax, ay}, {bx, by}}; }

// The brute-force reference: every stored shape tested with the index's epsilon.
struct Reference {
  struct Stored {
    Shape shape;
    uint64_t owner;
    std::string id;
  };
  std::vector<Stored> stored;

  bool query(const CollisionIndex& index, const Shape& q, uint64_t ignoreOwner) const {
    double eps = index.epsilon(q);
    for (const Stored& s : stored)
      if (s.owner != ignoreOwner && intersects(q, s.shape, eps)) return true;
    return false;
  }
  bool query(const CollisionIndex& index, const Shape& q, const std::vector<std::string>& ids) const {
    double eps = index.epsilon(q);
    for (const Stored& s : stored)
      if (std::find(ids.begin(), ids.end(), s.id) != ids.end() && intersects(q, s.shape, eps))
        return true;
    return false;
  }
};

Segment randomSegment(std::mt19937& rng, double size, double length) {
  std::uniform_real_distribution<double> pos(0, size), angle(0, 2 * std::numbers::pi),
      len(0, length);
  Vector2 a{pos(rng), pos(rng)};
  double t = angle(rng), l = len(rng);
  return {a, a + Vector2{std::cos(t), std::sin(t)} * l};
}

// Grows a tree-like set: each segment is queried, then stored under its own owner; answers
// are compared with the reference for each query, ignoring the owner and by id.
void compareGrowing(uint32_t seed, int count, double size, double length) {
  std::mt19937 rng(seed);
  CollisionIndex index;
  Reference ref;
  int collisions = 0;
  const std::vector<std::string> ids{"b"};
  for (int i = 0; i < count; ++i) {
    Segment s = randomSegment(rng, size, length);
    uint64_t owner = 1 + i % 97;
    bool got = index.query(s, owner);
    ASSERT_EQ(got, ref.query(index, s, owner)) << "seed " << seed << " query " << i;
    ASSERT_EQ(index.query(s, ids), ref.query(index, s, ids)) << "seed " << seed << " query " << i;
    collisions += got;
    std::string id = i % 3 == 0 ? "b" : "a";
    index.insert(s, owner, id);
    ref.stored.push_back({s, owner, id});
  }
  // Both answers occur: the test exercises collisions and free space.
  EXPECT_GT(collisions, count / 20) << "seed " << seed;
  EXPECT_LT(collisions, count - count / 20) << "seed " << seed;
}

TEST(CollisionIndex, MatchesBruteForceOnRandomSegments) {
  for (uint32_t seed : {1u, 2u, 3u, 42u, 2012u}) compareGrowing(seed, 2000, 100, 4);
}

TEST(CollisionIndex, MatchesBruteForceOnMixedShapes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0, 50), small(0, 2);
  std::uniform_int_distribution<int> kind(0, 3);
  CollisionIndex index;
  Reference ref;
  for (int i = 0; i < 1500; ++i) {
    Shape s;
    Vector2 c{pos(rng), pos(rng)};
    switch (kind(rng)) {
      case 0: s = Circle{c, small(rng)}; break;
      case 1: s = Polygon{{c, c + Vector2{small(rng), 0}, c + Vector2{0, small(rng)}}}; break;
      case 2: s = Segment{c, c}; break;
      default: s = randomSegment(rng, 50, 3);
    }
    uint64_t owner = 1 + i % 5;
    ASSERT_EQ(index.query(s, owner), ref.query(index, s, owner)) << i;
    index.insert(s, owner);
    ref.stored.push_back({s, owner, ""});
  }
  // One large polygon, stored among the scanned large shapes.
  Polygon big{{{-10, -10}, {60, -10}, {60, 60}}};
  index.insert(big, 999);
  ref.stored.push_back({big, 999, ""});
  for (int i = 0; i < 500; ++i) {
    Shape s = randomSegment(rng, 50, 3);
    ASSERT_EQ(index.query(s, uint64_t(1)), ref.query(index, s, 1)) << i;
  }
}

TEST(CollisionIndex, MatchesBruteForceOnNearParallelAndTouchingSets) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  CollisionIndex index;
  Reference ref;
  // A fan of long near-parallel segments 1e-12 × scene apart in angle, and a grid of segments
  // whose endpoints touch exactly.
  for (int i = 0; i < 200; ++i) {
    Segment s = seg(0, i * 0.5, 100, i * 0.5 + i * 1e-12);
    index.insert(s, 1 + i);
    ref.stored.push_back({s, uint64_t(1 + i), ""});
  }
  for (int i = 0; i < 200; ++i) {
    Segment s = seg(110 + i % 20, 10 + i / 20, 111 + i % 20, 10 + i / 20);
    index.insert(s, 1000 + i);
    ref.stored.push_back({s, uint64_t(1000 + i), ""});
  }
  for (int i = 0; i < 2000; ++i) {
    double y = std::floor(unit(rng) * 200) * 0.5;
    std::vector<Shape> queries{
        seg(unit(rng) * 100, y + 1e-12 * (unit(rng) - 0.5), unit(rng) * 100, y + 1e-12),
        seg(unit(rng) * 100, y + 0.25, unit(rng) * 100, y + 0.25),
        seg(130, 10 + i % 10, 131 + unit(rng), 10 + i % 10),      // touching the row's end
        seg(110 + i % 21, 9, 110 + i % 21, 10 - 1e-13 * (i % 3)),  // T or just short
    };
    for (const Shape& q : queries)
      ASSERT_EQ(index.query(q, uint64_t(0)), ref.query(index, q, 0)) << i;
  }
  EXPECT_TRUE(index.query(seg(130, 10, 140, 10), uint64_t(0)));  // end to end with (129, 10)–(130, 10)
  EXPECT_FALSE(index.query(seg(130.001, 10, 140, 10), uint64_t(0)));
}

// The module query (three owners left out, joints allowed) against brute force while mixed
// shapes of many owners come and go: removals compact the stored shapes (circles and polygons
// are renumbered) and forEach still lists exactly the live ones, in insertion order.
TEST(CollisionIndex, MatchesBruteForceWithExclusionsJointsAndRemovals) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> pos(0, 60), small(0, 2), unit(0, 1);
  std::uniform_int_distribution<int> kind(0, 9), ownerOf(1, 150);
  CollisionIndex index;
  Reference ref;
  std::vector<Segment> grown;  // segments a new one may start from, as branches do
  auto collides = [&](const Shape& q, const CollisionIndex::Exclusion& x) {
    double eps = index.epsilon(q);
    const Segment* qs = std::get_if<Segment>(&q);
    for (const Reference::Stored& s : ref.stored) {
      if (s.owner == x.owners[0] || s.owner == x.owners[1] || s.owner == x.owners[2]) continue;
      if (!intersects(q, s.shape, eps)) continue;
      const Segment* ss = std::get_if<Segment>(&s.shape);
      if (x.joints && qs && ss && s.id.empty() && segmentsMeetAtJoint(*qs, *ss, eps)) continue;
      return true;
    }
    return false;
  };
  int collisions = 0, joints = 0;
  for (int i = 0; i < 4000; ++i) {
    Shape s;
    Vector2 c{pos(rng), pos(rng)};
    int k = kind(rng);
    if (k == 0) s = Circle{c, small(rng)};
    else if (k == 1) s = Polygon{{c, c + Vector2{small(rng), 0}, c + Vector2{small(rng), small(rng)}}};
    else if (k < 6 && !grown.empty()) {
      Vector2 from = grown[size_t(unit(rng) * grown.size())].b;
      s = Segment{from, from + Vector2{small(rng) - 1, small(rng) - 1}};
    } else {
      s = randomSegment(rng, 60, 3);
    }
    uint64_t owner = ownerOf(rng);
    CollisionIndex::Exclusion x{{owner, uint64_t(ownerOf(rng)), owner}, i % 2 == 0};
    bool expected = collides(s, x);
    ASSERT_EQ(index.query(s, x), expected) << i;
    collisions += expected;
    joints += x.joints && expected != collides(s, {x.owners, false});
    std::string id = k == 0 && i % 4 == 0 ? "rock" : k > 1 && i % 7 == 0 ? "wall" : "";
    index.insert(s, owner, id);
    ref.stored.push_back({s, owner, id});
    if (auto* seg = std::get_if<Segment>(&s)) grown.push_back(*seg);
    if (i % 500 == 499) {
      for (int r = 0; r < 40; ++r) {
        uint64_t gone = ownerOf(rng);
        index.removeOwner(gone);
        std::erase_if(ref.stored, [&](const Reference::Stored& t) { return t.owner == gone; });
      }
      ASSERT_EQ(index.size(), ref.stored.size()) << i;
      size_t n = 0;
      index.forEach([&](const Shape& shape, uint64_t owner, std::string_view id) {
        ASSERT_LT(n, ref.stored.size());
        const Reference::Stored& t = ref.stored[n++];
        EXPECT_EQ(owner, t.owner);
        EXPECT_EQ(id, t.id);
        EXPECT_EQ(bounds(shape).min, bounds(t.shape).min);
        EXPECT_EQ(bounds(shape).max, bounds(t.shape).max);
        EXPECT_EQ(shape.index(), t.shape.index());
      });
      EXPECT_EQ(n, ref.stored.size());
    }
  }
  // Both answers occur, and joints decided some of them.
  EXPECT_GT(collisions, 300);
  EXPECT_LT(collisions, 3800);
  EXPECT_GT(joints, 10);
}

TEST(CollisionIndex, IgnoresItsOwnerAndRemovesOwners) {
  CollisionIndex index;
  index.insert(seg(0, 0, 10, 0), 1);
  index.insert(seg(0, 5, 10, 5), 2);
  EXPECT_EQ(index.size(), 2u);
  Segment crossingBoth = seg(5, -1, 5, 6), crossingFirst = seg(2, -1, 2, 1);
  EXPECT_TRUE(index.query(crossingFirst, uint64_t(2)));
  EXPECT_FALSE(index.query(crossingFirst, uint64_t(1)));
  EXPECT_TRUE(index.query(crossingBoth, uint64_t(1)));
  index.removeOwner(2);
  EXPECT_EQ(index.size(), 1u);
  EXPECT_FALSE(index.query(crossingBoth, uint64_t(1)));
  EXPECT_TRUE(index.query(crossingBoth, uint64_t(2)));
  index.removeOwner(2);  // unknown owners are ignored
  index.clear();
  EXPECT_EQ(index.size(), 0u);
  EXPECT_FALSE(index.query(crossingBoth, uint64_t(7)));
}

TEST(CollisionIndex, RemovingManyOwnersCompactsAndStaysCorrect) {
  std::mt19937 rng(5);
  CollisionIndex index;
  Reference ref;
  for (int i = 0; i < 3000; ++i) {
    Segment s = randomSegment(rng, 100, 4);
    index.insert(s, 1 + i % 10);
    ref.stored.push_back({s, uint64_t(1 + i % 10), ""});
  }
  for (uint64_t owner = 1; owner <= 8; ++owner) index.removeOwner(owner);
  std::erase_if(ref.stored, [](const Reference::Stored& s) { return s.owner <= 8; });
  EXPECT_EQ(index.size(), ref.stored.size());
  for (int i = 0; i < 2000; ++i) {
    Segment s = randomSegment(rng, 100, 4);
    ASSERT_EQ(index.query(s, uint64_t(0)), ref.query(index, s, 0)) << i;
    index.insert(s, 20);
    ref.stored.push_back({s, 20, ""});
  }
}

TEST(CollisionIndex, FiltersByIds) {
  CollisionIndex index;
  index.insert(seg(0, 0, 10, 0), 0, "obstacle");
  index.insert(seg(0, 5, 10, 5), 3);
  index.insert(Circle{{20, 0}, 2}, 0, "pond");
  Segment crossing = seg(5, -1, 5, 6);
  std::vector<std::string> obstacles{"obstacle"}, none{}, unknown{"nothing"},
      both{"obstacle", "pond"};
  EXPECT_TRUE(index.query(crossing, obstacles));
  EXPECT_FALSE(index.query(crossing, none));
  EXPECT_FALSE(index.query(crossing, unknown));
  EXPECT_FALSE(index.query(seg(19, 0, 21, 0), obstacles));
  EXPECT_TRUE(index.query(seg(19, 0, 21, 0), both));
  EXPECT_FALSE(index.query(seg(5, 3, 5, 6), obstacles));  // only the unnamed shape
  EXPECT_TRUE(index.query(seg(5, 3, 5, 6), uint64_t(0)));
}

TEST(CollisionIndex, BoundaryInside) {
  CollisionIndex index;
  index.setBoundary(Polygon{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
  EXPECT_EQ(index.size(), 0u);
  EXPECT_FALSE(index.query(seg(10, 10, 20, 20), uint64_t(1)));
  EXPECT_TRUE(index.query(seg(90, 50, 110, 50), uint64_t(1)));   // crossing the edge
  EXPECT_TRUE(index.query(seg(50, 50, 100, 50), uint64_t(1)));   // touching it
  EXPECT_TRUE(index.query(seg(150, 50, 160, 50), uint64_t(1)));  // outside
  EXPECT_TRUE(index.query(Circle{{50, 50}, 60}, uint64_t(1)));   // enclosing the boundary
  EXPECT_TRUE(index.query(Polygon{{{-10, -10}, {200, -10}, {-10, 200}}}, uint64_t(1)));
  EXPECT_FALSE(index.query(Circle{{50, 50}, 10}, uint64_t(1)));
  EXPECT_TRUE(index.query(Circle{{95, 50}, 10}, uint64_t(1)));
  // By id: only when "boundary" is listed.
  std::vector<std::string> boundary{"boundary"}, obstacle{"obstacle"};
  EXPECT_TRUE(index.query(seg(150, 50, 160, 50), boundary));
  EXPECT_FALSE(index.query(seg(150, 50, 160, 50), obstacle));
  // removeOwner and a replaced boundary.
  index.removeOwner(0);
  EXPECT_TRUE(index.query(seg(150, 50, 160, 50), uint64_t(1)));
  index.setBoundary(Polygon{{{0, 0}, {200, 0}, {200, 200}, {0, 200}}});
  EXPECT_FALSE(index.query(seg(150, 50, 160, 50), uint64_t(1)));
  EXPECT_FALSE(index.query(seg(90, 50, 110, 50), uint64_t(1)));
  index.clear();
  EXPECT_FALSE(index.query(seg(500, 50, 510, 50), uint64_t(1)));
}

TEST(CollisionIndex, BoundaryOutsideAndWithHoles) {
  CollisionIndex index;
  index.setBoundary(Polygon{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}, /*inside=*/false);
  EXPECT_TRUE(index.query(seg(2, 2, 3, 3), uint64_t(1)));
  EXPECT_FALSE(index.query(seg(20, 2, 30, 3), uint64_t(1)));
  EXPECT_TRUE(index.query(seg(-5, 5, 20, 5), uint64_t(1)));
  EXPECT_TRUE(index.query(Circle{{5, 5}, 100}, uint64_t(1)));
  // A pentagram boundary: its centre is a hole under even-odd.
  CollisionIndex star;
  star.setBoundary(Polygon{{{0, 10}, {5.9, -8.1}, {-9.5, 3.1}, {9.5, 3.1}, {-5.9, -8.1}}});
  EXPECT_TRUE(star.query(seg(0, 0, 0.1, 0.1), uint64_t(1)));
  EXPECT_FALSE(star.query(seg(0, 7, 0, 8), uint64_t(1)));
}

TEST(CollisionIndex, StoredShapesAndBoundaryTogether) {
  CollisionIndex index;
  index.setBoundary(Polygon{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}});
  std::mt19937 rng(3);
  Reference ref;
  for (int i = 0; i < 1000; ++i) {
    Segment s = randomSegment(rng, 120, 5);
    bool outside = s.a.x <= 0 || s.a.x >= 100 || s.a.y <= 0 || s.a.y >= 100 || s.b.x <= 0 ||
                   s.b.x >= 100 || s.b.y <= 0 || s.b.y >= 100;
    ASSERT_EQ(index.query(s, uint64_t(i + 1)), outside || ref.query(index, s, i + 1)) << i;
    if (!outside) {
      index.insert(s, i + 1);
      ref.stored.push_back({s, uint64_t(i + 1), ""});
    }
  }
}

TEST(CollisionIndex, TouchingToleranceScalesWithTheScene) {
  CollisionIndex index;
  index.insert(seg(0, 0, 1e6, 0), 1);
  EXPECT_DOUBLE_EQ(index.epsilon(seg(0, 0, 1, 1)), 1e6 * CollisionIndex::kRelativeEpsilon);
  EXPECT_TRUE(index.query(seg(5, 1e-4, 5, 1), uint64_t(2)));   // within 1e-3 of the line
  EXPECT_FALSE(index.query(seg(5, 1e-2, 5, 1), uint64_t(2)));
}

TEST(CollisionIndex, RejectsNonFiniteShapes) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  CollisionIndex index;
  index.insert(seg(0, 0, 1, 1), 1);
  EXPECT_THROW(index.insert(seg(nan, 0, 1, 1), 2), std::invalid_argument);
  EXPECT_THROW(index.query(seg(0, nan, 1, 1), uint64_t(2)), std::invalid_argument);
  EXPECT_THROW(index.query(Circle{{0, 0}, nan}, std::vector<std::string>{"a"}),
               std::invalid_argument);
  EXPECT_THROW(index.setBoundary(Polygon{{{0, 0}, {nan, 1}, {1, 1}}}), std::invalid_argument);
  EXPECT_THROW(index.insert(Segment{{std::numeric_limits<double>::infinity(), 0}, {0, 0}}, 2),
               std::invalid_argument);
  EXPECT_EQ(index.size(), 1u);
  EXPECT_TRUE(index.query(seg(0, 1, 1, 0), uint64_t(2)));
}

TEST(CollisionIndex, ZeroLengthAndCoincidentShapes) {
  CollisionIndex index;
  for (int i = 0; i < 100; ++i) index.insert(seg(3, 3, 3, 3), 1 + i);  // one point, many times
  EXPECT_TRUE(index.query(seg(3, 3, 3, 3), uint64_t(1)));
  EXPECT_TRUE(index.query(seg(0, 0, 6, 6), uint64_t(1)));
  EXPECT_FALSE(index.query(seg(3, 3.5, 3, 4), uint64_t(1)));
}

TEST(CollisionIndex, ForEachListsTheStoredShapesInOrder) {
  CollisionIndex index;
  index.insert(Segment{{0, 0}, {1, 0}}, 1);
  index.insert(Circle{{5, 5}, 1}, 0, "rock");
  index.insert(Segment{{2, 0}, {3, 0}}, 2);
  index.setBoundary(Polygon{{{-10, -10}, {10, -10}, {10, 10}}});
  index.removeOwner(1);
  std::vector<std::pair<uint64_t, std::string>> seen;
  index.forEach([&](const Shape&, uint64_t owner, std::string_view id) { seen.emplace_back(owner, id); });
  EXPECT_EQ(seen, (std::vector<std::pair<uint64_t, std::string>>{{0, "rock"}, {2, ""}}));
}

}  // namespace
}  // namespace deco
