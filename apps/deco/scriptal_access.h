// What a `deco run`, `check` or `fill` lets the scriptal reach (README, "What a scriptal may read
// and write"): --env-path folders for environmental libraries (env/environment_loader.h), and the
// file policy (core/file_policy.h) — read the scriptal's folder, the scriptal library shipped
// with deco, the files named on the command line and each --allow-read folder; write only in
// --allow-write folders.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "core/file_policy.h"

namespace deco {

struct ScriptalAccess {
  std::vector<std::string> envPath, allowRead, allowWrite;

  // Declares --env-path, --allow-read and --allow-write (each repeatable) on `command`.
  void addOptions(CLI::App& command);
  // The --env-path folders; throws std::invalid_argument naming the option and a folder that
  // does not exist.
  std::vector<std::filesystem::path> environmentFolders() const;
  // The policy for `scriptal` with `inputs` (the files the other options name) readable; throws
  // std::invalid_argument naming an --allow-read or --allow-write folder that does not exist.
  FilePolicy filePolicy(const std::string& scriptal, const std::vector<std::string>& inputs) const;
};

}  // namespace deco
