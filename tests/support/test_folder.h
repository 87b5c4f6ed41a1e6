// A fresh, empty temporary folder for the running GoogleTest test: named after the suite, the
// test and the process (tests run in parallel under ctest), emptied if a crashed run left it.
// Fixtures create it in SetUp and remove it in TearDown.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace deco::test {

inline std::filesystem::path makeTestFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              (std::string("deco-") + info->test_suite_name() + "-" + info->name() + "-" +
                               std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace deco::test
