#include "command_line.h"

#include <iostream>
#include <regex>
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

std::pair<int, int> parseSize(const std::string& text) {
  static const std::regex form(R"((\d{1,9})x(\d{1,9}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw std::invalid_argument("--size " + text + ": expected WIDTHxHEIGHT, e.g. 800x600");
  int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w <= 0 || h <= 0)
    throw std::invalid_argument("--size " + text + ": width and height must be at least 1");
  return {w, h};
}

std::optional<Color> parseHexColor(const std::string& text) {
  static const std::regex hex(R"(#?([0-9a-fA-F]{2})([0-9a-fA-F]{2})([0-9a-fA-F]{2}))");
  std::smatch m;
  if (!std::regex_match(text, m, hex)) return std::nullopt;
  auto channel = [&](int i) { return std::stoi(m[i].str(), nullptr, 16) / 255.0; };
  return Color{channel(1), channel(2), channel(3), 1};
}

std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet) {
  return [quiet](LogLevel level, const std::string& text) {
    if (level == LogLevel::Message && quiet) return;
    const char* prefix = level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "";
    std::cerr << prefix << text << "\n";
  };
}

}  // namespace deco
