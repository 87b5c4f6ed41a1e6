// The whole content of a file as bytes (empty when it cannot be read): what tests compare
// outputs and goldens with.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace deco::test {

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace deco::test
