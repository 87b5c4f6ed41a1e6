// The fixture of the command-line tests: a fresh folder per test (test_folder.h) with a `work`
// folder inside that `deco` runs in (deco_cli.h), the run's captured output kept beside it.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "deco_cli.h"
#include "test_folder.h"

namespace deco::test {

class CliFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = makeTestFolder();
    std::filesystem::create_directories(work());
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path work() const { return root_ / "work"; }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(work() / name, std::ios::binary) << text;
  }
  CliRun deco(const std::string& args, int timeoutSeconds = 300) { return runDeco(work(), args, root_, timeoutSeconds); }

  std::filesystem::path root_;
};

}  // namespace deco::test
