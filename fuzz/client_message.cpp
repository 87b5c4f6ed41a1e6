// Fuzz target: a WebSocket text message of the studio → parseClientMessage, and the `error` reply
// for a refusal (MessageError), serialised as the server sends it. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "studio/client_message.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    deco::parseClientMessage(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const deco::MessageError& e) {
    deco::errorReply(e).dump();
  }
  return 0;
}
