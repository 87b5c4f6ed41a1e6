// The Stroke environment as a scriptal sees it (src/env/stroke_environment.h): points, Geometry
// art and a width profile cross from JS, render(api) draws through the api's own methods —
// the engine's RenderAPI in a module's render, or any object with those methods — and wrong
// arguments give a JS exception naming EnvironmentStroke and the method.
#include <gtest/gtest.h>

#include "script_test_support.h"

namespace deco {
namespace {

class StrokeScript : public test::ScriptTest {
 protected:
  std::string errorOf(const std::string& statement) {
    run("var caught = ''; try { " + statement + " } catch (e) { caught = String(e) }");
    return eval("caught");
  }
  void setUpStroke() {
    run("Engine.addEnvironment('Stroke')\n"
        "var art = new Geometry()\n"
        "art.setColor(kFillColor, 1, 0, 0)\n"
        "art.addPolygon([new Vector2(0, -1), new Vector2(4, -1), new Vector2(4, 1), new Vector2(0, 1)])\n"
        "EnvironmentStroke.setPath([new Vector2(0, 0), new Vector3(50, 20, 0), new Vector2(100, 0)], 0.5)\n"
        "EnvironmentStroke.setArt(art)\n"
        "EnvironmentStroke.setWidth([new Vector2(0, 2), new Vector2(1, 10)])");
  }
};

TEST_F(StrokeScript, RenderDrawsTheBentArtThroughAnyRenderAPI) {
  setUpStroke();
  run("var calls = []\n"
      "var api = { Polygon: function (p) { calls.push('Polygon ' + p.length); this.points = p },\n"
      "            Color: function (kind, r, g, b, a) { calls.push('Color ' + [kind, r, g, b, a].join(',')) },\n"
      "            Line: function () { calls.push('Line') }, Point: function () { calls.push('Point') },\n"
      "            lineWidth: function () { calls.push('lineWidth') } }\n"
      "EnvironmentStroke.render(api)\n"
      "var q = EnvironmentStroke.query()");
  EXPECT_EQ(eval("calls[0]"), "Color 1,1,0,0,1");
  EXPECT_EQ(eval("calls.length + ' ' + calls[1].slice(0, 8)"), "2 Polygon ");
  // The art's corner (0, -1) at the path's start, half the start width (2) right of it: the
  // path leaves (0, 0) up and to the right, so the point lies below and right of the start.
  EXPECT_EQ(eval("api.points[0] instanceof Vector3"), "true");
  EXPECT_NEAR(number("Math.hypot(api.points[0].x, api.points[0].y)"), 1, 1e-9);
  EXPECT_GT(number("api.points[0].x"), 0);
  EXPECT_LT(number("api.points[0].y"), 0);
  EXPECT_GE(number("q.segments.length"), 1);
  EXPECT_EQ(eval("q.segments[0][0] instanceof Vector2"), "true");
  EXPECT_GT(number("q.length"), 100);
}

TEST_F(StrokeScript, AModuleRendersItIntoTheEngine) {
  setUpStroke();
  run("Engine.addModule({ render: function (api) { EnvironmentStroke.render(api) } })");
  step();
  EXPECT_EQ(count(Op::Polygon), 1u);
  EXPECT_EQ(count(Op::Color), 1u);
}

TEST_F(StrokeScript, WrongArgumentsNameTheMethod) {
  run("Engine.addEnvironment('Stroke')");
  EXPECT_NE(errorOf("EnvironmentStroke.render(RenderAPI)").find("EnvironmentStroke.render: there is no path yet (call setPath first)"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.setPath('abc', 1)").find("EnvironmentStroke.setPath: the first argument must be an array of points"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.setPath([new Vector2(0, 0), 7], 1)").find("EnvironmentStroke.setPath: point 2 is not a vector"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.setPath([new Vector2(0, 0), new Vector2(1, 0)], 'x')").find("EnvironmentStroke.setPath: the tolerance must be"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.setArt([1, 2])").find("EnvironmentStroke.setArt: the argument must be a Geometry"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.setWidth([new Vector2(2, 1)])").find("EnvironmentStroke.setWidth: point 1: x (the fraction of the length) must lie in [0, 1]"), std::string::npos);
  run("EnvironmentStroke.setPath([new Vector2(0, 0), new Vector2(1, 0)])");
  EXPECT_NE(errorOf("EnvironmentStroke.render(RenderAPI)").find("EnvironmentStroke.render: there is no art yet"), std::string::npos);
  run("var g = new Geometry(); g.addCircle(new Vector2(0, 0), 1); EnvironmentStroke.setArt(g)");
  EXPECT_NE(errorOf("EnvironmentStroke.render(g)").find("EnvironmentStroke.render: the argument is a Geometry"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentStroke.render(5)").find("EnvironmentStroke.render: the argument must be a RenderAPI"), std::string::npos);
}

}  // namespace
}  // namespace deco
