// Colours as the shipped tools set them (docs/scriptal-api.md, "RenderAPI additions" and
// "Geometry additions"): RenderAPI.Color without a kind — (r, g, b[, a]) or (vector[, a]) — sets
// the stroke and the fill colour; Geometry.setColor recolours the whole geometry, the primitives
// already in it (drawn or loaded) and those added later, and setColor(vector) sets both colours.
// Each test reads the style every primitive is drawn with, replaying what a step recorded.
#include <gtest/gtest.h>

#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "render/state_tracking_api.h"
#include "script_test_support.h"

namespace deco {
// Colours in failure messages as (r, g, b, a).
void PrintTo(const Color& c, std::ostream* os) { *os << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ")"; }
}  // namespace deco

namespace deco::test {
namespace {

// The style in force at each primitive, in drawing order.
struct StyleLog : StateTrackingAPI {
  std::vector<Style> styles;
  void line(Vector3, Vector3) override { styles.push_back(state_.style()); }
  void circle(Vector3, double) override { styles.push_back(state_.style()); }
  void polygon(std::span<const Vector3>) override { styles.push_back(state_.style()); }
  void bezier(Vector3, Vector3, Vector3, Vector3, double, double) override { styles.push_back(state_.style()); }
};

class Colors : public ScriptTest {
 protected:
  // Runs `setup`, then one step whose only module renders `call` with `api`, and returns the
  // style of each primitive drawn.
  std::vector<Style> drawn(const std::string& setup, const std::string& call) {
    run(setup + "\nfunction Show() {}\n"
        "Show.prototype.produce = function () { return kDontCallAgain; };\n"
        "Show.prototype.render = function (api) { " + call + " };\n"
        "Engine.addModule(new Show);");
    step();
    StyleLog log;
    replay(scene_.frame, log);
    return log.styles;
  }
};

const Color kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1}, kNone{0, 0, 0, 0};

TEST_F(Colors, ColorWithoutAKindSetsTheStrokeAndTheFill) {
  auto styles = drawn("var red = new Vector3(1, 0, 0);",
                      "api.Color(0, 1, 0); api.Line(0, 0, 1, 1);"        // (r, g, b)
                      "api.Color(0.5, 0, 1, 0.5); api.Circle(1);"        // (r, g, b, a)
                      "api.Color(red); api.Circle(2);"                   // (vector)
                      "api.Color(red, 0.25); api.Circle(3);");           // (vector, a)
  ASSERT_EQ(styles.size(), 4u);
  EXPECT_EQ(styles[0].stroke, kGreen);
  EXPECT_EQ(styles[0].fill, kGreen);
  EXPECT_EQ(styles[1].stroke, (Color{0.5, 0, 1, 0.5}));
  EXPECT_EQ(styles[1].fill, (Color{0.5, 0, 1, 0.5}));
  EXPECT_EQ(styles[2].stroke, kRed);
  EXPECT_EQ(styles[2].fill, kRed);
  EXPECT_EQ(styles[3].stroke, (Color{1, 0, 0, 0.25}));
  EXPECT_EQ(styles[3].fill, (Color{1, 0, 0, 0.25}));
}

TEST_F(Colors, ColorWithAKindSetsThatColourOnly) {
  auto styles = drawn("",
                      "api.Color(kStrokeColor, 1, 0, 0); api.Color(kFillColor, 0, 0, 1); api.Line(0, 0, 1, 1);"
                      "api.Color(kFillColor, new Vector3(0, 1, 0), 0.5); api.Circle(1);"
                      "api.Color(kStrokeColor, 0, 1, 0, 1); api.Circle(2);"
                      "api.Color(1, 0, 0, 1); api.Circle(3);");   // four numbers, the first 0 or 1: a kind
  ASSERT_EQ(styles.size(), 4u);
  EXPECT_EQ(styles[0].stroke, kRed);
  EXPECT_EQ(styles[0].fill, kBlue);
  EXPECT_EQ(styles[1].stroke, kRed);
  EXPECT_EQ(styles[1].fill, (Color{0, 1, 0, 0.5}));
  EXPECT_EQ(styles[2].stroke, kGreen);
  EXPECT_EQ(styles[2].fill, (Color{0, 1, 0, 0.5}));
  EXPECT_EQ(styles[3].stroke, kGreen);
  EXPECT_EQ(styles[3].fill, (Color{0, 0, 1, 1}));
}

TEST_F(Colors, SetColorRecoloursThePrimitivesAlreadyInTheGeometry) {
  // The symmetry brush's black square: built first, coloured afterwards — a filled polygon with
  // no stroke, not a hollow outline.
  auto styles = drawn("var square = new Geometry();\n"
                      "square.addPolygon([new Vector2(0, 0), new Vector2(1, 0), new Vector2(1, 1), new Vector2(0, 1)], 4);\n"
                      "square.setColor(kStrokeColor, 0, 0, 0, 0);\n"
                      "square.setColor(kFillColor, new Vector3(0, 0, 1));",
                      "square.render(api);");
  ASSERT_EQ(styles.size(), 1u);
  EXPECT_EQ(styles[0].stroke, kNone);
  EXPECT_EQ(styles[0].fill, kBlue);
}

TEST_F(Colors, SetColorRecoloursALoadedSymbolAndWhatIsAddedLater) {
  write("symbol.svg",
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">"
        "<rect x=\"1\" y=\"1\" width=\"3\" height=\"3\" fill=\"red\" stroke=\"green\"/>"
        "<circle cx=\"7\" cy=\"7\" r=\"2\" fill=\"green\" stroke=\"red\"/></svg>");
  auto styles = drawn("var symbol = Engine.loadGeometry(\"" + path("symbol.svg") + "\");\n"
                      "symbol.setColor(new Vector3(0, 0, 1));\n"     // no kind: stroke and fill
                      "symbol.addCircle(new Vector2(5, 5), 1);",       // added after: blue too
                      "symbol.render(api);");
  ASSERT_EQ(styles.size(), 3u);
  for (const Style& s : styles) {
    EXPECT_EQ(s.stroke, kBlue);
    EXPECT_EQ(s.fill, kBlue);
  }
}

TEST_F(Colors, SetColorOfOneKindKeepsTheOtherKindsColours) {
  // Only the stroke is recoloured: the loaded fills stay, the last setColor of a kind wins, and
  // a copy keeps the colours of the geometry it copies.
  write("symbol.svg",
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">"
        "<rect x=\"1\" y=\"1\" width=\"3\" height=\"3\" fill=\"red\"/>"
        "<rect x=\"5\" y=\"5\" width=\"3\" height=\"3\" fill=\"lime\"/></svg>");
  auto styles = drawn("var symbol = Engine.loadGeometry(\"" + path("symbol.svg") + "\");\n"
                      "symbol.setColor(kStrokeColor, 1, 0, 0);\n"
                      "symbol.setColor(kStrokeColor, new Vector3(0, 0, 1));\n"
                      "var copy = new Geometry(symbol);",
                      "copy.render(api);");
  ASSERT_EQ(styles.size(), 2u);
  EXPECT_EQ(styles[0].stroke, kBlue);
  EXPECT_EQ(styles[0].fill, kRed);
  EXPECT_EQ(styles[1].stroke, kBlue);
  EXPECT_EQ(styles[1].fill, kGreen);
}

}  // namespace
}  // namespace deco::test
