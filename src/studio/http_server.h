// StudioServer: the HTTP and WebSocket server of `deco studio` (docs/studio-protocol.md) on
// Boost.Beast/Asio. One thread runs the network (run()); each WebSocket gets a StudioSession
// in a process of its own (session_process.h). It serves the embedded page (web_assets.h),
// /api/library and /files/<root>/<path> of its LibraryRoots (streamed, never read whole), and
// nothing else; only to requests that StudioAccess admits (Host, Origin, the per-run token).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace deco {

struct StudioServerOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port (port() tells which)
  // Root 0 (the scriptal library), then the FOLDERs of the command line.
  std::vector<std::filesystem::path> roots;
  // Opened by every new session: (root, path inside it).
  std::optional<std::pair<size_t, std::string>> open;
  double stepTimeLimitSeconds = 2;
  std::vector<std::filesystem::path> environmentFolders;  // --env-path
  std::string token;  // the secret the page must present (StudioAccess); empty: a new random one
  // SIGINT / SIGTERM stop the server; the constructing thread's mask for them is cleared once
  // the handler is in place (deco blocks them from start-up until then).
  bool handleSignals = false;
  // The deco binary that runs the sessions (`deco studio-session`); empty: this process's own.
  std::filesystem::path sessionBinary;
  size_t maxMemoryBytes = 0;  // resident, per session process; 0: defaultMaxResidentBytes()
  bool strict = false;        // --strict: a NaN coordinate is a scriptal error (ModelOptions::strict)
};

class StudioServer {
 public:
  // Binds and listens; throws std::runtime_error (address in use, bad host) or
  // std::invalid_argument (a root that is not a folder).
  explicit StudioServer(StudioServerOptions options);
  ~StudioServer();
  StudioServer(const StudioServer&) = delete;
  StudioServer& operator=(const StudioServer&) = delete;

  uint16_t port() const;
  // The per-run secret (StudioAccess) that the WebSocket, /files and /api/library need.
  const std::string& token() const;
  std::string url() const;  // http://host:port/?token=TOKEN
  // Serves until stop(); returns once every session's process has been killed.
  void run();
  // Thread-safe.
  void stop();

  class Impl;  // in http_server.cpp, with the connections that use it

 private:
  std::unique_ptr<Impl> impl_;
};

// The scriptal library of the running deco (core/install_prefix.h): installed,
// <prefix>/share/opendeco/scriptals, else, in a build tree (<source>/build/deco),
// <source>/scriptals; empty when neither exists.
std::filesystem::path findScriptalLibrary();

// The Content-Type for a file name (by extension).
std::string contentType(const std::string& name);

}  // namespace deco
