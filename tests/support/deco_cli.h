// Running the built `deco` binary (DECO_BINARY) as a user does, for the command-line tests: in a
// folder, with standard input from /dev/null, standard output and error captured, and ended by
// timeout(1) after a limit, so a hang fails the test (exit code 124) instead of stalling the suite.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "read_file.h"

namespace deco::test {

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};

// Runs `<environment> deco <args>` in `folder` (environment: "NAME=VALUE …" or "env -u NAME …");
// the output is captured in `captureFolder` (outside `folder`, so it does not show among the
// files a run wrote).
inline CliRun runDeco(const std::filesystem::path& folder, const std::string& args,
                      const std::filesystem::path& captureFolder, int timeoutSeconds = 300,
                      const std::string& environment = "") {
  std::filesystem::path out = captureFolder / "stdout", err = captureFolder / "stderr";
  std::string command = "cd '" + folder.string() + "' && " + environment + (environment.empty() ? "" : " ") +
                        "timeout -s KILL " + std::to_string(timeoutSeconds) + " '" DECO_BINARY "' " + args + " >'" +
                        out.string() + "' 2>'" + err.string() + "' </dev/null";
  int status = std::system(command.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace deco::test
