// The script layer as a scriptal sees it, run inside JavaScriptCore through deco::ScriptRuntime:
// the operator rewrite on real Vector/Frame objects, the system objects and constants, the
// seeded Math.random, Engine.evalFile with <name>Initialize, Engine.message/warning, --set
// (ScriptRuntime::setVariable) and the top-level `return` of shipped scriptals.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "core/constants.h"
#include "core/prng.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptOperators = ScriptTest;
using ScriptSystemObjects = ScriptTest;
using ScriptRandom = ScriptTest;
using ScriptEvalFile = ScriptTest;
using ScriptLog = ScriptTest;
using ScriptSetVariable = ScriptTest;
using ScriptTopLevelReturn = ScriptTest;

// ---- operators -------------------------------------------------------------------------------

TEST_F(ScriptOperators, VectorArithmeticDispatchesToTheVectorMethods) {
  run("var v1 = new Vector3(1, 2, 3), v2 = new Vector3(1, 1, 1);");
  EXPECT_EQ(eval("String(v1 + v2)"), "(2, 3, 4)");
  EXPECT_EQ(eval("String(v1 - v2)"), "(0, 1, 2)");
  EXPECT_EQ(eval("String(v1 * 2)"), "(2, 4, 6)");
  EXPECT_EQ(eval("String(2 * v1)"), "(2, 4, 6)");
  EXPECT_EQ(eval("String(3/8 * new Vector2(8, 16))"), "(3, 6)");
  EXPECT_EQ(eval("String(v1 / 2)"), "(0.5, 1, 1.5)");
  EXPECT_EQ(eval("String(-v1)"), "(-1, -2, -3)");
  EXPECT_EQ(eval("String(v1 + v2 * 2 - -v2)"), "(4, 5, 6)");
}

TEST_F(ScriptOperators, VectorEqualityComparesComponents) {
  run("var v1 = new Vector3(1, 2, 3), v2 = new Vector3(1, 1, 1);");
  EXPECT_EQ(eval("v1 == new Vector3(1, 2, 3)"), "true");
  EXPECT_EQ(eval("v1 == v2"), "false");
  EXPECT_EQ(eval("v1 != v2"), "true");
  EXPECT_EQ(eval("v1 === new Vector3(1, 2, 3)"), "false");  // identity stays identity
}

TEST_F(ScriptOperators, CompoundAssignmentOnVectors) {
  run("var v = new Vector3(1, 2, 3); v *= 2; v += new Vector3(1, 1, 1); v -= new Vector3(0, 0, 7); v /= 1;");
  EXPECT_EQ(eval("String(v)"), "(3, 5, 0)");
}

TEST_F(ScriptOperators, IndexedCompoundAssignmentEvaluatesTheIndexOnce) {
  run("var calls = 0; function i() { calls++; return 1; }"
      "var a = [new Vector2(1, 1), new Vector2(2, 3)]; a[i()] *= 2;");
  EXPECT_EQ(number("calls"), 1);
  EXPECT_EQ(eval("String(a[1])"), "(4, 6)");
  EXPECT_EQ(eval("String(a[0])"), "(1, 1)");
}

TEST_F(ScriptOperators, NumbersAndStringsKeepJavaScriptResults) {
  EXPECT_EQ(eval("\"a\" + 1"), "a1");
  EXPECT_EQ(eval("1 + 2 + \"3\""), "33");
  EXPECT_EQ(number("7 / 2 - 1 * 3"), 0.5);
  EXPECT_EQ(number("\"3\" * \"4\""), 12);
  EXPECT_EQ(number("-\"5\""), -5);
  EXPECT_EQ(eval("null == undefined"), "true");
  EXPECT_EQ(eval("\"1\" == 1"), "true");
  EXPECT_EQ(eval("[1, 2] + {}"), "1,2[object Object]");
  EXPECT_EQ(eval("0.1 + 0.2"), "0.30000000000000004");
  run("var s = \"x\"; s += 1; var n = 10; n -= 4; n *= 2; n /= 3;");
  EXPECT_EQ(eval("s"), "x1");
  EXPECT_EQ(number("n"), 4);
}

TEST_F(ScriptOperators, FrameTimesFrameIsTheMatrixProduct) {
  run("var a = new Frame2d; a.translate(1, 0);"
      "var b = new Frame2d; b.rotateDeg(90);"
      "var c = a * b;");
  EXPECT_EQ(eval("c == a.multiply(b)"), "true");
  EXPECT_EQ(eval("c == b * a"), "false");
  // apply b (rotate (1, 0) to (0, -1)), then a (move by (1, 0))
  EXPECT_NEAR(number("c.applyToPoint(1, 0).x"), 1, 1e-12);
  EXPECT_NEAR(number("c.applyToPoint(1, 0).y"), -1, 1e-12);
  EXPECT_EQ(eval("String((a * new Vector2(2, 3)))"), "(3, 3)");  // frame * vector applies it
}

TEST_F(ScriptOperators, LengthOfADifference) {
  run("var p1 = new Vector2(1, 1), p2 = new Vector2(4, 5);");
  EXPECT_EQ(number("(p2 - p1).length()"), 5);
}

// ---- system objects --------------------------------------------------------------------------

TEST_F(ScriptSystemObjects, EngineAndSystemAreOneObject) {
  EXPECT_EQ(eval("Engine === System"), "true");
  for (const char* method : {"addModule", "removeModule", "setParameter", "getParameter", "setModuleParameter",
                             "evalFile", "message", "warning", "error", "rand", "produce", "render"})
    EXPECT_EQ(eval(std::string("typeof Engine.") + method), "function") << method;
}

TEST_F(ScriptSystemObjects, FramesVectorsAndRenderApiExist) {
  EXPECT_EQ(eval("Frame2 === Frame2d"), "true");
  EXPECT_EQ(eval("typeof Frame3"), "function");
  for (const char* type : {"Vector2", "Vector3", "Vector4"}) EXPECT_EQ(eval(std::string("typeof ") + type), "function");
  EXPECT_EQ(eval("typeof RenderAPI"), "object");
  EXPECT_EQ(eval("typeof RenderAPI.Line + typeof RenderAPI.pushMatrix"), "functionfunction");
}

TEST_F(ScriptSystemObjects, NewWithoutParenthesesConstructs) {
  run("var f = new Frame2d, g = new Frame3, v = new Vector3, w = new Vector2;");
  EXPECT_EQ(eval("f instanceof Frame2d && g instanceof Frame3"), "true");
  EXPECT_EQ(eval("String(f.position())"), "(0, 0)");
  EXPECT_EQ(eval("String(v) + String(w)"), "(0, 0, 0)(0, 0)");
}

TEST_F(ScriptSystemObjects, EveryConstantOfConstantsHeaderIsAGlobalWithItsValue) {
  // Read the header itself, so a constant added there but missing from the table is caught.
  std::ifstream header(std::string(DECO_SOURCE_DIR) + "/src/core/constants.h");
  std::stringstream text;
  text << header.rdbuf();
  std::string source = text.str();
  static const std::regex constant(R"(inline constexpr int (\w+) = (-?\d+);)");
  size_t seen = 0;
  for (std::sregex_iterator it(source.begin(), source.end(), constant), end; it != end; ++it, ++seen) {
    std::string name = (*it)[1].str();
    name.insert(name.begin(), 'k');  // not "k" + str: GCC 12 warns falsely (-Wrestrict) on that
    EXPECT_EQ(eval("typeof " + name), "number") << name;
    EXPECT_EQ(number(name), std::stod((*it)[2].str())) << name;
  }
  EXPECT_EQ(seen, namedConstants().size()) << "constants.h and the namedConstants() table disagree";
  EXPECT_GT(seen, 40u);
}

// ---- Math.random -----------------------------------------------------------------------------

TEST_F(ScriptRandom, MathRandomDrawsTheEnginePrngStream) {
  engine().prng().reseed(42);
  Prng expected(42);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(number("Math.random()"), expected.nextDouble()) << "draw " << i;
}

TEST_F(ScriptRandom, SameSeedGivesTheSameSequenceAndAnotherSeedAnother) {
  auto sequence = [&](uint32_t seed) {
    start();
    engine().prng().reseed(seed);
    return eval("[Math.random(), Math.random(), Math.random()].join()");
  };
  std::string first = sequence(7);
  EXPECT_EQ(sequence(7), first);
  EXPECT_NE(sequence(8), first);
}

TEST_F(ScriptRandom, MathRandomWithAnArgumentReseeds) {
  engine().prng().reseed(1);
  run("Math.random(); Math.random();");
  Prng expected(123);
  EXPECT_EQ(number("Math.random(123)"), expected.nextDouble());
  EXPECT_EQ(number("Math.random()"), expected.nextDouble());
}

TEST_F(ScriptRandom, EngineRandSharesTheStreamAndReseeds) {
  Prng expected(9);
  EXPECT_EQ(number("Engine.rand(9)"), expected.nextDouble());
  EXPECT_EQ(number("Math.random()"), expected.nextDouble());
  EXPECT_EQ(number("Engine.rand()"), expected.nextDouble());
}

TEST_F(ScriptSystemObjects, ApplyFrameSpelledAsTextMeansTheModuleParameterOnAModule) {
  load("main.js",
       "function M() {}\n"
       "var m = new M();\n"
       "Engine.addModule(m);\n"
       "Engine.setModuleParameter(m, \"apply frame\", 0);\n"
       "var applied = Engine.getModuleParameter(m, kApplyFrame);\n");
  EXPECT_EQ(number("applied"), 0);
  EXPECT_EQ(engine().getParameter(k::ApplyFrame), 1);  // the engine's own setting is untouched
}

TEST_F(ScriptSystemObjects, RenderApiSetSceneBBoxSetsTheEnginesWindow) {
  load("main.js", "RenderAPI.setSceneBBox(-2, 8, 1, 6);\n");
  ASSERT_TRUE(engine().sceneBBox());
  EXPECT_EQ(engine().sceneBBox()->min, (Vector3{-2, 1, 0}));
  EXPECT_EQ(engine().sceneBBox()->max, (Vector3{8, 6, 0}));
}

// ---- Engine.evalFile -------------------------------------------------------------------------

TEST_F(ScriptEvalFile, IncludeResolvesRelativeToTheIncludingFileAndCallsInitialize) {
  write("lib/helper.js",
        "var helperLoaded = true;\n"
        "Engine.evalFile(\"inner/deeper.js\");\n"  // relative to lib/, not to the main scriptal
        "function helperInitialize(a, b) { initArgs = [a, b, arguments.length].join(); return \"init result\"; }\n");
  write("lib/inner/deeper.js", "var deeperLoaded = 1;\n");
  load("main.js", "var initArgs = \"\";\nvar result = Engine.evalFile(\"lib/helper.js\", 3, \"x\");\n");
  EXPECT_EQ(eval("helperLoaded"), "true");
  EXPECT_EQ(number("deeperLoaded"), 1);
  EXPECT_EQ(eval("initArgs"), "3,x,2");
  EXPECT_EQ(eval("result"), "init result");
}

TEST_F(ScriptEvalFile, InitializeOfAFileNameThatIsNoIdentifierMayBeCamelCase) {
  write("lib/spiral-helpers.js", "function spiralHelpersInitialize(n) { initArg = n; }\n");
  load("main.js", "var initArg = 0;\nEngine.evalFile(\"lib/spiral-helpers.js\", 48);\n");
  EXPECT_EQ(number("initArg"), 48);
}

TEST_F(ScriptEvalFile, IncludeDuringARunResolvesAgainstTheScriptal) {
  write("lib/late.js", "var lateLoaded = true;\n");
  load("main.js",
       "function Late() {}\n"
       "Late.prototype.produce = function () { Engine.evalFile(\"lib/late.js\"); return kDontCallAgain; };\n"
       "Engine.addModule(new Late);\n");
  step();
  EXPECT_EQ(eval("lateLoaded"), "true");
}

TEST_F(ScriptEvalFile, MissingIncludeIsAScriptErrorAtTheCall) {
  std::string message = failure<ScriptError>([&] { load("main.js", "var a = 1;\nEngine.evalFile@(\"nope.js\");\n"); });
  EXPECT_EQ(firstLine(message).rfind(where("main.js") + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("Engine.evalFile(\"nope.js\"): " + path("nope.js") + " does not exist"), std::string::npos) << message;
  expectUsable();
}

TEST_F(ScriptEvalFile, ErrorInAnIncludedFileIsReportedOnceAtItsOwnPosition) {
  write("helper.js", "var h = 1;\nvar o = null;\nvar p = o@.field;\n");
  std::string message = failure<ScriptError>([&] { load("main.js", "Engine.evalFile(\"helper.js\");\n"); });
  EXPECT_EQ(firstLine(message), where("helper.js") + ": TypeError: null is not an object (evaluating 'o.field')");
  EXPECT_EQ(message.find("TypeError"), message.rfind("TypeError")) << message;
  expectUsable();
}

// ---- Engine.message / warning ----------------------------------------------------------------

TEST_F(ScriptLog, MessageAndWarningReachTheLogWithTheirArgumentsJoined) {
  run("Engine.message(\"a\", 1, \" b\", new Vector2(1, 2)); Engine.warning(\"w\", 2); System.message();");
  ASSERT_EQ(logs_.size(), 3u);
  EXPECT_EQ(logs_[0], std::make_pair(LogLevel::Message, std::string("a1 b(1, 2)")));
  EXPECT_EQ(logs_[1], std::make_pair(LogLevel::Warning, std::string("w2")));
  EXPECT_EQ(logs_[2], std::make_pair(LogLevel::Message, std::string("")));
}

// ---- --set -----------------------------------------------------------------------------------

TEST_F(ScriptSetVariable, SetsADeclaredGlobalAndCallsVariableUpdated) {
  load("menu.js",
       "var fSize = 1, sLabel = \"x\", iOn = 0;\n"
       "var updated = [];\n"
       "function variableUpdated(name) { updated.push(name + \"=\" + typeof globalThis[name]); }\n");
  runtime().setVariable("fSize", "2.5");
  runtime().setVariable("sLabel", "hello world");
  runtime().setVariable("iOn", "true");
  EXPECT_EQ(number("fSize"), 2.5);
  EXPECT_EQ(eval("sLabel"), "hello world");
  EXPECT_EQ(eval("iOn"), "true");
  EXPECT_EQ(eval("updated.join()"), "fSize=number,sLabel=string,iOn=boolean");
}

TEST_F(ScriptSetVariable, UnknownNameIsAScriptErrorNamingIt) {
  load("menu.js", "var fSize = 1;\nfunction helper() {}\n");
  for (const char* name : {"nosuch", "helper", "kRender", "__decoBudget"}) {
    std::string message = failure<ScriptError>([&] { runtime().setVariable(name, "1"); });
    EXPECT_NE(message.find(std::string("--set ") + name + ":"), std::string::npos) << message;
  }
  EXPECT_EQ(number("fSize"), 1);
}

TEST_F(ScriptSetVariable, VariableUpdatedGetsAFreshTimeBudget) {
  start(stepLimit(0.2));
  load("menu.js",
       "var fSize = 1, spins = 0;\n"
       "function variableUpdated(name) { for (var i = 0; i < 3000000; i++) spins++; }\n");  // > one budget block
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the load's time budget is long gone
  runtime().setVariable("fSize", "2");
  EXPECT_EQ(number("spins"), 3000000);
}

// ---- top-level return ------------------------------------------------------------------------

TEST_F(ScriptTopLevelReturn, ReturnEndsTheFileAndItsGlobalsStayGlobals) {
  load("main.js",
       "var a = 1;\n"
       "function Leaf() {}\n"
       "Leaf.prototype.render = function (api) { api.Line(0, 0, 1, 1); };\n"
       "Engine.addModule(new Leaf);\n"
       "if (a == 1) {\n"
       "  for (;;) return;\n"
       "}\n"
       "a = 2;\n"
       "Engine.addModule(new Leaf);\n"
       "function declaredAfter() { return \"hoisted\"; }\n");
  EXPECT_EQ(number("a"), 1);
  EXPECT_EQ(eval("declaredAfter()"), "hoisted");
  step();
  EXPECT_EQ(count(Op::BeginModule), 1u);
}

TEST_F(ScriptTopLevelReturn, ReturnValueIsEvaluatedOnce) {
  load("main.js", "var n = 0;\nfunction f() { n++; return new Vector2(1, 1) + new Vector2(1, 1); }\nreturn f();\nn = 10;\n");
  EXPECT_EQ(number("n"), 1);
}

TEST_F(ScriptTopLevelReturn, ReturnInAnIncludedFileEndsOnlyThatFile) {
  write("helper.js", "var h = 1;\nreturn;\nh = 2;\n");
  load("main.js", "Engine.evalFile(\"helper.js\");\nvar after = h + 1;\n");
  EXPECT_EQ(number("after"), 2);
}

TEST_F(ScriptTopLevelReturn, TopLevelCatchDoesNotSwallowTheReturn) {
  load("main.js", "var log = [];\ntry { return; } catch (e) { log.push(\"caught\"); } finally { log.push(\"finally\"); }\n"
                  "log.push(\"after\");\n");
  EXPECT_EQ(eval("log.join()"), "finally");
}

}  // namespace
}  // namespace deco::test
