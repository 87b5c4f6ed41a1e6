// Hostile numbers and nesting (issue 12, items 8 and 9): every numeric option of `deco run`,
// `deco fill` and `deco studio` out of its range — negative, nan, inf, absurdly large — is a usage
// error (exit 2) naming the option and the range, before anything runs (CLI11 read "-1" into an
// unsigned option as 2^64 − 1: `--steps -1` ran forever); an events file's "steps" past
// --max-steps, and an events file nested 100 000 deep (a SIGSEGV: its error message dumped the
// nested value recursively), are refused with exit 2 naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "image/image.h"
#include "../support/cli_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

// One module that asks to be called again forever: a run ends only by --steps or --max-steps.
constexpr const char* kForever = R"(function M() {}
M.prototype.produce = function () { return kCallAgain; };
M.prototype.render = function (api) { api.Circle(1); };
Engine.addModule(new M);
)";

class HostileNumbers : public test::CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    write("forever.js", kForever);
    write("fill.js", "RenderAPI.getParameter(kpsPattern).render(RenderAPI)\n");
    Image white(1, 1);
    white.at(0, 0) = {1, 1, 1, 1};
    white.save(work() / "white.png");
  }

  // `deco ARGS` must fail within 20 s with exit 2, stderr naming each of `parts`, no output file.
  void expectUsageError(const std::string& args, std::initializer_list<std::string> parts) {
    test::CliRun r = deco(args, 20);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << args << ": stderr lacks '" << p << "':\n" << r.err;
    EXPECT_FALSE(fs::exists(work() / "out.svg")) << args;
    EXPECT_FALSE(fs::exists(work() / "out.png")) << args;
  }
};

TEST_F(HostileNumbers, RunOptionsOutOfRangeAreUsageErrors) {
  const std::string run = "run forever.js -o out.svg ";
  for (const char* bad : {"-1", "nan", "1.5", "1e99", "18446744073709551615", "9999999999"})
    expectUsageError(run + "--steps " + bad, {"--steps", bad, "from 0 to 1000000000"});
  for (const char* bad : {"-1", "0", "inf", "9999999999"})
    expectUsageError(run + "--max-steps " + bad, {"--max-steps", "from 1 to 1000000000"});
  for (const char* bad : {"-1", "0", "nan", "18446744073709551615"})
    expectUsageError(run + "--max-modules " + bad, {"--max-modules", "from 1 to 1000000000"});
  for (const char* bad : {"-1", "0", "nan", "inf", "-inf", "1e400", "86401"})
    expectUsageError(run + "--step-timeout " + bad, {"--step-timeout", "from 0.001 to 86400"});
  for (const char* bad : {"-1", "4294967296", "nan"}) expectUsageError(run + "--seed " + bad, {"--seed", "from 0 to 4294967295"});
  for (const char* bad : {"-1", "nan", "inf", "1e300"}) expectUsageError(run + "--margin " + bad, {"--margin", "from 0 to 1000000"});
}

TEST_F(HostileNumbers, FillOptionsOutOfRangeAreUsageErrors) {
  const std::string fill = "fill fill.js --pattern white.png --size 4x4 -o out.png ";
  for (const char* bad : {"nan", "-0.5", "100.5", "inf"}) expectUsageError(fill + "--opacity " + bad, {"--opacity", "from 0 to 100"});
  for (const char* bad : {"-1", "4294967296"}) expectUsageError(fill + "--seed " + bad, {"--seed", "from 0 to 4294967295"});
  for (const char* bad : {"-1", "0", "1e20"}) expectUsageError(fill + "--max-steps " + bad, {"--max-steps", "from 1 to 1000000000"});
  for (const char* bad : {"-1", "nan"}) expectUsageError(fill + "--step-timeout " + bad, {"--step-timeout", "from 0.001 to 86400"});
  // Digits past double's range, or below its smallest value, made std::stod throw "stod".
  expectUsageError(fill + "--origin " + std::string(400, '9') + ",0", {"--origin", "at most 9 digits"});
  expectUsageError(fill + "--origin 0.0" + std::string(400, '0') + "1,0", {"--origin", "at most 9 digits"});
}

TEST_F(HostileNumbers, StudioOptionsOutOfRangeAreUsageErrors) {
  for (const char* bad : {"-1", "65536", "1e3"}) expectUsageError(std::string("studio --port ") + bad, {"--port", "from 0 to 65535"});
  for (const char* bad : {"-1", "nan", "inf"})
    expectUsageError(std::string("studio --port 0 --step-timeout ") + bad, {"--step-timeout", "from 0.001 to 86400"});
}

TEST_F(HostileNumbers, AnEventsStepsFieldPastMaxStepsIsRefused) {
  // 2^53 + 1: no double holds it, and it ran (for hours) past --max-steps.
  write("big.json", R"({"deco-events": 1, "events": [{"type": "step", "steps": 9007199254740993}]})");
  expectUsageError("run forever.js -o out.svg --events big.json",
                   {"big.json: event 0: field \"steps\"", "from 0 to 10000", "--max-steps", "9007199254740993"});
  write("some.json", R"({"deco-events": 1, "events": [{"type": "step", "steps": 30}]})");
  expectUsageError("run forever.js -o out.svg --events some.json --max-steps 20", {"event 0: field \"steps\"", "from 0 to 20"});
  test::CliRun ok = test::runDeco(work(), "run forever.js -o out.svg --events some.json --max-steps 30 -q", work().parent_path(), 20);
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_TRUE(fs::exists(work() / "out.svg"));
}

TEST_F(HostileNumbers, AnEventsFileNested100000DeepIsRefused) {
  const int depth = 100'000;
  write("deep.json", R"({"deco-events": 1, "events": [{"type": "step", "steps": )" + std::string(depth, '[') +
                         std::string(depth, ']') + "}]}");
  expectUsageError("run forever.js -o out.svg --events deep.json", {"deep.json: nested deeper than 64 levels"});
  // Deep but under the limit: the field's error quotes the value, cut short.
  write("nested.json", R"({"deco-events": 1, "events": [{"type": "step", "steps": )" + std::string(60, '[') +
                           std::string(60, ']') + "}]}");
  test::CliRun r = test::runDeco(work(), "run forever.js -o out.svg --events nested.json", work().parent_path(), 20);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("field \"steps\": expected a whole number from 0 to 10000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::string(60, '[') + std::string(20, ']') + "…"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(std::string(60, '[') + std::string(21, ']')), std::string::npos) << r.err;
}

}  // namespace
}  // namespace deco
