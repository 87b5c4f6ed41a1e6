// StudioAccess: who may talk to the studio server (docs/studio-protocol.md, "Access"). A request
// must name the server in its Host header (one of the names it listens on, with its port), so a
// web page on another domain that resolves to this machine (DNS rebinding) is refused; a
// WebSocket's Origin must be one of those same addresses; and the WebSocket, /files and
// /api/library need the per-run secret token that `deco studio` prints in its URL.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace deco {

class StudioAccess {
 public:
  // host: the address the server listens on (an IP literal, as --host takes it; 0.0.0.0 or ::
  // stand for every address of this machine's interfaces); port: the port it got. token: empty
  // draws a new one (randomToken()).
  StudioAccess(const std::string& host, uint16_t port, std::string token = {});

  const std::string& token() const { return token_; }
  // Every Host header value the server answers to: 127.0.0.1:PORT, localhost:PORT, [::1]:PORT,
  // the listening address with PORT (and each without the port when PORT is 80), lower case.
  const std::vector<std::string>& hosts() const { return hosts_; }

  // The Host header (compared without regard to case); an empty one is refused.
  bool acceptsHost(std::string_view host) const;
  // An Origin header: exactly http://<one of hosts()>.
  bool acceptsOrigin(std::string_view origin) const;
  // The request target carries ?token=<the token> (among other query parameters, in any order).
  bool acceptsToken(std::string_view target) const;

 private:
  std::string token_;
  std::vector<std::string> hosts_;
};

// 128 bits from the kernel's random source (getrandom, else /dev/urandom), as 32 hex digits;
// throws std::runtime_error when neither gives them.
std::string randomToken();

// a == b in a time that depends on their lengths only (the token's compare).
bool constantTimeEqual(std::string_view a, std::string_view b);

}  // namespace deco
