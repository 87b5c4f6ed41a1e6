// Runtimes made one after another in one JavaScriptCore context group (RuntimeOptions::
// contextGroup, what the scriptal_load fuzz target does for speed): each has a context of its
// own, so nothing a scriptal leaves behind (globals, patched prelude objects) reaches the next,
// and a runaway stopped in one does not stop the next.
#include <gtest/gtest.h>

#include <JavaScriptCore/JavaScript.h>

#include "script_test_support.h"

namespace deco::test {
namespace {

class ContextGroup : public ScriptTest {
 protected:
  ~ContextGroup() override { JSContextGroupRelease(group_); }
  RuntimeOptions inGroup(RuntimeOptions options = {}) {
    options.contextGroup = group_;
    return options;
  }
  JSContextGroupRef group_ = JSContextGroupCreate();
};

TEST_F(ContextGroup, TheContextIsMadeInTheGroup) {
  start(inGroup());
  EXPECT_EQ(JSContextGetGroup(runtime().context()), group_);
}

TEST_F(ContextGroup, ARuntimeSeesNothingThePreviousOneLeft) {
  start(inGroup());
  run("var leaked = 1;\n"
      "globalThis.alsoLeaked = { x: 1 };\n"
      "Vector2.prototype.dot = function () { return 'patched'; };\n"
      "Engine.message = function () { throw new Error('patched'); };\n");
  ASSERT_EQ(eval("new Vector2(1, 2).dot(new Vector2(3, 4))"), "patched");
  start(inGroup());
  EXPECT_EQ(eval("typeof leaked"), "undefined");
  EXPECT_EQ(eval("typeof alsoLeaked"), "undefined");
  EXPECT_EQ(number("new Vector2(1, 2).dot(new Vector2(3, 4))"), 11);
  run("Engine.message('fine');");
  ASSERT_FALSE(logs_.empty());
  EXPECT_EQ(logs_.back().second, "fine");
}

TEST_F(ContextGroup, ARunawayStopsOnlyItsOwnRuntime) {
  start(inGroup(stepLimit(0.3)));
  std::string message = failure<ScriptError>(
      [&] { run("var o = { toString: function () { for (;;) {} } };\n[o, o].join(\",\");\n"); });
  EXPECT_NE(message.find("runaway script"), std::string::npos) << message;
  start(inGroup(stepLimit(5)));
  run("var total = 0;\nfor (let i = 0; i < 1000; ++i) total += i;\n");
  EXPECT_EQ(number("total"), 499500);
}

}  // namespace
}  // namespace deco::test
