// The README's commands run as shown: every `build/deco …` line of its ```sh blocks (with its
// continuation lines) is run by the shell in a fresh folder holding `build/deco` (the binary
// under test) and `scriptals/` (the repository's), and must exit 0 and write its -o file, not
// empty. `deco studio` (a server) is left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

// The `build/deco …` commands of the ```sh blocks, continuation lines joined.
std::vector<std::string> readmeCommands(const std::string& readme) {
  std::vector<std::string> commands;
  std::istringstream lines(readme);
  bool inShell = false;
  std::string pending;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("```", 0) == 0) {
      inShell = !inShell && line == "```sh";
      continue;
    }
    if (!inShell) continue;
    if (!pending.empty()) {
      pending += " " + line;
    } else if (line.rfind("build/deco ", 0) == 0 && line.rfind("build/deco studio", 0) != 0) {
      pending = line;
    } else {
      continue;
    }
    if (!pending.empty() && pending.back() == '\\') {
      pending.pop_back();
      continue;
    }
    commands.push_back(pending);
    pending.clear();
  }
  return commands;
}

// The -o file a command names (its word after " -o ").
std::string outputOf(const std::string& command) {
  std::smatch m;
  static const std::regex output(R"( -o (\S+))");
  return std::regex_search(command, m, output) ? m[1].str() : "";
}

TEST(Readme, EveryCommandRunsAsShown) {
  std::vector<std::string> commands = readmeCommands(readFile(fs::path(DECO_SOURCE_DIR) / "README.md"));
  ASSERT_GE(commands.size(), 15u) << "the README's ```sh blocks were not found";
  fs::path root = makeTestFolder(), work = root / "work";
  fs::create_directories(work / "build");
  fs::create_symlink(DECO_BINARY, work / "build" / "deco");
  fs::create_symlink(fs::path(DECO_SOURCE_DIR) / "scriptals", work / "scriptals");
  for (const std::string& command : commands) {
    std::string output = outputOf(command);
    ASSERT_FALSE(output.empty()) << command << ": names no -o file";
    std::string shell = "cd '" + work.string() + "' && timeout -s KILL 120 " + command + " >'" + (root / "out").string() +
                        "' 2>'" + (root / "err").string() + "' </dev/null";
    int status = std::system(shell.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << readFile(root / "err");
    std::error_code ec;
    EXPECT_GT(fs::file_size(work / output, ec), 0u) << command << ": no " << output;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace deco::test
