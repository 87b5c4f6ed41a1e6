#include "render/svg_target.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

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

TEST(Svg, WritesAFile) {
  Scene scene = sceneWithWindow();
  SceneRecorder(scene).line({1, 1, 0}, {9, 9, 0});
  auto path = std::filesystem::temp_directory_path() /
              ("deco-svg-test-" + std::to_string(::getpid()) + ".svg");
  writeSvg(scene, kSquare, path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), renderSvg(scene, kSquare));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace deco
