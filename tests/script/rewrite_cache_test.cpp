// Issue 16, start-up: the operator rewrite of a loaded file is kept in the rewrite cache
// (script/rewrite_cache.h) and taken from there by the next runtime, which then neither parses
// the file with acorn nor evaluates acorn at all (the global `acorn` stays the prelude's getter
// until something reads it). What the scriptal does, and where its errors point, stay the same.
// The cache's defences against what sits in its folder are in tests/hostile/rewrite_cache_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "script/rewrite_cache.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

class RewriteCaching : public ScriptTest {
 protected:
  void SetUp() override {
    ScriptTest::SetUp();
    cache_ = std::make_unique<RewriteCache>(path("cache"));
    ASSERT_TRUE(cache_->enabled());
    restart();
  }
  void TearDown() override {
    ScriptTest::TearDown();
    cache_.reset();
  }
  // A new engine and runtime on the same cache (a second `deco run`).
  void restart() {
    RuntimeOptions options;
    options.rewriteCache = cache_.get();
    start(std::move(options));
  }
  size_t entries() const {
    size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(path("cache"))) n += e.path().extension() == ".rewrite";
    return n;
  }
  // Whether acorn was evaluated in this runtime, asked of JavaScriptCore directly (evaluate()
  // would rewrite the question first).
  bool acornEvaluated() {
    JSContextRef ctx = runtime().context();
    js::String code("'value' in Object.getOwnPropertyDescriptor(globalThis, 'acorn')");
    JSValueRef exception = nullptr;
    JSValueRef v = JSEvaluateScript(ctx, code, nullptr, nullptr, 1, &exception);
    EXPECT_EQ(exception, nullptr);
    return JSValueToBoolean(ctx, v);
  }
  std::unique_ptr<RewriteCache> cache_;
};

constexpr const char* kScriptal =
    "var v = new Vector2(1, 2) + new Vector2(3, 4) * 2;\n"  // operators: the rewrite is needed
    "var sum = 0;\n"
    "for (var i = 0; i < 4; i++) sum += i;\n"
    "Engine.evalFile('helper.js');\n";
constexpr const char* kHelper = "var fromHelper = v.x * 10;\n";

TEST_F(RewriteCaching, ASecondRunTakesEveryFileFromTheCacheAndNeverEvaluatesAcorn) {
  write("helper.js", kHelper);
  load("main.js", kScriptal);
  EXPECT_TRUE(acornEvaluated()) << "the first run rewrites, with acorn";
  EXPECT_EQ(entries(), 2u) << "main.js and the file it evaluates";

  restart();
  runtime().load(path("main.js"));
  EXPECT_FALSE(acornEvaluated()) << "every file came from the cache";
  EXPECT_EQ(entries(), 2u) << "nothing new to keep";
  EXPECT_EQ(number("v.x"), 7);
  EXPECT_EQ(number("v.y"), 10);
  EXPECT_EQ(number("sum"), 6);
  EXPECT_EQ(number("fromHelper"), 70);
}

TEST_F(RewriteCaching, AcornIsStillThereForAScriptalThatReadsIt) {
  write("helper.js", kHelper);
  load("main.js", kScriptal);
  restart();
  runtime().load(path("main.js"));
  ASSERT_FALSE(acornEvaluated());
  EXPECT_EQ(eval("typeof acorn.parse"), "function");
  EXPECT_EQ(eval("Object.keys(Object.getOwnPropertyDescriptor(globalThis, 'acorn')).sort().join()"),
            "configurable,enumerable,value,writable")
      << "a plain property, as acorn's own code makes it";
}

TEST_F(RewriteCaching, AFileWhoseTextChangedIsRewrittenAgain) {
  load("main.js", "var answer = new Vector2(1, 1) + new Vector2(1, 1);\n");
  restart();
  load("main.js", "var answer = new Vector2(1, 1) * 5;\n");
  EXPECT_TRUE(acornEvaluated());
  EXPECT_EQ(number("answer.x"), 5);
}

TEST_F(RewriteCaching, AnErrorInACachedFileNamesThePositionInTheUsersText) {
  // The rewrite shifts the columns of this line (the + and * become calls): the cached map must
  // take the position back to the text as written.
  const std::string text =
      "var a = new Vector2(1, 2) + new Vector2(3, 4) * 2; var b = a.x + 1; undefinedThing@.x = b;\n";
  std::string fresh = failure<ScriptError>([&] { load("bad.js", text); });
  EXPECT_EQ(firstLine(fresh), where("bad.js") + ": ReferenceError: Can't find variable: undefinedThing");
  restart();
  std::string cached = failure<ScriptError>([&] { runtime().load(path("bad.js")); });
  EXPECT_FALSE(acornEvaluated());
  EXPECT_EQ(cached, fresh);
}

TEST_F(RewriteCaching, ASyntaxErrorIsNotCachedAndIsReportedAgain) {
  std::string first = failure<ScriptError>([&] { load("bad.js", "var x = (1 + ;\n"); });
  EXPECT_EQ(entries(), 0u);
  restart();
  std::string second = failure<ScriptError>([&] { runtime().load(path("bad.js")); });
  EXPECT_EQ(second, first);
}

}  // namespace
}  // namespace deco::test
