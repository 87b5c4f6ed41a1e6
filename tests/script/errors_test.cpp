// docs/architecture.md "Failure is contained", for the script layer: every way a scriptal can
// fail — syntax, exceptions in produce / render / top level, bad return values, NaN coordinates,
// runaway loops and recursion, Engine.error, the module limit, missing files and APIs — is
// reported as `file:line:col: message` naming the user's own text (also on lines where the
// operator rewrite inserted calls before the failing spot), with the scriptal's stack, the same
// position and frames as fields (ScriptPosition, script/script_error.h), and the runtime stays
// usable afterwards.
//
// Columns are JavaScriptCore's: 1-based, at the "divot" of the failing expression — the `(` of
// a call, the `.` of a member access, the end of an unknown identifier; syntax errors (acorn)
// point at the offending token. The '@' in each scriptal marks the expected position.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/resident_memory.h"
#include "script/exposed_geometry.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptErrors = ScriptTest;

// The position that what `f` throws carries as fields (script_error.h), caught as a host catches
// it; fails the test when it throws none or one without a position.
template <class F>
ScriptPosition positionOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    if (const ScriptPosition* where = scriptPositionOf(e)) return *where;
    ADD_FAILURE() << "no position: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected an exception";
  return {};
}

// "file:line:col" ("file:line" without a column) of a position or a frame, as where() gives it.
template <class P>
std::string at(const P& p) {
  return p.file + ":" + std::to_string(p.line) + (p.column ? ":" + std::to_string(p.column) : "");
}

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
  EXPECT_EQ(eval("__decoFormatError({sourceURL: \"f.js\", line: 3, name: \"SyntaxError\", message: \"m\"}).text"),
            "f.js:3: SyntaxError: m");
  EXPECT_EQ(eval("JSON.stringify(__decoFormatError({sourceURL: \"f.js\", line: 3, name: \"SyntaxError\", message: \"m\"}))"),
            R"({"text":"f.js:3: SyntaxError: m","file":"f.js","line":3,"column":0,"stack":[]})");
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

TEST_F(ScriptErrors, AnExceptionCarriesItsPositionAndStackAsFields) {
  load("tree.js",
       "function grow(depth) {\n"
       "  throw new Error@(\"boom \" + depth);\n"
       "}\n" +
           moduleSource("Tree", "  grow(3);", ""));
  ScriptPosition p = positionOf([&] { step(); });
  EXPECT_EQ(at(p), where("tree.js"));
  ASSERT_EQ(p.stack.size(), 2u);
  EXPECT_EQ(p.stack[0].function, "grow");
  EXPECT_EQ(at(p.stack[0]), where("tree.js"));
  EXPECT_EQ(p.stack[1].function, "") << "an anonymous function, as the text shows it";
  EXPECT_EQ(at(p.stack[1]), path("tree.js") + ":6:7");
  expectUsable();
}

TEST_F(ScriptErrors, EveryKindOfFailureCarriesThePositionItsMessageNames) {
  struct Case {
    const char* file;
    const char* source;  // '@' at the expected position
  };
  for (const Case& c : {Case{"syntax.js", "var a = 1;\nvar b = @;\n"},
                        Case{"num.js", "var a = 1;\n  @throw 42;\n"},
                        Case{"top.js", "var o = {};\no.missing@();\n"},
                        Case{"err.js", "var a = 1;\n  Engine.error@(\"x\", 1);\n"},
                        Case{"cols.js", "var v = new Vector3(1, 2, 3) + new Vector3(1, 1, 1); null@.x;\n"}}) {
    start();
    std::string message;
    ScriptPosition p = positionOf([&] {
      try {
        load(c.file, c.source);
      } catch (const ScriptError& e) {
        message = e.what();
        throw;
      }
    });
    EXPECT_EQ(at(p), where(c.file)) << c.source;
    EXPECT_EQ(firstLine(message).rfind(at(p) + ": ", 0), 0u) << "the text names the same place: " << message;
  }
  expectUsable();
}

TEST_F(ScriptErrors, DeepRecursionListsTheRepeatedFrameOnce) {
  start(stepLimit(0.2));
  load("deep.js", "function deep(n) { return deep@(n); }\n" + moduleSource("Deep", "  deep(0);", ""));
  ScriptPosition p = positionOf([&] { step(); });
  EXPECT_EQ(at(p), where("deep.js"));
  ASSERT_FALSE(p.stack.empty());
  EXPECT_EQ(p.stack[0].function, "deep");
  EXPECT_LT(p.stack.size(), 5u) << "not a hundred frames of deep";
  for (size_t i = 1; i < p.stack.size(); ++i) EXPECT_FALSE(p.stack[i] == p.stack[i - 1]) << "frame " << i;
  expectUsable();
}

TEST_F(ScriptErrors, ARunawayCarriesItsLineAndNoColumn) {
  start(stepLimit(0.2));
  load("spin.js", moduleSource("Spin", "  var i = 0;\n  while (true) { i++; }", ""));
  ScriptPosition p = positionOf([&] { step(); });
  EXPECT_EQ(p.file, path("spin.js"));
  EXPECT_EQ(p.line, 4);
  EXPECT_EQ(p.column, 0);
  ASSERT_FALSE(p.stack.empty());
  EXPECT_EQ(at(p.stack[0]), path("spin.js") + ":4");
  expectUsable();
}

TEST_F(ScriptErrors, TheModuleLimitCarriesThePositionOfTheAddModule) {
  start({}, EngineLimits{1000});
  load("cells.js", moduleSource("Cell", "  Engine.addModule@(new Cell);", ""));
  ScriptPosition p = positionOf([&] {
    for (int i = 0; i < 20; ++i) step();
  });
  EXPECT_EQ(at(p), where("cells.js"));
  expectUsable();
}

TEST_F(ScriptErrors, AFailureThatNamesNoLineCarriesNoPosition) {
  load("tree.js", moduleSource("Tree", "  return 42;", ""));
  ScriptPosition p = positionOf([&] { step(); });
  EXPECT_EQ(p.file, "");
  EXPECT_EQ(p.line, 0);
  EXPECT_TRUE(p.stack.empty());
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

// Strict (deco --strict): a NaN coordinate ends the run at the scriptal's render call.
TEST_F(ScriptErrors, StrictNaNCoordinateIsReportedAtTheRenderCall) {
  RuntimeOptions strict;
  strict.strict = true;
  start(strict);
  load("nan.js", moduleSource("Leaf", "", "  api.Line@(NaN, 0, 0, 1);"));
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(firstLine(message), where("nan.js") + ": TypeError: RenderAPI.Line: a coordinate is NaN, infinite or missing");
  expectUsable();
}

// Not strict (Flash's behaviour): each call with a NaN, infinite or missing number is dropped,
// a transform's with the primitives drawn under it up to its popMatrix, and the first one of the
// run is one warning naming its file:line; the finite primitives are drawn.
TEST_F(ScriptErrors, NaNCoordinateDropsThePrimitiveWithOneWarningPerRun) {
  load("nan.js", moduleSource("Leaf", "  return kCallAgain;",
                              "  api.Line@(NaN, 0, 0, 1);\n"
                              "  api.Line(0, 0, 0, 1);\n"
                              "  api.Circle(this.x, 0, 0, 1);\n"
                              "  api.Polygon([new Vector2(0, 0), new Vector2(1, Infinity), new Vector2(1, 1)]);\n"
                              "  api.Color(kStrokeColor, NaN, 0, 0);\n"
                              "  api.pushMatrix(); api.rotate(undefined); api.Circle(1); api.Line(0, 0, 1, 1); api.popMatrix();\n"
                              "  api.Circle(2);"));
  step();
  EXPECT_EQ(count(Op::Line), 1u);
  EXPECT_EQ(count(Op::Circle), 1u);
  EXPECT_EQ(count(Op::Polygon), 0u);
  EXPECT_EQ(count(Op::Color), 0u);
  EXPECT_EQ(count(Op::MultMatrix), 0u);
  step();  // the same calls again: still one warning in the run
  EXPECT_EQ(count(Op::Line), 1u);
  EXPECT_EQ(count(Op::Circle), 1u);
  ASSERT_EQ(logs_.size(), 1u);
  EXPECT_EQ(logs_[0].first, LogLevel::Warning);
  EXPECT_EQ(logs_[0].second, where("nan.js") + ": RenderAPI.Line: a coordinate is NaN, infinite or missing; dropped "
                             "(warned once per run; --strict makes it an error)");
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

// ---- what the operator rewrite never sees (issue 12, item 4) -------------------------------

TEST_F(ScriptErrors, LoopsTheRewriteNeverSeesAreRunawaysNoCatchCanStop) {
  for (const char* spin : {
           "eval(\"while (true) {}\");",
           "new Function(\"for (;;) {}\")();",
           "try { eval(\"for (;;) {}\"); } catch (e) {} Engine.message(\"escaped\");",
           "Date.now = function () { return 0; }; for (;;) { try { for (;;) {} } catch (e) {} }",
           "var o = { get g() { for (;;) {} } }; o.g;",
           "(function () {}).constructor(\"while (true) {}\")();",
       }) {
    start(stepLimit(0.2));
    load("spin.js", std::string("function Spin() {}\nSpin.prototype.produce = function () {\n  ") + spin +
                        "\n};\nEngine.addModule(new Spin);\n");
    std::string message = failure<ScriptError>([&] { step(); });
    EXPECT_EQ(firstLine(message), path("spin.js") + ":3: runaway script: a step ran longer than 0.2 s") << spin;
    for (const auto& [level, text] : logs_) EXPECT_NE(text, "escaped") << spin;
    expectUsable();
  }
}

// A loop on line 3 runs past the 0.2 s budget, and the scriptal catches what stops it and
// returns: the host reports the runaway at that line all the same.
class CaughtRunaway : public ScriptTest {
 protected:
  void expectReportedAtItsLoop(RuntimeOptions options, const std::string& loopBody = "i++;") {
    start(std::move(options));
    load("catch.js",
         "function M() {}\n"
         "M.prototype.produce = function () {\n"
         "  try { var i = 0; while (true) { " + loopBody + " } } catch (e) { return kDontCallAgain; }\n"
         "};\n"
         "Engine.addModule(new M);\n");
    std::string message = failure<ScriptError>([&] { step(); });
    EXPECT_EQ(firstLine(message), path("catch.js") + ":3: runaway script: a step ran longer than 0.2 s");
    expectUsable();
  }
};

TEST_F(CaughtRunaway, IsReportedAtItsLoop) { expectReportedAtItsLoop(stepLimit(0.2)); }

// The poll of JavaScriptCore's time limit can interrupt the optimised loop before its own
// budget check sees the clock; its backtrace then named the function's line (catch.js:2, about
// one run in five with a 1 ms poll). Frequent polls make that the common case.
TEST_F(CaughtRunaway, IsReportedAtItsLoopWhenThePollSeesTheClockFirst) {
  for (int run = 0; run < 8; ++run) {
    RuntimeOptions options = stepLimit(0.2);
    options.pollSeconds = 0.001;
    SCOPED_TRACE("run " + std::to_string(run));
    expectReportedAtItsLoop(std::move(options));
  }
}

// On a busy machine the JS thread can wait for a core past the budget's end and past the grace
// the poll gives rewritten code; the grace counts the thread's own CPU time, so the loop's check
// still gets its turn. The wait: the host's answer to a command takes 0.4 s once the loop ran.
TEST_F(CaughtRunaway, IsReportedAtItsLoopWhenTheThreadWaitedPastTheBudget) {
  for (int run = 0; run < 8; ++run) {
    RuntimeOptions options = stepLimit(0.2);
    options.pollSeconds = 0.001;
    options.command = [](int, double) { std::this_thread::sleep_for(std::chrono::milliseconds(400)); };
    SCOPED_TRACE("run " + std::to_string(run));
    expectReportedAtItsLoop(std::move(options), "if (++i == 2000000) RenderAPI.command(4242, 0);");
  }
}

TEST_F(ScriptErrors, EachStepAndEachHostCallHasABudgetOfItsOwn) {
  start(stepLimit(0.3));
  load("slow.js",
       "function busy(ms) { var end = Date.now() + ms; while (Date.now() < end) {} }\n"
       "function M() {}\n"
       "M.prototype.produce = function () { busy(200); };\n"
       "Engine.addModule(new M);\n");
  for (int i = 0; i < 3; ++i) step();  // 0.6 s in all, 0.2 s a step
  run("busy(200);");
  run("busy(200);");
  EXPECT_EQ(number("1"), 1);
}

// Each poll of the time limit throws the optimised code on the stack away (RuntimeOptions::
// pollSeconds): a call into JS far from its budget's end runs unpolled. With a poll every 50 ms
// of CPU time, this one was polled about six times.
TEST_F(ScriptErrors, ACallFarFromItsBudgetsEndIsNotPolled) {
  start();  // a 20 s budget
  run("var end = Date.now() + 300, n = 0; while (Date.now() < end) n++;");
  EXPECT_GT(number("n"), 0);
  EXPECT_EQ(runtime().polls(), 0u);
  // Past its end, the budget is polled for.
  start(stepLimit(0.2));
  failure<ScriptError>([&] { run("eval('for (;;) {}');"); });
  EXPECT_GT(runtime().polls(), 0u);
}

TEST_F(ScriptErrors, WebAssemblyIsNotThere) { EXPECT_EQ(eval("typeof WebAssembly"), "undefined"); }

TEST_F(ScriptErrors, ResidentMemoryOverTheCapStopsTheScriptal) {
  RuntimeOptions options;
  options.maxResidentBytes = residentMemoryBytes(0).value() + (size_t{64} << 20);
  start(options);
  std::string message = failure<ScriptError>([&] {
    load("grow.js", "var a = [];\nfor (var i = 0; ; i++) a.push([i]);\n");
  });
  EXPECT_EQ(firstLine(message).rfind(path("grow.js") + ":2: resident memory ", 0), 0u) << message;
  EXPECT_NE(firstLine(message).find(" over the limit of " + memorySizeText(options.maxResidentBytes) + " (--max-memory)"),
            std::string::npos)
      << message;
  // Over the cap before any JS runs: no position in the scriptal, only its name.
  start(options);
  std::string big(size_t{80} << 20, 'x');
  message = failure<ScriptError>([&] { load("late.js", "var a = 1;\n"); });
  EXPECT_EQ(big.back(), 'x');
  EXPECT_EQ(message.rfind(path("late.js") + ": resident memory ", 0), 0u) << message;
}

TEST_F(ScriptErrors, MessagesToTheHostAreCut) {
  run("Engine.message(\"ab\".repeat(100000)); Engine.warning(\"short\");");
  ASSERT_EQ(logs_.size(), 2u);
  std::string head;
  for (size_t i = 0; i < ScriptRuntime::kMaxMessageBytes; ++i) head += i % 2 ? 'b' : 'a';
  EXPECT_EQ(logs_[0].second, head + "… (" + std::to_string(200000 - ScriptRuntime::kMaxMessageBytes) + " more characters)");
  EXPECT_EQ(logs_[1].second, "short");
  std::string message = failure<ScriptError>([&] { run("throw new Error(\"e\".repeat(1 << 20));"); });
  EXPECT_LT(message.size(), ScriptRuntime::kMaxMessageBytes + 100);
  EXPECT_NE(message.find(" more characters)"), std::string::npos);
}

// ---- positions (issue 12, item 14) ------------------------------------------------------------

TEST_F(ScriptErrors, AThrownPrimitiveHasThePositionOfTheThrow) {
  std::string message = failure<ScriptError>([&] { load("num.js", "var a = 1;\n  @throw 42;\n"); });
  EXPECT_EQ(message, where("num.js") + ": uncaught exception: 42");
  load("str.js", "function M() {}\nM.prototype.produce = function () {\n  if (true) @throw \"x\";\n};\nEngine.addModule(new M);\n");
  message = failure<ScriptError>([&] { step(); });
  EXPECT_EQ(message, where("str.js") + ": uncaught exception: x");
  expectUsable();
}

TEST_F(ScriptErrors, AThrownObjectSaysItsMessageOrItsJson) {
  struct Case {
    const char* thrown;
    const char* said;
  };
  for (const Case& c : {Case{"{message: \"m\"}", "uncaught exception: m"},
                        Case{"{name: \"Oops\", message: \"m\"}", "uncaught exception: Oops: m"},
                        Case{"{x: 1, y: [2]}", "uncaught exception: {\"x\":1,\"y\":[2]}"},
                        Case{"null", "uncaught exception: null"},
                        Case{"undefined", "uncaught exception: undefined"}}) {
    std::string message = failure<ScriptError>([&] { load("obj.js", std::string("var a = 1;\n@throw ") + c.thrown + ";\n"); });
    EXPECT_EQ(message, where("obj.js") + ": " + c.said) << c.thrown;
  }
  // A caught throw leaves nothing behind for a later one: an error thrown by JSC has its own.
  std::string message = failure<ScriptError>([&] {
    load("later.js", "try { throw 7; } catch (e) {}\nnull@.x;\n");
  });
  EXPECT_EQ(firstLine(message), where("later.js") + ": TypeError: null is not an object (evaluating 'null.x')");
  expectUsable();
}

TEST_F(ScriptErrors, AFrameThatIsNotAFrameIsAnErrorNamingTheModule) {
  for (const char* frame : {"{x: 1}", "3"}) {
    start();
    load("frame.js", std::string("function Leaf() { this.frame = ") + frame +
                         "; }\nLeaf.prototype.render = function (api) { api.Circle(1); };\nEngine.addModule(new Leaf);\n");
    std::string message = failure<ScriptError>([&] { step(); });
    EXPECT_EQ(firstLine(message), path("frame.js") + ": Leaf.frame is " + (frame[0] == '{' ? "an object" : "3") +
                                      ", not a Frame2 or Frame3 (the engine applies it before Leaf.render)");
    expectUsable();
  }
}

TEST_F(ScriptErrors, BoundaryErrorsNameTheFileOrTheScriptalNotAMadeUpPlace) {
  write("square.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"4\" height=\"3\"/></svg>");
  load("plain.js", "var a = 1;\n");
  std::string message = failure<ScriptError>([&] { handExposedGeometry(runtime(), 0, path("square.svg"), "--boundary"); });
  EXPECT_EQ(message, "--boundary: the scriptal exposes no geometry (it would call Engine.exposeGeometry(label, callback))");
  load("callback.js", "Engine.exposeGeometry(\"Shape\", function (g) {\n  g.nosuch@();\n});\n");
  message = failure<ScriptError>([&] { handExposedGeometry(runtime(), 0, path("square.svg"), "--boundary"); });
  EXPECT_EQ(firstLine(message).rfind(where("callback.js") + ": TypeError: g.nosuch is not a function", 0), 0u) << message;
  EXPECT_EQ(message.find("--boundary:"), std::string::npos) << message;
  expectUsable();
}

}  // namespace
}  // namespace deco::test
