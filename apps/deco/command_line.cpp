#include "command_line.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <stdexcept>

#include "core/atomic_file.h"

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

std::unique_ptr<Watchdog> startWatchdog(const std::string& scriptal, size_t maxResidentBytes) {
  Watchdog::Options options;
  options.maxResidentBytes = maxResidentBytes ? maxResidentBytes : defaultMaxResidentBytes();
  options.onOverrun = [scriptal](const std::string& verdict) {
    std::string line = terminalText(scriptal + ": " + verdict) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fflush(stderr);
    removeUnfinishedOutputs();  // the output being written, if any: a failed run leaves nothing
    _exit(1);
  };
  return std::make_unique<Watchdog>(std::move(options));
}

std::string terminalText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char escape[8];
  for (size_t i = 0; i < text.size(); ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      std::snprintf(escape, sizeof escape, "\\x%02x", c);
      out += escape;
    } else if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(text[++i]));
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet) {
  return [quiet](LogLevel level, const std::string& text) {
    if (level == LogLevel::Message && quiet) return;
    const char* prefix = level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "";
    std::cerr << prefix << terminalText(text) << "\n";
  };
}

const RewriteCache* userRewriteCache() {
  static const std::unique_ptr<RewriteCache> cache = [] {
    std::optional<std::filesystem::path> folder = RewriteCache::userFolder();
    return folder ? std::make_unique<RewriteCache>(*folder) : nullptr;
  }();
  return cache.get();
}

ModelOptions modelOptions(uint32_t seed, double stepTimeout, bool quiet, bool strict, Watchdog& watchdog,
                          const ScriptalAccess& access, FilePolicy files) {
  ModelOptions options;
  options.seed = seed;
  options.stepTimeLimitSeconds = stepTimeout;
  options.maxResidentBytes = watchdog.maxResidentBytes();
  options.watchdog = &watchdog;
  options.log = stderrLog(quiet);
  options.files = std::move(files);
  options.environmentFolders = access.environmentFolders();
  options.strict = strict;
  options.rewriteCache = userRewriteCache();
  return options;
}

}  // namespace deco
