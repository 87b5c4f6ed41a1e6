// The scriptal-facing Symmetry and SymmetryTopology (src/script/js/symmetry.js) in a real
// runtime: construction with and without parentheses, set / setSymmetry and their errors,
// membership kept bidirectional in SymmetryTopology and in the engine, children joining their
// parent's symmetry, nesting, and the copies drawn.
#include <gtest/gtest.h>

#include "core/constants.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptSymmetry = ScriptTest;

const char* kDot =
    "function Dot(x) { this.x = x; Engine.addModule(this); }\n"
    "Dot.prototype.render = function (api) { api.Point(new Vector3(this.x, 0, 0)); };\n";

TEST_F(ScriptSymmetry, ConstructionAndSet) {
  run("var a = new Symmetry, b = new Symmetry(), c = Symmetry();");
  EXPECT_EQ(eval("a instanceof Symmetry && b instanceof Symmetry && c instanceof Symmetry"), "true");
  EXPECT_EQ(eval("a.set(kSymmetryRotation, 4) === a && a.setSymmetry(kSymmetryWallpaperP4M, 2) === a"), "true");
  run("a.set(kSymmetryTranslation, 3, 2, new Frame2, kTransformToLocal);"
      "a.set(kSymmetryDilativeRotation, 5, 0, kFibonacciAngleInDegrees, 1, 0.9, new Frame2d, '');"
      "a.set('SymmetryFriezeGlideReflection', 1.5);"
      "a.set(kSymmetryTranslation, 3, 2, 'transform to local'); a.set(kSymmetryTranslation, 3, 2, kFirstMatrixIsIdentity);");
  EXPECT_EQ(eval("kFibonacciAngleInDegrees"), "137.50776405003785");
}

TEST_F(ScriptSymmetry, BadParametersNameTheMethodAndTheType) {
  run("var s = new Symmetry;");
  auto message = [&](const std::string& call) { return firstLine(failure<ScriptError>([&] { run(call); })); };
  EXPECT_EQ(message("s.set(kSymmetryWallpaperP4, 1, 2);"),
            path("inline.js") + ":1:6: TypeError: Symmetry.set: kSymmetryWallpaperP4: a square lattice has vStep = uStep, got uStep 1 and vStep 2");
  EXPECT_EQ(message("s.setSymmetry(999);"),
            path("inline.js") + ":1:14: TypeError: Symmetry.setSymmetry: unknown symmetry type 999 (expected a kSymmetry… constant)");
  EXPECT_NE(message("s.set(kSymmetryTranslation, 'four', 2);").find("Symmetry.set: parameter 2 is \"four\"; expected a number or a frame"),
            std::string::npos);
  EXPECT_NE(message("s.set(kSymmetryRotation, 4, 'four');").find("Symmetry.set: unknown constant \"four\""), std::string::npos);
  EXPECT_NE(message("s.set(kSymmetryRotation, 3, new Frame2, kRender);").find("local must be"), std::string::npos);
  EXPECT_NE(message("s.set(kSymmetryRotation);").find("kSymmetryRotation: expected 1 numeric parameter, got 0"),
            std::string::npos);
  EXPECT_NE(message("s.addModule(s);").find("Symmetry.addModule: this Symmetry is not in the engine"), std::string::npos);
  expectUsable();
}

TEST_F(ScriptSymmetry, MembershipIsBidirectional) {
  run(kDot);
  run("var s = new Symmetry; s.set(kSymmetryRotation, 3); Engine.addModule(s);"
      "var a = new Dot(1), b = new Dot(2), c = new Dot(3); s.addModule(a);"
      "SymmetryTopology.add(s, kSymmetryLabel, b);");  // from the symmetry's side
  EXPECT_EQ(eval("SymmetryTopology.isConnected(a, kSymmetryLabel, s) && SymmetryTopology.isConnected(s, kSymmetryLabel, a)"),
            "true");
  EXPECT_EQ(eval("SymmetryTopology.isConnected(b, kSymmetryLabel, s)"), "true");
  EXPECT_EQ(engine().moduleSymmetry(2), 1u);
  EXPECT_EQ(engine().moduleSymmetry(3), 1u);
  EXPECT_EQ(engine().moduleSymmetry(4), 0u);
  step();
  EXPECT_EQ(count(Op::DrawInstance), 3u);  // the instance drawn at the first matrix, then two more
  run("SymmetryTopology.remove(a, kSymmetryLabel, s);");
  EXPECT_EQ(eval("SymmetryTopology.isConnected(s, kSymmetryLabel, a)"), "false");
  EXPECT_EQ(engine().moduleSymmetry(2), 0u);
  run("SymmetryTopology.remove(s, kSymmetryLabel, b);");
  EXPECT_EQ(eval("SymmetryTopology.isConnected(b, kSymmetryLabel, s)"), "false");
  EXPECT_EQ(engine().moduleSymmetry(3), 0u);
  // Joining another symmetry leaves the first.
  run("var t = new Symmetry; Engine.addModule(t); s.addModule(c); t.addModule(c);");
  EXPECT_EQ(engine().moduleSymmetry(4), 5u);
  EXPECT_EQ(eval("SymmetryTopology.getAll(s, kSymmetryLabel).length + ' ' + SymmetryTopology.getAll(c, kSymmetryLabel).length + ' ' +"
                 "SymmetryTopology.isConnected(t, kSymmetryLabel, c)"),
            "0 1 true");
}

TEST_F(ScriptSymmetry, ChildrenJoinTheirParentsSymmetry) {
  run(kDot);
  run("function Seed() { Engine.addModule(this); }"
      "Seed.prototype.produce = function () { this.child = new Dot(5); return kDontCallAgain; };"
      "var s = new Symmetry; s.set(kSymmetryPointReflection); Engine.addModule(s);"
      "var seed = new Seed; s.addModule(seed);");
  step();
  EXPECT_EQ(eval("SymmetryTopology.isConnected(seed.child, kSymmetryLabel, s) && "
                 "SymmetryTopology.isConnected(s, kSymmetryLabel, seed.child)"),
            "true");
  EXPECT_EQ(engine().moduleSymmetry(3), 1u);
  EXPECT_EQ(eval("SymmetryTopology.getAll(s, kSymmetryLabel).length + ' ' + SymmetryTopology.getAll(seed.child, kSymmetryLabel).length"),
            "2 1");  // each connection once
}

TEST_F(ScriptSymmetry, SymmetriesNestAndCannotContainThemselves) {
  run(kDot);
  run("var outer = new Symmetry, inner = new Symmetry; outer.set(kSymmetryTranslation, 2, 10);"
      "inner.set(kSymmetryRotation, 3); Engine.addModule(outer); Engine.addModule(inner);"
      "outer.addModule(inner); var d = new Dot(1); inner.addModule(d);");
  EXPECT_EQ(engine().moduleSymmetry(2), 1u);
  EXPECT_EQ(engine().moduleSymmetry(3), 2u);
  EXPECT_EQ(eval("SymmetryTopology.getAll(outer, kSymmetryLabel).length + ' ' + SymmetryTopology.getAll(inner, kSymmetryLabel).length"),
            "1 2");
  step();
  EXPECT_EQ(count(Op::DrawInstance), 2u);  // the outer copies; the inner ones are inside its instance
  EXPECT_EQ(scene_.instances.size(), 2u);
  EXPECT_NE(failure<EngineError>([&] { run("inner.addModule(outer);"); }).find("the symmetry would contain itself"),
            std::string::npos);
  EXPECT_EQ(engine().moduleSymmetry(1), 0u);
}

TEST_F(ScriptSymmetry, RemovingModulesEndsTheirMembership) {
  run(kDot);
  run("var s = new Symmetry; s.set(kSymmetryRotation, 2); Engine.addModule(s);"
      "var a = new Dot(1), b = new Dot(2); s.addModule(a); s.addModule(b); Engine.removeModule(a);");
  EXPECT_EQ(eval("SymmetryTopology.getAll(s, kSymmetryLabel).length"), "1");
  step();
  EXPECT_EQ(count(Op::DrawInstance), 2u);
  run("Engine.removeModule(s);");
  EXPECT_EQ(eval("SymmetryTopology.getAll(b, kSymmetryLabel).length"), "0");
  EXPECT_EQ(engine().moduleSymmetry(3), 0u);
  step();
  EXPECT_EQ(count(Op::DrawInstance), 0u);
  EXPECT_EQ(count(Op::Point), 1u);  // b, drawn plainly
}

}  // namespace
}  // namespace deco::test
