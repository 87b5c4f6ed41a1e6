// SVG import (geometry/svg_import.h): the path grammar, basic shapes, transforms, paint and its
// inheritance, the viewBox, and the errors.
#include "geometry/svg_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace deco {
namespace {

using std::numbers::pi;

std::string svg(const std::string& body, const std::string& attributes = "") {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" " + attributes + ">\n" + body + "\n</svg>\n";
}
SvgDocument parse(const std::string& body, const std::string& attributes = "") {
  return importSvgText(svg(body, attributes), "test.svg");
}
void expectNear(Vector2 a, Vector2 b, double eps = 1e-9) {
  EXPECT_NEAR(a.x, b.x, eps) << "x";
  EXPECT_NEAR(a.y, b.y, eps) << "y";
}
std::string errorOf(const std::string& text) {
  try {
    importSvgText(text, "bad.svg");
  } catch (const SvgError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(SvgImport, LinesAbsoluteRelativeImplicitRepeatsAndClose) {
  auto doc = parse(R"svg(<path d="M0 0 L10 0 20 0 l 0 10 10 0 H 50 v 5 h -5 V 0 Z m 1 1 2 0"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 1u);
  const auto& s = doc.shapes[0];
  EXPECT_EQ(s.element, "path");
  ASSERT_EQ(s.subpaths.size(), 2u);
  const auto& a = s.subpaths[0];
  EXPECT_TRUE(a.closed);
  std::vector<Vector2> ends;
  for (const auto& seg : a.segments) {
    EXPECT_EQ(seg.type, SvgSegment::Type::Line);
    ends.push_back(seg.end());
  }
  std::vector<Vector2> expected{{10, 0}, {20, 0}, {20, 10}, {30, 10}, {50, 10}, {50, 15}, {45, 15}, {45, 0}};
  ASSERT_EQ(ends.size(), expected.size());
  for (size_t i = 0; i < ends.size(); ++i) expectNear(ends[i], expected[i]);
  // After Z the pen is back at the subpath's start; "m 1 1 2 0" is a moveto and a lineto.
  const auto& b = s.subpaths[1];
  expectNear(b.start, {1, 1});
  ASSERT_EQ(b.segments.size(), 1u);
  expectNear(b.segments[0].end(), {3, 1});
  EXPECT_FALSE(b.closed);
}

TEST(SvgImport, CubicShorthandReflectsTheControlPoint) {
  auto doc = parse(R"svg(<path d="M0 0 C 0 10 10 10 10 0 s 10 -10 10 0"/>)svg");
  const auto& segs = doc.shapes.at(0).subpaths.at(0).segments;
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[1].type, SvgSegment::Type::Cubic);
  expectNear(segs[1].points[0], {10, -10});
  expectNear(segs[1].points[1], {20, -10});
  expectNear(segs[1].points[2], {20, 0});
}

TEST(SvgImport, QuadraticsBecomeTheSameCurveAsCubics) {
  auto doc = parse(R"svg(<path d="M0 0 Q 10 10 20 0 T 40 0"/>)svg");
  const auto& segs = doc.shapes.at(0).subpaths.at(0).segments;
  ASSERT_EQ(segs.size(), 2u);
  expectNear(segs[0].points[0], {20.0 / 3, 20.0 / 3});
  expectNear(segs[0].points[1], {20 - 20.0 / 3, 20.0 / 3});
  // T reflects the quadratic control (10, 10) about (20, 0): (30, -10).
  expectNear(segs[1].points[0], {20 + 20.0 / 3, -20.0 / 3});
  expectNear(segs[1].points[2], {40, 0});
}

TEST(SvgImport, ArcsKeepTheirEllipseAndEndAtTheirEndpoints) {
  struct Case {
    const char* d;
    Vector2 center;
    double sweep;
  };
  // From (0,0) to (20,0) on circles of radius 10 and 20: the four flag combinations.
  double big = 2 * pi - 2 * std::asin(0.5), small = 2 * std::asin(0.5);
  double cy = std::sqrt(400.0 - 100);
  Case cases[] = {
      {"M0 0 A 10 10 0 0 1 20 0", {10, 0}, pi},
      {"M0 0 A 10 10 0 0 0 20 0", {10, 0}, -pi},
      {"M0 0 A 20 20 0 0 1 20 0", {10, cy}, small},
      {"M0 0 A 20 20 0 1 1 20 0", {10, -cy}, big},
      {"M0 0 A 20 20 0 0 0 20 0", {10, -cy}, -small},
      {"M0 0 A 20 20 0 1 0 20 0", {10, cy}, -big},
      {"M0 0 A 1 1 0 0 1 20 0", {10, 0}, pi},  // radii too small are scaled up
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.d);
    auto doc = parse(std::string("<path d=\"") + c.d + "\"/>");
    const auto& seg = doc.shapes.at(0).subpaths.at(0).segments.at(0);
    ASSERT_EQ(seg.type, SvgSegment::Type::Arc);
    expectNear(seg.arc.center, c.center);
    EXPECT_NEAR(seg.arc.sweep, c.sweep, 1e-9);
    expectNear(seg.arc.pointAt(seg.arc.startAngle), {0, 0});
    expectNear(seg.end(), {20, 0});
  }
}

TEST(SvgImport, RotatedEllipticalArc) {
  auto doc = parse(R"svg(<path d="M 0 0 a 20 10 30 0 1 30 10"/>)svg");
  const auto& arc = doc.shapes.at(0).subpaths.at(0).segments.at(0).arc;
  EXPECT_NEAR(arc.axisU.length(), 20, 1e-9);
  EXPECT_NEAR(arc.axisV.length(), 10, 1e-9);
  EXPECT_NEAR(std::atan2(arc.axisU.y, arc.axisU.x), pi / 6, 1e-12);
  expectNear(arc.pointAt(arc.startAngle), {0, 0});
  expectNear(arc.pointAt(arc.startAngle + arc.sweep), {30, 10});
}

TEST(SvgImport, ArcWithAZeroRadiusIsALineAndOneToItsOwnStartIsDropped) {
  auto doc = parse(R"svg(<path d="M0 0 A 0 5 0 0 1 10 0 A 5 5 0 0 1 10 0"/>)svg");
  const auto& segs = doc.shapes.at(0).subpaths.at(0).segments;
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_EQ(segs[0].type, SvgSegment::Type::Line);
}

TEST(SvgImport, BasicShapes) {
  auto doc = parse(R"svg(
    <rect x="1" y="2" width="10" height="5"/>
    <line x1="0" y1="0" x2="3" y2="4"/>
    <polyline points="0,0 1,1 2,0"/>
    <polygon points="0,0 4,0 4,3"/>
    <ellipse cx="5" cy="5" rx="4" ry="2"/>
    <circle cx="1" cy="2" r="3"/>
    <circle cx="1" cy="2" r="0"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 6u);  // the circle of radius 0 is not rendered
  EXPECT_EQ(doc.shapes[0].element, "rect");
  EXPECT_TRUE(doc.shapes[0].subpaths.at(0).closed);
  EXPECT_EQ(doc.shapes[0].subpaths[0].segments.size(), 3u);  // and Z
  EXPECT_EQ(doc.shapes[1].element, "line");
  EXPECT_FALSE(doc.shapes[1].subpaths.at(0).closed);
  expectNear(doc.shapes[1].subpaths[0].segments.at(0).end(), {3, 4});
  EXPECT_FALSE(doc.shapes[2].subpaths.at(0).closed);
  EXPECT_EQ(doc.shapes[2].subpaths[0].segments.size(), 2u);
  EXPECT_TRUE(doc.shapes[3].subpaths.at(0).closed);
  EXPECT_EQ(doc.shapes[4].element, "ellipse");
  EXPECT_TRUE(doc.shapes[4].subpaths.at(0).closed);
  for (const auto& seg : doc.shapes[4].subpaths[0].segments) {
    ASSERT_EQ(seg.type, SvgSegment::Type::Arc);
    expectNear(seg.arc.center, {5, 5});
  }
  EXPECT_TRUE(doc.shapes[5].isCircle);
  expectNear(doc.shapes[5].center, {1, 2});
  EXPECT_EQ(doc.shapes[5].radius, 3);
}

TEST(SvgImport, NestedTransformsComposeInTheOrderWritten) {
  auto doc = parse(R"svg(
    <g transform="translate(100, 50)">
      <g transform="scale(2) rotate(90)">
        <line x1="0" y1="0" x2="10" y2="0" transform="matrix(1 0 0 1 5 0)"/>
      </g>
    </g>
    <line x1="0" y1="0" x2="0" y2="10" transform="skewX(45)"/>
    <line x1="10" y1="0" x2="0" y2="0" transform="rotate(90 10 0)"/>
    <line x1="1" y1="1" x2="0" y2="0" transform="scale(2, 3) skewY(45)"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 4u);
  // (5,0) → rotate 90 → (0,5) → scale 2 → (0,10) → + (100,50).
  expectNear(doc.shapes[0].subpaths.at(0).start, {100, 60});
  expectNear(doc.shapes[0].subpaths[0].segments.at(0).end(), {100, 80});
  expectNear(doc.shapes[1].subpaths.at(0).segments.at(0).end(), {10, 10});
  expectNear(doc.shapes[2].subpaths.at(0).start, {10, 0});
  expectNear(doc.shapes[2].subpaths[0].segments.at(0).end(), {10, -10});
  expectNear(doc.shapes[3].subpaths.at(0).start, {2, 6});
}

TEST(SvgImport, CirclesStayCirclesUnderSimilaritiesOnly) {
  auto doc = parse(R"svg(
    <circle cx="1" cy="0" r="2" transform="rotate(90) scale(3)"/>
    <circle cx="0" cy="0" r="2" transform="scale(2, 1)"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 2u);
  EXPECT_TRUE(doc.shapes[0].isCircle);
  expectNear(doc.shapes[0].center, {0, 3});
  EXPECT_NEAR(doc.shapes[0].radius, 6, 1e-12);
  EXPECT_FALSE(doc.shapes[1].isCircle);
  const auto& sub = doc.shapes[1].subpaths.at(0);
  EXPECT_TRUE(sub.closed);
  const auto& arc = sub.segments.at(0).arc;
  expectNear(arc.pointAt(0), {4, 0});
  expectNear(arc.pointAt(pi / 2), {0, 2});
  EXPECT_NEAR(std::abs(arc.sweep), 2 * pi, 1e-12);
}

TEST(SvgImport, PaintIsInheritedAndOverridden) {
  auto doc = parse(R"svg(
    <g fill="red" stroke="#00f" stroke-width="2" opacity="0.5">
      <path d="M0 0 L1 1"/>
      <path d="M0 0 L1 1" style="fill: none; stroke: rgb(0, 255, 0); stroke-opacity: 0.5"/>
      <g fill="#123"><path d="M0 0 L1 1" fill-opacity="0.25"/></g>
    </g>
    <path d="M0 0 L1 1"/>
    <path d="M0 0 L1 1" fill="url(#gradient)" stroke="navy"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 5u);
  EXPECT_EQ(doc.shapes[0].fill, (SvgPaint{1, 0, 0, 0.5}));
  EXPECT_EQ(doc.shapes[0].stroke, (SvgPaint{0, 0, 1, 0.5}));
  EXPECT_EQ(doc.shapes[0].strokeWidth, 2);
  EXPECT_EQ(doc.shapes[1].fill.a, 0);
  EXPECT_EQ(doc.shapes[1].stroke, (SvgPaint{0, 1, 0, 0.25}));
  EXPECT_EQ(doc.shapes[2].fill, (SvgPaint{0x11 / 255.0, 0x22 / 255.0, 0x33 / 255.0, 0.125}));
  EXPECT_EQ(doc.shapes[3].fill, (SvgPaint{0, 0, 0, 1}));  // SVG's initial fill: black
  EXPECT_EQ(doc.shapes[3].stroke.a, 0);                   // and no stroke
  EXPECT_EQ(doc.shapes[4].fill.a, 0);                     // a paint server counts as none
  EXPECT_EQ(doc.shapes[4].stroke, (SvgPaint{0, 0, 128 / 255.0, 1}));
}

TEST(SvgImport, ViewBoxAndSizeAreReportedNotApplied) {
  auto doc = parse(R"svg(<line x1="0" y1="0" x2="1920" y2="1080"/>)svg",
                   R"svg(width="960" height="540" viewBox="0 0 1920 1080")svg");
  ASSERT_TRUE(doc.viewBox);
  EXPECT_EQ(doc.viewBox->width, 1920);
  EXPECT_EQ(doc.viewBox->height, 1080);
  EXPECT_EQ(doc.width, 960);
  EXPECT_EQ(doc.height, 540);
  expectNear(doc.shapes.at(0).subpaths.at(0).segments.at(0).end(), {1920, 1080});
}

TEST(SvgImport, DefsTextAndOtherNamespacesArePassedOver) {
  auto doc = parse(R"svg(
    <defs><path d="M0 0 L5 5"/></defs>
    <text x="0" y="0">hello</text>
    <path d="M0 0 L2 2" inkscape:label="a" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
          style="-inkscape-font-specification: Sans"/>)svg");
  ASSERT_EQ(doc.shapes.size(), 1u);
  expectNear(doc.shapes[0].subpaths.at(0).segments.at(0).end(), {2, 2});
}

TEST(SvgImport, ErrorsNameTheFileAndWhereTheyCanTheLineAndElement) {
  EXPECT_NE(errorOf("this is not xml").find("bad.svg:1: not an SVG file"), std::string::npos) << errorOf("this is not xml");
  std::string root = errorOf("<html><body/></html>");
  EXPECT_NE(root.find("bad.svg: not an SVG file: the root element is <html>"), std::string::npos) << root;
  std::string path = errorOf(svg("<g>\n<path d=\"M 0 0 L 1\"/>\n</g>"));
  EXPECT_NE(path.find("bad.svg:3: <path>"), std::string::npos) << path;
  std::string circle = errorOf(svg("<circle cx=\"1\" cy=\"1\" r=\"-2\"/>"));
  EXPECT_NE(circle.find("bad.svg:2: <circle>"), std::string::npos) << circle;
  try {
    importSvg("/nonexistent/shape.svg");
    ADD_FAILURE() << "no error";
  } catch (const SvgError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/shape.svg: cannot read"), std::string::npos) << e.what();
  }
}

TEST(SvgImport, ACoordinateThatOverflowsIsAnErrorNamingTheElement) {
  std::string e = errorOf(svg("<path d=\"M 0 0 L 1e308 0\" transform=\"scale(10)\"/>"));
  EXPECT_NE(e.find("<path>"), std::string::npos) << e;
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

}  // namespace
}  // namespace deco
