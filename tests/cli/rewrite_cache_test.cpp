// Issue 16, start-up: `deco` keeps the operator rewrite of the files it loads in the user's cache
// ($XDG_CACHE_HOME/opendeco, script/rewrite_cache.h); a second run takes them from there. Every
// output, message and exit code is the same with a cold cache, a warm one and none
// (DECO_NO_CACHE).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTree = R"(Engine.evalFile("branch.js");
function Tip(frame, depth) { this.frame = frame; this.depth = depth; }
Tip.prototype.produce = function () {
  if (this.depth > 0) {
    var f = new Frame2(this.frame);
    f.advance(1 + Math.random() * 0.5);
    Engine.addModule(new Tip(turned(f, 25), this.depth - 1));
    Engine.addModule(new Tip(turned(f, -35), this.depth - 1));
  }
  return kDontCallAgain;
};
Tip.prototype.render = function (api) { api.Line(0, 0, 0, 1); };
Engine.addModule(new Tip(new Frame2(), 5));
)";
constexpr const char* kBranch = "function turned(f, a) { var g = new Frame2(f); g.rotateDeg(a * 0.5 + a / 2); return g; }\n";
// Fails in produce, on a line whose columns the rewrite shifts.
constexpr const char* kFails = R"(function M() {}
M.prototype.produce = function () { var v = new Vector2(1, 2) * 3 + new Vector2(0, 1); return v.x + missing.y; };
Engine.addModule(new M);
)";

class RewriteCacheRuns : public CliFolder {
 protected:
  CliRun decoWith(const std::string& environment, const std::string& args) {
    return runDeco(work(), args, root_, 300, environment);
  }
  std::string cacheHome() const { return "XDG_CACHE_HOME='" + (root_ / "cache").string() + "'"; }
  size_t entries() const {
    size_t n = 0;
    std::error_code error;
    for (const auto& e : fs::directory_iterator(root_ / "cache" / "opendeco", error)) n += e.path().extension() == ".rewrite";
    return n;
  }
};

TEST_F(RewriteCacheRuns, ColdWarmAndNoCacheWriteTheSameBytes) {
  write("tree.js", kTree);
  write("branch.js", kBranch);
  ASSERT_EQ(decoWith("DECO_NO_CACHE=1", "run tree.js --steps 6 -q -o none.svg").exitCode, 0);
  EXPECT_EQ(entries(), 0u);
  CliRun cold = decoWith(cacheHome(), "run tree.js --steps 6 -q -o cold.svg");
  ASSERT_EQ(cold.exitCode, 0) << cold.err;
  EXPECT_EQ(entries(), 2u) << "tree.js and branch.js";
  CliRun warm = decoWith(cacheHome(), "run tree.js --steps 6 -q -o warm.svg");
  ASSERT_EQ(warm.exitCode, 0) << warm.err;
  EXPECT_FALSE(readFile(work() / "none.svg").empty());
  EXPECT_EQ(readFile(work() / "cold.svg"), readFile(work() / "none.svg"));
  EXPECT_EQ(readFile(work() / "warm.svg"), readFile(work() / "none.svg"));
  EXPECT_EQ(warm.err, cold.err);
}

TEST_F(RewriteCacheRuns, AnErrorReadsTheSameFromACachedRewrite) {
  write("fails.js", kFails);
  CliRun none = decoWith("DECO_NO_CACHE=1", "run fails.js --steps 1 -o out.svg");
  ASSERT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("fails.js:2:"), std::string::npos) << none.err;
  decoWith(cacheHome(), "run fails.js --steps 1 -o out.svg");
  ASSERT_EQ(entries(), 1u);
  CliRun warm = decoWith(cacheHome(), "run fails.js --steps 1 -o out.svg");
  EXPECT_EQ(warm.exitCode, 1);
  EXPECT_EQ(warm.err, none.err);
  EXPECT_FALSE(fs::exists(work() / "out.svg"));
}

TEST_F(RewriteCacheRuns, AnUnusableCacheFolderChangesNothing) {
  write("tree.js", kTree);
  write("branch.js", kBranch);
  fs::create_directories(root_ / "cache");
  write("not-a-folder", "");
  fs::rename(work() / "not-a-folder", root_ / "cache" / "opendeco");  // a file where the folder goes
  CliRun run = decoWith(cacheHome(), "run tree.js --steps 6 -q -o out.svg");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.err, "");
  ASSERT_EQ(decoWith("DECO_NO_CACHE=1", "run tree.js --steps 6 -q -o none.svg").exitCode, 0);
  EXPECT_EQ(readFile(work() / "out.svg"), readFile(work() / "none.svg"));
}

}  // namespace
}  // namespace deco::test
