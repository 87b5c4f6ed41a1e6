#include "studio/http_server.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <list>
#include <mutex>
#include <optional>
#include <sstream>
#include <variant>

#include "core/install_prefix.h"
#include "render/export.h"
#include "studio/library_roots.h"
#include "studio/session_process.h"
#include "studio/studio_access.h"
#include "studio/studio_session.h"
#include "studio/thumbnails.h"
#include "studio/web_assets.h"

namespace deco {

namespace fs = std::filesystem;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

fs::path findScriptalLibrary() {
  std::error_code ec;
  fs::path prefix = installPrefix();
  for (fs::path candidate : {prefix / kInstalledScriptals, prefix / "scriptals"})
    if (fs::is_directory(candidate, ec)) return fs::canonical(candidate, ec);
  return {};
}

std::string contentType(const std::string& name) {
  if (std::optional<std::string_view> type = exportMimeTypeOf(name)) return std::string(*type);  // svg, png, pdf, obj, tga
  static const std::pair<const char*, const char*> types[] = {
      {".html", "text/html; charset=utf-8"},  {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},          {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},                {".txt", "text/plain; charset=utf-8"},
      {".md", "text/plain; charset=utf-8"},   {".ico", "image/x-icon"}};
  std::string ext = fs::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (auto& [e, type] : types)
    if (ext == e) return type;
  return "application/octet-stream";
}

namespace {

using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;
// A file of a library root, read in pieces as the socket takes them (never whole).
using FileResponse = http::response<http::file_body>;
using Answer = std::variant<Response, FileResponse>;

constexpr size_t kMaxRequestBody = 64 * 1024;
constexpr auto kHttpTimeout = std::chrono::seconds(30);
// When accept() fails for want of resources (no file descriptor left: EMFILE, ENFILE), the
// waiting connection stays in the backlog, so an immediate retry fails again: wait this long.
constexpr auto kAcceptBackOff = std::chrono::milliseconds(100);

template <class Body>
void decorate(http::response<Body>& res, const Request& req, const std::string& type) {
  res.set(http::field::server, "deco-studio");
  res.set(http::field::content_type, type);
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.keep_alive(req.keep_alive());
}

Response answer(const Request& req, http::status status, std::string body, const std::string& type) {
  Response res{status, req.version()};
  decorate(res, req, type);
  res.body() = std::move(body);
  res.prepare_payload();
  if (req.method() == http::verb::head) res.body().clear();  // Content-Length stays the full size
  return res;
}

Response failure(const Request& req, http::status status, const std::string& why) {
  return answer(req, status, why + "\n", "text/plain; charset=utf-8");
}

std::string_view view(beast::string_view text) { return {text.data(), text.size()}; }

// The path of a request target, without its query or fragment.
std::string pathOf(beast::string_view target) { return std::string(target.substr(0, target.find_first_of("?#"))); }

// The percent-decoded value of query parameter `name` of a request target; nullopt when absent or malformed.
std::optional<std::string> queryParameter(beast::string_view target, std::string_view name) {
  size_t q = target.find('?');
  if (q == beast::string_view::npos) return std::nullopt;
  std::string_view query = view(target.substr(q + 1, target.find('#') == beast::string_view::npos ? beast::string_view::npos : target.find('#') - q - 1));
  while (!query.empty()) {
    std::string_view pair = query.substr(0, query.find('&'));
    query.remove_prefix(std::min(query.size(), pair.size() + 1));
    if (pair.substr(0, pair.find('=')) != name || pair.find('=') == std::string_view::npos) continue;
    std::string raw(pair.substr(pair.find('=') + 1)), value;
    for (char& c : raw)
      if (c == '+') c = ' ';
    if (!percentDecode(raw, value)) return std::nullopt;
    return value;
  }
  return std::nullopt;
}

bool needsBackOff(const beast::error_code& ec) {
  return ec == net::error::no_descriptors || ec == beast::error_code(ENFILE, beast::system_category()) ||
         ec == net::error::no_buffer_space || ec == net::error::no_memory;
}

// A file found in a library root, opened without blocking (a FIFO put there after the lookup
// must not hang the network thread) and served only when it is a regular file. HEAD answers
// from fstat alone.
Answer fileAnswer(const Request& req, const fs::path& file, const std::string& target) {
  int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return failure(req, http::status::not_found, "cannot read " + target + ": " + std::strerror(errno));
  beast::file_posix posix;
  posix.native_handle(fd);  // closes it from here on
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    return failure(req, http::status::not_found, "not a regular file: " + target);
  std::string type = contentType(file.filename().string());
  if (req.method() == http::verb::head) {
    Response res = answer(req, http::status::ok, "", type);
    res.content_length(static_cast<uint64_t>(st.st_size));
    return res;
  }
  FileResponse res{http::status::ok, req.version()};
  decorate(res, req, type);
  beast::error_code ec;
  res.body().reset(std::move(posix), ec);
  if (ec) return failure(req, http::status::not_found, "cannot read " + target + ": " + ec.message());
  res.prepare_payload();
  return res;
}

}  // namespace

class WebSocketConnection;

class StudioServer::Impl {
 public:
  explicit Impl(StudioServerOptions options)
      : options_(std::move(options)), roots_(options_.roots), acceptor_(ioc_), acceptRetry_(ioc_), signals_(ioc_),
        thumbnails_(roots_, options_.sessionBinary,
                    fs::temp_directory_path() / ("deco-studio-" + std::to_string(getpid()) + "-thumbnails")) {
    beast::error_code ec;
    auto address = net::ip::make_address(options_.host, ec);
    if (ec) throw std::runtime_error("--host " + options_.host + ": not an IP address (" + ec.message() + ")");
    tcp::endpoint endpoint(address, options_.port);
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec)
      throw std::runtime_error("cannot listen on " + options_.host + ":" + std::to_string(options_.port) + ": " +
                               ec.message());
    port_ = acceptor_.local_endpoint().port();
    access_.emplace(options_.host, port_, options_.token);
    if (options_.handleSignals) {
      signals_.add(SIGINT);
      signals_.add(SIGTERM);
      signals_.async_wait([this](beast::error_code e, int) {
        if (!e) shutdown();
      });
      // deco blocks them from start-up (apps/deco/main.cpp): one sent before now waits for this handler.
      sigset_t stopSignals;
      sigemptyset(&stopSignals);
      sigaddset(&stopSignals, SIGINT);
      sigaddset(&stopSignals, SIGTERM);
      pthread_sigmask(SIG_UNBLOCK, &stopSignals, nullptr);
    }
    accept();
  }

  uint16_t port() const { return port_; }
  const StudioAccess& access() const { return *access_; }
  const StudioServerOptions& options() const { return options_; }
  const LibraryRoots& roots() const { return roots_; }
  net::io_context& ioc() { return ioc_; }

  void run() { ioc_.run(); }

  void stop() {
    net::post(ioc_, [this] { shutdown(); });
  }

  // Sessions: numbered; their connections are closed (their processes killed) on stop.
  uint64_t nextSessionId() { return ++sessionIds_; }
  void track(const std::shared_ptr<WebSocketConnection>& c);
  bool stopping() const { return stopping_; }

  // The 403 for a request from outside (Host, Origin, token: StudioAccess), else nullopt.
  std::optional<Response> refusal(const Request& req) const;
  Answer route(const Request& req) const;
  // GET /api/thumbnail?root=R&path=P: `reply` gets the answer, at once or later (on the network thread).
  void thumbnail(const Request& req, std::function<void(Response)> reply);

 private:
  void accept();
  void shutdown();

  StudioServerOptions options_;
  LibraryRoots roots_;
  std::optional<StudioAccess> access_;  // once the port is known
  net::io_context ioc_{1};
  tcp::acceptor acceptor_;
  net::steady_timer acceptRetry_;
  net::signal_set signals_;
  uint16_t port_ = 0;
  bool stopping_ = false;
  std::list<std::weak_ptr<WebSocketConnection>> sockets_;
  uint64_t sessionIds_ = 0;
  Thumbnails thumbnails_;  // after ioc_: its worker is stopped before the io_context goes
};

void StudioServer::Impl::thumbnail(const Request& req, std::function<void(Response)> reply) {
  std::optional<std::string> rootText = queryParameter(req.target(), "root"), path = queryParameter(req.target(), "path");
  if (!rootText || !path || rootText->empty() || rootText->size() > 6 ||
      rootText->find_first_not_of("0123456789") != std::string::npos)
    return reply(failure(req, http::status::not_found, "expected /api/thumbnail?root=<root>&path=<scriptal path>"));
  LookupResult found = roots_.resolve(std::stoul(*rootText), *path);
  if (found.status == Lookup::Refused) return reply(failure(req, http::status::forbidden, "refused: " + *path));
  if (found.status == Lookup::NotFound || !path->ends_with(".js"))
    return reply(failure(req, http::status::not_found, "no such scriptal: " + *path));
  Request head = req;  // what the answer needs of the request (version, keep-alive, method)
  head.body().clear();
  thumbnails_.request(std::stoul(*rootText), *path, found.file, [this, head, reply](const Thumbnails::Result& r) {
    // No picture is no error of the request: 204, with the reason (a 404 would be a console error on the page).
    Response res = answer(head, r.png.empty() ? http::status::no_content : http::status::ok, r.png, "image/png");
    if (r.png.empty()) res.set("X-Deco-Problem", "no thumbnail: " + r.problem);
    net::post(ioc_, [reply, res = std::move(res)]() mutable { reply(std::move(res)); });
  });
}

std::optional<Response> StudioServer::Impl::refusal(const Request& req) const {
  auto host = req.find(http::field::host);
  if (host == req.end() || !access_->acceptsHost(view(host->value()))) {
    std::string names;
    for (const std::string& h : access_->hosts()) names += (names.empty() ? "" : ", ") + h;
    std::string given = host == req.end() ? "no Host header" : "Host \"" + std::string(host->value()) + "\"";
    return failure(req, http::status::forbidden,
                   "refused: " + given + " does not name this server (it answers to " + names + ")");
  }
  std::string path = pathOf(req.target());
  bool upgrade = websocket::is_upgrade(req);
  if (upgrade) {
    auto origin = req.find(http::field::origin);
    if (origin != req.end() && !access_->acceptsOrigin(view(origin->value())))
      return failure(req, http::status::forbidden,
                     "WebSocket refused: Origin " + std::string(origin->value()) + " is not this server");
  }
  bool guarded = upgrade || path == "/ws" || path == "/api/library" || path == "/api/thumbnail" || path.starts_with("/files/");
  if (guarded && !access_->acceptsToken(view(req.target())))
    return failure(req, http::status::forbidden,
                   "refused: " + path + " needs this run's token: open the URL that `deco studio` printed "
                   "(http://…/?token=…)");
  return std::nullopt;
}

Answer StudioServer::Impl::route(const Request& req) const {
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    Response res = failure(req, http::status::method_not_allowed, "method not allowed: use GET");
    res.set(http::field::allow, "GET, HEAD");
    return res;
  }
  std::string target = pathOf(req.target());
  auto asset = [&](std::string_view path) -> std::optional<Response> {
    for (const WebAsset& a : webAssets())
      if (a.path == path) return answer(req, http::status::ok, std::string(a.content), contentType(std::string(path)));
    return std::nullopt;
  };
  if (target == "/") {
    if (auto r = asset("index.html")) return *r;
    return failure(req, http::status::not_found, "the page (apps/studio/web/index.html) was not built into this binary");
  }
  if (target.starts_with("/static/")) {
    std::string path;
    if (percentDecode(target.substr(8), path))
      if (auto r = asset(path)) return *r;
    return failure(req, http::status::not_found, "no such file: " + target);
  }
  if (target == "/api/library") return answer(req, http::status::ok, roots_.library().dump(), "application/json");
  if (target == "/ws") return failure(req, http::status::upgrade_required, "/ws takes WebSocket connections only");
  if (target.starts_with("/files/")) {
    std::string rest = target.substr(7);
    size_t slash = rest.find('/');
    std::string rootText = rest.substr(0, slash);
    if (slash == std::string::npos || rootText.empty() || rootText.size() > 6 ||
        rootText.find_first_not_of("0123456789") != std::string::npos)
      return failure(req, http::status::not_found, "expected /files/<root>/<path>");
    std::string path;
    if (!percentDecode(rest.substr(slash + 1), path))
      return failure(req, http::status::forbidden, "refused: malformed percent escape");
    LookupResult found = roots_.resolve(std::stoul(rootText), path);
    if (found.status == Lookup::Refused) return failure(req, http::status::forbidden, "refused: " + target);
    if (found.status == Lookup::NotFound) return failure(req, http::status::not_found, "no such file: " + target);
    return fileAnswer(req, found.file, target);
  }
  return failure(req, http::status::not_found, "no such path: " + target);
}

// One WebSocket: reads client messages (each at most kMaxClientMessageBytes; larger ones are
// read through and dropped with an error reply), hands them to its session's process, and writes
// the session's messages in order.
class WebSocketConnection : public std::enable_shared_from_this<WebSocketConnection> {
 public:
  WebSocketConnection(StudioServer::Impl& server, tcp::socket socket) : server_(server), ws_(std::move(socket)) {}

  void start(Request req) {
    // Small updates go out at once (Nagle's algorithm would hold them for the peer's delayed ACK).
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().set_option(tcp::no_delay(true), ec);
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(256u << 20);  // what is over the protocol's limit is dropped while reading
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->opened();
    });
  }

  // On the network thread, at shutdown: the session's process is killed.
  void close() {
    if (session_) session_->stop();
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).close();
  }

 private:
  void opened() {
    const StudioServerOptions& o = server_.options();
    SessionProcessOptions options;
    options.binary = o.sessionBinary;
    options.id = server_.nextSessionId();
    options.roots = o.roots;
    options.environmentFolders = o.environmentFolders;
    options.initial = o.open;
    options.stepTimeLimitSeconds = o.stepTimeLimitSeconds;
    options.strict = o.strict;
    if (o.maxMemoryBytes) options.maxMemoryBytes = o.maxMemoryBytes;
    std::weak_ptr<WebSocketConnection> weak = shared_from_this();
    try {  // no session folder or no process: the page is told, the server goes on
      session_ = std::make_shared<SessionProcess>(server_.ioc(), std::move(options),
                                                  [weak](bool binary, std::string data, uint64_t generation) {
                                                    if (auto self = weak.lock()) self->write(binary, std::move(data), generation);
                                                  });
      session_->start();
    } catch (const std::exception& e) {
      write(false, logMessage(LogLevel::Error, e.what()).dump(), 0);
      return;
    }
    read();
  }

  void read() {
    ws_.async_read_some(buffer_.prepare(64 * 1024), [self = shared_from_this()](beast::error_code ec, size_t n) {
      self->received(ec, n);
    });
  }

  void received(beast::error_code ec, size_t n) {
    if (ec) {
      session_->stop();  // the tab is closed: its process goes at once
      return;
    }
    buffer_.commit(n);
    if (message_.size() + buffer_.size() <= kMaxClientMessageBytes)
      message_.append(static_cast<const char*>(buffer_.data().data()), buffer_.size());
    else
      tooLarge_ = true;
    total_ += buffer_.size();
    buffer_.consume(buffer_.size());
    if (ws_.is_message_done()) {
      if (ws_.got_binary())
        session_->postError({"binary messages are not accepted: send JSON text", "", ""});
      else if (tooLarge_)
        session_->postError({"message of " + std::to_string(total_) + " bytes is over the limit of " +
                                 std::to_string(kMaxClientMessageBytes), "", ""});
      else
        session_->post(message_);
      message_.clear();
      tooLarge_ = false;
      total_ = 0;
    }
    read();
  }

  struct Outgoing {
    bool binary;
    std::string data;
    uint64_t generation;  // of the session process that sent it
  };
  void write(bool binary, std::string data, uint64_t generation) {
    queue_.push_back({binary, std::move(data), generation});
    if (queue_.size() == 1) writeNext();
  }
  void writeNext() {
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(queue_.front().data), [self = shared_from_this()](beast::error_code ec, size_t) {
      Outgoing done = std::move(self->queue_.front());
      self->queue_.pop_front();
      if (ec) {
        self->queue_.clear();
        return;
      }
      self->session_->written(done.generation, done.data.size());
      if (!self->queue_.empty()) self->writeNext();
    });
  }

  StudioServer::Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::string message_;
  size_t total_ = 0;
  bool tooLarge_ = false;
  std::shared_ptr<SessionProcess> session_;
  std::deque<Outgoing> queue_;
};

void StudioServer::Impl::track(const std::shared_ptr<WebSocketConnection>& c) {
  sockets_.remove_if([](const auto& w) { return w.expired(); });
  sockets_.push_back(c);
}

// One HTTP connection: requests answered in turn until it closes or is upgraded.
class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(StudioServer::Impl& server, tcp::socket socket) : server_(server), stream_(std::move(socket)) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(kMaxRequestBody);
    stream_.expires_after(kHttpTimeout);
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, size_t) {
      self->received(ec);
    });
  }

 private:
  void received(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return close();
    if (ec) {
      if (ec == http::error::body_limit || ec == http::error::header_limit) {
        Request req;
        req.version(11);
        req.keep_alive(false);
        send(failure(req, http::status::payload_too_large, "request too large"));
      }
      return;
    }
    Request req = parser_->release();
    if (auto refused = server_.refusal(req)) return send(std::move(*refused));
    if (websocket::is_upgrade(req)) {
      if (pathOf(req.target()) != "/ws") return send(failure(req, http::status::not_found, "no WebSocket here: use /ws"));
      stream_.expires_never();
      auto ws = std::make_shared<WebSocketConnection>(server_, stream_.release_socket());
      server_.track(ws);
      ws->start(std::move(req));
      return;
    }
    bool readable = req.method() == http::verb::get || req.method() == http::verb::head;
    if (readable && pathOf(req.target()) == "/api/thumbnail")
      return server_.thumbnail(req, [self = shared_from_this()](Response res) { self->send(std::move(res)); });
    Answer answer = server_.route(req);
    std::visit([this](auto& res) { send(std::move(res)); }, answer);
  }

  template <class Body>
  void send(http::response<Body> res) {
    auto shared = std::make_shared<http::response<Body>>(std::move(res));
    http::async_write(stream_, *shared, [self = shared_from_this(), shared](beast::error_code ec, size_t) {
      if (ec) return;
      if (shared->need_eof()) return self->close();
      self->read();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  StudioServer::Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void StudioServer::Impl::accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket socket) {
    if (stopping_) return;
    if (needsBackOff(ec)) {
      acceptRetry_.expires_after(kAcceptBackOff);
      acceptRetry_.async_wait([this](beast::error_code e) {
        if (!e && !stopping_) accept();
      });
      return;
    }
    if (!ec) std::make_shared<HttpConnection>(*this, std::move(socket))->read();
    accept();
  });
}

void StudioServer::Impl::shutdown() {
  if (stopping_) return;
  stopping_ = true;
  beast::error_code ec;
  acceptor_.close(ec);
  acceptRetry_.cancel();
  signals_.cancel(ec);
  for (auto& w : sockets_)
    if (auto c = w.lock()) c->close();
  sockets_.clear();
  ioc_.stop();
}

StudioServer::StudioServer(StudioServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
StudioServer::~StudioServer() = default;
uint16_t StudioServer::port() const { return impl_->port(); }
const std::string& StudioServer::token() const { return impl_->access().token(); }
std::string StudioServer::url() const {
  const std::string& host = impl_->options().host;
  bool v6 = host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(impl_->port()) + "/?token=" + token();
}
void StudioServer::run() { impl_->run(); }
void StudioServer::stop() { impl_->stop(); }

}  // namespace deco
