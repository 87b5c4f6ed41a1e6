// Tests of a scriptal's modules on the C++ side (src/script/script_module.h, made in the
// runtime's pool; the engine's records in theirs): adding and removing them from JavaScript
// allocates nothing per module in C++, a removed module's JS object becomes collectable, and
// each ScriptModule finds its own runtime (by its RuntimeIndex) with other runtimes alive.
#define DECO_DEFINE_ALLOCATION_COUNTER
#include "../support/allocation_counter.h"

#include <memory>
#include <string>

#include "script_test_support.h"

// A full collection now (exported by libjavascriptcoregtk, declared in WebKit's private
// API/JSBasePrivate.h); JSGarbageCollect only hints that one would be welcome.
extern "C" JS_EXPORT void JSSynchronousGarbageCollectForDebugging(JSContextRef ctx);

namespace deco::test {
namespace {

using ModuleRecords = ScriptTest;

constexpr int kMany = 20000;

// A Root adds kMany leaves in its produce; a Remover removes them all in its.
const char* kLeaves = R"(
var leaves = [];
function Leaf() { this.frame = new Frame2() }
Leaf.prototype.produce = function () { return kDontCallAgain }
function Root() {}
Root.prototype.produce = function (engine) {
  for (var i = 0; i < 20000; i++) leaves.push(engine.addModule(new Leaf()));
  return kDontCallAgain;
}
function Remover() {}
Remover.prototype.produce = function (engine) {
  for (var i = 0; i < leaves.length; i++) engine.removeModule(leaves[i]);
  leaves = [];
  return kDontCallAgain;
}
Engine.addModule(new Root());
)";

TEST_F(ModuleRecords, AddingAndRemovingModulesInJavaScriptAllocatesNoRecordPerModule) {
  load("leaves.js", kLeaves);
  size_t before = allocationCount();
  step();  // the Root adds the leaves
  size_t adding = allocationCount() - before;
  EXPECT_EQ(engine().moduleCount(), kMany + 1u);
  EXPECT_LT(adding, kMany / 20u);  // a record and a ScriptModule each would be 2 per leaf
  step();                          // the leaves produce once
  run("Engine.addModule(new Remover())");
  before = allocationCount();
  step();  // the Remover removes them
  size_t removing = allocationCount() - before;
  EXPECT_EQ(engine().moduleCount(), 2u);
  EXPECT_LT(removing, kMany / 20u);
  // Their slots are free again: a new generation of leaves takes their places.
  run("Engine.addModule(new Root())");
  before = allocationCount();
  step();
  EXPECT_LT(allocationCount() - before, kMany / 20u);
  EXPECT_EQ(engine().moduleCount(), kMany + 3u);
}

TEST_F(ModuleRecords, ARemovedModulesObjectIsCollected) {
  load("weak.js", R"(
function Leaf() { this.frame = new Frame2() }
Leaf.prototype.produce = function () { return kDontCallAgain }
var kept = Engine.addModule(new Leaf()), gone = Engine.addModule(new Leaf());
var keptRef = new WeakRef(kept), goneRef = new WeakRef(gone);
Engine.removeModule(gone);
kept = gone = undefined;
)");
  step();  // the list drops the removed module and hands its slot back
  step();
  JSSynchronousGarbageCollectForDebugging(runtime().context());
  EXPECT_EQ(eval("goneRef.deref() === undefined"), "true");
  EXPECT_EQ(eval("keptRef.deref() instanceof Leaf"), "true");  // the engine still holds it
}

TEST_F(ModuleRecords, ModulesOfRuntimesAliveAtOnceCallTheirOwnRuntime) {
  auto source = [](const std::string& name) {
    return "function " + name + "() {}\n" + name + ".prototype.produce = function () { return kDontCallAgain }\n" +
           "Engine.addModule(new " + name + "());\n";
  };
  Engine otherEngine;
  RuntimeOptions options;
  options.files.allowReadingFolder(path(""));
  auto other = std::make_unique<ScriptRuntime>(otherEngine, std::move(options));
  EXPECT_NE(other->index(), runtime().index());
  load("here.js", source("Here"));
  other->load(write("there.js", source("There")));
  ModuleId here = engine().moduleIds().at(0), there = otherEngine.moduleIds().at(0);
  EXPECT_EQ(engine().module(here).name(), "Here");
  EXPECT_EQ(otherEngine.module(there).name(), "There");
  uint16_t freed = other->index();
  other.reset();  // its modules go with it, and its number is free again
  Engine third;
  ScriptRuntime next(third, {});
  EXPECT_EQ(next.index(), freed);
  EXPECT_EQ(engine().module(here).name(), "Here");
}

}  // namespace
}  // namespace deco::test
