// Scriptals that try to hang, exhaust or scribble over `deco` (issue 12, items 4, 6 and 13), run
// as a user would meet them: the built binary (DECO_BINARY) as a process, with a short
// --step-timeout and a hard time limit of its own (a hang fails the test, it does not stall
// the suite). Code the operator rewrite never sees (eval, new Function, a getter, a builtin's
// loop), an overridden Date.now and WebAssembly are all stopped with the runaway message, exit
// code 1 and no output file; resident memory over --max-memory likewise; Engine.message text is
// capped, and control characters reach the terminal escaped. (The watchdog, for what even the
// time limit cannot interrupt, has tests of its own: tests/core/watchdog_test.cpp.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "../support/test_folder.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DecoRun {
  int exitCode = -1;
  std::string err;
  double seconds = 0;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = deco::test::makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  bool exists(const std::string& name) const { return fs::exists(dir_ / name); }

  // Runs `deco <args>` in the test folder; killed after 60 s (exit code 137: it hung).
  DecoRun deco(const std::string& args) {
    fs::path err = dir_ / "stderr.txt";
    std::string command = "cd '" + dir_.string() + "' && timeout -s KILL 60 '" DECO_BINARY "' " + args +
                          " >/dev/null 2>'" + err.string() + "' </dev/null";
    auto start = Clock::now();
    int status = std::system(command.c_str());
    DecoRun r;
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::ifstream in(err, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    r.err = text.str();
    return r;
  }

  // `deco run` of `source` with a 1 s step budget: a runaway, reported as one, with no output.
  void expectRunaway(const std::string& source) {
    write("hostile.js", source);
    DecoRun r = deco("run hostile.js --step-timeout 1 -o out.svg");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "hostile.js:")) << r.err;
    EXPECT_TRUE(contains(r.err, "runaway script: a step ran longer than 1 s")) << r.err;
    EXPECT_FALSE(exists("out.svg"));
    EXPECT_LT(r.seconds, 30) << "stopped near its budget, not by the test's own limit";
  }

  fs::path dir_;
};

TEST_F(Hostile, EvalLoopIsARunaway) { expectRunaway("eval(\"while (true) {}\");\n"); }

TEST_F(Hostile, NewFunctionLoopIsARunaway) {
  expectRunaway("new Function(\"while (true) {}\")();\n");
  // The position is the scriptal's line that called into the generated code.
  EXPECT_TRUE(contains(deco("run hostile.js --step-timeout 1 -o out.svg").err, "hostile.js:1: runaway script"));
}

TEST_F(Hostile, FunctionConstructorThroughAPrototypeIsARunaway) {
  expectRunaway("(function () {}).constructor(\"for (;;) {}\")();\n");
}

TEST_F(Hostile, OverriddenDateNowAndACatchDoNotEscapeTheBudget) {
  expectRunaway(
      "Date.now = function () { return 0; };\n"
      "var n = 0;\n"
      "for (;;) { try { for (;;) n++; } catch (e) { n = 0; } }\n");
}

TEST_F(Hostile, LoopInAGetterCalledFromProduceIsARunaway) {
  expectRunaway(
      "var o = { get spin() { for (;;) {} } };\n"
      "function M() {}\n"
      "M.prototype.produce = function () { return o.spin; };\n"
      "Engine.addModule(new M);\n");
}

TEST_F(Hostile, LoopInToStringReachedByABuiltinIsARunaway) {
  expectRunaway("var o = { toString: function () { for (;;) {} } };\n[o, o].join(\",\");\n");
}

TEST_F(Hostile, HugeArrayFillIsStopped) {
  write("hostile.js", "var a = new Array(2e9).fill();\n");
  DecoRun r = deco("run hostile.js --step-timeout 1 --max-memory 1G -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "runaway script") || contains(r.err, "(--max-memory)")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

TEST_F(Hostile, WebAssemblyIsNotThere) {
  write("hostile.js",
        "var bytes = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]);\n"
        "var m = new WebAssembly.Module(bytes);\n");
  DecoRun r = deco("run hostile.js --step-timeout 1 -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "hostile.js:2:")) << r.err;
  EXPECT_TRUE(contains(r.err, "ReferenceError: Can't find variable: WebAssembly")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

// Doubling an array in a builtin (concat): stopped near the cap, by the runtime's poll or by
// the watchdog, whichever sees it first.
TEST_F(Hostile, ExponentialGrowthStopsNearTheMemoryCap) {
  write("hostile.js", "var a = [1];\nfor (;;) a = a.concat(a);\n");
  DecoRun r = deco("run hostile.js --max-memory 300M -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex(R"(resident memory ([0-9.]+) MB over the limit of 300 MB \(--max-memory\))")))
      << r.err;
  EXPECT_LT(std::stod(m[1]), 600) << "stopped near the cap";
  EXPECT_FALSE(exists("out.svg"));
}

TEST_F(Hostile, MaxMemoryIsRangeChecked) {
  write("ok.js", "Engine.message(1);\n");
  for (const char* bad : {"10", "abc", "-1G", "2T", "nan"}) {
    DecoRun r = deco(std::string("run ok.js -o out.svg --max-memory ") + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--max-memory")) << r.err;
  }
  EXPECT_EQ(deco("check ok.js --max-memory 512M").exitCode, 0);
  EXPECT_EQ(deco("run ok.js -o out.svg --max-memory 1.5G").exitCode, 0);
}

TEST_F(Hostile, HugeMessageIsCut) {
  write("hostile.js", "Engine.message(\"x\".repeat(300 * 1024 * 1024));\n");
  DecoRun r = deco("run hostile.js -o out.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err.substr(0, 200);
  EXPECT_LT(r.err.size(), 70'000u);
  EXPECT_TRUE(contains(r.err, "x… (" + std::to_string(300 * 1024 * 1024 - 64 * 1024) + " more characters)\n"))
      << r.err.substr(r.err.size() - 100);
}

TEST_F(Hostile, ControlCharactersReachTheTerminalEscaped) {
  write("hostile.js",
        "Engine.message(\"\\x1b[2J\\x07clear\\rme\\u009b\\tend\");\n"
        "Engine.warning(\"\\x1b]0;title\\x07\");\n"
        "throw new Error(\"\\x1b[31mred\");\n");
  DecoRun r = deco("run hostile.js -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(contains(r.err, "\x1b")) << r.err;
  EXPECT_FALSE(contains(r.err, "\x07")) << r.err;
  EXPECT_FALSE(contains(r.err, "\r")) << r.err;
  EXPECT_TRUE(contains(r.err, "\\x1b[2J\\x07clear\\x0dme\\u009b\tend\n")) << r.err;
  EXPECT_TRUE(contains(r.err, "warning: \\x1b]0;title\\x07\n")) << r.err;
  EXPECT_TRUE(contains(r.err, "Error: \\x1b[31mred")) << r.err;
}

}  // namespace
