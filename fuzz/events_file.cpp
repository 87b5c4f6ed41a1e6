// Fuzz target: an events file → parseEvents; what parses must survive formatEvents and read back
// to the same text (the studio writes what `deco run --events` replays). EventFileError is the
// documented refusal; anything else, or a round trip that changes the log, is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "host/event_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  deco::EventLog log;
  try {
    log = deco::parseEvents(text, "fuzz.json");
  } catch (const deco::EventFileError&) {
    return 0;
  }
  std::string formatted = deco::formatEvents(log);
  if (deco::formatEvents(deco::parseEvents(formatted, "formatted")) != formatted) std::abort();
  return 0;
}
