// What the `deco` subcommands (main.cpp's run and check, fill_command.cpp's fill) read and print
// alike: --set assignments, the watchdog of --max-memory, the scriptal's log on stderr, and the
// model options (host/model_runner.h) made of them.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/log_level.h"
#include "core/watchdog.h"
#include "host/model_runner.h"
#include "render/render_api.h"
#include "script/rewrite_cache.h"
#include "scriptal_access.h"

namespace deco {

// --set NAME=VALUE (or OWNER.NAME=VALUE) as (name, value) pairs, in order; throws
// std::invalid_argument naming the assignment without a NAME= part.
std::vector<std::pair<std::string, std::string>> parseSets(const std::vector<std::string>& assignments);

// --size WIDTHxHEIGHT, each side 1 or more and at most 9 digits; throws std::invalid_argument
// naming the option (callers check their own upper limits).
std::pair<int, int> parseSize(const std::string& text);

// "#rrggbb" (the # optional) as an opaque colour; nullopt for any other text.
std::optional<Color> parseHexColor(const std::string& text);

// --max-memory is read by core/option_range.h's memorySize().
inline constexpr const char* kStrictHelp =
    "A NaN, infinite or missing coordinate ends the run with an error (default: the primitive is dropped, "
    "with one warning)";
inline constexpr const char* kMaxMemoryHelp =
    "Stop when resident memory exceeds SIZE, e.g. 512M or 4G (default: 3/4 of RAM, at most 8G)";

// The watchdog of a `deco` run (core/watchdog.h) with the cap of --max-memory (0, not given:
// defaultMaxResidentBytes()): an overrun is printed as "SCRIPTAL: verdict" and ends the process
// with exit code 1.
std::unique_ptr<Watchdog> startWatchdog(const std::string& scriptal, size_t maxResidentBytes);

// Text for the terminal: control characters other than newline and tab (ESC, BEL, CR, DEL, and
// the C1 controls U+0080–U+009F) written as visible escapes (`\x1b`, `\u009b`), so that text
// from a scriptal cannot move the cursor, clear the screen or retitle the window.
std::string terminalText(std::string_view text);

// The scriptal's log on stderr (terminalText), warnings and errors prefixed; `quiet` drops
// Engine.message output.
std::function<void(LogLevel, const std::string&)> stderrLog(bool quiet);

// This user's rewrite cache (script/rewrite_cache.h: RewriteCache::userFolder), opened on first
// use; null when there is none.
const RewriteCache* userRewriteCache();

// The options of the model a subcommand runs: its --seed and --step-timeout, the watchdog and
// its cap, the log on stderr (stderrLog), `files`, the --env-path folders, --strict and the
// user's rewrite cache.
ModelOptions modelOptions(uint32_t seed, double stepTimeout, bool quiet, bool strict, Watchdog& watchdog,
                          const ScriptalAccess& access, FilePolicy files);

}  // namespace deco
