#include "studio/studio_access.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/random.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

#include <boost/asio/ip/address.hpp>

namespace deco {

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// An address as a URL writes it: IPv6 in brackets, in its canonical text form.
std::string urlHost(const boost::asio::ip::address& address) {
  return address.is_v6() ? "[" + address.to_string() + "]" : address.to_string();
}

// Every address of this machine's network interfaces (for a server listening on all of them).
std::vector<boost::asio::ip::address> interfaceAddresses(bool v6) {
  std::vector<boost::asio::ip::address> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr) continue;
    if (i->ifa_addr->sa_family == AF_INET) {
      auto* a = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
      out.push_back(boost::asio::ip::address_v4(ntohl(a->sin_addr.s_addr)));
    } else if (v6 && i->ifa_addr->sa_family == AF_INET6) {
      auto* a = reinterpret_cast<const sockaddr_in6*>(i->ifa_addr);
      boost::asio::ip::address_v6::bytes_type bytes;
      std::copy(std::begin(a->sin6_addr.s6_addr), std::end(a->sin6_addr.s6_addr), bytes.begin());
      boost::asio::ip::address_v6 address(bytes);
      if (!address.is_link_local()) out.push_back(address);  // those need a zone id in a URL
    }
  }
  freeifaddrs(list);
  return out;
}

}  // namespace

std::string randomToken() {
  unsigned char bytes[16];
  size_t got = 0;
  while (got < sizeof bytes) {
    ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n > 0) got += static_cast<size_t>(n);
    else if (n < 0 && errno != EINTR) break;
  }
  if (got < sizeof bytes) {
    int fd = open("/dev/urandom", O_RDONLY | O_CLOEXEC);
    got = 0;
    while (fd >= 0 && got < sizeof bytes) {
      ssize_t n = read(fd, bytes + got, sizeof bytes - got);
      if (n > 0) got += static_cast<size_t>(n);
      else if (n == 0 || errno != EINTR) break;
    }
    if (fd >= 0) close(fd);
    if (got < sizeof bytes) throw std::runtime_error("no random bytes for the studio's token (getrandom and /dev/urandom failed)");
  }
  static const char digits[] = "0123456789abcdef";
  std::string hex;
  for (unsigned char b : bytes) {
    hex += digits[b >> 4];
    hex += digits[b & 15];
  }
  return hex;
}

bool constantTimeEqual(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

StudioAccess::StudioAccess(const std::string& host, uint16_t port, std::string token)
    : token_(token.empty() ? randomToken() : std::move(token)) {
  std::vector<std::string> names = {"127.0.0.1", "localhost", "[::1]"};
  boost::system::error_code ec;
  auto address = boost::asio::ip::make_address(host, ec);
  if (!ec) names.push_back(urlHost(address));
  if (!ec && address.is_unspecified())
    for (const auto& a : interfaceAddresses(address.is_v6())) names.push_back(urlHost(a));
  for (const std::string& name : names) {
    for (std::string entry : {name + ":" + std::to_string(port), port == 80 ? name : std::string()}) {
      entry = lower(entry);
      if (!entry.empty() && std::find(hosts_.begin(), hosts_.end(), entry) == hosts_.end()) hosts_.push_back(entry);
    }
  }
}

bool StudioAccess::acceptsHost(std::string_view host) const {
  return !host.empty() && std::find(hosts_.begin(), hosts_.end(), lower(host)) != hosts_.end();
}

bool StudioAccess::acceptsOrigin(std::string_view origin) const {
  if (!origin.starts_with("http://")) return false;
  return std::find(hosts_.begin(), hosts_.end(), origin.substr(7)) != hosts_.end();
}

bool StudioAccess::acceptsToken(std::string_view target) const {
  size_t query = target.find('?');
  if (query == std::string_view::npos) return false;
  std::string_view rest = target.substr(query + 1);
  rest = rest.substr(0, rest.find('#'));
  bool found = false;
  while (!rest.empty()) {
    size_t amp = rest.find('&');
    std::string_view pair = rest.substr(0, amp);
    if (pair.starts_with("token=") && constantTimeEqual(pair.substr(6), token_)) found = true;
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
  }
  return found;
}

}  // namespace deco
