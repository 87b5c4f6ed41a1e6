// CLI11 validators for the numeric options of the `deco` subcommands (run, fill, studio): a value
// out of its range — a negative count, nan, inf, an absurdly large number — is a usage error
// naming the option and the range ("--steps: -1 is not a whole number from 0 to 1000000000"),
// checked on the text before CLI11 converts it (which reads "-1" into an unsigned option as
// 2^64 − 1, and takes "nan" for a double).
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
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

// The ranges the subcommands share.
inline constexpr int64_t kMaxStepsOption = 1'000'000'000;  // --steps, --max-steps
inline constexpr int64_t kMaxModulesOption = 1'000'000'000;  // --max-modules
inline constexpr double kMinStepTimeout = 0.001, kMaxStepTimeout = 86400;  // --step-timeout, seconds
inline constexpr int64_t kMaxSeedOption = 4'294'967'295;  // --seed: the generator's 32 bits

}  // namespace deco
