// What the `deco` subcommands (main.cpp's run, fill_command.cpp's fill) read and print alike:
// --set assignments, --max-memory and its watchdog, and the scriptal's log on stderr.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/log_level.h"
#include "core/watchdog.h"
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

// --max-memory SIZE: bytes, or a number with K, M, G or T (units of 1024; "512M", "1.5G"), from
// 64M to 1T; empty: defaultMaxResidentBytes(). Throws std::invalid_argument naming the option.
size_t parseMaxMemory(const std::string& text);
inline constexpr const char* kMaxMemoryHelp =
    "Stop when resident memory exceeds SIZE, e.g. 512M or 4G (default: 3/4 of RAM, at most 8G)";

// The watchdog of a `deco` run (core/watchdog.h): an overrun is printed as "SCRIPTAL: verdict"
// and ends the process with exit code 1.
std::unique_ptr<Watchdog> startWatchdog(const std::string& scriptal, size_t maxResidentBytes);

// Text for the terminal: control characters other than newline and tab (ESC, BEL, CR, DEL, and
// the C1 controls U+0080–U+009F) written as visible escapes (`\x1b`, `\u009b`), so that text
// from a scriptal cannot move the cursor, clear the screen or retitle the window.
std::string terminalText(std::string_view text);

// The scriptal's log on stderr (terminalText), warnings and errors prefixed; `quiet` drops
// Engine.message output.
std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet);

}  // namespace deco
