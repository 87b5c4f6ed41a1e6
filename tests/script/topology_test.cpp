// The scriptal-facing Topology (src/script/js/topology.js) in a real runtime: the global
// Topology and `new Topology`, labels, the bad-input errors, the …Old snapshot and delayed
// updates through engine steps (with Engine.removeModule held back), removals made by C++ and
// by clearModules, kUpdateTopology, and the __observe hook; the signal of
// scriptals/paper/lsystem-context.js and Listing 6's Loop subdivision (bench/topology) through
// real steps. Its answers against the C++ twin are checked by topology_diff_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/constants.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptTopology = ScriptTest;

// Three plain modules a, b, c and a helper naming a list of them.
const char* kModules =
    "function Node(name) { this.name = name; }\n"
    "var a = Engine.addModule(new Node('a')), b = Engine.addModule(new Node('b')), c = Engine.addModule(new Node('c'));\n"
    "function names(list) { return list.map(function (m) { return m.name; }).join(''); }\n";

TEST_F(ScriptTopology, TheGlobalTopologyAndNewOnesAreSeparate) {
  run(kModules);
  run("var t1 = new Topology, t2 = new Topology();"
      "Topology.add(a, 'x', b); t1.add(a, 'x', c); t2.add(a, 'x', a);");
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x')) + names(t1.getAll(a, 'x')) + names(t2.getAll(a, 'x'))"), "bca");
  EXPECT_EQ(eval("t1 instanceof Topology && t1.constructor === Topology"), "true");
  EXPECT_EQ(firstLine(failure<ScriptError>([&] { run("Topology();"); })),
            path("inline.js") + ":1:9: TypeError: Topology: create one with new Topology");
  EXPECT_NE(failure<ScriptError>([&] { run("var f = Topology.add; f(a, 'x', b);"); })
                .find("Topology.add: called on undefined, not on a Topology"),
            std::string::npos);
}

TEST_F(ScriptTopology, IntegerAndStringLabelsDiffer) {
  run(kModules);
  run("Topology.add(a, 1, b); Topology.add(a, '1', c); Topology.add(a, -3, a);");
  EXPECT_EQ(eval("names(Topology.getAll(a, 1)) + names(Topology.getAll(a, '1')) + names(Topology.getAll(a, -3))"), "bca");
  EXPECT_EQ(eval("Topology.isConnected(a, 1, c)"), "false");
  for (const char* bad : {"true", "1.5", "null", "undefined", "{}", "NaN", "Infinity"}) {
    std::string message = failure<ScriptError>([&] { run(std::string("Topology.add(a, ") + bad + ", b);"); });
    EXPECT_NE(message.find("TypeError: Topology.add: a label is an integer or a string, not"), std::string::npos)
        << bad << ": " << message;
  }
}

TEST_F(ScriptTopology, GetAllIsAFreshArrayAndSetAllTakesBothForms) {
  run(kModules);
  run("Topology.setAll(a, 'x', b, c, b); var list = Topology.getAll(a, 'x'); list.pop();");
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x'))"), "bcb");
  run("Topology.setAll(a, 'x', [c, a]);");
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x'))"), "ca");
  run("Topology.setAll(a, 'x');");
  EXPECT_EQ(eval("Topology.getAll(a, 'x').length + ' ' + Topology.get(a, 'x')"), "0 undefined");
  EXPECT_EQ(eval("Array.isArray(Topology.getAll(b, 'none'))"), "true");
}

TEST_F(ScriptTopology, AModuleNotInTheEngineIsATypeErrorNamingTheMethod) {
  run(kModules);
  std::string message = failure<ScriptError>([&] { run("Topology.add(a, 'x', {});"); });
  EXPECT_NE(message.find("TypeError: Topology.add: m2 is not a module added with Engine.addModule (got an object)"),
            std::string::npos)
      << message;
  message = failure<ScriptError>([&] { run("Topology.getNextOld(5, 'x', a);"); });
  EXPECT_NE(message.find("Topology.getNextOld: m1 is not a module added with Engine.addModule (got 5)"), std::string::npos)
      << message;
  run("Topology.add(a, 'x', b); Engine.removeModule(b);");
  message = failure<ScriptError>([&] { run("Topology.isConnected(a, 'x', b);"); });
  EXPECT_NE(message.find("TypeError: Topology.isConnected: m2 (a Node (id 2)) is no longer in the engine"),
            std::string::npos)
      << message;
  EXPECT_EQ(eval("Topology.getAll(a, 'x').length"), "0");
}

// setAll names the bad neighbour by its index among the neighbours, in both forms, and changes
// nothing.
TEST_F(ScriptTopology, SetAllNamesTheBadNeighbourByItsIndex) {
  run(kModules);
  run("Topology.setAll(a, 'x', b);");
  std::string message = failure<ScriptError>([&] { run("Topology.setAll(a, 'x', b, c, 7);"); });
  EXPECT_NE(message.find("TypeError: Topology.setAll: neighbour 2 is not a module added with Engine.addModule (got 7)"),
            std::string::npos)
      << message;
  run("Engine.removeModule(c);");
  message = failure<ScriptError>([&] { run("Topology.setAll(a, 'x', [b, c]);"); });
  EXPECT_NE(message.find("TypeError: Topology.setAll: neighbour 1 (a Node (id 3)) is no longer in the engine"),
            std::string::npos)
      << message;
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x'))"), "b");
}

TEST_F(ScriptTopology, ModulesRemovedBeforeTheFirstTopologyCallAreKnownToBeGone) {
  run(kModules);
  run("Engine.removeModule(c);");
  engine().removeModule(1);  // a, removed by C++ before any Topology call
  std::string message = failure<ScriptError>([&] { run("Topology.add(b, 'x', c);"); });
  EXPECT_NE(message.find("Topology.add: m2 (a Node (id 3)) is no longer in the engine"), std::string::npos) << message;
  message = failure<ScriptError>([&] { run("Topology.add(a, 'x', b);"); });
  EXPECT_NE(message.find("Topology.add: m1 (a Node (id 1)) is no longer in the engine"), std::string::npos) << message;
}

TEST_F(ScriptTopology, WrongArgumentCountsAreTypeErrors) {
  run(kModules);
  const std::pair<const char*, const char*> cases[] = {
      {"Topology.add(a, 'x');", "Topology.add: expected (m1, label, m2), got 2 arguments"},
      {"Topology.addBefore(a, 'x', b);", "Topology.addBefore: expected (m1, label, existing, m2), got 3 arguments"},
      {"Topology.remove();", "Topology.remove: expected (m1[, label[, m2]]), got 0 arguments"},
      {"Topology.remove(a, 'x', b, c);", "Topology.remove: expected (m1[, label[, m2]]), got 4 arguments"},
      {"Topology.getPrevious(a, 'x');", "Topology.getPrevious: expected (m1, label, m2), got 2 arguments"},
      {"Topology.getAllOld(a);", "Topology.getAllOld: expected (m1, label), got 1 argument"},
      {"Topology.setAll(a);", "Topology.setAll: expected (m1, label, m2, m3, …) or (m1, label, [m2, m3, …]), got 1 argument"},
      {"Topology.move(a);", "Topology.move: expected (moduleTo, moduleFrom), got 1 argument"},
      {"Topology.setParameter(kDelayedUpdates);", "Topology.setParameter: expected (kDelayedUpdates, 0 or 1), got 1 argument"},
      {"Topology.setParameter(kApplyFrame, 1);", "Topology.setParameter: unknown parameter 101 (Topology has kDelayedUpdates)"},
  };
  for (const auto& [call, expected] : cases) {
    std::string message = failure<ScriptError>([&] { run(call); });
    EXPECT_NE(message.find(std::string("TypeError: ") + expected), std::string::npos) << call << ": " << message;
  }
}

// A module that many modules point at (a Symmetry's members): its sources outgrow the small
// array topology.js keeps for a few; move and removal still find every one of them.
TEST_F(ScriptTopology, ManyModulesPointingAtOne) {
  run(kModules);
  run("var beads = [], hub2 = Engine.addModule(new Node('hub2'));"
      "for (var i = 0; i < 100; i++) beads.push(Engine.addModule(new Node('bead')));"
      "beads.forEach(function (m, i) { Topology.add(m, 's', a); if (i % 2 === 0) Topology.add(m, 's', a); });"
      "for (var i = 0; i < 30; i++) Topology.remove(beads[i], 's', a);"
      "function total(to) { var n = 0; beads.forEach(function (m) {"
      "  n += Topology.getAll(m, 's').filter(function (x) { return x === to; }).length; }); return n; }");
  EXPECT_EQ(number("total(a)"), 150 - 30);
  run("Topology.move(hub2, a);");
  EXPECT_EQ(number("total(a)"), 0);
  EXPECT_EQ(number("total(hub2)"), 120);
  run("Engine.removeModule(hub2);");
  EXPECT_EQ(number("total(hub2)"), 0);
  EXPECT_EQ(eval("beads.every(function (m, i) { return Topology.getAll(m, 's').length === 0; })"), "true");
}

TEST_F(ScriptTopology, PreviousAndNextOfANonNeighbourNameMethodModulesAndLabel) {
  run(kModules);
  run("Topology.add(a, 'x', b);");
  EXPECT_EQ(eval("Topology.getNext(a, 'x', b).name + Topology.getPrevious(a, 'x', b).name"), "bb");
  std::string message = firstLine(failure<ScriptError>([&] { load("bad.js", "Topology.getPrevious@(a, 'x', c);\n"); }));
  EXPECT_EQ(message, where("bad.js") +
                         ": Error: Topology.getPrevious: a Node (id 3) is not a neighbour of a Node (id 1) under the label \"x\"");
  message = failure<ScriptError>([&] { run("Topology.getNextOld(b, 7, a);"); });
  EXPECT_NE(message.find("Topology.getNextOld: a Node (id 1) is not a neighbour of a Node (id 2) under the label 7"),
            std::string::npos)
      << message;
}

// Old queries see the topology of the start of each produce pass, steps and Engine.produce().
TEST_F(ScriptTopology, OldQueriesSeeTheStartOfTheProducePass) {
  run(kModules);
  run("var seen = [];"
      "function Changer() {}"
      "Changer.prototype.produce = function () {"
      "  seen.push(names(Topology.getAllOld(a, 'x')) + '/' + names(Topology.getAll(a, 'x')));"
      "  Topology.add(a, 'x', c);"
      "  seen.push(names(Topology.getAllOld(a, 'x')) + '/' + names(Topology.getAll(a, 'x')));"
      "};"
      "Topology.add(a, 'x', b);"
      "Engine.addModule(new Changer);");
  step();
  step();
  run("Engine.produce();");
  EXPECT_EQ(eval("seen.join(' ')"), "b/b b/bc bc/bc bc/bcc bcc/bcc bcc/bccc");
  EXPECT_EQ(eval("names(Topology.getAllOld(a, 'x'))"), "bcc") << "outside a pass, Old is the last pass's start";
}

// Under kDelayedUpdates the changes and Engine.removeModule calls of a pass wait for its end:
// connection changes first, in order, then the removals.
TEST_F(ScriptTopology, DelayedUpdatesAndRemovalsApplyAtTheEndOfThePass) {
  run(kModules);
  run("var seen = [];"
      "function Replacer() {}"
      "Replacer.prototype.produce = function () {"
      "  Topology.add(a, 'x', b);"
      "  Topology.add(b, 'x', a);"
      "  Engine.removeModule(b);"
      "  Engine.removeModule(this);"
      "  seen.push(names(Topology.getAll(a, 'x')) + ' ' + Engine.moduleProcessed(b) + ' ' + Topology.isConnected(b, 'x', a));"
      "  return kDontCallAgain;"
      "};"
      "function Later() {}"
      "Later.prototype.produce = function () { seen.push('later ' + Topology.getAll(a, 'x').length); };"
      "Topology.setParameter(kDelayedUpdates, 1);"
      "Engine.addModule(new Replacer); Engine.addModule(new Later);");
  EXPECT_EQ(number("Topology.getParameter(kDelayedUpdates)"), 1);
  EXPECT_EQ(engine().moduleCount(), 5u);
  step();
  EXPECT_EQ(eval("seen.join(', ')"), " false false, later 0");
  EXPECT_EQ(engine().moduleCount(), 3u) << "b and the Replacer went at the end of the pass";
  EXPECT_EQ(eval("Topology.getAll(a, 'x').length"), "0") << "a → b went with b";
  // Outside a pass a removal happens at once; changes wait for the next pass.
  run("Topology.add(a, 'y', c); Engine.removeModule(c);");
  EXPECT_EQ(engine().moduleCount(), 2u);
  run("Topology.setParameter(kDelayedUpdates, 0);");
  EXPECT_EQ(eval("Topology.getAll(a, 'y').length"), "0") << "recorded before the removal, applied before it";
}

// Listing 6's engine.removeModule(this): once Topology is used, the module stays until the end
// of the pass (without kDelayedUpdates too), so the modules after it can still name it.
TEST_F(ScriptTopology, AModuleRemovingItselfLeavesAtTheEndOfThePass) {
  run(kModules);
  run("var seen = [];"
      "function Leaver(name) { this.name = name; }"
      "Leaver.prototype.produce = function () { Topology.move(c, this); Engine.removeModule(this); };"
      "function Asker() {}"
      "Asker.prototype.produce = function () {"
      "  seen.push(Engine.moduleProcessed(leaver) + ' ' + names(Topology.getAllOld(leaver, 'x')) + ' ' +"
      "            names(Topology.getAll(c, 'x')) + ' ' + names(Topology.getAll(a, 'x')));"
      "  Engine.removeModule(b);"  // another module: at once
      "  seen.push(Engine.getModuleParameter(a, kModuleProcessed));"
      "};"
      "var leaver = Engine.addModule(new Leaver('l'));"
      "Topology.add(leaver, 'x', a); Topology.add(a, 'x', leaver); Topology.add(a, 'x', b);"
      "Engine.addModule(new Asker);");
  size_t before = engine().moduleCount();
  step();
  EXPECT_EQ(eval("seen.join(', ')"), "true a a cb, 0");
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x'))"), "c");
  EXPECT_EQ(engine().moduleCount(), before - 2);
  EXPECT_NE(failure<ScriptError>([&] { run("Topology.getAllOld(leaver, 'x');"); }).find("is no longer in the engine"),
            std::string::npos);
}

// Until a Topology is used nothing of it runs: a module removing itself leaves at once, as it
// always did.
TEST_F(ScriptTopology, WithoutATopologyCallRemovalsAreImmediate) {
  const std::string scriptal =
      "var seen = [];"
      "function Leaver() {}"
      "Leaver.prototype.produce = function () { Engine.removeModule(this); };"
      "function Asker() {}"
      "Asker.prototype.produce = function () {"
      "  try { seen.push(Engine.moduleProcessed(leaver)); } catch (e) { seen.push('gone'); }"
      "};"
      "var leaver = Engine.addModule(new Leaver), asker = Engine.addModule(new Asker);";
  run(scriptal);
  step();
  EXPECT_EQ(eval("seen.join()"), "gone");
  start();
  run(scriptal + "Topology.getAll(asker, 'x');");
  step();
  EXPECT_EQ(eval("seen.join()"), "true");
}

TEST_F(ScriptTopology, ADelayedChangeThatNoLongerAppliesFailsTheStepNamingTheMethod) {
  run(kModules);
  run("function Editor() {}"
      "Editor.prototype.produce = function () {"
      "  Topology.remove(a, 'x', b);"
      "  Topology.addBefore(a, 'x', b, c);"  // b is still there now, not when this applies
      "  return kDontCallAgain;"
      "};"
      "Topology.add(a, 'x', b);"
      "Topology.setParameter(kDelayedUpdates, 1);"
      "Engine.addModule(new Editor);");
  std::string message = failure<ScriptError>([&] { step(); });
  EXPECT_NE(message.find("Error: Topology.addBefore: a Node (id 2) is not a neighbour of a Node (id 1) under the label "
                         "\"x\" (applying the delayed updates)"),
            std::string::npos)
      << message;
  EXPECT_EQ(eval("Topology.getAll(a, 'x').length"), "0") << "the changes before it were applied";
}

TEST_F(ScriptTopology, ModulesRemovedByCppOrClearedLoseTheirConnections) {
  run(kModules);
  run("var t = new Topology; Topology.add(a, 'x', b); Topology.add(b, 'x', c); t.add(c, 1, b); t.add(c, 1, a);");
  engine().removeModule(2);  // b, as an environment would
  EXPECT_EQ(eval("names(Topology.getAll(a, 'x')) + '|' + names(t.getAll(c, 1))"), "|a");
  EXPECT_NE(failure<ScriptError>([&] { run("Topology.add(a, 'x', b);"); }).find("is no longer in the engine"),
            std::string::npos);
  run("Engine.clearModules(); var d = Engine.addModule(new Node('d')), e = Engine.addModule(new Node('e'));"
      "Topology.add(d, 'x', e);");
  EXPECT_EQ(eval("names(Topology.getAll(d, 'x')) + t.getAll(d, 1).length"), "e0");
  EXPECT_NE(failure<ScriptError>([&] { run("t.getAll(c, 1);"); }).find("m1 (a Node (id 3)) is no longer in the engine"),
            std::string::npos);
}

// kUpdateTopology: a module added from the produce of M joins M's neighbours P under the
// parent label, and P gets it under the child label.
TEST_F(ScriptTopology, UpdateTopologyConnectsChildrenLikeTheirParent) {
  run(kModules);
  run("var t = new Topology, children = [];"
      "function Grower(name) { this.name = name; }"
      "Grower.prototype.produce = function () {"
      "  children.push(Engine.addModule(new Grower(this.name + '+')));"
      "  return kDontCallAgain;"
      "};"
      "var g = Engine.addModule(new Grower('g'));"
      "t.add(g, 'parent', a); t.add(g, 'parent', b); t.add(g, kSymmetryLabel, c); t.add(c, kSymmetryLabel, g);"
      "Engine.setParameter(kUpdateTopology, t, 'parent', 'child');"
      "Engine.setParameter(kUpdateTopology, t, 'parent', 'child');"  // counts once
      "Engine.setParameter('update topology', t, kSymmetryLabel, kSymmetryLabel);"
      "var orphan = Engine.addModule(new Node('top level'));");
  EXPECT_EQ(eval("t.getAll(orphan, 'parent').length"), "0") << "added from the top level: no parent";
  step();
  EXPECT_EQ(eval("names(t.getAll(children[0], 'parent')) + ' ' + names(t.getAll(a, 'child')) + ' ' +"
                 "names(t.getAll(b, 'child'))"),
            "ab g+ g+");
  EXPECT_EQ(eval("names(t.getAll(children[0], kSymmetryLabel)) + ' ' + names(t.getAll(c, kSymmetryLabel))"), "c gg+");
  step();  // the grandchild follows its parent g+, which is connected the same way
  EXPECT_EQ(eval("names(t.getAll(a, 'child')) + ' ' + names(t.getAll(c, kSymmetryLabel))"), "g+g++ gg+g++");
  std::string message = failure<ScriptError>([&] { run("Engine.setParameter(kUpdateTopology, {}, 1, 2);"); });
  EXPECT_NE(message.find("TypeError: Engine.setParameter(kUpdateTopology, …): an object is not a Topology"),
            std::string::npos)
      << message;
  message = failure<ScriptError>([&] { run("Engine.setParameter(kUpdateTopology, t, 1);"); });
  EXPECT_NE(message.find("expected (kUpdateTopology, topology, parentLabel, childLabel), got 3 arguments"),
            std::string::npos)
      << message;
  message = failure<ScriptError>([&] { run("Engine.setParameter(kUpdateTopology, Topology, 1, 0.5);"); });
  EXPECT_NE(message.find("a label is an integer or a string, not 0.5"), std::string::npos) << message;
  message = failure<ScriptError>([&] { run("Engine.getParameter(kUpdateTopology);"); });
  EXPECT_NE(message.find("TypeError: Engine.getParameter: kUpdateTopology is set only, not read"), std::string::npos)
      << message;
}

TEST_F(ScriptTopology, ObserversSeeEveryConnectionChangeOfTheirLabel) {
  run(kModules);
  run("var t = new Topology, seen = [];"
      "t.__observe('x', function (m1, m2, added) {"
      "  seen.push((added ? '+' : '-') + m1.name + m2.name);"
      "  if (added && m2 === c && m1 !== c) t.add(c, 'x', m1);"  // may change the topology: reported after
      "});"
      "t.add(a, 'x', b); t.add(a, 'y', b); t.add(b, 'x', c); t.replace(a, 'x', b, a); t.move(c, a);");
  EXPECT_EQ(eval("seen.join(' ')"), "+ab +bc +cb -ab +aa -aa +ac -ac +cc +ca");
  run("seen = []; Engine.removeModule(c);");
  EXPECT_EQ(eval("seen.join(' ')"), "-cb -cc -ca -bc");
  EXPECT_EQ(eval("Object.keys(t).indexOf('__observe') < 0 && Object.keys(Topology.prototype).indexOf('__observe') < 0"),
            "true");
}

}  // namespace
}  // namespace deco::test

namespace deco::test {
namespace {

// scriptals/paper/lsystem-context.js: the flowering signal climbs one segment a day, so the
// segment at depth k above the base flowers on day flowerDay + k, and on that day exactly the
// 2^k segments of that depth flower (the trunk is depth 0); the tips open flowers.
TEST_F(ScriptTopology, TheLSystemSignalReachesDepthKOnDayFlowerDayPlusK) {
  runtime().load(std::string(DECO_SOURCE_DIR) + "/scriptals/paper/lsystem-context.js");
  int flowerDay = static_cast<int>(number("flowerDay")), maxDepth = static_cast<int>(number("maxDepth"));
  for (int day = 1; day <= flowerDay + maxDepth + 1; ++day) {
    step();
    SCOPED_TRACE("day " + std::to_string(day));
    int depth = day - flowerDay;
    std::string today = eval("flowered.filter(function (f) { return f[1] === " + std::to_string(day) +
                             "; }).map(function (f) { return f[0]; }).join(',')");
    std::string expected;
    if (depth >= 0 && depth <= maxDepth)
      for (int i = 0; i < (1 << depth); ++i) expected += (expected.empty() ? "" : ",") + std::to_string(depth);
    EXPECT_EQ(today, expected);
  }
  EXPECT_EQ(number("flowered.length"), (1 << (maxDepth + 1)) - 1) << "every segment flowered once";
  EXPECT_EQ(count(Op::Circle), static_cast<size_t>(1 << maxDepth)) << "a flower on every tip";
}

}  // namespace
}  // namespace deco::test

namespace deco::test {
namespace {

// bench/topology/loop-torus.js, the paper's Listing 6 on the scriptal Topology, on a small
// torus: each pass multiplies the triangles by 4, adds a vertex per edge, and keeps the Euler
// characteristic of a torus (V − E + F = 0, with E = 3F/2 on a closed triangle mesh).
TEST_F(ScriptTopology, ListingSixLoopSubdivisionKeepsTheTorusATorus) {
  runtime().load(std::string(DECO_SOURCE_DIR) + "/bench/topology/loop-torus.js");
  runtime().setVariable("cells", "6");
  for (int i = 0; i < 3; ++i) step();
  std::vector<std::pair<long, long>> counts;  // vertices, triangles after the build and each pass
  for (const auto& [level, text] : logs_) {
    long v = 0, f = 0;
    size_t at = text.find("vertices=");
    if (text.rfind("bench-topology", 0) != 0 || at == std::string::npos) continue;
    ASSERT_EQ(std::sscanf(text.c_str() + at, "vertices=%ld triangles=%ld", &v, &f), 2) << text;
    counts.emplace_back(v, f);
  }
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[0], std::make_pair(36L, 72L));
  for (size_t k = 1; k < counts.size(); ++k) {
    auto [v0, f0] = counts[k - 1];
    auto [v, f] = counts[k];
    EXPECT_EQ(f, 4 * f0);
    EXPECT_EQ(v, v0 + 3 * f0 / 2) << "a new vertex on every edge";
    EXPECT_EQ(v - 3 * f / 2 + f, 0) << "Euler characteristic of the torus";
  }
  EXPECT_EQ(engine().moduleCount(), static_cast<size_t>(counts.back().first)) << "the old vertices left";
}

}  // namespace
}  // namespace deco::test
