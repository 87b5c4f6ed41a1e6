// RenderAPI.genCylinder, setLight and setMaterial from a scriptal (src/script/js/
// generalized_cylinder.js): a module's genCylinder records one Mesh in order with its other calls,
// the Curve's counts decide the strips, and bad input — a light index beyond the last, an unknown
// face, profiles of different counts, a contour of zero length, a NaN frame — is a clear error
// naming the call at the scriptal's line (or, for the NaN, dropped with a warning), the runtime
// usable afterwards.
#include "script_test_support.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace deco::test {
namespace {

class GenCylinderScript : public ScriptTest {
 protected:
  // A module whose render runs `body` (api is the RenderAPI), drawn once.
  void drawOnce(const std::string& body) {
    load("cyl.js",
         "function M() {}\n"
         "M.prototype.produce = function () { return kDontCallAgain; };\n"
         "M.prototype.render = function (api) {\n" + body + "\n};\n"
         "Engine.addModule(new M);\n");
    step();
  }
  // The meshes of the frame's Mesh calls, in order.
  std::vector<MeshRef> meshes() const {
    std::vector<MeshRef> out;
    const auto& d = scene_.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i))
      if (static_cast<Op>(static_cast<int>(d[i])) == Op::Mesh) out.push_back(meshAt(scene_.frame.meshes, d[i + 1]));
    return out;
  }
  // The vertex and triangle counts of the frame's first Mesh.
  std::pair<double, double> firstMesh() const {
    std::vector<MeshRef> m = meshes();
    if (m.empty()) return {-1, -1};
    return {static_cast<double>(m[0]->positions.size()), static_cast<double>(m[0]->triangles.size() / 3)};
  }
  // The opcodes of the frame, in order (planar forms as their long forms).
  std::vector<Op> ops() const {
    std::vector<Op> out = frameOps();
    for (Op& op : out) op = longForm(op);
    return out;
  }
};

constexpr const char* kTwoPoints =
    "var p1 = new GenCylPoint(), f = new Frame3(); f.setPosition(0, 2, 0);\n"
    "var p2 = new GenCylPoint(f);\n";

TEST_F(GenCylinderScript, OneMeshInOrderWithTheOtherCalls) {
  drawOnce(std::string(kTwoPoints) + "api.Line(0, 0, 1, 1); api.genCylinder(p1, p2); api.Point(0, 0);");
  EXPECT_EQ(count(Op::Mesh), 1u);
  EXPECT_EQ(firstMesh(), (std::pair<double, double>{17.0 * 16, 16.0 * 16 * 2}));  // the defaults: a circle, 16 rings
  std::vector<Op> order = ops();
  auto line = std::find(order.begin(), order.end(), Op::Line), mesh = std::find(order.begin(), order.end(), Op::Mesh);
  ASSERT_NE(mesh, order.end());
  EXPECT_LT(line, mesh);
  EXPECT_EQ(*(mesh + 1), Op::Point);
}

// genCylinder tessellates straight into the mesh store: a big cylinder then a small one are two
// meshes of their own sizes, every index within its own vertices, and the module's saved calls
// hold the very meshes the frame holds, so a frame drawn from them (the render not called again)
// is the same and shares them.
TEST_F(GenCylinderScript, EachCallIsItsOwnMeshAndTheModuleKeepsIt) {
  load("cyl.js",
       "function M() {}\n"
       "M.prototype.produce = function () { return kDontCallAgain; };\n"
       "M.prototype.render = function (api) {\n" + std::string(kTwoPoints) +
           "var big = new Curve(); big.addCircle(1); big.setNumSegments(40);\n"
           "var long = new Curve(); long.addLine(new Vector2(1, 0), new Vector2(1, 1)); long.setNumSegments(30);\n"
           "p1.setContour(big); p1.addProfile(long);\n"
           "api.genCylinder(p1, p2);\n"
           "api.genCylinder(new GenCylPoint(), p2);\n"
           "return kDontCallAgain;\n};\n"
           "Engine.addModule(new M);\n");
  step();
  CommandData first = scene_.frame.data;
  std::vector<MeshRef> drawn = meshes();
  std::vector<std::pair<size_t, size_t>> counts;
  for (const MeshRef& m : drawn) {
    counts.push_back({m->positions.size(), m->triangles.size() / 3});
    EXPECT_LT(*std::max_element(m->triangles.begin(), m->triangles.end()), m->positions.size());
  }
  EXPECT_EQ(counts, (std::vector<std::pair<size_t, size_t>>{{31 * 40, 30 * 40 * 2}, {17 * 16, 16 * 16 * 2}}));
  step();
  EXPECT_EQ(scene_.frame.data, first);
  EXPECT_EQ(meshes(), drawn) << "the saved calls hold the frame's meshes themselves";
}

TEST_F(GenCylinderScript, ContourAndProfileCountsMakeTheStrips) {
  drawOnce(std::string(kTwoPoints) +
           "var a = new Frame2d(); a.setPosition(-0.5, 0); var b = new Frame2d(); b.setPosition(0.5, 0);\n"
           "var contour = new Curve(); contour.addBezier(a, b); contour.addLine(new Vector2(-0.5, 0));\n"
           "contour.setNumSegments(0, 10); contour.setNumSegments(1, 2);\n"
           "var profile = new Curve(); profile.addLine(new Vector2(1, 0), new Vector2(0.5, 1)); profile.setNumSegments(5);\n"
           "p1.setContour(contour); p1.addProfile(profile, 0);\n"
           "api.genCylinder(p1, p2);");
  // A closed contour of 12 segments (12 points around), 5 strips.
  EXPECT_EQ(firstMesh(), (std::pair<double, double>{6.0 * 12, 5.0 * 12 * 2}));
}

TEST_F(GenCylinderScript, LightsAndMaterialsAreRecorded) {
  drawOnce("var l = new Light(); l.setDirection(0, -1, 0); l.setDiffuse([1, 0.9, 0.8]); api.setLight(7, l);\n"
           "var m = new Material(); m.setDiffuse(new Vector3(1, 0, 0)); m.setShininess(40);\n"
           "api.setMaterial(kFrontAndBack, m); api.setMaterial(kBack, null);");
  EXPECT_EQ(count(Op::Light), 1u);
  EXPECT_EQ(count(Op::Material), 2u);
  const auto& d = scene_.frame.data;
  size_t at = 0;
  while (static_cast<Op>(static_cast<int>(d[at])) != Op::Light) at += commandLength(d, at);
  // index 7, shining down: it comes from +y.
  EXPECT_EQ(std::vector<double>(d.begin() + static_cast<long>(at) + 1, d.begin() + static_cast<long>(at) + 6),
            (std::vector<double>{7, -0.0, 1, -0.0, 0}));
}

// The colours arrive as given, as [r, g, b] arrays and as vectors (arrays were read as objects
// with no x, y, z and came out black: every lit picture was black).
TEST_F(GenCylinderScript, LightAndMaterialColoursArriveAsGiven) {
  drawOnce("var l = new Light(); l.setDiffuse([1, 0.5, 0.25]); l.setAmbient(new Vector3(0.1, 0.2, 0.3)); api.setLight(0, l);\n"
           "var m = new Material(); m.setDiffuse([1, 0, 0]); m.setAmbient(new Vector3(0, 0.5, 0)); m.setSpecular([0.25, 0.25, 0.25, 0.5]);\n"
           "api.setMaterial(kFront, m);");
  const auto& d = scene_.frame.data;
  size_t light = 0, material = 0;
  while (static_cast<Op>(static_cast<int>(d[light])) != Op::Light) light += commandLength(d, light);
  while (static_cast<Op>(static_cast<int>(d[material])) != Op::Material) material += commandLength(d, material);
  auto operands = [&](size_t at, size_t from, size_t n) {
    return std::vector<double>(d.begin() + static_cast<long>(at + 1 + from), d.begin() + static_cast<long>(at + 1 + from + n));
  };
  EXPECT_EQ(operands(light, 5, 3), (std::vector<double>{0.1, 0.2, 0.3}));   // ambient
  EXPECT_EQ(operands(light, 8, 3), (std::vector<double>{1, 0.5, 0.25}));    // diffuse
  EXPECT_EQ(operands(material, 2, 4), (std::vector<double>{0, 0.5, 0, 1}));  // ambient
  EXPECT_EQ(operands(material, 6, 4), (std::vector<double>{1, 0, 0, 1}));    // diffuse
  EXPECT_EQ(operands(material, 10, 4), (std::vector<double>{0.25, 0.25, 0.25, 0.5}));  // specular
}

TEST_F(GenCylinderScript, ALightIndexBeyondTheLastIsAnError) {
  EXPECT_EQ(errorOf("RenderAPI.setLight(8, new Light())"),
            "RangeError: RenderAPI.setLight: light index 8 is out of range (0 to 7)");
  EXPECT_EQ(errorOf("RenderAPI.setLight(-1, new Light())"),
            "RangeError: RenderAPI.setLight: light index -1 is out of range (0 to 7)");
  EXPECT_EQ(errorOf("RenderAPI.setLight(0, {})"), "TypeError: RenderAPI.setLight takes (index, light), a Light object");
  EXPECT_EQ(errorOf("RenderAPI.setMaterial(3, new Material())"),
            "TypeError: RenderAPI.setMaterial: the face must be kFront, kBack or kFrontAndBack");
  EXPECT_EQ(errorOf("new Material().setShininess(200)"),
            "RangeError: Material.setShininess: the exponent must be in [0, 128], not 200");
  EXPECT_EQ(errorOf("new Curve().setNumSegments(0, 4)"),
            "RangeError: Curve.setNumSegments: the curve has no primitive 0 (it has 0)");
  EXPECT_EQ(errorOf("new Curve().addLine(new Vector2(NaN, 0))"),
            "TypeError: Curve.addLine: a coordinate is NaN, infinite or missing");
}

TEST_F(GenCylinderScript, ProfilesOfDifferentCountsNameTheRule) {
  std::string message = failure<ScriptError>([&] {
    drawOnce(std::string(kTwoPoints) +
             "var a = new Curve(); a.addLine(new Vector2(1, 0), new Vector2(1, 1)); a.setNumSegments(8);\n"
             "var b = new Curve(); b.addLine(new Vector2(1, 0), new Vector2(2, 1)); b.setNumSegments(6);\n"
             "p1.addProfile(a, 0); p1.addProfile(b, 0.5);\n"
             "api.genCylinder@(p1, p2);");
  });
  EXPECT_EQ(firstLine(message), where("cyl.js") +
                                    ": Error: RenderAPI.genCylinder: the profiles have 8 and 6 segments: all profiles of a "
                                    "GenCylPoint need the same number (setNumSegments)");
  expectUsable();
}

TEST_F(GenCylinderScript, AContourOfZeroLengthIsAnError) {
  std::string message = failure<ScriptError>([&] {
    drawOnce(std::string(kTwoPoints) + "p2.setContour(new Curve());\napi.genCylinder@(p1, p2);");
  });
  EXPECT_EQ(firstLine(message),
            where("cyl.js") + ": Error: RenderAPI.genCylinder: the contour of the second control point has zero length");
  expectUsable();
}

TEST_F(GenCylinderScript, ANaNFrameIsDroppedWithAWarning) {
  drawOnce(std::string(kTwoPoints) + "f.setPosition(NaN, 0, 0); api.genCylinder(p1, new GenCylPoint(f)); api.genCylinder(p1, p2);");
  EXPECT_EQ(count(Op::Mesh), 1u);
  bool warned = false;
  for (auto& [level, text] : logs_) warned = warned || text.find("RenderAPI.genCylinder: a coordinate is NaN") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace deco::test
