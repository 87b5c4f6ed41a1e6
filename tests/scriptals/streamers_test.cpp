// The Streamer model (scriptals/3d/lib/streamers.js, paper Section 9.4): points that keep a
// constant speed and turn towards the cursor wind round a slow cursor and stretch out after a
// fast one; the pointer's z (an events file's "z") takes them off the z = 0 plane; both
// scriptals repeat a stroke by their symmetry. Each case replays a hand-made events file with
// `deco run … -o streamers.obj` and measures the tube's vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

struct Extent {
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300, minZ = 1e300, maxZ = -1e300;
  size_t vertices = 0;
  double width() const { return std::max(maxX - minX, maxY - minY); }
};

class Streamers : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  // One stroke: a pointer-down at (x0, y0, z0), `moves` moves of (dx, dy) each (one step each),
  // a pointer-up. The stroke's tubes, as the bounds of the OBJ's vertices.
  Extent stroke(const std::string& scriptal, double z0, double dx, double dy, int moves, const std::string& options) {
    std::ostringstream events;
    events << R"({"deco-events": 1, "events": [{"type": "pointerdown", "x": 0.5, "y": 0.5, "z": )" << z0 << "}";
    for (int i = 1; i <= moves; ++i)
      events << R"(, {"type": "pointermove", "x": )" << 0.5 + dx * i << R"(, "y": )" << 0.5 + dy * i << R"(, "z": )" << z0 << "}";
    events << R"(, {"type": "pointerup", "x": )" << 0.5 + dx * moves << R"(, "y": )" << 0.5 + dy * moves << "}]}";
    std::ofstream(dir_ / "stroke.json") << events.str();
    CliRun run = runDeco(dir_, "run '" + std::string(DECO_SOURCE_DIR) + "/scriptals/3d/" + scriptal +
                                   "' --events stroke.json --set iChasers=1 --set iSides=4 " + options +
                                   " --quiet -o streamers.obj",
                         dir_);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    Extent e;
    std::ifstream obj(dir_ / "streamers.obj");
    for (std::string line; std::getline(obj, line);) {
      if (line.rfind("v ", 0) != 0) continue;
      std::istringstream v(line.substr(2));
      double x, y, z;
      v >> x >> y >> z;
      e.minX = std::min(e.minX, x), e.maxX = std::max(e.maxX, x);
      e.minY = std::min(e.minY, y), e.maxY = std::max(e.maxY, y);
      e.minZ = std::min(e.minZ, z), e.maxZ = std::max(e.maxZ, z);
      ++e.vertices;
    }
    return e;
  }

  fs::path dir_;
};

// 60 steps at the streamer's speed (0.12 a step): round a cursor that hardly moves the chaser
// circles within twice its turning radius; after a cursor faster than itself it runs almost
// straight, 60 × 0.12 = 7.2 units.
TEST_F(Streamers, ASlowCursorIsCircledAFastOneFollowed) {
  Extent slow = stroke("streamers.js", 0, 0.002, 0, 60, "--set iOrder=1");
  Extent fast = stroke("streamers.js", 0, 0.3, 0, 60, "--set iOrder=1");
  ASSERT_GT(slow.vertices, 0u);
  ASSERT_GT(fast.vertices, 0u);
  EXPECT_LT(slow.width(), 1.6);
  EXPECT_GT(fast.width(), 5.5);
}

// The pointer's z: the tube reaches it.
TEST_F(Streamers, ThePointersZTakesTheStreamersOffThePlane) {
  Extent lifted = stroke("streamers.js", 1.0, 0.002, 0, 40, "--set iOrder=1");
  EXPECT_GT(lifted.maxZ, 0.9);
}

// The rotational symmetry repeats the stroke round the origin: with iOrder 4 the copies reach
// round to the other side of it; the tiling repeats it over the whole window.
TEST_F(Streamers, EachScriptalRepeatsTheStrokeByItsSymmetry) {
  Extent one = stroke("streamers.js", 0, 0.002, 0, 20, "--set iOrder=1");
  Extent four = stroke("streamers.js", 0, 0.002, 0, 20, "--set iOrder=4");
  EXPECT_GT(one.minX, -0.5);
  EXPECT_LT(four.minX, -0.5);
  EXPECT_LT(four.minY, -0.5);
  EXPECT_EQ(four.vertices, 4 * one.vertices);
  Extent tiled = stroke("streamers-tiling.js", 0, 0.002, 0, 20, "");
  EXPECT_GT(tiled.vertices, 16 * one.vertices);
  EXPECT_GT(tiled.width(), 8);
}

}  // namespace
}  // namespace deco::test
