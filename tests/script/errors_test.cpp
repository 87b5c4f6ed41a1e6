// "Failure is contained" (DESIGN.md) for the script layer: every way a scriptal can fail —
// syntax, exceptions in produce / render / top level, bad return values, NaN coordinates,
// runaway loops and recursion, Engine.error, the module limit, missing files and APIs — is
// reported as `file:line:col: message` naming the user's own text (also on lines where the
// operator rewrite inserted calls before the failing spot), with the scriptal's stack, and the
// runtime stays usable afterwards.
//
// Columns are JavaScriptCore's: 1-based, at the "divot" of the failing expression — the `(` of
// a call, the `.` of a member access, the end of an unknown identifier; syntax errors (acorn)
// point at the offending token. The '@' in each scriptal marks the expected position.
#include <gtest/gtest.h>

#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptErrors = ScriptTest;

// A module constructor `Name` whose produce / render bodies are given.
std::string moduleSource(const std::string& name, const std::string& produce, const std::string& render) {
  std::string s = "function " + name + "() {}\n";
  if (!produce.empty()) s += name + ".prototype.produce = function (engine) {\n" + produce + "\n};\n";
  if (!render.empty()) s += name + ".prototype.render = function (api) {\n" + render + "\n};\n";
  return s + "Engine.addModule(new " + name + ");\n";
}

TEST_F(ScriptErrors, SyntaxErrorNamesTheOffendingToken) {
  std::string message = failure<ScriptError>([&] { load("bad.js", "var a = 1;\nvar b = @;\n"); });
  EXPECT_EQ(message, where("bad.js") + ": Unexpected token");
  expectUsable();
}

TEST_F(ScriptErrors, SyntaxErrorWithoutAColumnNamesFileAndLine) {
  // JSC's own SyntaxErrors (for text acorn accepted) carry a line but no column.
  EXPECT_EQ(eval("__decoFormatError({sourceURL: \"f.js\", line: 3, name: \"SyntaxError\", message: \"m\"})"),
            "f.js:3: SyntaxError: m");
}

TEST_F(ScriptErrors, ExceptionInProduceHasThePositionOfTheThrowAndTheStack) {
  load("tree.js",
       "function grow(depth) {\n"
       "  throw new Error@(\"boom \" + depth);\n"
       "}\n" +
           moduleSource("Tree", "  grow(3);", ""));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("tree.js") + ": Error: boom 3");
  EXPECT_NE(message.find("\n    at grow (" + where("tree.js") + ")"), std::string::npos) << message;
  EXPECT_NE(message.find("\n    at " + path("tree.js") + ":6:7"), std::string::npos) << message;  // the call in produce
  EXPECT_EQ(message.find("deco:"), std::string::npos) << "prelude frames are hidden: " << message;
  expectUsable();
}

TEST_F(ScriptErrors, ExceptionInRender) {
  load("leaf.js", moduleSource("Leaf", "", "  api.Line(0, 0, 1, 1); undefinedThing@();"));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("leaf.js") + ": ReferenceError: Can't find variable: undefinedThing");
  expectUsable();
}

TEST_F(ScriptErrors, ExceptionAtTopLevel) {
  std::string message = failure<ScriptError>([&] { load("top.js", "var a = 1;\nvar o = {};\no.missing@();\n"); });
  EXPECT_EQ(firstLine(message).rfind(where("top.js") + ": TypeError: o.missing is not a function", 0), 0u) << message;
  expectUsable();
}

TEST_F(ScriptErrors, GarbageReturnValueNamesTheConstructorAndMethod) {
  struct Case {
    const char* produce;
    const char* render;
    const char* expected;
  };
  for (const Case& c : {Case{"  return \"abc\";", "", "Tree.produce returned \"abc\";"},
                        Case{"  return {};", "", "Tree.produce returned an object;"},
                        Case{"  return 42;", "", "Tree.produce returned 42;"},
                        Case{"", "  return [];", "Tree.render returned an array;"}}) {
    start();
    load("tree.js", moduleSource("Tree", c.produce, c.render));
    std::string message = failure<ScriptError>([&] { step(); });
    EXPECT_EQ(message, path("tree.js") + ": " + c.expected + " expected kCallAgain, kDontCallAgain or nothing");
    expectUsable();
  }
}

TEST_F(ScriptErrors, NaNCoordinateIsReportedAtTheRenderCall) {
  load("nan.js", moduleSource("Leaf", "", "  api.Line@(NaN, 0, 0, 1);"));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("nan.js") + ": TypeError: RenderAPI.Line: a coordinate is NaN, infinite or missing");
  expectUsable();
}

TEST_F(ScriptErrors, EndlessLoopInProduceIsStoppedAsARunaway) {
  start(stepLimit(0.2));
  load("spin.js", moduleSource("Spin", "  var i = 0;\n  while (true) { i++; }", ""));
  std::string message = failure<ScriptError>([&] { step(); });
  // JavaScriptCore's stack at the stop has lines, no columns.
  EXPECT_EQ(firstLine(message), path("spin.js") + ":4: runaway script: a step ran longer than 0.2 s");
  expectUsable();
}

TEST_F(ScriptErrors, EndlessLoopAtTopLevelIsStoppedAsARunaway) {
  start(stepLimit(0.2));
  std::string message = failure<ScriptError>([&] { load("spin.js", "var x = 0;\n  for (;;) { x++; }\n"); });
  EXPECT_EQ(firstLine(message).rfind(path("spin.js") + ":2: runaway script:", 0), 0u) << message;
  expectUsable();
}

TEST_F(ScriptErrors, InfiniteRecursionIsARangeErrorNotACrash) {
  start(stepLimit(0.2));
  load("deep.js", "function deep(n) { return deep@(n); }\n" + moduleSource("Deep", "  deep(0);", ""));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("deep.js") + ": RangeError: Maximum call stack size exceeded.");
  EXPECT_NE(message.find("\n    at deep (" + where("deep.js") + ")\n    ... the frame above "), std::string::npos)
      << "repeated frames are collapsed: " << message;
  EXPECT_LT(message.size(), 2000u);
  expectUsable();
}

TEST_F(ScriptErrors, RecursiveIncludeIsOneRangeError) {
  std::string message = failure<ScriptError>([&] { load("self.js", "var n = 1;\nEngine.evalFile@(\"self.js\");\n"); });
  EXPECT_EQ(firstLine(message), where("self.js") + ": RangeError: Maximum call stack size exceeded.");
  EXPECT_LT(message.size(), 2000u) << "each level must not wrap the message again";
  expectUsable();
}

TEST_F(ScriptErrors, EnginePassInsideAModuleIsRefused) {
  // The engine's passes are not reentrant (a nested render pass recursed without bound).
  load("nested.js", moduleSource("Nested", "", "  Engine.render@(api);"));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("nested.js") + ": Error: Engine.render() cannot run inside a module's produce or render");
  start();
  load("nested.js", moduleSource("Nested", "  Engine.produce@();", ""));
  message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("nested.js") + ": Error: Engine.produce() cannot run inside a module's produce or render");
  expectUsable();
}

TEST_F(ScriptErrors, EngineErrorJoinsItsArguments) {
  std::string message = failure<ScriptError>([&] { load("err.js", "var a = 1;\n  Engine.error@(\"x\", 1);\n"); });
  EXPECT_EQ(firstLine(message), where("err.js") + ": error: x1");
  expectUsable();
}

TEST_F(ScriptErrors, ModuleLimitIsAnEngineErrorAtTheAddModule) {
  start({}, EngineLimits{1000});
  load("cells.js", moduleSource("Cell", "  Engine.addModule@(new Cell);", ""));
  std::string message = failure<EngineError>([&] {
    for (int i = 0; i < 20; ++i) step();
  });
  EXPECT_EQ(firstLine(message), where("cells.js") +
                                    ": Error: module limit of 1000 reached: the scriptal keeps adding modules (raise it "
                                    "with --max-modules)");
  expectUsable();
}

TEST_F(ScriptErrors, MissingFileIsAnInputError) {
  std::string message = failure<InputError>([&] { runtime().load(path("missing.js")); });
  EXPECT_EQ(message.rfind(path("missing.js") + ": cannot read", 0), 0u) << message;
  expectUsable();
}

TEST_F(ScriptErrors, CallingAnApiThatDoesNotExistIsATypeErrorAtThatLine) {
  load("api.js", moduleSource("Leaf", "", "  api.Line(0, 0, 1, 1);\n  api.NoSuchThing@(1, 2);"));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message).rfind(where("api.js") + ": TypeError: api.NoSuchThing is not a function", 0), 0u) << message;
  message = failure<ScriptError>([&] { load("engine.js", "var a = 1;\nSystem.noSuchMethod@();\n"); });
  EXPECT_EQ(firstLine(message).rfind(where("engine.js") + ": TypeError: System.noSuchMethod is not a function", 0), 0u)
      << message;
  expectUsable();
}

TEST_F(ScriptErrors, ColumnsStayRightAfterCallsTheRewriteInserted) {
  const std::string vectors = "var v1 = new Vector3(1, 2, 3), v2 = new Vector3(1, 1, 1);\n";
  struct Case {
    const char* line;  // the failing line, '@' at the expected column
    const char* error;
  };
  for (const Case& c : {
           Case{"var a = v1 + v2; null@.x;", "TypeError: null is not an object (evaluating 'null.x')"},
           Case{"var s = v1 * 2 - v2 / 4 == v1; s += -v1 * 3; var o = null; var q = o@.p;",
                "TypeError: null is not an object (evaluating 'o.p')"},
           Case{"var arr = [v1]; arr[0] *= 2; arr[0] += v2 * (v1 - v2); undefinedThing@;",
                "ReferenceError: Can't find variable: undefinedThing"},
           Case{"function f(p) { return p + v1; } var r = f(v2) * 2; Engine.error@(\"at \", r);", "error: at (4, 6, 8)"},
       }) {
    start();
    std::string message = failure<ScriptError>([&] { load("cols.js", vectors + c.line + "\n"); });
    EXPECT_EQ(firstLine(message), where("cols.js") + ": " + c.error) << c.line;
  }
  expectUsable();
}

}  // namespace
}  // namespace deco::test
