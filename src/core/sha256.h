// SHA-256 digests as lowercase hex, for what must name content exactly: the rewrite cache's keys
// (script/rewrite_cache.h) and the files a `deco run --manifest` lists. GLib's implementation
// (already loaded with JavaScriptCore).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace deco {

// The digest of `bytes`: 64 hex digits.
std::string sha256Hex(std::string_view bytes);

// The digest of a file's bytes, read in pieces (an output of any size); nullopt when it cannot
// be read.
std::optional<std::string> fileSha256Hex(const std::filesystem::path& file);

}  // namespace deco
