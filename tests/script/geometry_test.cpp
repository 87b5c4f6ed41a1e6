// The Geometry system object (src/script/js/geometry.js) as a scriptal uses it: each add method
// and what it records, frames, colours, deep copies, measures against analytic values,
// rendering (the bounding-box flag, instances), load and Engine.loadGeometry with their errors,
// and exposed geometry handed over by a host (script/exposed_geometry.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "script/exposed_geometry.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using std::numbers::pi;
using ExposedGeometry = ScriptTest;

constexpr const char* kSquare = R"svg(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">
<rect x="1" y="2" width="4" height="3" fill="red"/>
</svg>
)svg";

class Geometry : public ScriptTest {
 protected:
  // A module whose render runs `call` (with `api`), added to the engine.
  void show(const std::string& call) {
    run("function Show() {}\n"
        "Show.prototype.produce = function () { return kDontCallAgain; };\n"
        "Show.prototype.render = function (api) { " + call + " };\n"
        "Engine.addModule(new Show);");
  }
};

TEST_F(Geometry, AliasesAndConstants) {
  EXPECT_EQ(eval("DecoGeometry === Geometry"), "true");
  EXPECT_EQ(number("kRenderGeometryBBox"), 1);
  EXPECT_EQ(number("kGetGeometryLength"), k::GetGeometryLength);
  EXPECT_EQ(eval("(new Geometry) instanceof Geometry"), "true");
}

TEST_F(Geometry, EachAddMethodRecordsItsPrimitive) {
  run("var g = new Geometry;\n"
      "var f = new Frame2(); f.setPosition(1, 1);\n"
      "g.addLineStrip(f); g.addLineStrip(new Vector2(0, 0), new Vector2(1, 0));\n"
      "g.addLineStrip([new Vector2(0, 0), new Vector2(1, 0), new Vector2(1, 1)]);\n"
      "var f2 = new Frame2(); f2.setPosition(3, 0);\n"
      "g.addBezier(f, f2); g.addBezier(new Vector2(0,0), new Vector2(0,1), new Vector2(1,1), new Vector2(1,0));\n"
      "g.addArc(1, 90);\n"
      "g.addCircle(); g.addCircle(2); g.addCircle(f, 1); g.addCircle(new Vector2(5, 5), 1);\n"
      "g.addPolygon([new Vector2(0,0), new Vector2(1,0), new Vector2(0,1)]);\n"
      "g.addPolygon([new Vector2(0,0), new Vector2(1,0), new Vector2(0,1), new Vector2(2,2)], 3);\n"
      "g.addPoint(); g.addPoint(new Vector2(2, 2));\n"
      "g.setColor(kStrokeColor, 1, 0, 0); g.setColor(kFillColor, new Vector3(0, 1, 0)); g.setColor(new Vector3(0, 0, 1));\n");
  show("g.render(api);");
  step();
  EXPECT_EQ(count(Op::Line), 4u);
  EXPECT_EQ(count(Op::Bezier), 2u);
  EXPECT_EQ(count(Op::Arc), 1u);
  EXPECT_EQ(count(Op::Circle), 4u);
  EXPECT_EQ(count(Op::Polygon), 2u);
  EXPECT_EQ(count(Op::Point), 2u);
  EXPECT_EQ(count(Op::Color), 2u);  // one a kind: setColor colours the whole geometry, the last call wins
  EXPECT_EQ(count(Op::PushMatrix), count(Op::PopMatrix));
}

// Not strict: an add with a NaN, infinite or missing number is dropped, and so is what a
// dropped setFrame frames (up to the popFrame); the run goes on with one warning.
TEST_F(Geometry, NaNCoordinatesAreDroppedWithOneWarning) {
  run("var g = new Geometry;\n"
      "g.addArc(NaN, 3); g.addCircle(2); g.addPoint(new Vector2(NaN, 1));\n"
      "g.setColor(kStrokeColor, NaN, 0, 0);\n"
      "var bad = new Frame2(); bad.setPosition(NaN, 0);\n"
      "g.pushFrame(); g.setFrame(bad); g.addCircle(1); g.popFrame(); g.addLineStrip(new Vector2(0, 0), new Vector2(1, 0));\n");
  show("g.render(api);");
  step();
  EXPECT_EQ(count(Op::Arc), 0u);
  EXPECT_EQ(count(Op::Point), 0u);
  EXPECT_EQ(count(Op::Color), 0u);
  EXPECT_EQ(count(Op::Circle), 1u);
  EXPECT_EQ(count(Op::Line), 1u);
  ASSERT_EQ(logs_.size(), 1u);
  EXPECT_NE(logs_[0].second.find(path("inline.js") + ":2:"), std::string::npos) << logs_[0].second;
  EXPECT_NE(logs_[0].second.find("Geometry.addArc: a coordinate is NaN, infinite or missing; dropped"), std::string::npos);
}

// An environment is a RenderAPI of its own: the geometry is sent through the API's methods, in
// their public forms.
TEST_F(Geometry, RendersIntoAnyObjectWithTheRenderAPIMethods) {
  run("var log = [];\n"
      "var api = {};\n"
      "['Line', 'Circle', 'Point', 'Polygon', 'Arc', 'Bezier', 'setFrame', 'pushMatrix', 'popMatrix', 'Color',\n"
      " 'setParameter'].forEach(function (name) {\n"
      "  api[name] = function () { log.push(name + '(' + Array.prototype.map.call(arguments, String).join(' ') + ')'); };\n"
      "});\n"
      "var g = new Geometry;\n"
      "g.setColor(kStrokeColor, 1, 0, 0);\n"
      "g.addLineStrip(new Vector2(0, 0), new Vector2(1, 2));\n"
      "var f = new Frame2(); f.setPosition(5, 0); g.setFrame(f);\n"
      "g.addCircle(new Vector2(1, 1), 2);\n"
      "g.addPolygon([new Vector2(0, 0), new Vector2(1, 0), new Vector2(0, 1)]);\n"
      "g.render(api); g.instantiate(api);\n");
  EXPECT_EQ(eval("log.join('; ')"),
            "Color(0 1 0 0 1); Line(0 0 0 1 2 0); pushMatrix(); setFrame(Frame3(right (1, 0, 0), heading (0, 1, 0), up (0, 0, 1), position (5, 0, 0))); "
            "Circle((1, 1, 0) 2); Polygon((0, 0, 0),(1, 0, 0),(0, 1, 0)); popMatrix(); "
            "Color(0 1 0 0 1); Line(0 0 0 1 2 0); pushMatrix(); setFrame(Frame3(right (1, 0, 0), heading (0, 1, 0), up (0, 0, 1), position (5, 0, 0))); "
            "Circle((1, 1, 0) 2); Polygon((0, 0, 0),(1, 0, 0),(0, 1, 0)); popMatrix()");
}

TEST_F(Geometry, BadArgumentsNameTheMethod) {
  RuntimeOptions strict;  // a NaN coordinate is an error only when strict
  strict.strict = true;
  start(strict);
  run("var g = new Geometry;");
  auto message = [&](const std::string& call) { return failure<ScriptError>([&] { run(call); }); };
  EXPECT_NE(message("g.addLineStrip(1)").find("Geometry.addLineStrip takes"), std::string::npos);
  EXPECT_NE(message("g.addLineStrip([new Vector2(0, 0)])").find("at least two points"), std::string::npos);
  EXPECT_NE(message("g.addArc(NaN, 3)").find("Geometry.addArc: a coordinate is NaN"), std::string::npos);
  EXPECT_NE(message("g.addPolygon(3)").find("Geometry.addPolygon takes an array"), std::string::npos);
  EXPECT_NE(message("g.setColor(7, 1, 1, 1)").find("kStrokeColor or kFillColor"), std::string::npos);
  EXPECT_NE(message("g.popFrame()").find("Geometry.popFrame: no frame was pushed"), std::string::npos);
  EXPECT_NE(message("g.getValue(99)").find("Geometry.getValue: 99 is not"), std::string::npos);
  EXPECT_NE(message("g.getValue(kGetPointAlongGeometry)").find("needs a distance"), std::string::npos);
  EXPECT_NE(message("g.render(5)").find("Geometry.render: the first argument is not a RenderAPI"), std::string::npos);
  EXPECT_NE(message("new Geometry(5)").find("other is not a Geometry"), std::string::npos);
}

TEST_F(Geometry, LengthsMatchTheAnalyticValues) {
  run("function len(build) { var g = new Geometry; build(g); return g.getValue(kGetGeometryLength); }");
  EXPECT_NEAR(number("len(function (g) { g.addCircle(3) })"), 6 * pi, 6 * pi * 1e-6);
  EXPECT_NEAR(number("len(function (g) { g.addArc(2, 135) })"), 2 * 135 * pi / 180, 1e-6);
  EXPECT_NEAR(number("len(function (g) { g.addLineStrip(new Vector2(1, 1), new Vector2(4, 5)) })"), 5, 1e-12);
  EXPECT_NEAR(number("len(function (g) { g.addPolygon([new Vector2(0,0), new Vector2(3,0), new Vector2(3,4)]) })"), 12, 1e-12);
  // Under a frame of size 2 the circle doubles.
  EXPECT_NEAR(number("len(function (g) { var f = new Frame2(); f.setSize(2, 2); g.setFrame(f); g.addCircle(1) })"),
              4 * pi, 4 * pi * 1e-6);
  EXPECT_EQ(number("len(function (g) {})"), 0);
}

TEST_F(Geometry, PointAndNormalAlong) {
  run("var g = new Geometry;\n"
      "g.addLineStrip([new Vector2(0, 0), new Vector2(4, 0), new Vector2(4, 3)]);\n");
  EXPECT_EQ(eval("String(g.getValue(kGetPointAlongGeometry, 2))"), "(2, 0)");
  EXPECT_EQ(eval("String(g.getValue(kGetPointAlongGeometry, 5))"), "(4, 1)");
  EXPECT_EQ(eval("String(g.getValue(kGetPointAlongGeometry, -1))"), "(0, 0)");   // clamped
  EXPECT_EQ(eval("String(g.getValue(kGetPointAlongGeometry, 100))"), "(4, 3)");  // clamped
  EXPECT_EQ(eval("String(g.getValue(kGetNormalAlongGeometry, 1))"), "(0, 1)");    // left of +x
  EXPECT_EQ(eval("String(g.getValue(kGetNormalAlongGeometry, 6))"), "(-1, 0)");   // left of +y
  // On a circle of radius 2 about the origin, a quarter of the way round: (0, 2), normal inward.
  run("var c = new Geometry; c.addCircle(2);");
  EXPECT_NEAR(number("c.getValue(kGetPointAlongGeometry, Math.PI).x"), 0, 1e-6);
  EXPECT_NEAR(number("c.getValue(kGetPointAlongGeometry, Math.PI).y"), 2, 1e-6);
  EXPECT_NEAR(number("c.getValue(kGetNormalAlongGeometry, Math.PI).y"), -1, 1e-6);
  EXPECT_EQ(eval("String(new Geometry().getValue(kGetPointAlongGeometry, 1))"), "null");
  // A point has no extent: it answers itself; zero-length segments are passed over.
  run("var p = new Geometry; p.addPoint(new Vector2(3, 4));\n"
      "var z = new Geometry; z.addLineStrip([new Vector2(0, 0), new Vector2(1, 0), new Vector2(1, 0), new Vector2(1, 1)]);");
  EXPECT_EQ(eval("String(p.getValue(kGetPointAlongGeometry, 2))"), "(3, 4)");
  EXPECT_EQ(eval("String(p.getValue(kGetNormalAlongGeometry, 2))"), "(0, 0)");
  EXPECT_EQ(eval("String(z.getValue(kGetNormalAlongGeometry, 1))"), "(0, 1)");
  EXPECT_EQ(eval("String(z.getValue(kGetNormalAlongGeometry, 1.5))"), "(-1, 0)");
  EXPECT_EQ(number("z.getValue(kGetGeometryLength)"), 2);
}

TEST_F(Geometry, BoundingBoxAndItsRendering) {
  run("var g = new Geometry; g.addCircle(new Vector2(1, 2), 3); g.addPoint(new Vector2(10, 0));");
  EXPECT_EQ(eval("String(g.getValue(kGetBoundingBox))"), "(-2, -1),(10, 5)");
  EXPECT_EQ(eval("String(new Geometry().getValue(kGetBoundingBox))"), "null");
  show("g.render(api, kRenderGeometryBBox); g.render(api, 1);");
  step();
  EXPECT_EQ(count(Op::Polygon), 2u);
  EXPECT_EQ(count(Op::Circle), 0u);
}

TEST_F(Geometry, FramesApplyToWhatIsAddedAfterwards) {
  run("var g = new Geometry;\n"
      "g.addPoint();\n"
      "var f = new Frame2(); f.setPosition(10, 0);\n"
      "g.setFrame(f); g.addPoint();\n"
      "g.pushFrame(); var r = new Frame2(); r.rotateDeg(-90); g.multFrame(r); g.addLineStrip(new Vector2(0, 0), new Vector2(1, 0));\n"
      "g.popFrame(); g.addPoint(new Vector2(0, 1));\n"
      "g.setFrame(new Frame2()); g.addPoint(new Vector2(0, 5));\n");
  EXPECT_EQ(eval("String(g.getValue(kGetBoundingBox))"), "(0, 0),(10, 5)");
  EXPECT_EQ(eval("String(g.getValue(kGetPointAlongGeometry, 0.5))"), "(10, 0.5)");
  // applyFrame moves everything added so far, not what comes later.
  run("var t = new Frame2(); t.setPosition(0, 100); g.applyFrame(t); g.addPoint(new Vector2(-1, 0));");
  EXPECT_EQ(eval("String(g.getValue(kGetBoundingBox))"), "(-1, 0),(10, 105)");
}

TEST_F(Geometry, CopiesAreDeep) {
  run("var a = new Geometry; a.addCircle(1);\n"
      "var b = new Geometry(a); b.addCircle(new Vector2(10, 0), 1);\n"
      "var f = new Frame2(); f.setPosition(0, 50); a.setFrame(f); var c = new DecoGeometry(a); c.addPoint();");
  EXPECT_EQ(eval("String(a.getValue(kGetBoundingBox))"), "(-1, -1),(1, 1)");
  EXPECT_EQ(eval("String(b.getValue(kGetBoundingBox))"), "(-1, -1),(11, 1)");
  EXPECT_EQ(eval("String(c.getValue(kGetBoundingBox))"), "(-1, -1),(1, 50)");  // the frame is copied too
  EXPECT_NEAR(number("b.getValue(kGetGeometryLength)"), 4 * pi, 1e-5);
  EXPECT_NEAR(number("a.getValue(kGetGeometryLength)"), 2 * pi, 1e-5);
}

TEST_F(Geometry, InstantiateMakesAnInstanceThatRenderDraws) {
  run("var g = new Geometry; g.addCircle(1); g.addLineStrip(new Vector2(0, 0), new Vector2(1, 1)); var first = true;");
  show("if (first) { g.instantiate(api); first = false; } else g.render(api);");
  step();
  ASSERT_EQ(scene_.instances.size(), 1u);  // the definition went to the instance library
  const auto& definition = scene_.instances.begin()->second.data;
  size_t circles = 0;
  for (size_t i = 0; i < definition.size(); i += commandLength(definition, i))
    circles += static_cast<Op>(static_cast<int>(definition[i])) == Op::Circle;
  EXPECT_EQ(circles, 1u);
  EXPECT_EQ(count(Op::DrawInstance), 1u);
  step();
  EXPECT_EQ(count(Op::DrawInstance), 1u);
  EXPECT_EQ(count(Op::Circle), 0u);
}

TEST_F(Geometry, LoadResolvesAgainstTheScriptal) {
  write("shapes/square.svg", kSquare);
  load("main.js", "var g = Engine.loadGeometry('shapes/square.svg'); var h = new Geometry().load('shapes/square.svg');");
  EXPECT_EQ(eval("String(g.getValue(kGetBoundingBox))"), "(1, 2),(5, 5)");
  EXPECT_EQ(number("g.getValue(kGetGeometryLength)"), 14);
  EXPECT_EQ(number("h.getValue(kGetGeometryLength)"), 14);
  show("g.render(api);");
  step();
  EXPECT_EQ(count(Op::Polygon), 1u);
  EXPECT_EQ(count(Op::Color), 2u);
}

TEST_F(Geometry, LoadErrorsNameTheFileAndTheScriptalLine) {
  write("bad.svg", "<svg xmlns='http://www.w3.org/2000/svg'><path d='M 0'/></svg>");
  write("plain.svg", "<svg><rect width='1' height='1'/></svg>");
  write("notes.txt", "hello");
  std::string missing = failure<ScriptError>([&] { load("a.js", "var g = Engine.loadGeometry@('missing.svg');"); });
  EXPECT_NE(missing.find(where("a.js")), std::string::npos) << missing;
  EXPECT_NE(missing.find("Geometry.load(\"missing.svg\"): " + path("missing.svg") + " does not exist"), std::string::npos)
      << missing;
  std::string bad = failure<ScriptError>([&] { load("b.js", "Engine.loadGeometry('bad.svg');"); });
  EXPECT_NE(bad.find("bad.svg:1: <path>"), std::string::npos) << bad;
  std::string plain = failure<ScriptError>([&] { load("p.js", "Engine.loadGeometry('plain.svg');"); });
  EXPECT_NE(plain.find("plain.svg:1: not an SVG file: <svg> is not in the SVG namespace"), std::string::npos) << plain;
  std::string kind = failure<ScriptError>([&] { load("c.js", "Engine.loadGeometry('notes.txt');"); });
  EXPECT_NE(kind.find("cannot load geometry from a .txt file"), std::string::npos) << kind;
  std::string arg = failure<ScriptError>([&] { load("d.js", "new Geometry().load(3);"); });
  EXPECT_NE(arg.find("Geometry.load takes a file name"), std::string::npos) << arg;
}

TEST_F(ExposedGeometry, TheHostHandsAShapeToACallbackByName) {
  std::string shape = write("shape.svg", kSquare);
  load("main.js",
       "var got = null, extent = null;\n"
       "function setShape(g) { got = g; extent = g.getValue(kGetBoundingBox); }\n"
       "Engine.exposeGeometry('Shape to fill', 'setShape');\n"
       "Engine.exposeGeometry('Leaf', function (g) {}, 'enableLeaf');\n");
  auto entries = exposedGeometry(runtime());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].label, "Shape to fill");
  EXPECT_TRUE(entries[0].isCallback);
  EXPECT_FALSE(entries[0].optional);
  EXPECT_TRUE(entries[1].optional);
  handExposedGeometry(runtime(), 0, shape, "--boundary");
  EXPECT_EQ(eval("got instanceof Geometry"), "true");
  EXPECT_EQ(eval("String(extent)"), "(1, 2),(5, 5)");
}

TEST_F(ExposedGeometry, AnExposedGeometryGetsTheShapeAsItsContent) {
  std::string shape = write("shape.svg", kSquare);
  load("main.js", "var g = new Geometry; g.addCircle(100); Engine.exposeGeometry('Obstacle', g);\n");
  EXPECT_FALSE(exposedGeometry(runtime()).at(0).isCallback);
  handExposedGeometry(runtime(), 0, shape, "--boundary");
  EXPECT_EQ(eval("String(g.getValue(kGetBoundingBox))"), "(1, 2),(5, 5)");
}

TEST_F(ExposedGeometry, ErrorsNameTheOptionOrTheCall) {
  std::string shape = write("shape.svg", kSquare);
  load("none.js", "var x = 1;");
  std::string none = failure<ScriptError>([&] { handExposedGeometry(runtime(), 0, shape, "--boundary"); });
  EXPECT_NE(none.find("--boundary: the scriptal exposes no geometry"), std::string::npos) << none;
  run("Engine.exposeGeometry('Shape', 'noSuchFunction');");
  std::string name = failure<ScriptError>([&] { handExposedGeometry(runtime(), 0, shape, "--boundary"); });
  EXPECT_NE(name.find("no function named noSuchFunction"), std::string::npos) << name;
  std::string bad = failure<ScriptError>([&] { run("Engine.exposeGeometry('Shape', 5);"); });
  EXPECT_NE(bad.find("expected a Geometry, a function or the name of a global function"), std::string::npos) << bad;
  std::string file = failure<ScriptError>([&] { handExposedGeometry(runtime(), 0, path("nofile.svg"), "--boundary"); });
  EXPECT_NE(file.find(path("nofile.svg") + " does not exist"), std::string::npos) << file;
}

}  // namespace
}  // namespace deco::test
