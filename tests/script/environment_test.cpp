// Environment<Name> objects in scriptals (src/script/js/environment.js, environment_natives.cpp,
// environment_host.cpp), driven through the fixture library Echo and the example Density,
// found through DECO_ENV_PATH.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "script_test_support.h"

namespace deco::test {
namespace {

class EnvironmentScript : public ScriptTest {
 protected:
  void SetUp() override {
    ::setenv("DECO_ENV_PATH", (std::string(DECO_FIXTURE_ENV_DIR) + ":" + DECO_EXAMPLE_ENV_DIR).c_str(), 1);
    ScriptTest::SetUp();
  }
  void TearDown() override {
    ScriptTest::TearDown();
    ::unsetenv("DECO_ENV_PATH");
  }
};

TEST_F(EnvironmentScript, LoadsOneLibraryTwiceUnderTwoObjectNames) {
  run("Engine.addEnvironment('Density');\n"
      "Engine.addEnvironment('Density', 'EnvironmentDensity2');\n"
      "function M(x) { this.frame = new Frame2(); this.frame.setPosition(new Vector3(x, 0, 0)); }\n"
      "M.prototype.render = function (api) { api.Line(); };\n"
      "M.prototype.environmentDensity = function (engine, env) { this.render(env); return kDontCallAgain; };\n"
      "for (var i = 0; i < 3; i++) Engine.addModule(new M(i));\n");
  step();
  EXPECT_EQ(number("EnvironmentDensity.query().primitives"), 3);
  EXPECT_EQ(number("EnvironmentDensity.query().cells"), 3);
  EXPECT_EQ(number("EnvironmentDensity2.query().primitives"), 0);
  EXPECT_EQ(number("EnvironmentDensity.count(new Vector3(1.5, 0.5, 0))"), 1);
  EXPECT_EQ(count(Op::Line), 3u) << "drawing into the environment left the render target alone";
}

// An answer's strings and objects are made one after the other before the array that holds them;
// each must be rooted as it is made, or a collection in between frees the earlier ones (JSC
// scans the stack, not a C++ vector's heap storage).
TEST_F(EnvironmentScript, ALargeAnswerSurvivesTheCollectionsMadeWhileItIsBuilt) {
  run("Engine.addEnvironment('Echo');\n"
      "var sent = [];\n"
      "for (var i = 0; i < 200000; i++) sent.push(i % 2 ? 'text ' + i : [i, 'inner ' + i]);\n"
      "var got = EnvironmentEcho.echo(sent);\n"
      "var bad = -1;\n"
      "for (var i = 0; i < sent.length && bad < 0; i++)\n"
      "  if (i % 2 ? got[i] !== sent[i] : (got[i][0] !== i || got[i][1] !== sent[i][1])) bad = i;\n");
  EXPECT_EQ(number("got.length"), 200000);
  EXPECT_EQ(number("bad"), -1) << eval("bad < 0 ? '' : String(got[bad])");
}

TEST_F(EnvironmentScript, TheModulesFrameIsAppliedAndTheEnvironmentKnowsTheModule) {
  run("Engine.addEnvironment('Echo');\n"
      "function M() { this.frame = new Frame2(); this.frame.setPosition(new Vector3(3, 4, 0)); }\n"
      "M.prototype.render = function (api, byEnvironment) { this.by = byEnvironment; api.Line(); };\n"
      "M.prototype.environmentEcho = function (engine, env) { this.render(env, 1); return kDontCallAgain; };\n"
      "var m = Engine.addModule(new M());\n");
  step();
  EXPECT_EQ(eval("[EnvironmentEcho.lines().count, EnvironmentEcho.lines().a, EnvironmentEcho.lines().b]"),
            "1,(3, 4, 0),(3, 5, 0)");
  EXPECT_EQ(eval("EnvironmentEcho.lines().module === m"), "true");
  EXPECT_EQ(eval("m.by"), "undefined") << "the engine's render pass calls render(api) alone";
}

TEST_F(EnvironmentScript, DrawingInProduceOrRenderIsAttributedToTheModule) {
  run("Engine.addEnvironment('Echo');\n"
      "var seen = [];\n"
      "function M(name) { this.name = name; }\n"
      "M.prototype.produce = function () {\n"
      "  EnvironmentEcho.pushMatrix(); EnvironmentEcho.translate(2, 0);\n"
      "  RenderAPI.Line();\n"  // back and forth: the environment keeps its transform
      "  EnvironmentEcho.Line();\n"
      "  seen.push(EnvironmentEcho.lines().module === this, EnvironmentEcho.lines().a.x);\n"
      "  return kDontCallAgain;\n"
      "};\n"
      "M.prototype.render = function (api) { EnvironmentEcho.Line(); seen.push(EnvironmentEcho.lines().module === this); };\n"
      "var a = Engine.addModule(new M('a')), b = Engine.addModule(new M('b'));\n");
  step();
  EXPECT_EQ(eval("seen.join()"), "true,2,true,2,true,true");
  run("EnvironmentEcho.Line(); seen.push(EnvironmentEcho.lines().module);");
  EXPECT_EQ(eval("seen[6]"), "null") << "top-level drawing belongs to no module";
}

TEST_F(EnvironmentScript, ValuesCrossBothWays) {
  run("Engine.addEnvironment('Echo');\n"
      "function M() {}\n"
      "var m = Engine.addModule(new M()), o = {a: 1}, f = new Frame2(); f.setPosition(new Vector3(7, 8, 0));\n"
      "var f3 = new Frame3(); f3.setPosition(new Vector3(1, 2, 3));\n"
      "var r = EnvironmentEcho.echo(1, true, new Vector2(1, 2), new Vector3(1, 2, 3), new Vector4(1, 2, 3, 4), f, m,\n"
      "                             o, [1, [2, 'x']], null, f3);\n");
  EXPECT_EQ(eval("r.length"), "11");
  EXPECT_EQ(eval("[r[0] === 1, r[1] === true, r[2] instanceof Vector2, r[3] instanceof Vector3, "
                 "r[4] instanceof Vector4, r[5] instanceof Frame2, r[6] === m, r[7] === o, r[9]]"),
            "true,true,true,true,true,true,true,true,");
  EXPECT_EQ(eval("[r[2].x, r[2].y, r[3].z, r[4].w, r[5].px, r[5].py, r[8][1][1], r[10].pz]"), "1,2,3,4,7,8,x,3");
  EXPECT_EQ(eval("EnvironmentEcho.echo(5)"), "5");
  EXPECT_EQ(eval("EnvironmentEcho.echo()"), "undefined");
  EXPECT_EQ(eval("JSON.stringify(EnvironmentEcho.query('a', 1, 'b', 'text', 9))"), "{\"4\":9,\"a\":1,\"b\":\"text\"}");
  EXPECT_EQ(eval("JSON.stringify(EnvironmentEcho.query(1, 2))"), "[1,2]");
  run("Engine.removeModule(m);");
  EXPECT_EQ(eval("EnvironmentEcho.echo(m, 0)[0]"), "null") << "a module that is gone";
}

TEST_F(EnvironmentScript, ErrorsNameTheEnvironmentAndTheMethod) {
  run("Engine.addEnvironment('Echo');");
  auto message = [&](const std::string& code) { return firstLine(failure<ScriptError>([&] { run(code); })); };
  EXPECT_NE(message("EnvironmentEcho.fail();").find("EnvironmentEcho.fail: on purpose"), std::string::npos);
  EXPECT_NE(message("EnvironmentEcho.number('x');").find("EnvironmentEcho.number: argument 1 must be a number"),
            std::string::npos);
  EXPECT_NE(message("EnvironmentEcho.delayedQuery([], 3, 'f');").find("the second argument must be the object"),
            std::string::npos);
  std::string unknown = failure<ScriptError>([&] { run("Engine.addEnvironment('Nope');"); });
  EXPECT_NE(unknown.find("Engine.addEnvironment: unknown environment Nope"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(std::string(DECO_FIXTURE_ENV_DIR) + "/libdeco-env-Nope.so"), std::string::npos) << unknown;
  std::string twice = failure<ScriptError>([&] { run("Engine.addEnvironment('Echo');"); });
  EXPECT_NE(twice.find("the global EnvironmentEcho exists already"), std::string::npos) << twice;
  std::string abi = failure<ScriptError>([&] { run("Engine.addEnvironment('WrongAbi');"); });
  EXPECT_NE(abi.find("libdeco-env-WrongAbi.so was built for environment ABI"), std::string::npos) << abi;
}

TEST_F(EnvironmentScript, DelayedAnswersComeAfterEveryModulesCallInTheEnvironmentsOrder) {
  run("Engine.addEnvironment('Echo');\n"
      "var log = [];\n"
      "function M(i) { this.i = i; }\n"
      "M.prototype.environmentEcho = function (engine, env) {\n"
      "  log.push('call ' + this.i);\n"
      "  env.delayedQuery([this.i], this, 'answer', 'p' + this.i);\n"
      "  return kDontCallAgain;\n"
      "};\n"
      "M.prototype.answer = function (tag, position) { log.push('answer ' + tag + ' ' + position); };\n"
      "for (var i = 0; i < 3; i++) Engine.addModule(new M(i));\n");
  step();
  EXPECT_EQ(eval("log.join('; ')"), "call 0; call 1; call 2; answer p2 2; answer p1 1; answer p0 0");
  step();
  EXPECT_EQ(eval("log.length"), "6") << "kDontCallAgain: no more calls";
}

TEST_F(EnvironmentScript, CommonQueryServesModulesWithoutTheirOwnMethod) {
  // Section 6.2's example: the environment removes every module through a delayed query.
  run("Engine.addEnvironment('Echo');\n"
      "var removed = [];\n"
      "EnvironmentEcho.prototype.commonQuery = function (module, engine) {\n"
      "  module.render(this, 1);\n"
      "  this.delayedQuery(module, this, 'removeModule', engine, module);\n"
      "  return kDontCallAgain;\n"
      "};\n"
      "EnvironmentEcho.prototype.removeModule = function (engine, module) {\n"
      "  removed.push(module.i); engine.removeModule(module);\n"
      "};\n"
      "function M(i) { this.i = i; }\n"
      "M.prototype.render = function (api, by) { if (by === 1) api.Line(0, 0, this.i, 1); };\n"
      "function Own() {}\n"
      "Own.prototype.environmentEcho = function () { return kDontCallAgain; };\n"
      "for (var i = 0; i < 3; i++) Engine.addModule(new M(i));\n"
      "var own = Engine.addModule(new Own());\n");
  step();
  EXPECT_EQ(eval("removed.join()"), "2,1,0");
  EXPECT_EQ(eval("EnvironmentEcho.lines().count"), "3");
  EXPECT_EQ(engine().moduleCount(), 1u);
  EXPECT_EQ(eval("EnvironmentEcho.removed().join()"), "3,2,1") << "the engine told the environment";
}

TEST_F(EnvironmentScript, UndefinedMeansCallAgainAndBadReturnsAreNamed) {
  run("Engine.addEnvironment('Echo');\n"
      "var calls = 0;\n"
      "function M() {}\n"
      "M.prototype.environmentEcho = function () { calls++; };\n"
      "Engine.addModule(new M());\n");
  step();
  step();
  EXPECT_EQ(number("calls"), 2);
  run("function Bad() {}\nBad.prototype.environmentEcho = function () { return 'yes'; };\nEngine.addModule(new Bad());");
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_NE(message.find("Bad.environmentEcho returned \"yes\""), std::string::npos) << message;
}

TEST_F(EnvironmentScript, DrawingIntoAnEnvironmentKeepsTheRenderAPIsStateAndSavedCalls) {
  run("Engine.addEnvironment('Echo');\n"
      "function M() {}\n"
      "M.prototype.render = function (api) {\n"
      "  EnvironmentEcho.pushMatrix(); EnvironmentEcho.translate(5, 5); EnvironmentEcho.Line();\n"
      "  api.Line(0, 0, 1, 0);\n"
      "  return kDontCallAgain;\n"
      "};\n"
      "Engine.addModule(new M());\n");
  step();
  EXPECT_EQ(count(Op::Line), 1u);
  EXPECT_EQ(count(Op::MultMatrix), 0u) << "the environment's transform stayed in the environment";
  step();  // the saved calls are replayed
  EXPECT_EQ(count(Op::Line), 1u);
  EXPECT_EQ(eval("[EnvironmentEcho.lines().count, EnvironmentEcho.lines().a]"), "1,(5, 5, 0)");
  EXPECT_EQ(number("(EnvironmentEcho.translate(1, 2), EnvironmentEcho.getFrame().px)"), 1)
      << "the module's transform in the environment ended with the module";
  EXPECT_EQ(number("RenderAPI.getFrame().px"), 0);
}

TEST_F(EnvironmentScript, AnEnvironmentHasTheRenderAPIsMethodsAndItsMenu) {
  run("Engine.addEnvironment('Density', kEnvDontProcessEvents);");
  EXPECT_EQ(eval("Object.getOwnPropertyNames(__decoRenderAPIPrototype).filter(function (k) {\n"
                 "  return typeof RenderAPI[k] === 'function' && typeof EnvironmentDensity[k] !== 'function'; })"),
            "");
  EXPECT_EQ(eval("EnvironmentDensity.getMenu().map(function (i) { return i.name + ':' + i.type + ':' + i.value; })"),
            "cell:float:1,show:boolean:false");
  EXPECT_EQ(eval("EnvironmentDensity.setParamValue('cell', 2)"), "true");
  EXPECT_EQ(eval("EnvironmentDensity.setParamValue('other', 2)"), "false");
  std::string message = failure<ScriptError>([&] { run("EnvironmentDensity.setParamValue('cell', -1);"); });
  EXPECT_NE(message.find("EnvironmentDensity.setParamValue: the cell size must be > 0"), std::string::npos) << message;
}

}  // namespace
}  // namespace deco::test
