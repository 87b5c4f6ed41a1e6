// A small Beast client for the studio protocol tests: HTTP requests (with or without the
// studio's token, any Host and Origin) and one WebSocket, every read bounded by a timeout (a test
// fails rather than hangs).
#pragma once

#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace deco::test {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

inline void setReadTimeout(tcp::socket& socket, double seconds) {
  timeval tv{static_cast<time_t>(seconds), static_cast<suseconds_t>((seconds - static_cast<time_t>(seconds)) * 1e6)};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

struct HttpAnswer {
  int status = 0;
  std::string body, contentType, contentLength;
};

// The target with the studio's token as a query parameter (?token= or &token=).
inline std::string withToken(const std::string& target, const std::string& token) {
  return target + (target.find('?') == std::string::npos ? "?token=" : "&token=") + token;
}

struct HttpOptions {
  beast::http::verb verb = beast::http::verb::get;
  std::string token;                 // sent as ?token= when not empty
  std::optional<std::string> host;   // the Host header; default 127.0.0.1:PORT; nullopt with noHost: none
  bool noHost = false;
  std::string origin;                // an Origin header when not empty
  bool upgrade = false;              // a WebSocket upgrade request (answered 101 when accepted)
};

inline HttpAnswer httpRequest(uint16_t port, const std::string& target, const HttpOptions& o = {}) {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({net::ip::make_address("127.0.0.1"), port});
  setReadTimeout(socket, 5);
  beast::http::request<beast::http::string_body> req{o.verb, o.token.empty() ? target : withToken(target, o.token), 11};
  if (!o.noHost) req.set(beast::http::field::host, o.host.value_or("127.0.0.1:" + std::to_string(port)));
  if (!o.origin.empty()) req.set(beast::http::field::origin, o.origin);
  if (o.upgrade) {
    req.set(beast::http::field::upgrade, "websocket");
    req.set(beast::http::field::connection, "Upgrade");
    req.set(beast::http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    req.set(beast::http::field::sec_websocket_version, "13");
  } else {
    req.keep_alive(false);
  }
  beast::http::write(socket, req);
  beast::flat_buffer buffer;
  beast::http::response_parser<beast::http::string_body> parser;
  parser.body_limit(64u << 20);
  parser.skip(o.verb == beast::http::verb::head);  // the answer to a HEAD has no body, whatever its length
  beast::http::read(socket, buffer, parser);
  const auto& res = parser.get();
  return {static_cast<int>(res.result_int()), res.body(), std::string(res[beast::http::field::content_type]),
          std::string(res[beast::http::field::content_length])};
}

class WsClient {
 public:
  // token: the server's (StudioServer::token()); origin: an Origin header when not empty.
  WsClient(uint16_t port, const std::string& token, const std::string& origin = "") : ws_(ioc_) {
    ws_.next_layer().connect({net::ip::make_address("127.0.0.1"), port});
    ws_.next_layer().set_option(tcp::no_delay(true));
    ws_.read_message_max(64u << 20);
    std::string host = "127.0.0.1:" + std::to_string(port);
    ws_.set_option(beast::websocket::stream_base::decorator([origin](beast::websocket::request_type& req) {
      if (!origin.empty()) req.set(beast::http::field::origin, origin);
    }));
    ws_.handshake(host, withToken("/ws", token));
  }

  void sendText(const std::string& text) {
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  void send(const nlohmann::json& message) { sendText(message.dump()); }
  void sendBinary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(net::buffer(bytes));
  }

  struct Message {
    bool binary = false;
    std::string data;
    nlohmann::json json() const { return nlohmann::json::parse(data); }
  };
  // The next message, or nullopt when none comes within `seconds` (a read then stays pending
  // for the next call, so that waiting does not break the stream).
  std::optional<Message> next(double seconds = 10) {
    if (!reading_ && !closed_) {
      reading_ = true;
      buffer_.clear();
      ws_.async_read(buffer_, [this](beast::error_code ec, size_t) {
        reading_ = false;
        arrived_ = true;
        if (ec) closed_ = true;
      });
    }
    auto deadline = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    ioc_.restart();
    while (!arrived_ && reading_ && std::chrono::steady_clock::now() < deadline)
      ioc_.run_one_until(deadline);
    if (!arrived_) return std::nullopt;
    arrived_ = false;
    if (closed_) return std::nullopt;
    return Message{ws_.got_binary(), beast::buffers_to_string(buffer_.data())};
  }
  // Reads until a text message of this type arrives (others are counted into `skipped`).
  std::optional<nlohmann::json> until(const std::string& type, double seconds = 10) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      auto m = next(std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
      if (!m) return std::nullopt;
      if (m->binary) {
        updates.push_back(m->data);
        continue;
      }
      auto j = m->json();
      if (j["type"] == type) return j;
      seen.push_back(j);
    }
    return std::nullopt;
  }
  // Reads until a binary update arrives.
  std::optional<std::string> update(double seconds = 10) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      auto m = next(std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
      if (!m) return std::nullopt;
      if (m->binary) return m->data;
      seen.push_back(m->json());
    }
    return std::nullopt;
  }

  std::vector<std::string> updates;      // binary updates passed over by until()
  std::vector<nlohmann::json> seen;      // text messages passed over

 private:
  net::io_context ioc_;
  beast::websocket::stream<tcp::socket> ws_;
  beast::flat_buffer buffer_;
  bool reading_ = false, arrived_ = false, closed_ = false;
};

}  // namespace deco::test
