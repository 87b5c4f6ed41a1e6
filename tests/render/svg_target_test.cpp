#include "render/svg_target.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

namespace deco {
namespace {

// A 100 × 100 px image of the scene window (0, 0)–(10, 10): 10 px per unit, y up.
Scene sceneWithWindow() {
  Scene scene;
  scene.sceneBBox = SceneBBox{{0, 0, 0}, {10, 10, 0}};
  return scene;
}
const OutputOptions kSquare{.width = 100, .height = 100};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Svg, SingleLineHasPixelCoordinates) {
  Scene scene = sceneWithWindow();
  SceneRecorder(scene).line({1, 1, 0}, {9, 9, 0});
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\" "
                     "viewBox=\"0 0 100 100\" stroke-linecap=\"round\">"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<path d=\"M10 90L90 10\" stroke=\"#000000\" stroke-width=\"1\" "
                     "fill=\"none\"/>"),
            std::string::npos)
      << svg;
  EXPECT_EQ(svg.find("<defs>"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(Svg, YDownKeepsSceneY) {
  Scene scene = sceneWithWindow();
  SceneRecorder(scene).line({1, 1, 0}, {9, 9, 0});
  OutputOptions options = kSquare;
  options.yUp = false;
  EXPECT_NE(renderSvg(scene, options).find("d=\"M10 10L90 90\""), std::string::npos);
}

TEST(Svg, NumbersHaveAtMostThreeDecimalsAndNoNegativeZero) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.line({0.123456, 10.00001, 0}, {0.05, 9.9, 0});  // (1.23456, -0.0001) px, (0.5, 1) px
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_NE(svg.find("d=\"M1.235 0L0.5 1\""), std::string::npos) << svg;
  EXPECT_EQ(svg.find("-0"), std::string::npos);
}

TEST(Svg, ModulesBecomeGroupsInDocumentOrder) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.beginModule(7);
  r.line({0, 0, 0}, {1, 0, 0});
  r.endModule();
  r.beginModule(3);
  r.point({5, 5, 0});
  r.endModule();
  r.beginModule(7);  // a module rendered twice keeps ids unique
  r.endModule();
  std::string svg = renderSvg(scene, kSquare);
  size_t g7 = svg.find("<g id=\"module-7\">\n<path d=\"M0 100L10 100\"");
  size_t g3 = svg.find("<g id=\"module-3\">\n<path d=\"M50 50L50 50\"");
  size_t again = svg.find("<g id=\"module-7-2\">\n</g>");
  ASSERT_NE(g7, std::string::npos) << svg;
  ASSERT_NE(g3, std::string::npos) << svg;
  ASSERT_NE(again, std::string::npos) << svg;
  EXPECT_LT(g7, g3);
  EXPECT_LT(g3, again);
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
}

TEST(Svg, UnclosedModuleGroupsAreClosed) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.beginModule(1);
  r.line({0, 0, 0}, {1, 0, 0});
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_NE(svg.find("</g>\n</svg>\n"), std::string::npos);
}

TEST(Svg, InstanceDrawnThreeTimesIsOneSymbolAndThreeUses) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.pushMatrix();
  r.multMatrix(Frame::translation({1, 1, 0}));
  r.beginInstance("leaf");
  r.color(ColorKind::Stroke, {0, 0.5, 0, 1});
  r.line({0, 0, 0}, {0.5, 0.25, 0});
  r.endInstance();  // first draw, at (1, 1)
  r.popMatrix();
  r.pushMatrix();
  r.multMatrix(Frame::translation({5, 5, 0}));
  r.drawInstance("leaf");
  r.multMatrix(Frame::rotation(90, {0, 0, 1}) * Frame::scaling({2, 2, 2}));
  r.drawInstance("leaf");
  r.popMatrix();
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_EQ(count(svg, "<symbol "), 1u) << svg;
  EXPECT_NE(svg.find("<defs>\n<symbol id=\"instance-1\" overflow=\"visible\">\n"
                     "<path d=\"M0 0L0.5 0.25\" stroke=\"#008000\" stroke-width=\"1\" "
                     "vector-effect=\"non-scaling-stroke\" fill=\"none\"/>\n</symbol>\n</defs>\n"),
            std::string::npos)
      << svg;
  EXPECT_EQ(count(svg, "<use "), 3u);
  // view × transform: scale 10 with y flipped, then translated to the drawing position.
  EXPECT_NE(svg.find("<use href=\"#instance-1\" transform=\"matrix(10 0 0 -10 10 90)\"/>"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<use href=\"#instance-1\" transform=\"matrix(10 0 0 -10 50 50)\"/>"),
            std::string::npos);
  EXPECT_NE(svg.find("<use href=\"#instance-1\" transform=\"matrix(0 -20 -20 0 50 50)\"/>"),
            std::string::npos);
  EXPECT_LT(svg.find("</defs>"), svg.find("<use "));
}

TEST(Svg, InstanceSeenEdgeOnIsDrawnInPlace) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.beginInstance("post");
  r.line({0, 0, 0}, {0, 0, 1});  // along local z
  r.endInstance();
  r.loadIdentity();
  r.multMatrix(Frame::rotation(90, {1, 0, 0}));  // local z now points along scene −y
  r.drawInstance("post");
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_EQ(count(svg, "<use "), 1u) << svg;  // the first draw, at the identity
  EXPECT_NE(svg.find("<path d=\"M0 100L0 110\""), std::string::npos) << svg;
}

TEST(Svg, StyleAttributes) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.color(ColorKind::Stroke, {1, 0, 0, 0.5});
  r.color(ColorKind::Fill, {0, 0, 1, 0.25});
  r.lineWidth(2.5);
  std::vector<Vector3> triangle{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  r.polygon(triangle);
  r.circle({5, 5, 0}, 1);
  r.line({0, 0, 0}, {1, 0, 0});  // open: never filled
  r.color(ColorKind::Stroke, {0, 0, 0, 0});
  r.color(ColorKind::Fill, {1, 1, 1, 1});
  r.circle({5, 5, 0}, 2);
  std::string svg = renderSvg(scene, kSquare);
  const std::string paint =
      " stroke=\"#ff0000\" stroke-width=\"2.5\" stroke-opacity=\"0.5\" fill=\"#0000ff\" "
      "fill-opacity=\"0.25\"/>";
  EXPECT_NE(svg.find("<path d=\"M0 100L100 100 0 0Z\"" + paint), std::string::npos) << svg;
  EXPECT_NE(svg.find("<circle cx=\"50\" cy=\"50\" r=\"10\"" + paint), std::string::npos) << svg;
  EXPECT_NE(svg.find("<path d=\"M0 100L10 100\" stroke=\"#ff0000\" stroke-width=\"2.5\" "
                     "stroke-opacity=\"0.5\" fill=\"none\"/>"),
            std::string::npos);
  EXPECT_NE(svg.find("<circle cx=\"50\" cy=\"50\" r=\"20\" fill=\"#ffffff\"/>"), std::string::npos);
}

TEST(Svg, Background) {
  Scene scene = sceneWithWindow();
  OutputOptions options = kSquare;
  EXPECT_EQ(renderSvg(scene, options).find("<rect"), std::string::npos);
  options.background = Color{1, 1, 1, 0.5};
  EXPECT_NE(renderSvg(scene, options).find("<rect width=\"100\" height=\"100\" fill=\"#ffffff\" "
                                           "fill-opacity=\"0.5\"/>"),
            std::string::npos);
}

TEST(Svg, NonFinitePrimitivesAreSkipped) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.line({0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0, 0});
  r.circle({std::numeric_limits<double>::infinity(), 0, 0}, 1);
  r.line({0, 0, 0}, {1, 0, 0});
  std::string svg = renderSvg(scene, kSquare);
  EXPECT_EQ(count(svg, "<path "), 1u) << svg;
  EXPECT_EQ(count(svg, "<circle "), 0u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

Scene richScene() {
  Scene scene;
  SceneRecorder r(scene);
  for (int i = 0; i < 20; ++i) {
    r.beginModule(static_cast<ModuleId>(i + 1));
    r.pushMatrix();
    r.multMatrix(Frame::rotation(i * 17.0, {0, 0, 1}) * Frame::translation({i * 0.3, 0, 0}));
    r.color(ColorKind::Stroke, {i / 20.0, 0.3, 0.7, 0.9});
    r.arc(1 + i * 0.1, 45 + i * 11);
    r.bezier({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 0.1, 0.9);
    r.circle({0.5, 0.5, 0}, 0.2);
    if (i == 0) {
      r.beginInstance("twig");
      r.line({0, 0, 0}, {0, 1, 0});
      r.endInstance();
    } else {
      r.drawInstance("twig");
    }
    r.popMatrix();
    r.endModule();
  }
  return scene;
}

TEST(Svg, SameSceneGivesTheSameBytes) {
  Scene scene = richScene();
  std::string first = renderSvg(scene, {});
  EXPECT_EQ(first, renderSvg(scene, {}));
  EXPECT_EQ(first, renderSvg(richScene(), {}));
}

// The number format as first written: std::to_chars in fixed notation, trailing zeros and a
// bare point trimmed, "-0" as "0". The writer's integer fast path must match it exactly.
std::string referenceNumber(double v, int decimals) {
  char buffer[400];
  auto result = std::to_chars(buffer, std::end(buffer), v, std::chars_format::fixed, decimals);
  std::string_view s(buffer, static_cast<size_t>(result.ptr - buffer));
  if (s.find('.') != std::string_view::npos) {
    s.remove_suffix(s.size() - 1 - s.find_last_not_of('0'));
    if (s.back() == '.') s.remove_suffix(1);
  }
  return std::string(s == "-0" ? "0" : s);
}

std::vector<double> numbersToFormat() {
  std::vector<double> values{0.0, -0.0, 1, -1, 0.5, 0.0005, -0.0005, 0.0004999, 0.0625, 0.1875,
                             2.5e-7, 5e-7, -5e-7, 999.9995, 999.9994999, 999999.9995, 1e6, 1e9,
                             999999999.9995, 1e9 - 0.0005, 4294967.295, 4294967295, 1e12, 1e-300,
                             5e-324, 1e300, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 random(12345);
  auto uniform = [&](double range) {
    return std::uniform_real_distribution<double>(-range, range)(random);
  };
  for (double range : {1e-6, 1e-3, 1.0, 1e3, 1e6, 1e9, 1e12})
    for (int i = 0; i < 40000; ++i) values.push_back(uniform(range));
  for (int i = 0; i < 40000; ++i) values.push_back(std::bit_cast<double>(random()));  // any
  // Around the rounding ties of both precisions, and exactly on binary ones.
  for (int i = 0; i < 40000; ++i) {
    double base = std::round(uniform(1e6)) / 1000 + 0.0005;
    double fine = std::round(uniform(1e3)) / 1e6 + 5e-7;
    for (double v : {base, fine}) {
      values.push_back(v);
      values.push_back(std::nextafter(v, 0.0));
      values.push_back(std::nextafter(v, 1e300));
    }
    values.push_back(std::ldexp(std::round(uniform(1 << 20)), -(4 + i % 20)));
  }
  return values;
}

TEST(SvgNumber, MatchesTheToCharsReference) {
  for (double v : numbersToFormat()) {
    for (int decimals : {3, 6}) {
      ASSERT_EQ(formatSvgNumber(v, decimals), referenceNumber(v, decimals))
          << "v = " << std::hexfloat << v << ", decimals " << decimals;
    }
  }
}

TEST(SvgNumber, Examples) {
  EXPECT_EQ(formatSvgNumber(433.80901699437495, 3), "433.809");
  EXPECT_EQ(formatSvgNumber(-0.0004, 3), "0");
  EXPECT_EQ(formatSvgNumber(-0.0006, 3), "-0.001");
  EXPECT_EQ(formatSvgNumber(0.0625, 3), "0.062");  // an exact tie: to even
  EXPECT_EQ(formatSvgNumber(0.1875, 3), "0.188");
  EXPECT_EQ(formatSvgNumber(12.5, 3), "12.5");
  EXPECT_EQ(formatSvgNumber(1e21, 3), "1000000000000000000000");
  EXPECT_EQ(formatSvgNumber(0.7071067811865476, 6), "0.707107");
  EXPECT_EQ(formatSvgNumber(-3.000001, 6), "-3.000001");
  EXPECT_EQ(formatSvgNumber(2.10000000001, 6), "2.1");
}

TEST(Svg, ModuleIdsOutOfOrderAndRepeatedAreCounted) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  for (ModuleId id : std::vector<ModuleId>{5, 2, 5, 9, 2, 2, 1, 9, 4294967296}) {
    r.beginModule(id);
    r.endModule();
  }
  std::string svg = renderSvg(scene, kSquare);
  std::string expected;
  for (const char* id : {"5", "2", "5-2", "9", "2-2", "2-3", "1", "9-2", "4294967296"})
    expected += std::string("<g id=\"module-") + id + "\">\n</g>\n";
  EXPECT_NE(svg.find(expected), std::string::npos) << svg;
}

TEST(Svg, EveryStyleChangeReachesThePaint) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  r.beginInstance("red");  // drawn in place when seen edge-on, with its own style
  r.color(ColorKind::Stroke, {1, 0, 0, 1});
  r.line({0, 0, 0}, {0, 0, 1});
  r.endInstance();
  r.line({0, 0, 0}, {1, 0, 0});
  r.color(ColorKind::Stroke, {0, 0, 1, 1});
  r.line({0, 0, 0}, {1, 0, 0});
  r.color(ColorKind::Stroke, {0, 0, 1, 1});  // the same again
  r.line({0, 0, 0}, {1, 0, 0});
  r.lineWidth(3);
  r.line({0, 0, 0}, {1, 0, 0});
  r.pushMatrix();
  r.multMatrix(Frame::rotation(90, {1, 0, 0}));
  r.drawInstance("red");  // in place: red inside, the caller's style after it
  r.popMatrix();
  r.line({0, 0, 0}, {1, 0, 0});
  r.color(ColorKind::Fill, {0, 1, 0, 1});
  r.line({0, 0, 0}, {1, 0, 0});  // open: the fill does not show
  r.circle({5, 5, 0}, 1);
  std::string svg = renderSvg(scene, kSquare);
  const std::string line = "<path d=\"M0 100L10 100\"";
  const std::string edge = "<path d=\"M0 100L0 110\"";
  std::string expected =
      line + " stroke=\"#000000\" stroke-width=\"1\" fill=\"none\"/>\n" +
      line + " stroke=\"#0000ff\" stroke-width=\"1\" fill=\"none\"/>\n" +
      line + " stroke=\"#0000ff\" stroke-width=\"1\" fill=\"none\"/>\n" +
      line + " stroke=\"#0000ff\" stroke-width=\"3\" fill=\"none\"/>\n" +
      edge + " stroke=\"#ff0000\" stroke-width=\"1\" fill=\"none\"/>\n" +
      line + " stroke=\"#0000ff\" stroke-width=\"3\" fill=\"none\"/>\n" +
      line + " stroke=\"#0000ff\" stroke-width=\"3\" fill=\"none\"/>\n" +
      "<circle cx=\"50\" cy=\"50\" r=\"10\" stroke=\"#0000ff\" stroke-width=\"3\" "
      "fill=\"#00ff00\"/>\n";
  EXPECT_NE(svg.find(expected), std::string::npos) << svg;
}

// Many elements of varying length, with numbers only std::to_chars can write (a huge
// coordinate, a huge line width) among them: the text is assembled in pieces, which must join
// seamlessly.
TEST(Svg, LongDocumentsAndLongNumbersJoinUp) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  std::string expected;
  auto px = [](double v) { return formatSvgNumber(v, 3); };
  for (int i = 0; i < 3000; ++i) {
    // Multiples of 1/64: their images (10 x, 100 - 10 y) are exact.
    double x0 = (i % 640) / 64.0, y0 = (i * 7 % 640) / 64.0, x1 = (i * 13 % 640) / 64.0;
    double y1 = i % 97 == 0 ? 1e20 : (i * 3 % 640) / 64.0;
    std::string stroke = " stroke=\"#000000\" stroke-width=\"1\"";
    if (i % 500 == 250) {
      r.lineWidth(1e300);
      stroke = " stroke=\"#000000\" stroke-width=\"" + referenceNumber(1e300, 3) + "\"";
    }
    r.beginModule(static_cast<ModuleId>(i + 1));
    r.line({x0, y0, 0}, {x1, y1, 0});
    r.endModule();
    if (i % 500 == 250) r.lineWidth(1);
    expected += "<g id=\"module-" + std::to_string(i + 1) + "\">\n<path d=\"M" + px(10 * x0) +
                " " + px(100 - 10 * y0) + "L" + px(10 * x1) + " " + px(100 - 10 * y1) + "\"" +
                stroke + " fill=\"none\"/>\n</g>\n";
  }
  std::string svg = renderSvg(scene, kSquare);
  size_t body = svg.find("<g ");
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(svg.substr(body), expected + "</svg>\n");
  EXPECT_NE(expected.find("L0 -1000000000000000000000\""), std::string::npos);  // 100 - 1e21
}

// Many lines, then, when `bad`, a call that only the replay finds malformed (a material of a
// face that is none): thrown late in the drawing.
Scene manyLines(bool bad) {
  Scene scene = sceneWithWindow();
  SceneRecorder r(scene);
  for (int i = 0; i < 20000; ++i) r.line({0, 0, 0}, {10, i * 5e-4, 0});
  if (!bad) return scene;
  size_t at = scene.frame.data.size();
  r.material(MaterialFace::Front, std::nullopt);
  scene.frame.data[at + 1] = 7;
  return scene;
}

TEST(Svg, AFrameWithoutInstancesGoesToTheSinkInPiecesAsItIsDrawn) {
  std::vector<std::string> pieces;
  writeSvg(manyLines(false), kSquare, [&](std::string_view text) { pieces.emplace_back(text); });
  std::string joined;
  for (const std::string& piece : pieces) {
    EXPECT_LE(piece.size(), 64u * 1024);
    joined += piece;
  }
  EXPECT_GT(pieces.size(), 10u);  // 20,000 lines: about 1.2 MB
  EXPECT_EQ(joined, renderSvg(manyLines(false), kSquare));

  // The pieces drawn before a failure were handed over already: the sink (a file) is the one to
  // throw away what it got.
  size_t handed = 0;
  EXPECT_THROW(writeSvg(manyLines(true), kSquare, [&](std::string_view text) { handed += text.size(); }),
               CommandStreamError);
  EXPECT_GT(handed, joined.size() / 2);
}

}  // namespace
}  // namespace deco
