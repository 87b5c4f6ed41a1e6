// Issue 16, scale-out: `deco run --manifest FILE.json` records what the run produced (README
// "Many runs: job arrays"): the deco version, the scriptal and its SHA-256, seed, --set values,
// steps, each file written with its size and SHA-256, and the exit status; a failed run is
// recorded with its status and no outputs; a manifest path that cannot be written is a usage
// error before the run (exit 2) that leaves no file at all.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "../support/cli_folder.h"
#include "core/sha256.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCircles = R"(var count = 2;
function C() {}
C.prototype.render = function (api) { api.Circle(count * Math.random()); };
Engine.addModule(new C);
)";

using Manifest = CliFolder;

TEST_F(Manifest, ListsEveryFileTheRunWroteWithItsSizeAndDigest) {
  write("c.js", kCircles);
  CliRun run = deco("run c.js --steps 3 --seed 9 --set count=4 --frames f%02d.png -o out.svg --manifest run.json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  nlohmann::json m = nlohmann::json::parse(readFile(work() / "run.json"));
  EXPECT_EQ("deco " + m["deco"].get<std::string>() + "\n", deco("--version").out);
  EXPECT_EQ(m["scriptal"]["path"], "c.js");
  EXPECT_EQ(m["scriptal"]["sha256"], sha256Hex(kCircles));
  EXPECT_EQ(m["seed"], 9);
  EXPECT_EQ(m["set"], nlohmann::json::array({"count=4"}));
  EXPECT_EQ(m["steps"], 3);
  EXPECT_EQ(m["events"], nullptr);
  EXPECT_EQ(m["exitStatus"], 0);
  std::vector<std::string> paths;
  for (const nlohmann::json& f : m["outputs"]) {
    std::string path = f["path"];
    paths.push_back(path);
    std::string bytes = readFile(work() / path);
    EXPECT_EQ(f["bytes"], bytes.size()) << path;
    EXPECT_EQ(f["sha256"], sha256Hex(bytes)) << path;
  }
  EXPECT_EQ(paths, (std::vector<std::string>{"f01.png", "f02.png", "f03.png", "out.svg"}));
}

TEST_F(Manifest, AFailedRunIsRecordedWithItsExitStatusAndNoOutputs) {
  write("bad.js", "null.x;\n");
  CliRun run = deco("run bad.js -o out.svg --manifest run.json");
  ASSERT_EQ(run.exitCode, 1);
  nlohmann::json m = nlohmann::json::parse(readFile(work() / "run.json"));
  EXPECT_EQ(m["exitStatus"], 1);
  EXPECT_EQ(m["outputs"], nlohmann::json::array());
  EXPECT_EQ(m["steps"], nullptr);
  EXPECT_FALSE(fs::exists(work() / "out.svg"));
}

TEST_F(Manifest, AnUnwritablePathIsAUsageErrorBeforeTheRunAndLeavesNoFile) {
  write("c.js", kCircles);
  fs::create_directories(work() / "folder");
  for (const std::string& path : {"missing/run.json", "c.js/run.json", "folder"}) {
    CliRun run = deco("run c.js -o out.svg --manifest " + path);
    EXPECT_EQ(run.exitCode, 2) << path;
    EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(work() / "out.svg")) << path << ": the run did not start";
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(work())) files += e.is_regular_file();
    EXPECT_EQ(files, 1u) << path << ": only c.js";
  }
}

}  // namespace
}  // namespace deco::test
