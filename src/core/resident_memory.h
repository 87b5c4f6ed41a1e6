// Resident memory of a process, the measure behind --max-memory (core/watchdog.h): what it
// holds in RAM, read from /proc/PID/statm. Not its virtual size: JavaScriptCore reserves huge
// address ranges it never touches, so RLIMIT_AS would stop a healthy run.
#pragma once

#include <cstddef>
#include <optional>

namespace deco {

// The resident set of process `pid` (0: this process) in bytes; nullopt when it cannot be read
// (no such process, no /proc).
std::optional<size_t> residentMemoryBytes(int pid);

}  // namespace deco
