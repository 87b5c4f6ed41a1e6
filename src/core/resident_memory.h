// The resident memory of a process (/proc/PID/statm): what the studio's --max-memory watches.
// JavaScriptCore reserves large virtual ranges, so the resident set, not the address space, is
// what tells a runaway allocation.
#pragma once

#include <cstddef>
#include <optional>

namespace deco {

// The resident set size of process `pid` in bytes; nullopt when it cannot be read (no such
// process, no /proc).
std::optional<size_t> residentMemoryBytes(int pid);

}  // namespace deco
