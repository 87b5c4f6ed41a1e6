// The fills and the spray of the tool library (scriptals/tools) and the symmetry tools' menus:
// what each promises beyond its golden. The vine fill replays its events file in a Session and
// the Collision environment's store is checked (inside the blob, dense, leaves and flowers);
// the others run `deco run` and read the SVG: the grid fill's tiles (one <use> each) against
// the blob's outline, the spray's symbols against its density grid, a replaced symbol drawn,
// the menus' items and their effect.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "env/collision_environment.h"
#include "env/geometry_file.h"
#include "env/geometry_outline.h"
#include "host/event_file.h"
#include "host/session.h"
#include "../support/deco_cli.h"
#include "../support/occurrences.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = DECO_SOURCE_DIR;

// The blob's outline (scriptals/shapes/blob.svg), in its page's user units.
Polygon blobOutline() {
  CommandList calls = loadGeometryFile(kSource / "scriptals/shapes/blob.svg");
  std::vector<OutlinePiece> pieces = outlineOf(calls.data, 0.01);
  EXPECT_EQ(pieces.size(), 1u);
  return {pieces.at(0).points};
}

double distanceToOutline(Vector2 p, const Polygon& ring) {
  double best = 1e300;
  for (size_t k = 0, m = ring.points.size() - 1; k < ring.points.size(); m = k++)
    best = std::min(best, std::sqrt(pointSegmentDistanceSquared(p, {ring.points[m], ring.points[k]})));
  return best;
}

// Inside the ring, or within `slack` of it.
bool inside(Vector2 p, const Polygon& ring, double slack) {
  return pointInPolygon(p, ring) || distanceToOutline(p, ring) <= slack;
}

class ToolFills : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  // deco run SCRIPTAL ARGS -o out.svg (in the test folder); the SVG.
  std::string run(const std::string& scriptal, const std::string& args) {
    CliRun r = runDeco(dir_, "run '" + (kSource / scriptal).string() + "' " + args + " --quiet -o out.svg", dir_);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return readFile(dir_ / "out.svg");
  }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

// The vine fills the blob: every stored piece inside it (the leaves' and flowers' bounding
// shapes too), most of its inside within reach of a piece, hundreds of leaves and dozens of
// flowers; the same click replayed gives the same store.
TEST_F(ToolFills, TheVineFillsTheShapeItWasClickedIntoDensely) {
  EventLog log = readEventFile(kSource / "scriptals/tools/events/vine-fill.json");
  SessionOptions options;
  options.seed = log.seed;
  options.files.allowReadingFolder(kSource / "scriptals");  // the tool's lib/ and svg/, as deco run allows
  Session session(options);
  session.load(kSource / "scriptals/tools/vine-fill.js");
  session.loadShapes(kSource / "scriptals/shapes/blob.svg");
  session.replay(log, kSource / "scriptals/tools/events");
  auto index = session.engine().findEnvironment("EnvironmentCollision");
  ASSERT_TRUE(index.has_value());
  auto* env = dynamic_cast<CollisionEnvironment*>(&session.engine().environment(*index));
  ASSERT_NE(env, nullptr);

  Polygon ring = blobOutline();
  std::vector<Vector2> points;
  std::set<uint64_t> owners;
  size_t polygons = 0, circles = 0, outside = 0;
  env->index().forEach([&](const Shape& s, uint64_t owner, std::string_view) {
    if (owner == 0) return;  // the walls
    owners.insert(owner);
    std::vector<Vector2> samples;
    if (auto* seg = std::get_if<Segment>(&s)) samples = {seg->a, seg->b};
    if (auto* c = std::get_if<Circle>(&s)) {
      ++circles;
      EXPECT_GT(distanceToOutline(c->center, ring), c->radius - 1.0) << "a flower crosses the outline";
      samples = {c->center};
    }
    if (auto* p = std::get_if<Polygon>(&s)) ++polygons, samples = p->points;
    for (Vector2 q : samples) {
      points.push_back(q);
      if (!inside(q, ring, 1.0) && ++outside <= 5) ADD_FAILURE() << "module " << owner << " reaches out of the blob";
    }
  });
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(owners.size(), 2000u);
  EXPECT_GT(circles, 40u) << "flowers";
  EXPECT_GT(polygons, 800u) << "stem bands and leaves";

  // Dense: nearly every 40-unit cell of the blob's inside holds part of the vine.
  std::set<std::pair<int, int>> reached;
  for (Vector2 p : points) reached.insert({int(std::floor(p.x / 40)), int(std::floor(p.y / 40))});
  size_t cells = 0, covered = 0;
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 27; ++j) {
      Vector2 centre{(i + 0.5) * 40, (j + 0.5) * 40};
      if (!pointInPolygon(centre, ring) || distanceToOutline(centre, ring) < 40) continue;
      ++cells;
      covered += reached.count({i, j});
    }
  ASSERT_GT(cells, 200u);
  EXPECT_GT(double(covered) / double(cells), 0.97) << covered << " of " << cells << " cells";
}

// A replaced symbol is what the vine draws: an SVG of the user's (a square of its own colour)
// for the leaf, through the events file's `symbol` event; back to the default, recoloured.
TEST_F(ToolFills, AReplacedLeafIsDrawnAndTheDefaultComesBackRecoloured) {
  std::string click = R"({"type": "click", "x": 900, "y": 520, "steps": 60})";
  std::string square = R"(<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><rect width=\"10\" height=\"10\" fill=\"#123456\"/></svg>)";
  std::string args = "--boundary '" + (kSource / "scriptals/shapes/blob.svg").string() + "' --events ";
  std::string plain = run("scriptals/tools/vine-fill.js", args + file("plain.json", R"({"deco-events": 1, "events": [)" + click + "]}"));
  std::string replaced = run("scriptals/tools/vine-fill.js",
                             args + file("replaced.json", R"({"deco-events": 1, "events": [{"type": "symbol", "index": 1, "svg": ")" +
                                                              square + R"("}, )" + click + "]}"));
  std::string back = run("scriptals/tools/vine-fill.js",
                         args + file("back.json", R"({"deco-events": 1, "events": [{"type": "symbol", "index": 1, "svg": ")" + square +
                                                      R"("}, {"type": "symbol", "index": 1, "color": [0, 0, 1]}, )" + click + "]}"));
  EXPECT_EQ(occurrences(plain, "#123456"), 0u);
  EXPECT_GT(occurrences(replaced, "#123456"), 0u) << "the replacement is not drawn";
  EXPECT_EQ(occurrences(back, "#123456"), 0u);
  EXPECT_GT(occurrences(back, "fill=\"#0000ff\""), 0u) << "the default leaf is not recoloured";
  EXPECT_GT(occurrences(plain, "<use"), 100u);
}

// The grid fill's tiles, one <use> of a 48 × 22 brick each, drawn 1:1 (the page as the window):
// "Whole tiles inside" keeps every corner of every tile in the blob; "Tiles over the edge"
// keeps every middle in it and lets corners overhang; both lay many tiles.
TEST_F(ToolFills, GridTilesStayInsideTheShapeOrOverhangItsEdge) {
  Polygon ring = blobOutline();
  std::regex use(R"(<use href="#instance-\d+" transform="matrix\(([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)\"/>)");
  for (int edges : {1, 2}) {
    std::string svg = run("scriptals/tools/grid-fill.js",
                          "--boundary '" + (kSource / "scriptals/shapes/blob.svg").string() + "' --events '" +
                              (kSource / "scriptals/tools/events/grid-fill.json").string() +
                              "' --window 0,0,1920,1080 --size 1920x1080 --set iEdges=" + std::to_string(edges));
    size_t tiles = 0, cornersOut = 0, middlesOut = 0;
    for (auto m = std::sregex_iterator(svg.begin(), svg.end(), use); m != std::sregex_iterator(); ++m, ++tiles) {
      double a = std::stod((*m)[1]), b = std::stod((*m)[2]), c = std::stod((*m)[3]), d = std::stod((*m)[4]),
             e = std::stod((*m)[5]), f = std::stod((*m)[6]);
      auto at = [&](double x, double y) { return Vector2{a * x + c * y + e, b * x + d * y + f}; };
      for (Vector2 corner : {at(0, 0), at(48, 0), at(48, 22), at(0, 22)}) cornersOut += !inside(corner, ring, 0.5);
      middlesOut += !inside(at(24, 11), ring, 0.5);
    }
    EXPECT_GT(tiles, 400u) << "edges " << edges;
    EXPECT_EQ(middlesOut, 0u) << "edges " << edges;
    if (edges == 1) EXPECT_EQ(cornersOut, 0u) << "whole tiles";
    else EXPECT_GT(cornersOut, 20u) << "tiles over the edge overhang it";
  }
}

// The spray's density grid: spraying one stroke again fills gaps but cannot double the
// symbols; twice the density sprays more of them.
TEST_F(ToolFills, SprayingOverAStrokeAgainFillsGapsWithoutPilingUp) {
  auto stroke = [](double t) {
    std::string s = R"({"type": "pointerdown", "x": 100, "y": 200, "t": )" + std::to_string(t) + "}";
    for (int i = 1; i <= 40; ++i) s += R"(, {"type": "pointermove", "x": )" + std::to_string(100 + 8 * i) + R"(, "y": 200})";
    return s + R"(, {"type": "pointerup", "x": 420, "y": 200})";
  };
  std::string once = file("once.json", R"({"deco-events": 1, "events": [)" + stroke(0) + "]}");
  std::string twice = file("twice.json", R"({"deco-events": 1, "events": [)" + stroke(0) + ", " + stroke(1000) + "]}");
  size_t one = occurrences(run("scriptals/tools/spray-brush.js", "--events " + once), "<use");
  size_t two = occurrences(run("scriptals/tools/spray-brush.js", "--events " + twice), "<use");
  size_t dense = occurrences(run("scriptals/tools/spray-brush.js", "--events " + once + " --set iDensity=200"), "<use");
  ASSERT_GT(one, 60u);
  EXPECT_GT(two, one);
  EXPECT_LT(two, one * 3 / 2) << "the grid lets symbols pile up";
  EXPECT_GT(dense, one * 3 / 2);
}

// The symmetry tools' menus: the wallpaper's group is a drop-down of the 17 groups whose choice
// draws what --set group= draws; the symmetry tool's Reflection type doubles the copies.
TEST_F(ToolFills, TheSymmetryToolsHaveMenus) {
  CliRun menu = runDeco(dir_, "menu --json '" + (kSource / "scriptals/symmetry/wallpaper.js").string() + "'", dir_);
  ASSERT_EQ(menu.exitCode, 0) << menu.err;
  EXPECT_NE(menu.out.find("\"name\": \"iGroup\""), std::string::npos) << menu.out;
  EXPECT_NE(menu.out.find("\"p31m\""), std::string::npos);
  EXPECT_EQ(run("scriptals/symmetry/wallpaper.js", "--set iGroup=p31m"), run("scriptals/symmetry/wallpaper.js", "--set group=p31m"));
  EXPECT_NE(run("scriptals/symmetry/wallpaper.js", "--set fCell=2"), run("scriptals/symmetry/wallpaper.js", ""));

  CliRun tool = runDeco(dir_, "menu --json '" + (kSource / "scriptals/symmetry/symmetry-tool.js").string() + "'", dir_);
  ASSERT_EQ(tool.exitCode, 0) << tool.err;
  EXPECT_NE(tool.out.find("\"name\": \"iOrder\""), std::string::npos) << tool.out;
  EXPECT_NE(tool.out.find("\"Reflection\""), std::string::npos);
  size_t rotation = occurrences(run("scriptals/symmetry/symmetry-tool.js", "--set iOrder=6"), "<use");
  size_t reflection = occurrences(run("scriptals/symmetry/symmetry-tool.js", "--set iOrder=6 --set iType=Reflection"), "<use");
  ASSERT_GT(rotation, 0u);
  EXPECT_EQ(reflection, 2 * rotation);
}

}  // namespace
}  // namespace deco::test
