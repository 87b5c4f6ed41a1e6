// What the `deco` subcommands (main.cpp's run, fill_command.cpp's fill) read and print alike:
// --set assignments, and the scriptal's log on stderr.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/log_level.h"
#include "render/render_api.h"

namespace deco {

// --set NAME=VALUE (or OWNER.NAME=VALUE) as (name, value) pairs, in order; throws
// std::invalid_argument naming the assignment without a NAME= part.
std::vector<std::pair<std::string, std::string>> parseSets(const std::vector<std::string>& assignments);

// --size WIDTHxHEIGHT, each side 1 or more and at most 9 digits; throws std::invalid_argument
// naming the option (callers check their own upper limits).
std::pair<int, int> parseSize(const std::string& text);

// "#rrggbb" (the # optional) as an opaque colour; nullopt for any other text.
std::optional<Color> parseHexColor(const std::string& text);

// The scriptal's log on stderr, warnings and errors prefixed; `quiet` drops Engine.message output.
std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet);

}  // namespace deco
