// Issue 16, start-up: a run loads only the libraries its output needs, and evaluates only the
// prelude it needs. EGL and OpenGL ES are opened for a shaded PNG only (render/gl_functions.h),
// so a 2D run never maps them, and Cairo for a PNG, PDF or pattern fill only
// (render/cairo_functions.h), so an SVG run never maps it nor what it pulls in; the dynamic
// loader's own log (LD_DEBUG=files) says which libraries a process opened. Acorn and the operator rewrite are evaluated on first use
// (src/script/js/lazy.js): a run whose file comes from the rewrite cache never evaluates them,
// and sees the same globals. So are Topology and Symmetry, and the optional objects (Curve and
// the RenderAPI's genCylinder, Image, ModelAPI, MeshLoader, the pattern fill's entry), on the
// first use of one of their properties.
#include <gtest/gtest.h>

#include <string>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

constexpr const char* kLine = "function L() {}\nL.prototype.render = function (api) { api.Line(0, 0, 0, 1); };\n"
                              "Engine.addModule(new L());\n";
// A tetrahedron: 3D, so its .png is shaded through EGL.
constexpr const char* kTetrahedron = R"(function T() {}
T.prototype.render = function (api) {
  var a = new Vector3(1, 1, 1), b = new Vector3(-1, -1, 1), c = new Vector3(-1, 1, -1), d = new Vector3(1, -1, -1);
  api.Polygon([a, b, c]); api.Polygon([a, d, b]); api.Polygon([a, c, d]); api.Polygon([b, d, c]);
};
Engine.addModule(new T());
)";

// Says whether each lazy global is still waiting (a getter), then what a scriptal sees of them.
constexpr const char* kLazyGlobals = R"(function state(name) {
  var d = Object.getOwnPropertyDescriptor(globalThis, name);
  return name + (d.get ? " waits" : " loaded");
}
var names = Object.getOwnPropertyNames(globalThis);
Engine.message([state("acorn"), state("decoRewrite"), state("decoOriginalPosition")].join(", "));
Engine.message(typeof acorn.parse + " " + typeof decoRewrite + " " + typeof decoOriginalPosition + " " +
               decoOriginalPosition({}, 3, 4).line);
var d = Object.getOwnPropertyDescriptor(globalThis, "decoRewrite");
Engine.message([state("acorn"), state("decoRewrite"), d.writable, d.enumerable, d.configurable].join(", ") +
               (Object.getOwnPropertyNames(globalThis).length === names.length ? ", same names" : ", other names"));
Engine.addModule({ render: function (api) { api.Line(0, 0, 0, 1); } });
)";

// The same for Topology and Symmetry (topology.js and symmetry.js, one piece): waiting until the
// first read, then what a prelude evaluated at boot gives.
constexpr const char* kLazyTopology = R"(function state(name) {
  var d = Object.getOwnPropertyDescriptor(globalThis, name);
  return name + (d.get ? " waits" : " loaded");
}
var lazy = ["Topology", "Symmetry", "SymmetryTopology", "kFibonacciAngleInDegrees"];
var names = Object.getOwnPropertyNames(globalThis);
Engine.message(lazy.map(state).join(", "));
var a = { render: function (api) { api.Line(0, 0, 0, 1); } }, b = { render: function () {} };
Engine.addModule(a), Engine.addModule(b);
Topology.add(a, 1, b);
Engine.message(lazy.map(state).join(", ") + " " + Topology.getAll(a, 1).length + " " + typeof new Symmetry().addModule + " " +
               typeof SymmetryTopology.add + " " + kFibonacciAngleInDegrees.toFixed(3));
var d = Object.getOwnPropertyDescriptor(globalThis, "Symmetry");
Engine.message([d.writable, d.enumerable, d.configurable].join(", ") +
               (Object.getOwnPropertyNames(globalThis).length === names.length ? ", same names" : ", other names"));
)";

// A scriptal's own global of a lazy piece's name stays its own when the piece loads later.
constexpr const char* kOwnSymmetry = R"(function Symmetry() { return "mine"; }
var m = { render: function (api) { api.Line(0, 0, 0, 1); } };
Engine.addModule(m);
Topology.add(m, 1, m);
Engine.message(Symmetry() + " " + typeof SymmetryTopology.add + " " + Object.getOwnPropertyDescriptor(globalThis, "Symmetry").configurable);
)";

// The optional objects' pieces (generalized_cylinder.js, image.js, pattern_fill.js, model_api.js,
// mesh_loader.js): each property waits until one of its piece is used; then every property is
// what a prelude evaluated at boot gives, on the global object, the RenderAPI prototype and the
// user objects alike.
constexpr const char* kLazyObjects = R"(var proto = Object.getPrototypeOf(RenderAPI);
var lazy = [[globalThis, "Curve"], [globalThis, "GenCylPoint"], [globalThis, "Light"], [globalThis, "Material"],
            [proto, "genCylinder"], [proto, "setLight"], [proto, "setMaterial"], [globalThis, "Image"],
            [globalThis, "__decoLibraryImage"], [globalThis, "__decoEnterPatternFill"], [globalThis, "ModelAPI"],
            [__decoUserObjects, "MeshLoader"]];
function states() {
  return lazy.map(function (p) {
    var d = Object.getOwnPropertyDescriptor(p[0], p[1]);
    return p[1] + (d.get ? " waits" : " loaded " + (d.writable ? "w" : "") + (d.enumerable ? "e" : "") + (d.configurable ? "c" : ""));
  }).join(", ");
}
function counts() {
  return [globalThis, proto, __decoUserObjects].map(function (o) { return Object.getOwnPropertyNames(o).length; }).join(" ");
}
var before = counts();
Engine.message("before: " + states());
var c = new Curve();
c.addLine(new Vector2(0, 0), new Vector2(1, 0));
Engine.message("curve: " + states());
Engine.message("used: " + [c.primitiveCount(), typeof RenderAPI.setLight, typeof new Light().setDirection, typeof new Image().getSize,
                           typeof ModelAPI.chooseModel, typeof Engine.loadUserObject("MeshLoader", "loader").load,
                           typeof __decoEnterPatternFill].join(" "));
delete globalThis.loader;  // Engine.loadUserObject's global
Engine.message("after: " + states() + (counts() === before ? ", same names" : ", other names"));
Engine.addModule({ render: function (api) { api.Line(0, 0, 0, 1); } });
)";

// A scriptal's own definitions before those pieces load stay its own, where a prelude evaluated
// at boot would have left them: its function Curve, a RenderAPI method assigned to the global
// RenderAPI (that object's own property, the prototype's method untouched), a method it defined
// on the prototype.
constexpr const char* kOwnObjects = R"(function Curve() { return "my curve"; }
var proto = Object.getPrototypeOf(RenderAPI);
RenderAPI.setLight = function () { return "my light"; };
Object.defineProperty(proto, "setMaterial", { value: function () { return "my material"; }, writable: false });
Engine.message([Curve(), RenderAPI.setLight(), RenderAPI.hasOwnProperty("setLight"), typeof proto.setLight,
                proto.setLight === RenderAPI.setLight, RenderAPI.setMaterial(), typeof new GenCylPoint().setFrame,
                Object.getOwnPropertyDescriptor(proto, "setMaterial").writable].join(" "));
Engine.addModule({ render: function (api) { api.Line(0, 0, 0, 1); } });
)";

class StartUp : public CliFolder {
 protected:
  // The libraries the run's dynamic loader opened (its LD_DEBUG=files log).
  CliRun tracedRun(const std::string& args) { return runDeco(work(), args, root_, 120, "LD_DEBUG=files"); }
  static bool opened(const CliRun& r, const std::string& library) {
    return r.err.find("file=" + library) != std::string::npos;
  }
};

TEST_F(StartUp, A2DRunOpensNeitherEglNorOpenGlEs) {
  write("line.js", kLine);
  CliRun svg = tracedRun("run line.js -q -o line.svg");
  ASSERT_EQ(svg.exitCode, 0) << svg.err;
  ASSERT_TRUE(opened(svg, "libjavascriptcoregtk-4.1.so.0")) << "LD_DEBUG=files logs every library: " << svg.err;
  EXPECT_FALSE(opened(svg, "libEGL.so.1"));
  EXPECT_FALSE(opened(svg, "libGLESv2.so.2"));
  CliRun png = tracedRun("run line.js -q -o line.png");
  ASSERT_EQ(png.exitCode, 0) << png.err;
  EXPECT_FALSE(opened(png, "libEGL.so.1")) << "a 2D PNG is drawn by Cairo";
}

TEST_F(StartUp, AnSvgRunOpensNeitherCairoNorItsFontAndXLibraries) {
  write("line.js", kLine);
  CliRun svg = tracedRun("run line.js -q -o line.svg");
  ASSERT_EQ(svg.exitCode, 0) << svg.err;
  ASSERT_TRUE(opened(svg, "libjavascriptcoregtk-4.1.so.0")) << "LD_DEBUG=files logs every library: " << svg.err;
  for (const char* library : {"libcairo.so.2", "libfontconfig.so.1", "libpixman-1.so.0", "libX11.so.6"})
    EXPECT_FALSE(opened(svg, library)) << library;
}

TEST_F(StartUp, APngAndAPdfOpenCairoWhenTheyDraw) {
  write("line.js", kLine);
  for (const char* output : {"line.png", "line.pdf"}) {
    CliRun r = tracedRun(std::string("run line.js -q -o ") + output);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(opened(r, "libcairo.so.2")) << output;
    EXPECT_GT(std::filesystem::file_size(work() / output), 0u) << output;
  }
}

TEST_F(StartUp, AShadedPngOpensThemWhenItDraws) {
  write("t.js", kTetrahedron);
  CliRun r = tracedRun("run t.js -q --size 64x64 -o t.png");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(opened(r, "libEGL.so.1"));
  EXPECT_TRUE(opened(r, "libGLESv2.so.2"));
  EXPECT_TRUE(std::filesystem::exists(work() / "t.png"));
}

TEST_F(StartUp, AWarmRunEvaluatesNeitherAcornNorTheRewriteAndSeesTheSameGlobals) {
  write("g.js", kLazyGlobals);
  const std::string cache = "XDG_CACHE_HOME='" + (root_ / "cache").string() + "'";
  CliRun cold = runDeco(work(), "run g.js -o g.svg", root_, 120, cache);
  ASSERT_EQ(cold.exitCode, 0) << cold.err;
  EXPECT_NE(cold.err.find("acorn loaded, decoRewrite loaded, decoOriginalPosition loaded"), std::string::npos) << cold.err;
  CliRun warm = runDeco(work(), "run g.js -o g.svg", root_, 120, cache);
  ASSERT_EQ(warm.exitCode, 0) << warm.err;
  EXPECT_NE(warm.err.find("acorn waits, decoRewrite waits, decoOriginalPosition waits"), std::string::npos) << warm.err;
  for (const CliRun& r : {cold, warm}) {
    EXPECT_NE(r.err.find("function function function 3"), std::string::npos) << r.err;
    // As a prelude evaluated at boot declares it: a plain function, not deletable.
    EXPECT_NE(r.err.find("acorn loaded, decoRewrite loaded, true, true, false, same names"), std::string::npos) << r.err;
  }
}

TEST_F(StartUp, TopologyAndSymmetryWaitForTheirFirstUseAndThenAreThoseOfTheBoot) {
  write("t.js", kLazyTopology);
  CliRun r = deco("run t.js -o t.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Topology waits, Symmetry waits, SymmetryTopology waits, kFibonacciAngleInDegrees waits"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Topology loaded, Symmetry loaded, SymmetryTopology loaded, kFibonacciAngleInDegrees loaded 1 "
                       "function function 137.508"), std::string::npos) << r.err;
  // As symmetry.js's assignment globalThis.Symmetry = … makes it.
  EXPECT_NE(r.err.find("true, true, true, same names"), std::string::npos) << r.err;
}

TEST_F(StartUp, AScriptalsOwnGlobalOfALazyPieceStaysItsOwn) {
  write("s.js", kOwnSymmetry);
  CliRun r = deco("run s.js -o s.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("mine function false"), std::string::npos) << r.err;
}

TEST_F(StartUp, TheOptionalObjectsWaitForTheirFirstUseAndThenAreThoseOfTheBoot) {
  write("o.js", kLazyObjects);
  CliRun r = deco("run o.js -o o.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("before: Curve waits, GenCylPoint waits, Light waits, Material waits, genCylinder waits, setLight waits, "
                       "setMaterial waits, Image waits, __decoLibraryImage waits, __decoEnterPatternFill waits, "
                       "ModelAPI waits, MeshLoader waits"), std::string::npos) << r.err;
  // Curve's piece is GenCylPoint's, Light's and the RenderAPI methods' too; no other loaded.
  EXPECT_NE(r.err.find("curve: Curve loaded wec, GenCylPoint loaded wec, Light loaded wec, Material loaded wec, "
                       "genCylinder loaded wec, setLight loaded wec, setMaterial loaded wec, Image waits, "
                       "__decoLibraryImage waits, __decoEnterPatternFill waits, ModelAPI waits, MeshLoader waits"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("used: 1 function function function function function function"), std::string::npos) << r.err;
  // As their assignments (globalThis.Image = …, proto.setLight = …, kinds.MeshLoader = …) make them.
  EXPECT_NE(r.err.find("after: Curve loaded wec, GenCylPoint loaded wec, Light loaded wec, Material loaded wec, "
                       "genCylinder loaded wec, setLight loaded wec, setMaterial loaded wec, Image loaded wec, "
                       "__decoLibraryImage loaded wec, __decoEnterPatternFill loaded wec, ModelAPI loaded wec, "
                       "MeshLoader loaded wec, same names"), std::string::npos) << r.err;
}

TEST_F(StartUp, AScriptalsOwnDefinitionsBeforeAnOptionalPieceLoadsStayWhereTheBootLeftThem) {
  write("o.js", kOwnObjects);
  CliRun r = deco("run o.js -o o.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("my curve my light true function false my material function false"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace deco::test
