// `deco studio [--host H] [--port P] [--open SCRIPTAL] [FOLDER…]`: the command line of the studio
// server (docs/studio-protocol.md). Root 0 is the scriptal library found next to the binary, then
// each FOLDER; --open names a scriptal that every new session opens (its folder becomes a root when
// it is in none of them). The URL, with the run's secret token (?token=…), is printed as the
// first line on stdout. DECO_STUDIO_TOKEN, when set, is the token instead of a random one.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace deco {

struct StudioCommand {
  std::string host = "127.0.0.1";
  uint16_t port = 8080;
  std::string open;
  std::vector<std::string> folders;
  double stepTimeout = 2;
  uint64_t maxMemory = 0;  // bytes; 0: defaultMaxResidentBytes()
  bool strict = false;     // --strict (StudioServerOptions::strict)
  std::vector<std::string> envPath;
};

void addStudioOptions(CLI::App& command, StudioCommand& options);
// Serves until SIGINT/SIGTERM; returns the exit code (2 for a usage or listening error).
int runStudio(const StudioCommand& options);

// `deco studio-session --fd N --parent PID`: one studio session, as the server spawns it
// (studio/session_process.h); not listed by --help.
struct StudioSessionCommand {
  int fd = -1;
  int parent = 0;
};
CLI::App* addStudioSessionCommand(CLI::App& app, StudioSessionCommand& options);
int runStudioSession(const StudioSessionCommand& options);

}  // namespace deco
