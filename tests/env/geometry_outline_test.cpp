// A Geometry's calls flattened (env/geometry_outline.h) and geometry files as calls
// (env/geometry_file.h): pieces per primitive under the transform, circles kept exact under
// similarities, kGeometryID grouping, SVG shapes as polygons and exact curves, OBJ faces.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/constants.h"
#include "env/geometry_file.h"
#include "env/geometry_outline.h"

namespace deco {
namespace {

using std::numbers::pi;

CommandList record(const std::function<void(Recorder&)>& draw) {
  CommandList calls;
  Recorder r(calls);
  draw(r);
  return calls;
}

double polylineLength(const OutlinePiece& p) {
  double total = 0;
  size_t n = p.points.size(), edges = p.kind == OutlinePiece::Kind::Closed ? n : n - 1;
  for (size_t i = 0; i < edges; ++i) total += (p.points[(i + 1) % n] - p.points[i]).length();
  return total;
}

TEST(GeometryOutline, OnePiecePerPrimitiveUnderTheTransform) {
  CommandList calls = record([](Recorder& r) {
    r.line({0, 0, 0}, {1, 0, 0});
    r.pushMatrix();
    r.multMatrix(Frame::translation({10, 0, 0}));
    r.point({1, 1, 0});
    std::vector<Vector3> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    r.polygon(tri);
    r.popMatrix();
    r.translate({0, 5, 0});
    r.line({0, 0, 0}, {0, 1, 0});
  });
  auto pieces = outlineOf(calls.data, 0.01);
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(pieces[0].kind, OutlinePiece::Kind::Open);
  EXPECT_EQ(pieces[1].points, (std::vector<Vector2>{{11, 1}}));
  EXPECT_EQ(pieces[2].kind, OutlinePiece::Kind::Closed);
  EXPECT_EQ(pieces[2].points, (std::vector<Vector2>{{10, 0}, {11, 0}, {10, 1}}));
  EXPECT_EQ(pieces[3].points, (std::vector<Vector2>{{0, 5}, {0, 6}}));
  auto world = outlineOf(calls.data, 0.01, Frame::scaling({2, 2, 1}));
  EXPECT_EQ(world[0].points.back(), (Vector2{2, 0}));
}

TEST(GeometryOutline, CirclesAreRingsOnTheCircleAndExactUnderSimilarities) {
  CommandList calls = record([](Recorder& r) {
    r.circle({1, 2, 0}, 3);
    r.multMatrix(Frame::rotation(30, {0, 0, 1}) * Frame::scaling({2, 2, 1}));
    r.circle({0, 0, 0}, 1);
    r.multMatrix(Frame::scaling({1, 3, 1}));
    r.circle({0, 0, 0}, 1);
    r.circle({0, 0, 0}, 0);  // draws nothing
  });
  double tol = 1e-3;
  auto pieces = outlineOf(calls.data, tol);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_TRUE(pieces[0].isCircle);
  EXPECT_EQ(pieces[0].center, (Vector2{1, 2}));
  EXPECT_EQ(pieces[0].radius, 3);
  EXPECT_NEAR(pieces[0].points.front().x, 4, 1e-12);  // starts at local angle 0
  EXPECT_NEAR(pieces[0].points.front().y, 2, 1e-12);
  EXPECT_GT(pieces[0].points[1].y, 2);                // counter-clockwise
  for (Vector2 p : pieces[0].points) EXPECT_NEAR((p - Vector2{1, 2}).length(), 3, 1e-12);
  EXPECT_NEAR(polylineLength(pieces[0]), 6 * pi, 6 * pi * 1e-3);
  EXPECT_TRUE(pieces[1].isCircle);
  EXPECT_NEAR(pieces[1].radius, 2, 1e-12);
  EXPECT_FALSE(pieces[2].isCircle);  // an ellipse
  EXPECT_EQ(pieces[2].kind, OutlinePiece::Kind::Closed);
}

TEST(GeometryOutline, CurvesStayWithinTheTolerance) {
  CommandList calls = record([](Recorder& r) {
    r.arc(2, 90);
    r.bezier({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 0, 1);
  });
  auto pieces = outlineOf(calls.data, 1e-4);
  ASSERT_EQ(pieces.size(), 2u);
  for (Vector2 p : pieces[0].points) EXPECT_NEAR((p - Vector2{2, 0}).length(), 2, 1e-12);
  EXPECT_NEAR(pieces[0].points.back().x, 2, 1e-12);
  EXPECT_NEAR(pieces[0].points.back().y, 2, 1e-12);
  EXPECT_NEAR(polylineLength(pieces[0]), pi, 1e-4);
  EXPECT_EQ(pieces[1].points.back(), (Vector2{1, 0}));
}

TEST(GeometryOutline, PiecesCarryTheGeometryIdInForce) {
  CommandList calls = record([](Recorder& r) {
    r.point({0, 0, 0});
    r.setParameter(k::GeometryID, 7);
    r.color(ColorKind::Fill, {1, 0, 0, 1});
    r.point({1, 0, 0});
  });
  auto pieces = outlineOf(calls.data, 0.1);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].geometryId, 0);
  EXPECT_EQ(pieces[1].geometryId, 7);
}

TEST(GeometryOutline, BadInputIsRefused) {
  CommandList calls = record([](Recorder& r) { r.line({0, 0, 0}, {NAN, 0, 0}); });
  EXPECT_THROW(outlineOf(calls.data, 0.1), std::invalid_argument);
  EXPECT_THROW(outlineOf({}, 0), std::invalid_argument);
  EXPECT_THROW(outlineOf({}, NAN), std::invalid_argument);
  std::vector<double> truncated{static_cast<double>(Op::Line), 1, 2};
  EXPECT_THROW(outlineOf(truncated, 0.1), CommandStreamError);
}

TEST(GeometryOutline, MeasuringToleranceFollowsTheExtent) {
  CommandList calls = record([](Recorder& r) { r.circle({0, 0, 0}, 500); });
  EXPECT_NEAR(measuringTolerance(calls.data), 1e-4, 1e-9);
  EXPECT_EQ(measuringTolerance({}), 1e-9);
}

// ---- geometry files --------------------------------------------------------------------------

SvgDocument svgOf(const std::string& body) {
  return importSvgText("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">" + body + "</svg>", "t.svg");
}

TEST(GeometryFile, SvgClosedSubpathsArePolygonsWithinTheTolerance) {
  SvgDocument doc = svgOf(R"svg(<path d="M 0 50 A 50 50 0 0 1 100 50 A 50 50 0 0 1 0 50 Z" fill="#f00"/>)svg");
  EXPECT_EQ(svgPolygonTolerance(doc), 1e-2);
  CommandList calls = svgGeometryCalls(doc);
  auto pieces = outlineOf(calls.data, 1e-3);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].kind, OutlinePiece::Kind::Closed);
  EXPECT_EQ(pieces[0].geometryId, 1);
  EXPECT_GT(pieces[0].points.size(), 20u);
  for (Vector2 p : pieces[0].points) {
    double r = (p - Vector2{50, 50}).length();
    EXPECT_LE(r, 50 + 1e-9);
    EXPECT_GE(r, 50 - 1e-2 - 1e-9);
  }
  EXPECT_NE(pieces[0].points.back(), pieces[0].points.front());  // the ring is not closed twice
}

TEST(GeometryFile, SvgOpenSubpathsAreExactCurves) {
  SvgDocument doc = svgOf(R"svg(
    <path d="M 0 0 C 0 10 10 10 10 0" fill="none" stroke="blue"/>
    <path d="M 0 0 A 20 10 30 0 1 30 10" fill="none"/>
    <circle cx="5" cy="5" r="2"/>)svg");
  CommandList calls = svgGeometryCalls(doc);
  size_t beziers = 0, arcs = 0, circles = 0, colors = 0;
  for (size_t i = 0; i < calls.data.size(); i += commandLength(calls.data, i)) {
    auto op = static_cast<Op>(static_cast<int>(calls.data[i]));
    beziers += op == Op::Bezier, arcs += op == Op::Arc, circles += op == Op::Circle, colors += op == Op::Color;
  }
  EXPECT_EQ(beziers, 1u);
  EXPECT_EQ(arcs, 1u);
  EXPECT_EQ(circles, 1u);
  EXPECT_EQ(colors, 6u);  // stroke and fill per element
  auto pieces = outlineOf(calls.data, 1e-6);
  ASSERT_EQ(pieces.size(), 3u);
  const auto& arc = pieces[1].points;
  EXPECT_NEAR(arc.front().x, 0, 1e-9);
  EXPECT_NEAR(arc.front().y, 0, 1e-9);
  EXPECT_NEAR(arc.back().x, 30, 1e-9);
  EXPECT_NEAR(arc.back().y, 10, 1e-9);
  // Every point on the rotated ellipse: in its axes, (u/20)² + (v/10)² = 1.
  const auto& seg = doc.shapes[1].subpaths[0].segments[0].arc;
  for (Vector2 p : arc) {
    Vector2 d = p - seg.center;
    double u = d.dot(seg.axisU) / 20, v = d.dot(seg.axisV) / 10;
    EXPECT_NEAR(u * u / 400 + v * v / 100, 1, 1e-6);
  }
  EXPECT_TRUE(pieces[2].isCircle);
}

class GeometryFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("deco-geometry-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  std::string errorOf(const std::filesystem::path& file) {
    try {
      loadGeometryFile(file);
    } catch (const GeometryFileError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(GeometryFiles, ObjFacesArePolygonsAndLinesAreLines) {
  auto file = write("square.obj",
                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 1\n"
                    "f 1 2 3 4\n"
                    "l 1 3 2\n");
  CommandList calls = loadGeometryFile(file);
  auto pieces = outlineOf(calls.data, 0.1);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].kind, OutlinePiece::Kind::Closed);
  EXPECT_EQ(pieces[0].points, (std::vector<Vector2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(pieces[1].points, (std::vector<Vector2>{{0, 0}, {1, 1}}));
  EXPECT_EQ(pieces[2].points, (std::vector<Vector2>{{1, 1}, {1, 0}}));
  // The polygon keeps z.
  ASSERT_EQ(static_cast<Op>(static_cast<int>(calls.data[0])), Op::Polygon);
  EXPECT_EQ(calls.data[2 + 3 * 3 + 2], 1);
}

TEST_F(GeometryFiles, SvgByExtensionInAnyCase) {
  auto file = write("shape.SVG", "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"2\" height=\"1\"/></svg>");
  auto pieces = outlineOf(loadGeometryFile(file).data, 0.1);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].points.size(), 4u);
}

TEST_F(GeometryFiles, ErrorsNameTheFile) {
  EXPECT_NE(errorOf(dir_ / "missing.svg").find("missing.svg: cannot read"), std::string::npos);
  EXPECT_NE(errorOf(dir_ / "missing.obj").find("missing.obj: cannot read"), std::string::npos);
  EXPECT_NE(errorOf(write("notes.txt", "x")).find("notes.txt: cannot load geometry from a .txt file"), std::string::npos);
  EXPECT_NE(errorOf(write("bad.svg", "<svg")).find("bad.svg:1: not an SVG file"), std::string::npos);
  std::string face = errorOf(write("bad.obj", "v 0 0 0\nf 1 2 3\n"));
  EXPECT_NE(face.find("bad.obj:2: "), std::string::npos) << face;
  std::string huge = errorOf(write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n"));
  EXPECT_NE(huge.find("huge.obj:3: "), std::string::npos) << huge;  // 1e999 is no finite number
}

}  // namespace
}  // namespace deco
