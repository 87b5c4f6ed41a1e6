#include "env/collision_environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "core/constants.h"
#include "env_test_support.h"
#include "render/command_list.h"

namespace deco {
namespace {

using test::errorOf;
using test::geometry;

struct FakeHost : EnvironmentHost {
  std::optional<std::pair<Vector3, Vector3>> scene;
  std::vector<std::pair<Callback, Args>> calls;
  Variant call(const Callback& c, const Args& args) override {
    calls.emplace_back(c, args);
    return {};
  }
  void removeModule(ModuleId) override {}
  bool containsModule(ModuleId) const override { return true; }
  double random() override { return 0.5; }
  std::optional<std::pair<Vector3, Vector3>> sceneBounds() const override { return scene; }
  void log(LogLevel, const std::string&) override {}
  std::string resolve(const std::string& name) const override { return name; }
};

struct CollisionEnv : ::testing::Test {
  FakeHost host;
  CollisionEnvironment env{"EnvironmentCollision", host};

  // Module `id` draws a line from a to b (in the frame `f`) and asks.
  bool lineCollides(ModuleId id, Vector3 a, Vector3 b, Args extra = {}, const Frame& f = Frame::identity()) {
    env.beginModule(id);
    env.multMatrix(f);
    env.line(a, b);
    bool hit = env.collides(extra);
    env.endModule();
    return hit;
  }
};

GeometryRef square(double x0, double y0, double x1, double y1) {
  return geometry([&](RenderAPI& api) {
    std::vector<Vector3> p{{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
    api.polygon(p);
  });
}

TEST_F(CollisionEnv, AnswersEqualBruteForceOnRandomSegmentsDrawnThroughFrames) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> pos(0, 20), unit(-1, 1), angle(0, 360);
  struct Stored {
    Segment s;
    ModuleId owner;
  };
  std::vector<Stored> stored;
  int collisions = 0, joints = 0;
  for (ModuleId id = 1; id <= 600; ++id) {
    // A local segment from the origin under a random rotation, scale and translation; a third
    // of them start at an earlier segment's end (joints, touching) or run almost parallel to one.
    Frame f = Frame::translation({pos(rng), pos(rng), 0}) * Frame::rotation(angle(rng), {0, 0, 1}) *
              Frame::scaling({0.5 + unit(rng) * 0.25, 0.5 + unit(rng) * 0.25, 1});
    Vector3 b{unit(rng) * 3, unit(rng) * 3, 0};
    if (!stored.empty() && id % 3 == 0) {
      const Segment& t = stored[rng() % stored.size()].s;
      Vector2 d = t.b - t.a;
      if (id % 2) {
        f = Frame::translation({t.b.x, t.b.y, 0}) * Frame::rotation(angle(rng), {0, 0, 1});
      } else {
        Vector2 n = Vector2{-d.y, d.x} * (1e-7 * unit(rng));
        f = Frame::translation({t.a.x + n.x, t.a.y + n.y, 0});
        b = {d.x * (0.5 + unit(rng)), d.y * (0.5 + unit(rng)), 0};
      }
    }
    Segment world{{f.position.x, f.position.y}, {f.applyToPoint(b).x, f.applyToPoint(b).y}};
    double eps = env.index().epsilon(world);
    bool expected = false;
    for (const Stored& t : stored) {
      if (segmentsIntersect(world, t.s, eps)) {
        if (segmentsMeetAtJoint(world, t.s, eps)) ++joints;
        else expected = true;
      }
    }
    ASSERT_EQ(lineCollides(id, {0, 0, 0}, b, {}, f), expected) << "module " << id;
    collisions += expected;
    stored.push_back({world, id});
  }
  EXPECT_GT(collisions, 50);
  EXPECT_GT(joints, 20);
  EXPECT_LT(collisions, 550);
}

TEST_F(CollisionEnv, BranchesMeetingAtAJointDoNotCollideButCrossingsAndTJunctionsDo) {
  EXPECT_FALSE(lineCollides(1, {0, 0, 0}, {0, 1, 0}));
  EXPECT_FALSE(lineCollides(2, {0, 1, 0}, {-0.5, 2, 0}));  // child, at the parent's end
  EXPECT_FALSE(lineCollides(3, {0, 1, 0}, {0.5, 2, 0}));   // its sibling: same joint
  EXPECT_TRUE(lineCollides(4, {-1, 0.5, 0}, {0, 0.5, 0}));  // ends on the parent's middle
  EXPECT_TRUE(lineCollides(5, {-1, 1.9, 0}, {1, 1.9, 0}));  // crosses both children
  EXPECT_TRUE(lineCollides(6, {0, 1, 0}, {0, 0.5, 0}));     // from the joint back along the parent
}

TEST_F(CollisionEnv, TransformsApplyAndStackPops) {
  EXPECT_FALSE(lineCollides(1, {0, 0, 0}, {10, 0, 0}));
  // Local (0,0)-(0,1) moved 5 up: clear; rotated 180°: it reaches down to y = 4, still clear.
  EXPECT_FALSE(lineCollides(2, {0, 0, 0}, {0, 1, 0}, {}, Frame::translation({3, 5, 0})));
  EXPECT_TRUE(lineCollides(3, {0, 0, 0}, {0, 1, 0}, {},
                           Frame::translation({4, 0.5, 0}) * Frame::rotation(180, {0, 0, 1})));
  env.beginModule(4);
  env.pushMatrix();
  env.multMatrix(Frame::translation({7, -3, 0}) * Frame::scaling({1, 10, 1}));
  env.popMatrix();
  env.line({7, 1, 0}, {7, 2, 0});  // the pushed frame is gone: drawn as given
  EXPECT_FALSE(env.collides({}));
  env.endModule();
}

TEST_F(CollisionEnv, CirclesPolygonsCurvesAndPoints) {
  env.beginModule(1);
  env.circle({0, 0, 0}, 1);
  EXPECT_FALSE(env.collides({}));
  env.beginModule(2);
  env.point({0.5, 0.5, 0});  // inside the disc
  EXPECT_TRUE(env.collides({}));
  env.beginModule(11);
  env.circle({30, 0, 0}, -1);  // a negative radius is its magnitude, as on every target
  EXPECT_FALSE(env.collides({}));
  EXPECT_TRUE(lineCollides(12, {30.5, -2, 0}, {30.5, 2, 0}));
  env.beginModule(3);
  std::vector<Vector3> tri{{5, 0, 0}, {7, 0, 0}, {6, 2, 0}};
  env.polygon(tri);
  EXPECT_FALSE(env.collides({}));
  env.beginModule(4);
  env.line({6, 1, 0}, {6, 1, 0});  // zero length: a point inside the triangle
  EXPECT_TRUE(env.collides({}));
  // A Bézier bulging up to y ≈ 0.75 between (10, 0) and (12, 0) meets a line at y = 0.7 …
  env.beginModule(5);
  env.bezier({10, 0, 0}, {10, 1, 0}, {12, 1, 0}, {12, 0, 0}, 0, 1);
  EXPECT_FALSE(env.collides({}));
  EXPECT_TRUE(lineCollides(6, {9, 0.7, 0}, {13, 0.7, 0}));
  EXPECT_FALSE(lineCollides(7, {9, 0.8, 0}, {13, 0.8, 0}));
  // … and an arc of radius 1 from (20, 0) heading +y bends towards +x, ending at (22, 0).
  env.beginModule(8);
  env.multMatrix(Frame::translation({20, 0, 0}));
  env.arc(1, 180);
  EXPECT_FALSE(env.collides({}));
  EXPECT_TRUE(lineCollides(9, {21, 0.9, 0}, {21, 1.5, 0}));
  EXPECT_FALSE(lineCollides(10, {21.3, 1.0, 0}, {21.3, 1.5, 0}));
}

TEST_F(CollisionEnv, ACircleUnderAStretchingFrameIsAnEllipse) {
  env.beginModule(1);
  env.multMatrix(Frame::scaling({3, 1, 1}));
  env.circle({0, 0, 0}, 1);
  EXPECT_FALSE(env.collides({}));
  env.endModule();
  EXPECT_TRUE(lineCollides(2, {2.9, -0.1, 0}, {2.9, 0.1, 0}));
  EXPECT_FALSE(lineCollides(3, {0, 1.1, 0}, {1, 1.1, 0}));
}

TEST_F(CollisionEnv, IgnoreModuleAndDontAddGeometry) {
  EXPECT_FALSE(lineCollides(1, {0, 0, 0}, {0, 2, 0}));
  EXPECT_TRUE(lineCollides(2, {-1, 1, 0}, {1, 1, 0}));
  EXPECT_FALSE(lineCollides(3, {-1, 1.5, 0}, {1, 1.5, 0}, {ModuleRef{3}, ModuleRef{1}}));
  EXPECT_FALSE(lineCollides(4, {5, 0, 0}, {6, 0, 0}, {ModuleRef{4}, Variant{}, k::DontAddGeometry}));
  EXPECT_FALSE(lineCollides(5, {5.5, -1, 0}, {5.5, 1, 0}));  // 4 was not stored
  EXPECT_TRUE(lineCollides(6, {5.5, -1, 0}, {5.5, 1, 0}, {k::DontAddGeometry}));
  EXPECT_EQ(env.index().countOf(6), 0u);
  EXPECT_EQ(env.index().countOf(5), 1u);
}

TEST_F(CollisionEnv, ObstaclesById) {
  env.addObstacle({square(0, 0, 1, 1), k::DontRenderGeometry, "rock"});
  env.addObstacle({square(10, 0, 11, 1)});
  EXPECT_TRUE(lineCollides(1, {0.5, 0.5, 0}, {1.6, 0.6, 0}));  // across the rock's edge
  EXPECT_TRUE(lineCollides(2, {10.5, 0.5, 0}, {11.6, 0.6, 0}, {ModuleRef{2}, Args{"obstacle"}, k::DontAddGeometry}));
  EXPECT_FALSE(lineCollides(3, {10.5, 0.5, 0}, {11.6, 0.6, 0}, {ModuleRef{3}, Args{"rock"}, k::DontAddGeometry}));
  EXPECT_FALSE(lineCollides(4, {20, 0, 0}, {21, 0, 0}, {ModuleRef{4}, Args{"rock", "obstacle"}}));
  // With ids, other modules' shapes do not count.
  EXPECT_FALSE(lineCollides(5, {20.5, -1, 0}, {20.5, 1, 0}, {ModuleRef{5}, Args{"rock", "obstacle"}}));
  EXPECT_TRUE(lineCollides(6, {20.5, -1, 0}, {20.5, 1, 0}));
  Args q = env.query({"stored"});
  EXPECT_EQ(q, (Args{"shapes", 12.0, "modules", 4.0, "obstacles", 8.0}));  // each square: four walls
  // Only the rendered obstacle is drawn into the scene.
  CommandList out;
  Recorder recorder(out);
  EXPECT_TRUE(env.render(recorder));
  EXPECT_EQ(out.data.at(0), double(Op::Polygon));
  EXPECT_EQ(out.data.at(2), 10.0);
}

// query() with no argument, right after a module rendered itself into the environment, is
// collides() answered as a number: 1 when that drawing collides, else 0; it stores the drawing
// (Vine Fill removes the module when the answer is 1). query("stored") tells what is stored.
TEST_F(CollisionEnv, QueryAnswersWhetherTheDrawingJustRenderedCollides) {
  env.beginModule(1);
  env.line({0, 0, 0}, {0, 2, 0});
  EXPECT_EQ(env.query({}), Args{0.0});
  env.endModule();
  env.beginModule(2);
  env.line({-1, 1, 0}, {1, 1, 0});  // crosses module 1's line
  EXPECT_EQ(env.query({}), Args{1.0});
  env.endModule();
  env.beginModule(3);
  env.line({5, 0, 0}, {5, 1, 0});
  EXPECT_EQ(env.query({}), Args{0.0});
  env.endModule();
  EXPECT_EQ(env.query({"stored"}), (Args{"shapes", 3.0, "modules", 3.0, "obstacles", 0.0}));
  EXPECT_EQ(env.index().countOf(2), 1u) << "the colliding drawing is stored too, as by collides()";
  EXPECT_NE(errorOf([&] { env.query({}); }).find("query: no module"), std::string::npos);
  EXPECT_NE(errorOf([&] { env.query({"counts"}); }).find("query: the only argument it takes is \"stored\""),
            std::string::npos);
}

// addObstacle adds the geometry's outlines as walls: a closed shape (a polygon, a circle) is not a
// solid region; what is drawn inside it, clear of its edge, does not collide.
TEST_F(CollisionEnv, AnObstacleIsItsOutlineNotASolidRegion) {
  env.addObstacle({square(0, 0, 10, 10), k::DontRenderGeometry});
  env.addObstacle({geometry([](RenderAPI& api) { api.circle({20, 5, 0}, 4); }), k::DontRenderGeometry, "pond"});
  EXPECT_FALSE(lineCollides(1, {2, 2, 0}, {8, 3, 0})) << "inside the square";
  EXPECT_TRUE(lineCollides(2, {8, 5, 0}, {12, 5, 0})) << "across its edge";
  EXPECT_TRUE(lineCollides(3, {3, 10, 0}, {4, 10, 0})) << "along its edge";
  env.beginModule(4);
  env.circle({20, 5, 0}, 1);  // a disc in the pond
  EXPECT_FALSE(env.collides({}));
  env.endModule();
  env.beginModule(5);
  std::vector<Vector3> big{{-1, -1, 0}, {11, -1, 0}, {11, 11, 0}, {-1, 11, 0}};
  env.polygon(big);  // a module's polygon stays a region: the square's walls lie in it
  EXPECT_TRUE(env.collides({ModuleRef{5}, Args{"obstacle"}, k::DontAddGeometry}));
  env.endModule();
  EXPECT_TRUE(lineCollides(6, {23.5, 5, 0}, {25, 5, 0}, {ModuleRef{6}, Args{"pond"}})) << "across the pond's shore";
  EXPECT_FALSE(lineCollides(7, {19, 5, 0}, {21, 6, 0}, {ModuleRef{7}, Args{"pond"}}));
  // Open lines are walls as they are.
  env.addObstacle({geometry([](RenderAPI& api) { api.line({30, 0, 0}, {30, 10, 0}); }), "fence"});
  EXPECT_TRUE(lineCollides(8, {29, 5, 0}, {31, 5, 0}));
}

TEST_F(CollisionEnv, BoundaryInsideOutsideAndSelfIntersecting) {
  env.addObstacle({square(0, 0, 10, 10), k::DontRenderGeometry, "boundary"});
  EXPECT_FALSE(lineCollides(1, {1, 1, 0}, {2, 2, 0}));
  EXPECT_TRUE(lineCollides(2, {9, 9, 0}, {11, 9, 0}));     // crosses the outline
  EXPECT_TRUE(lineCollides(3, {12, 12, 0}, {13, 13, 0}));  // wholly outside
  EXPECT_TRUE(lineCollides(4, {5, 5, 0}, {6, 6, 0}, {ModuleRef{4}, Args{"boundary"}}) == false);
  EXPECT_TRUE(lineCollides(5, {12, 5, 0}, {13, 5, 0}, {ModuleRef{5}, Args{"boundary"}}));

  // Outside: the region is forbidden; a boundary drawn as joined lines.
  GeometryRef lines = geometry([](RenderAPI& api) {
    api.line({0, 0, 0}, {10, 0, 0});
    api.line({10, 0, 0}, {10, 10, 0});
    api.line({10, 10, 0}, {0, 10, 0});
    api.line({0, 10, 0}, {0, 0, 0});
  });
  env.reset();
  env.setBoundary({lines, k::BoundaryOutside});
  EXPECT_TRUE(lineCollides(1, {1, 1, 0}, {2, 2, 0}));
  EXPECT_FALSE(lineCollides(2, {12, 12, 0}, {13, 13, 0}));

  // A bow tie: even-odd, both lobes inside, the crossing point on the outline.
  GeometryRef bowtie = geometry([](RenderAPI& api) {
    std::vector<Vector3> p{{0, 0, 0}, {10, 10, 0}, {10, 0, 0}, {0, 10, 0}};
    api.polygon(p);
  });
  env.reset();
  env.setBoundary({bowtie});
  EXPECT_FALSE(lineCollides(1, {1, 4, 0}, {1, 6, 0}));
  EXPECT_FALSE(lineCollides(2, {9, 4, 0}, {9, 6, 0}));
  EXPECT_TRUE(lineCollides(3, {5, 1, 0}, {5, 2, 0}));  // below the crossing: outside
  EXPECT_TRUE(lineCollides(4, {4, 5, 0}, {6, 5, 0}));  // through the crossing

  // A ring with a hole (two outlines, even-odd), the hole drawn as a circle.
  GeometryRef ringWithHole = geometry([](RenderAPI& api) {
    std::vector<Vector3> p{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
    api.polygon(p);
    api.circle({5, 5, 0}, 2);
  });
  env.reset();
  env.addObstacle({ringWithHole, k::DontRenderGeometry, "boundary"});
  EXPECT_FALSE(lineCollides(1, {1, 1, 0}, {2, 1, 0}));
  EXPECT_TRUE(lineCollides(2, {5, 5, 0}, {5.5, 5, 0}));    // in the hole
  EXPECT_TRUE(lineCollides(3, {5, 1, 0}, {5, 4, 0}));      // into the hole
  EXPECT_TRUE(lineCollides(4, {-1, -1, 0}, {-2, -2, 0}));  // outside
}

// The blob of scriptals/shapes (1920 × 1080, y down, centred at (960, 540)) from its file.
TEST_F(CollisionEnv, BoundaryFromAnSvgFile) {
  env.setBoundary({std::string(DECO_SOURCE_DIR) + "/scriptals/shapes/blob.svg"});
  EXPECT_FALSE(lineCollides(1, {950, 530, 0}, {970, 550, 0}));
  EXPECT_TRUE(lineCollides(2, {10, 10, 0}, {20, 20, 0}));        // a corner of the page: outside
  EXPECT_TRUE(lineCollides(3, {960, 540, 0}, {1910, 540, 0}));   // out through the outline
}

TEST_F(CollisionEnv, SceneBoxIsAWallUnlessTheGridGrows) {
  host.scene = {{-5, 0, 0}, {5, 10, 0}};
  EXPECT_FALSE(lineCollides(1, {0, 0, 0}, {0, 1, 0}));  // touching the floor from inside
  EXPECT_TRUE(lineCollides(2, {4, 5, 0}, {6, 5, 0}));
  env.setParameter(k::GrowGrid, 1);
  EXPECT_FALSE(lineCollides(3, {4, 7, 0}, {6, 7, 0}));
  env.setParameter(k::GrowGrid, 0);
  EXPECT_TRUE(lineCollides(4, {4, 8, 0}, {6, 8, 0}));
  env.setParameter(k::RenderID, 3);  // a rendering parameter: ignored
  EXPECT_NE(errorOf([&] { env.setParameter(k::GrowGrid, 2); }).find("setParameter(kGrowGrid)"), std::string::npos);
}

TEST_F(CollisionEnv, RemovalAndReset) {
  EXPECT_FALSE(lineCollides(1, {0, 0, 0}, {0, 2, 0}));
  EXPECT_TRUE(lineCollides(2, {-1, 1, 0}, {1, 1, 0}));
  env.removeModule(1);
  env.removeModule(2);
  EXPECT_FALSE(lineCollides(3, {-1, 1, 0}, {1, 1, 0}));
  env.addObstacle({square(0, 0, 1, 1)});
  env.reset();
  EXPECT_EQ(env.index().size(), 0u);
  EXPECT_FALSE(lineCollides(4, {-1, 1, 0}, {1, 1, 0}));
  CommandList out;
  Recorder recorder(out);
  EXPECT_FALSE(env.render(recorder));
}

// Section 6.2: two siblings that cross. Asked one after the other, the later one always loses;
// asked by delayedQuery, both are judged on the same state whatever the order.
TEST_F(CollisionEnv, DelayedQueriesJudgeAllOnTheSameState) {
  auto sibling = [&](ModuleId id, bool delayed) {
    env.beginModule(id);
    if (id == 1) env.line({0, 0, 0}, {2, 2, 0});
    else if (id == 2) env.line({0, 2, 0}, {2, 0, 0});
    else env.line({5, 0, 0}, {5, 1, 0});
    bool hit = false;
    if (delayed) env.delayedQuery({ModuleRef{id}}, {ObjectRef{id}, "removeModule", {}});
    else hit = env.collides({});
    env.endModule();
    return hit;
  };
  for (bool reversed : {false, true}) {
    env.reset();
    ModuleId first = reversed ? 2 : 1, second = reversed ? 1 : 2;
    EXPECT_FALSE(sibling(first, false));
    EXPECT_TRUE(sibling(second, false));
  }
  for (bool reversed : {false, true}) {
    env.reset();
    host.calls.clear();
    env.beginEnvironmentPass();
    for (ModuleId id : reversed ? std::vector<ModuleId>{3, 2, 1} : std::vector<ModuleId>{1, 2, 3}) sibling(id, true);
    EXPECT_TRUE(host.calls.empty());  // nothing is answered before the pass ends
    env.endEnvironmentPass();
    ASSERT_EQ(host.calls.size(), 2u);
    std::vector<uint64_t> called{host.calls[0].first.object.handle, host.calls[1].first.object.handle};
    EXPECT_EQ(called, reversed ? (std::vector<uint64_t>{2, 1}) : (std::vector<uint64_t>{1, 2}));
    EXPECT_EQ(host.calls[0].second, Args{true});
    EXPECT_EQ(env.index().size(), 3u);  // all stored
  }
}

TEST_F(CollisionEnv, DelayedQueriesWithoutAddingAndRemovedModules) {
  EXPECT_FALSE(lineCollides(9, {10, 0, 0}, {10, 1, 0}));
  env.beginEnvironmentPass();
  env.beginModule(1);
  env.line({0, 0, 0}, {2, 2, 0});
  env.delayedQuery({Args{ModuleRef{1}, k::DontAddGeometry}}, {ObjectRef{1}, "hit", {"one"}});
  env.beginModule(2);
  env.line({0, 2, 0}, {2, 0, 0});
  env.delayedQuery({ModuleRef{2}}, {ObjectRef{2}, "hit", {}});
  env.beginModule(3);
  env.line({1, 0, 0}, {1, 2, 0});
  env.delayedQuery({ModuleRef{3}}, {ObjectRef{3}, "hit", {}});
  env.endModule();
  env.removeModule(3);
  env.endEnvironmentPass();
  ASSERT_EQ(host.calls.size(), 2u);
  EXPECT_EQ(host.calls[0].second, Args{"one"});
  EXPECT_EQ(host.calls[1].first.object.handle, 2u);
  EXPECT_EQ(env.index().size(), 2u);  // 9 and 2; 1 was not added, 3 was removed
  EXPECT_EQ(env.index().countOf(1), 0u);
}

TEST_F(CollisionEnv, ErrorsNameTheMethod) {
  auto has = [](const std::string& what, const std::string& part) {
    return what.find(part) != std::string::npos ? ::testing::AssertionSuccess()
                                                : ::testing::AssertionFailure() << what;
  };
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(has(errorOf([&] { env.collides({}); }), "collides: no module"));
  env.beginModule(1);
  EXPECT_TRUE(has(errorOf([&] { env.collides({ModuleRef{1}, Args{1.0}}); }), "collides: argument 2 must be a list"));
  EXPECT_TRUE(has(errorOf([&] { env.collides({ModuleRef{1}, 5.0}); }), "collides: argument 2 must be kDontAddGeometry"));
  EXPECT_TRUE(has(errorOf([&] { env.collides({ModuleRef{1}, ModuleRef{2}, 0.0, 1.0}); }), "argument 4 is unexpected"));
  EXPECT_TRUE(has(errorOf([&] { env.collides({"x"}); }), "collides: argument 1 must be a number"));
  EXPECT_TRUE(has(errorOf([&] { env.line({nan, 0, 0}, {1, 1, 0}); }), "Line:"));
  EXPECT_TRUE(has(errorOf([&] { env.circle({nan, 0, 0}, 1); }), "Circle: the centre and radius must be finite"));
  EXPECT_TRUE(has(errorOf([&] { env.polygon({}); }), "Polygon: needs"));
  EXPECT_TRUE(has(errorOf([&] { env.arc(nan, 10); }), "Arc:"));
  EXPECT_TRUE(has(errorOf([&] { env.bezier({}, {}, {}, {0, nan, 0}, 0, 1); }), "Bezier:"));
  EXPECT_TRUE(has(errorOf([&] { env.addObstacle({}); }), "addObstacle: argument 1 must be a Geometry"));
  EXPECT_TRUE(has(errorOf([&] { env.addObstacle({square(0, 0, 1, 1), 3.0}); }), "addObstacle: argument 2 must be"));
  EXPECT_TRUE(has(errorOf([&] { env.addObstacle({square(0, 0, 1, 1), ""}); }), "the id is empty"));
  EXPECT_TRUE(has(errorOf([&] { env.addObstacle({geometry([](RenderAPI&) {})}); }), "draws nothing"));
  GeometryRef open = geometry([](RenderAPI& api) {
    api.line({0, 0, 0}, {1, 0, 0});
    api.line({1, 0, 0}, {1, 1, 0});
  });
  EXPECT_TRUE(has(errorOf([&] { env.setBoundary({open}); }), "setBoundary: a boundary is made of closed outlines"));
  GeometryRef openAfterRing = geometry([](RenderAPI& api) {
    api.circle({0, 0, 0}, 1);
    api.line({5, 0, 0}, {6, 0, 0});
  });
  EXPECT_TRUE(has(errorOf([&] { env.addObstacle({openAfterRing, "boundary"}); }), "addObstacle: a boundary is made of"));
  EXPECT_TRUE(has(errorOf([&] { env.setBoundary({square(0, 0, 1, 1), 9.0}); }), "setBoundary: argument 2"));
  EXPECT_TRUE(has(errorOf([&] { env.setBoundary({"no-such-shape.svg"}); }), "setBoundary: "));
  EXPECT_TRUE(has(errorOf([&] { env.setBoundary({1.0}); }), "setBoundary: argument 1 must be a Geometry or"));
  EXPECT_TRUE(has(errorOf([&] { env.circle({0, 0, nan}, 1); }), "EnvironmentCollision.Circle:"));
  EXPECT_TRUE(has(errorOf([&] { env.query({1.0}); }), "query: the only argument it takes is \"stored\""));
  EXPECT_TRUE(has(errorOf([&] { env.delayedQuery({"x"}, {}); }), "delayedQuery: argument 1 must be a number"));
  // The environment still works after the errors.
  env.line({0, 0, 0}, {1, 1, 0});
  EXPECT_FALSE(env.collides({}));
}

TEST_F(CollisionEnv, RegistersItsMethods) {
  std::vector<std::string> names;
  for (const auto& [name, method] : env.methods()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"collides", "addObstacle", "setBoundary", "reset"}));
  env.beginModule(1);
  env.line({0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(env.methods()[0].second({}), Args{false});
}

}  // namespace
}  // namespace deco

namespace deco {
namespace {

// Listing 1 played in C++: each line makes two children at its end (turned −25° and +35°);
// each new line is drawn into the environment and removed when it collides. The tree stops
// growing where branches would cross and at the scene box (Figure 4), and what is stored
// crosses nowhere but at joints.
TEST_F(CollisionEnv, ListingOneTreeStopsGrowing) {
  host.scene = {{-5, 0, 0}, {5, 10, 0}};
  struct Line {
    ModuleId id;
    Frame frame;
  };
  std::vector<Line> alive, fresh{{1, Frame::identity()}};
  ModuleId next = 2;
  int steps = 0;
  while (!fresh.empty()) {
    ASSERT_LT(++steps, 100) << "the tree does not stop";
    std::vector<Line> kept;
    for (const Line& l : fresh) {
      env.beginModule(l.id);
      env.multMatrix(l.frame);
      env.line({0, 0, 0}, {0, 1, 0});
      if (env.collides({})) env.removeModule(l.id);
      else kept.push_back(l);
      env.endModule();
    }
    fresh.clear();
    for (const Line& l : kept) {
      alive.push_back(l);
      for (double turn : {-25.0, 35.0}) {
        Frame f = l.frame;
        f.advance(1);
        f.rotateDeg(turn);
        fresh.push_back({next++, f});
      }
    }
  }
  EXPECT_GT(alive.size(), 40u);
  EXPECT_EQ(env.index().size(), alive.size());
  std::vector<Segment> world;
  for (const Line& l : alive) {
    Vector3 a = l.frame.applyToPoint({0, 0, 0}), b = l.frame.applyToPoint({0, 1, 0});
    world.push_back({{a.x, a.y}, {b.x, b.y}});
    EXPECT_GE(std::min(a.y, b.y), -1e-9);
    EXPECT_LE(std::max(std::abs(a.x), std::abs(b.x)), 5 + 1e-9);
  }
  double eps = 1e-8;
  for (size_t i = 0; i < world.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (segmentsIntersect(world[i], world[j], eps))
        EXPECT_TRUE(segmentsMeetAtJoint(world[i], world[j], eps)) << i << " crosses " << j;
}

}  // namespace
}  // namespace deco
