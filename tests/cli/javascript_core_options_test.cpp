// The JavaScriptCore options deco runs with (src/script/javascript_core_options.h), seen from
// what JavaScriptCore reports of its compiles (JSC_reportCompileTimes=1 writes a line per
// compile to standard error): a hot function keeps its optimised code while the step budget is
// polled, unless the user chose the signal traps that throw it away; and from what it reports of
// its collections (JSC_logGC=1: a "GC END!" line each), a start-up that collects no garbage; and
// from the compiles it makes (JSC_verboseCompilation=1: "… compiling f#… with Baseline" each), a
// start-up that compiles none.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

class JavaScriptCoreOptions : public CliFolder {
 protected:
  // Runs a scriptal whose top level calls `hot` for 3 s (polled a second apart: the budget is
  // 20 s, ScriptRuntime's RuntimeOptions::maxPollSeconds), and counts the DFG compiles of `hot`
  // that JavaScriptCore reports (and its FTL compiles with `ftlToo`: code thrown away is
  // compiled again in either tier).
  int dfgCompilesOfAHotFunction(const std::string& environment, bool ftlToo = false) {
    write("hot.js",
          "function hot(n) { var s = 0; for (var i = 0; i < n; i++) s += i % 7; return s }\n"
          "var t = Date.now(), total = 0\n"
          "while (Date.now() - t < 3000) total += hot(100000)\n"
          "Engine.message(\"spun \" + (total > 0))\n");
    CliRun r = runDeco(work(), "run hot.js -o hot.svg", root_, 120, "JSC_reportCompileTimes=1 " + environment);
    EXPECT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("spun true"), std::string::npos);
    std::istringstream lines(r.err);
    int compiles = 0;
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("Optimized hot#", 0) == 0 &&
          (line.find("using DFG") != std::string::npos || (ftlToo && line.find("using FTL") != std::string::npos)))
        ++compiles;
    return compiles;
  }
};

TEST_F(JavaScriptCoreOptions, AHotFunctionKeepsItsOptimisedCodeWhileTheStepBudgetIsPolled) {
  int compiles = dfgCompilesOfAHotFunction("env -u JSC_usePollingTraps");
  EXPECT_GE(compiles, 1) << "JavaScriptCore reported no DFG compile of hot()";
  EXPECT_LE(compiles, 2) << "hot() was compiled again after polls threw its code away";
}

TEST_F(JavaScriptCoreOptions, AUsersOwnChoiceOfTrapsStays) {
  // The signal traps: every poll throws hot()'s optimised code away (6-9 compiles seen here in
  // 1.5-2.2 s, 3 in 2 s under the full test run's load; 16 in 600 ms when the poll came every
  // 50 ms). On a quiet machine half of the compiles after the first are FTL ones (4-9 DFG and
  // FTL compiles together in 3 s, of which 2-4 DFG), so both tiers count.
  EXPECT_GE(dfgCompilesOfAHotFunction("JSC_usePollingTraps=false", true), 4);
}

TEST_F(JavaScriptCoreOptions, AStartUpCollectsNoGarbage) {
  // The prelude, Topology, the MeshLoader and a mesh of 8 vertices loaded: with JavaScriptCore's
  // own first collection at 1 MiB allocated, of which the command buffer takes half, one came.
  std::string scriptal = "'" DECO_SOURCE_DIR "/scriptals/paper/loop-subdivision.js'";
  CliRun r = runDeco(work(), "run " + scriptal + " --steps 0 -o cube.svg", root_, 120, "JSC_logGC=1");
  ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.find("GC END"), std::string::npos) << r.err.substr(0, 2000);
  // The user's own choice stays, and with JavaScriptCore's 1 MiB the log shows the collection,
  // so the absence above is not a log that says nothing.
  CliRun own = runDeco(work(), "run " + scriptal + " --steps 0 -o cube.svg", root_, 120,
                       "JSC_logGC=1 JSC_smallHeapSize=1048576");
  ASSERT_EQ(own.exitCode, 0) << own.err.substr(0, 2000);
  EXPECT_NE(own.err.find("GC END"), std::string::npos) << own.err.substr(0, 2000);
}

TEST_F(JavaScriptCoreOptions, AStartUpCompilesNothingInTheBaselineJIT) {
  // Topology, the MeshLoader and a mesh of 8 vertices: with JavaScriptCore's own threshold (500),
  // five functions were compiled while the scriptal loaded. The compiles are made on the JS
  // thread here (JSC_useConcurrentJIT=0), so that each is logged before the run ends: a compiler
  // thread may not take one up before then (0-5 of the five logged on a loaded machine).
  std::string scriptal = "'" DECO_SOURCE_DIR "/scriptals/paper/loop-subdivision.js'";
  const std::string log = "JSC_verboseCompilation=1 JSC_useConcurrentJIT=0";
  CliRun r = runDeco(work(), "run " + scriptal + " --steps 0 -o cube.svg", root_, 120, log);
  ASSERT_EQ(r.exitCode, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.find("with Baseline"), std::string::npos) << r.err.substr(0, 2000);
  // The user's own choice stays (JavaScriptCore's 500), and the log then shows the compiles.
  CliRun own = runDeco(work(), "run " + scriptal + " --steps 0 -o cube.svg", root_, 120,
                       log + " JSC_thresholdForJITAfterWarmUp=500");
  ASSERT_EQ(own.exitCode, 0) << own.err.substr(0, 2000);
  EXPECT_NE(own.err.find("with Baseline"), std::string::npos) << own.err.substr(0, 2000);
}

}  // namespace
}  // namespace deco::test
