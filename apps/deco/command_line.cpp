#include "command_line.h"

#include <iostream>
#include <stdexcept>

namespace deco {

std::vector<std::pair<std::string, std::string>> parseSets(const std::vector<std::string>& assignments) {
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& assignment : assignments) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + assignment + ": expected NAME=VALUE");
    sets.emplace_back(assignment.substr(0, eq), assignment.substr(eq + 1));
  }
  return sets;
}

std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet) {
  return [quiet](LogLevel level, const std::string& text) {
    if (level == LogLevel::Message && quiet) return;
    const char* prefix = level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "";
    std::cerr << prefix << text << "\n";
  };
}

}  // namespace deco
