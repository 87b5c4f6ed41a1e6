// The Image object (paper Appendix F; src/script/js/image.js, src/script/image_natives.cpp) and
// the answers of pattern-fill mode (src/script/js/pattern_fill.js, script/pattern_fill.h) as a
// scriptal meets them: load / save / getSize, the blend parameters and their errors, what
// render(api) records (the blend parameters, the image centred on the origin, Op::Image with the
// library id) and every RenderAPI.getParameter answer of a fill (a whole fill run:
// tests/host/model_runner_test.cpp).
#include <gtest/gtest.h>

#include <memory>

#include "core/constants.h"
#include "image/image.h"
#include "script/pattern_fill.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

class ImageObject : public ScriptTest {
 protected:
  // A 3x2 image, opaque red, written as PNG into the test folder.
  std::string writeImage(const std::string& name) {
    Image image(3, 2);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) image.at(x, y) = {1, 0, 0, 1};
    image.save(path(name));
    return path(name);
  }
  // The commands of the top-level calls, as opcodes.
  std::vector<Op> topLevelOps() {
    runtime().flushCommands();
    std::vector<Op> ops;
    const auto& d = runtime().topLevelCalls().data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i)) ops.push_back(static_cast<Op>(static_cast<int>(d[i])));
    return ops;
  }
};

TEST_F(ImageObject, LoadsRelativeToTheScriptalAndTellsItsSize) {
  writeImage("red.png");
  load("main.js", "var a = new Image('red.png'); var b = new Image(); var c = b.load('red.png');\n");
  EXPECT_EQ(eval("a.getSize().x + ',' + a.getSize().y"), "3,2");
  EXPECT_EQ(eval("a.getSize() instanceof Vector2"), "true");
  EXPECT_EQ(eval("c === b"), "true");
  EXPECT_EQ(eval("a.getParameter(kpsSize).x"), "3");
  // getSize answers a copy.
  EXPECT_EQ(eval("(function () { var s = a.getSize(); s.x += 5; return a.getSize().x; })()"), "3");
  EXPECT_EQ(runtime().images().size(), 2u);
}

TEST_F(ImageObject, SavesPngAndTga) {
  writeImage("red.png");
  load("main.js", "var a = new Image('red.png'); a.save('copy.png'); a.save('copy.tga');\n");
  for (const char* name : {"copy.png", "copy.tga"}) {
    Image copy = Image::load(path(name));
    EXPECT_EQ(copy.width(), 3);
    EXPECT_EQ(copy.at(2, 1), (Rgba{1, 0, 0, 1})) << name;
  }
}

TEST_F(ImageObject, BadFilesAreErrorsNamingThem) {
  write("corrupt.png", "not a png at all");
  EXPECT_NE(failure<ScriptError>([&] { run("new Image('missing.png')"); }).find("missing.png"), std::string::npos);
  std::string corrupt = failure<ScriptError>([&] { run("new Image('corrupt.png')"); });
  EXPECT_NE(corrupt.find("corrupt.png"), std::string::npos) << corrupt;
  EXPECT_NE(failure<ScriptError>([&] { run("new Image().save('x.png')"); }).find("no image loaded"), std::string::npos);
  writeImage("red.png");
  std::string ext = failure<ScriptError>([&] { load("save.js", "new Image('red.png').save('x.bmp')\n"); });
  EXPECT_NE(ext.find("x.bmp"), std::string::npos) << ext;
  EXPECT_FALSE(std::filesystem::exists(path("x.bmp")));
  EXPECT_NE(failure<ScriptError>([&] { run("new Image(42)"); }).find("file name"), std::string::npos);
}

TEST_F(ImageObject, BlendParametersTakeTheTwentySevenModesOnly) {
  run("var i = new Image();");
  EXPECT_EQ(number("i.getParameter(kpsColorBlendMode)"), k::psBlendMultiply);
  EXPECT_EQ(number("i.getParameter(kpsPatternBlendMode)"), k::psBlendNormal);
  run("i.setParameter(kpsColorBlendMode, kpsBlendDivide); i.setParameter('kpsPatternBlendMode', 'kpsBlendScreen');");
  EXPECT_EQ(number("i.getParameter(kpsColorBlendMode)"), k::psBlendDivide);
  EXPECT_EQ(number("i.getParameter(kpsPatternBlendMode)"), k::psBlendScreen);
  std::string unknown = failure<ScriptError>([&] { run("i.setParameter(kpsColorBlendMode, kpsBlendDivide + 1)"); });
  EXPECT_NE(unknown.find("not a blend mode"), std::string::npos) << unknown;
  EXPECT_NE(failure<ScriptError>([&] { run("i.setParameter(kpsPatternBlendMode, 'kpsBlendNope')"); }).find("kpsBlendNope"),
            std::string::npos);
  EXPECT_NE(failure<ScriptError>([&] { run("i.setParameter(kpsSize, 3)"); }).find("read-only"), std::string::npos);
  EXPECT_NE(failure<ScriptError>([&] { run("i.getParameter(kpsOrigin)"); }).find("not an Image parameter"),
            std::string::npos);
}

TEST_F(ImageObject, RenderRecordsTheBlendModesThenTheImageCentredOnTheOrigin) {
  writeImage("red.png");
  load("main.js", "var a = new Image('red.png'); a.setParameter(kpsPatternBlendMode, kpsBlendDarken);\n"
                  "a.render(RenderAPI);\n");
  runtime().flushCommands();
  const auto& d = runtime().topLevelCalls().data;
  std::vector<Op> ops = topLevelOps();
  ASSERT_EQ(ops, (std::vector<Op>{Op::SetParameter, Op::SetParameter, Op::PushMatrix, Op::MultMatrix, Op::Image,
                                  Op::PopMatrix}));
  EXPECT_EQ(d[1], k::psColorBlendMode);
  EXPECT_EQ(d[2], k::psBlendMultiply);
  EXPECT_EQ(d[4], k::psPatternBlendMode);
  EXPECT_EQ(d[5], k::psBlendDarken);
  // MultMatrix: identity axes, translation (-1.5, -1, 0).
  EXPECT_EQ(d[17], -1.5);
  EXPECT_EQ(d[18], -1);
  EXPECT_EQ(d[21], 0);  // Image's operand: library id 0
  EXPECT_NE(failure<ScriptError>([&] { run("a.render({})"); }).find("takes a RenderAPI"), std::string::npos);
  EXPECT_NE(failure<ScriptError>([&] { run("new Image().render(RenderAPI)"); }).find("no image loaded"),
            std::string::npos);
}

TEST_F(ImageObject, OutsideAFillTheRenderAPIHasNoFillParameters) {
  EXPECT_EQ(eval("RenderAPI.getParameter(kRenderAPIname)"), "Flash");  // the Flash-style host (host/model_runner.h)
  std::string e = failure<ScriptError>([&] { run("RenderAPI.getParameter(kpsSize)"); });
  EXPECT_NE(e.find("not available"), std::string::npos) << e;
}

class PatternFillMode : public ScriptTest {
 protected:
  void enter(PatternFillArea area, int patternWidth = 4, int patternHeight = 6) {
    enterPatternFill(runtime(), area, std::make_shared<const Image>(patternWidth, patternHeight));
  }
};

TEST_F(PatternFillMode, GetParameterAnswersTheFill) {
  PatternFillArea area;
  area.width = 200;
  area.height = 100;
  area.originX = 30;
  area.originY = 40;
  area.foreground = Color{0.25, 0.5, 1, 1};
  enter(area);
  auto vec = [&](const std::string& key) {
    return eval("(function () { var v = RenderAPI.getParameter(" + key + "); return v.x + ',' + v.y; })()");
  };
  EXPECT_EQ(vec("kpsSize"), "200,100");
  EXPECT_EQ(vec("kpsVisibleSize"), "200,100");
  EXPECT_EQ(vec("kpsOrigin"), "30,40");
  EXPECT_EQ(vec("kpsVisibleOrigin"), "30,40");
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsSize) instanceof Vector2"), "true");
  // Copies: a script that changes what it got changes nothing else.
  run("var s = RenderAPI.getParameter(kpsSize); s.x += 1;");
  EXPECT_EQ(vec("kpsSize"), "200,100");
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsPattern) === RenderAPI.getParameter(kpsPattern)"), "true");
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsPattern) instanceof Image"), "true");
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsPattern).getParameter(kpsSize).x + ',' + "
                 "RenderAPI.getParameter(kpsPattern).getSize().y"), "4,6");
  EXPECT_EQ(eval("(function () { var c = RenderAPI.getParameter(kpsForegroundColor); return [c.r, c.g, c.b].join(); })()"),
            "0.25,0.5,1");
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsSelectedPaths).length"), "0");
  EXPECT_EQ(number("RenderAPI.getParameter(kpsUseOpenGL)"), 0);
  EXPECT_EQ(eval("(function () { var b = RenderAPI.getParameter(kUpdatedBoundingBox); return [b[0].x, b[0].y, b[1].x, b[1].y].join(); })()"),
            "0,0,200,100");
  EXPECT_EQ(eval("RenderAPI.getParameter(kRenderAPIname)"), "OpenDeco");
  EXPECT_EQ(eval("restart"), "false");
  EXPECT_EQ(eval("previewParameters"), "null");
  EXPECT_EQ(eval("typeof skipRun"), "undefined");
  EXPECT_EQ(runtime().images().size(), 1u);
}

TEST_F(PatternFillMode, SelectedPathsAreGeometryInTheAreasPixels) {
  write("path.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path d="M10 20 L60 20"/></svg>)");
  PatternFillArea area;
  area.width = area.height = 100;
  area.selectedPaths = {path("path.svg")};
  enter(area);
  EXPECT_EQ(eval("RenderAPI.getParameter(kpsSelectedPaths)[0] instanceof Geometry"), "true");
  EXPECT_NEAR(number("RenderAPI.getParameter(kpsSelectedPaths)[0].getValue(kGetGeometryLength)"), 50, 1e-9);
  EXPECT_NEAR(number("RenderAPI.getParameter(kpsSelectedPaths)[0].getValue(kGetPointAlongGeometry, 10).x"), 20, 1e-9);
  // SVG's own y-down coordinates, the fill scene's.
  EXPECT_NEAR(number("RenderAPI.getParameter(kpsSelectedPaths)[0].getValue(kGetPointAlongGeometry, 10).y"), 20, 1e-9);
}

TEST_F(PatternFillMode, AMissingSelectedPathIsAnErrorNamingIt) {
  PatternFillArea area;
  area.width = area.height = 10;
  area.selectedPaths = {path("nope.svg")};
  std::string e = failure<ScriptError>([&] { enter(area); });
  EXPECT_NE(e.find("nope.svg"), std::string::npos) << e;
}
}  // namespace
}  // namespace deco::test
