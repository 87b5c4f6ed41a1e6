// CLI11 validators for the numeric options of the `deco` subcommands (run, check, fill, studio):
// a value out of its range — a negative count, nan, inf, an absurdly large number — is a usage
// error naming the option and the range ("--steps: -1 is not a whole number from 0 to
// 1000000000"), checked on the text before CLI11 converts it (which reads "-1" into an unsigned
// option as 2^64 − 1, and takes "nan" for a double).
#pragma once

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <regex>
#include <string>

namespace deco {

// A whole number (decimal digits, a minus sign where min < 0) from min to max.
inline CLI::Validator wholeNumberIn(int64_t min, int64_t max) {
  std::string range = "from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [=](std::string& text) {
        int64_t value = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < min || value > max)
          return text + " is not a whole number " + range;
        return std::string();
      },
      "whole number " + range);
}

// A finite number (decimal, as 0.25 or 1e3) from min to max.
inline CLI::Validator numberIn(double min, double max) {
  auto decimal = [](double v) {  // 1000000, 0.001: no exponent
    char buffer[400];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed).ptr);
  };
  std::string range = "from " + decimal(min) + " to " + decimal(max);
  return CLI::Validator(
      [=](std::string& text) {
        double value = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
            value < min || value > max)
          return text + " is not a number " + range;
        return std::string();
      },
      "number " + range);
}

// --max-memory SIZE: bytes, or a number with K, M, G or T (units of 1024: "512M", "1.5G"), from
// 64M to 1T. A transform: the text becomes the number of bytes (the option is an integer).
inline CLI::Validator memorySize() {
  return CLI::Validator(
      [](std::string& text) {
        static const std::regex form(R"((\d{1,13}(?:\.\d{1,6})?)([KkMmGgTt]?))");
        std::smatch m;
        if (!std::regex_match(text, m, form)) return text + ": expected a size such as 512M or 4G";
        std::string unit = m[2];
        size_t power = unit.empty() ? 0 : 1 + std::string("KMGT").find(static_cast<char>(std::toupper(unit[0])));
        double bytes = std::stod(m[1]) * std::pow(1024.0, static_cast<double>(power));
        constexpr double kMin = 64.0 * (1 << 20), kMax = 1024.0 * (1ull << 30);
        if (!(bytes >= kMin && bytes <= kMax)) return text + " must be between 64M and 1T";
        text = std::to_string(static_cast<uint64_t>(bytes));
        return std::string();
      },
      "SIZE from 64M to 1T");
}

// The ranges the subcommands share.
inline constexpr int64_t kMaxStepsOption = 1'000'000'000;  // --steps, --max-steps
inline constexpr int64_t kMaxModulesOption = 1'000'000'000;  // --max-modules
inline constexpr double kMinStepTimeout = 0.001, kMaxStepTimeout = 86400;  // --step-timeout, seconds
inline constexpr int64_t kMaxSeedOption = 4'294'967'295;  // --seed: the generator's 32 bits

}  // namespace deco
