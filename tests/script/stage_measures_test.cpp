// Three host facts of docs/scriptal-api.md "Host semantics the shipped tools rely on" that live
// in the script layer: Frame2.scale(sx, sy) scales the frame's axes; RenderAPI.getParameter(
// "BBoxScale") is the scene units per stage pixel and getParameter(kUpdatedBoundingBox) the
// stage's corners in scene units — the scene window fitted onto the stage
// (RuntimeOptions::stage: deco run's output size) as the outputs fit it.
#include <gtest/gtest.h>

#include "script_test_support.h"

namespace deco {
namespace {

class StageMeasures : public test::ScriptTest {
 protected:
  void startWithStage(int width, int height, double margin = 0) {
    RuntimeOptions options;
    options.stage.width = width, options.stage.height = height, options.stage.margin = margin;
    start(std::move(options));
  }
};

TEST_F(StageMeasures, Frame2ScaleScalesTheAxesInTheFramesOwnCoordinates) {
  run("var f = new Frame2(); f.translate(1, 2); var same = f.scale(2, 3) === f;\n"
      "var p = f.applyToPoint(new Vector2(1, 1));\n"
      "f.translate(1, 0); var q = f.position();\n"  // translations after the scale are scaled
      "var g = new Frame3(); g.scale(2); var h = new Frame3(); h.scale(new Vector2(4, 5));\n");
  EXPECT_EQ(eval("same"), "true");
  EXPECT_EQ(eval("[p.x, p.y].join()"), "3,5");
  EXPECT_EQ(eval("[q.x, q.y].join()"), "3,2");
  EXPECT_EQ(eval("[g.size().x, g.size().y, g.size().z].join()"), "2,2,2");
  EXPECT_EQ(eval("[h.size().x, h.size().y, h.size().z].join()"), "4,5,1");
  run("var k = new Frame2(); k.scale(2, 3); k.scale(0.5, 2);");
  EXPECT_EQ(eval("[k.size().x, k.size().y].join()"), "1,6") << "scales multiply, unlike setSize";
}

TEST_F(StageMeasures, BBoxScaleIsSceneUnitsPerStagePixel) {
  startWithStage(550, 400);
  run("Engine.setSceneBBox(0, 1100, 0, 800); var s = RenderAPI.getParameter('BBoxScale');\n"
      "var same = RenderAPI.getParameter(kBBoxScale);");
  EXPECT_EQ(eval("[s.x, s.y].join()"), "2,2");
  EXPECT_EQ(eval("[same.x, same.y].join()"), "2,2");
  EXPECT_EQ(eval("[550 * s.x, 400 * s.y].join()"), "1100,800") << "the 3D brush's scene: the stage in scene units";
}

TEST_F(StageMeasures, UpdatedBoundingBoxIsTheSceneWindowStretchedToTheStage) {
  startWithStage(400, 100);  // a wide stage: the square window is stretched in x
  run("Engine.setSceneBBox(-1, 1, -1, 1, -2, 2); var b = RenderAPI.getParameter(kUpdatedBoundingBox);");
  EXPECT_EQ(eval("b.length"), "2");
  EXPECT_EQ(eval("[b[0].x, b[0].y, b[0].z, b[1].x, b[1].y, b[1].z].join()"), "-4,-1,-2,4,1,2");
  EXPECT_EQ(eval("RenderAPI.getParameter('BBoxScale').x"), "0.02");
}

TEST_F(StageMeasures, WithoutASizeTheStageIsTheDefaultOutput) {
  run("Engine.setSceneBBox(0, 8, 0, 4); var s = RenderAPI.getParameter('BBoxScale');");
  EXPECT_EQ(eval("s.x"), "0.01") << "the longer side is 800 pixels";
}

TEST_F(StageMeasures, WithoutASceneWindowTheyAreTypeErrorsNamingIt) {
  std::string error = errorOf("RenderAPI.getParameter('BBoxScale')");
  EXPECT_NE(error.find("BBoxScale needs a scene window (Engine.setSceneBBox)"), std::string::npos) << error;
  EXPECT_NE(errorOf("RenderAPI.getParameter(kUpdatedBoundingBox)").find("kUpdatedBoundingBox needs a scene window"), std::string::npos);
}

}  // namespace
}  // namespace deco
