// What the RenderAPI writes for drawing in the plane (render/command_ops.h, the planar forms):
// a module whose frame and line lie in z = 0 records Line2D and MultMatrix2D (17 doubles for a
// module of Listing 1's tree instead of 25), and anything off the plane, or with a z part of
// -0, keeps the long forms with its doubles as given, so that replaying gives the same calls.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/command_list.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using PlanarCalls = ScriptTest;

constexpr const char* kModule =
    "function M(frame) { this.frame = frame; }\n"
    "M.prototype.render = function (api) { api.Line(); };\n";

TEST_F(PlanarCalls, AModuleOfListing1sTreeRecordsSeventeenDoubles) {
  load("main.js", std::string(kModule) +
                      "var f = new Frame2(); f.advance(1); f.rotateDeg(-25); Engine.addModule(new M(f));\n");
  step();
  EXPECT_EQ(frameOps(), (std::vector<Op>{Op::BeginModule, Op::PushMatrix, Op::MultMatrix2D, Op::Line2D,
                                                  Op::PopMatrix, Op::EndModule}));
  EXPECT_EQ(scene_.frame.data.size(), 17u);
}

TEST_F(PlanarCalls, AFrameOffThePlaneKeepsTheLongForm) {
  load("main.js", std::string(kModule) + "var f = new Frame2(); f.rotatePitch(30); Engine.addModule(new M(f));\n");
  step();
  EXPECT_EQ(frameOps(), (std::vector<Op>{Op::BeginModule, Op::PushMatrix, Op::MultMatrix, Op::Line2D,
                                                  Op::PopMatrix, Op::EndModule}));
}

TEST_F(PlanarCalls, AZPartOfMinusZeroKeepsTheLongFormAndItsSign) {
  load("main.js",
       "function M(frame) { this.frame = frame; }\n"
       "M.prototype.render = function (api) { api.Line(1, 2, -0, 3, 4, 0); };\n"
       "var f = new Frame2(); f.pz = -0; Engine.addModule(new M(f));\n");
  step();
  const CommandData& d = scene_.frame.data;
  ASSERT_EQ(frameOps(), (std::vector<Op>{Op::BeginModule, Op::PushMatrix, Op::MultMatrix, Op::Line,
                                                  Op::PopMatrix, Op::EndModule}));
  size_t mult = 3, line = mult + 13;
  EXPECT_EQ(d[mult + 12], 0.0);
  EXPECT_TRUE(std::signbit(d[mult + 12])) << "position.z stays -0";
  EXPECT_TRUE(std::signbit(d[line + 3])) << "the line's first z stays -0";
  EXPECT_FALSE(std::signbit(d[line + 6]));
}

TEST_F(PlanarCalls, ALineOffThePlaneKeepsTheLongForm) {
  load("main.js",
       "function M() {}\n"
       "M.prototype.render = function (api) { api.Line(0, 0, 1, 0, 1, 0); api.Line(0, 0, 1, 1); };\n"
       "Engine.addModule(new M());\n");
  step();
  EXPECT_EQ(frameOps(), (std::vector<Op>{Op::BeginModule, Op::Line, Op::Line2D, Op::EndModule}));
}

}  // namespace
}  // namespace deco::test
