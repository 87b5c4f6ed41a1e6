// Runs the built `deco` binary (DECO_BINARY) as a user would, for the command-line tests: in a
// folder, stdin from /dev/null, stdout and stderr captured, ended by SIGKILL after a time limit
// (a hang shows as exit code 137 rather than a stuck suite).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace deco::test {

struct DecoRun {
  int exitCode = -1;  // 128 + the signal when one ended it
  std::string out, err;
};

// `deco ARGS` (shell words) in `folder`; the captured output goes to files beside `folder`.
inline DecoRun runDeco(const std::filesystem::path& folder, const std::string& args, int timeLimitSeconds = 120) {
  std::filesystem::path out = folder.parent_path() / "stdout", err = folder.parent_path() / "stderr";
  std::string command = "cd '" + folder.string() + "' && timeout -s KILL " + std::to_string(timeLimitSeconds) + " '" +
                        DECO_BINARY "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  int status = std::system(command.c_str());
  DecoRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace deco::test
