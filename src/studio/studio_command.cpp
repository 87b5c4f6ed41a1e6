#include "studio/studio_command.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/option_range.h"
#include "core/subcommand_on_use.h"
#include "studio/http_server.h"
#include "studio/library_roots.h"
#include "studio/session_process.h"

namespace deco {

namespace fs = std::filesystem;

namespace {

// DECO_STUDIO_TOKEN: a fixed token instead of a random one (a restarted server that open pages
// reconnect to). An environment variable, not an option, as other users can read a command line.
std::string checkedToken(std::string token) {
  bool plain = token.find_first_not_of("0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ-_") ==
               std::string::npos;
  if (token.size() < 32 || token.size() > 256 || !plain)
    throw std::invalid_argument("DECO_STUDIO_TOKEN: expected 32 to 256 letters, digits, - or _ (or leave it unset "
                                "for a random token)");
  return token;
}

}  // namespace

void addStudioOptions(CLI::App& command, StudioCommand& o) {
  command.add_option("--host", o.host, "Address to listen on")->capture_default_str();
  command.add_option("--port", o.port, "Port to listen on (0: any free port)")->capture_default_str()
      ->check(wholeNumberIn(0, 65535));
  command.add_option("--open", o.open, "A scriptal every new session opens");
  command.add_option("--step-timeout", o.stepTimeout, "Seconds a step may run before it is stopped as a runaway")
      ->capture_default_str()
      ->check(numberIn(kMinStepTimeout, kMaxStepTimeout));
  command.add_option("--max-memory", o.maxMemory,
                     "Resident memory a session may use before it is stopped and restored, e.g. 2G or 500M, "
                     "from 64M to 1T (default: 3/4 of the physical memory, at most 8G)")
      ->transform(memorySize());
  command.add_option("--env-path", o.envPath,
                     "A folder of environmental libraries (libdeco-env-NAME.so), searched before DECO_ENV_PATH "
                     "(repeatable); a session's folder is never searched")
      ->allow_extra_args(false);  // one folder each, so the FOLDERs after it stay library folders
  command.add_flag("--strict", o.strict,
                   "In every session, a NaN, infinite or missing coordinate is a scriptal error at its line; "
                   "without it the call draws nothing, with one warning (as deco run --strict)");
  command.add_option("folders", o.folders, "More folders of scriptals and shapes to serve");
}

int runStudio(const StudioCommand& o) {
  try {
    StudioServerOptions options;
    options.host = o.host;
    options.port = o.port;
    options.stepTimeLimitSeconds = o.stepTimeout;
    options.strict = o.strict;
    options.handleSignals = true;
    if (const char* token = std::getenv("DECO_STUDIO_TOKEN")) options.token = checkedToken(token);
    if (o.maxMemory) options.maxMemoryBytes = o.maxMemory;
    for (const auto& folder : o.envPath) {
      std::error_code ec;
      if (!fs::is_directory(folder, ec)) throw std::invalid_argument("--env-path " + folder + ": not a folder");
      options.environmentFolders.emplace_back(folder);
    }
    fs::path library = findScriptalLibrary();
    if (library.empty()) std::cerr << "warning: no scriptal library found next to the binary\n";
    else options.roots.push_back(library);
    for (const auto& folder : o.folders) options.roots.emplace_back(folder);
    if (!o.open.empty()) {
      std::error_code ec;
      if (!fs::is_regular_file(o.open, ec)) throw std::invalid_argument("--open " + o.open + ": no such file");
      fs::path file = fs::canonical(o.open);
      // The first root it is inside, else its own folder as a new root.
      LibraryRoots roots(options.roots);
      for (size_t i = 0; i < roots.size() && !options.open; ++i) {
        std::string rel = file.lexically_relative(roots.root(i)).generic_string();
        if (!rel.empty() && !rel.starts_with("..") && roots.resolve(i, rel).status == Lookup::Found)
          options.open = {{i, rel}};
      }
      if (!options.open) {
        options.roots.push_back(file.parent_path());
        options.open = {{options.roots.size() - 1, file.filename().string()}};
      }
    }
    StudioServer server(options);
    std::cout << server.url() << std::endl;
    server.run();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "deco studio: " << e.what() << "\n";
    return 2;
  }
}

CLI::App* addStudioSessionCommand(CLI::App& app, StudioSessionCommand& o) {
  CLI::App* command = addSubcommandOnUse(app, "studio-session", "One studio session (spawned by deco studio)",
                                         [&o](CLI::App& session) {
                                           session.add_option("--fd", o.fd, "The socket to the server")->required();
                                           session.add_option("--parent", o.parent, "The server's process id")->required();
                                         });
  command->group("");  // hidden
  return command;
}

int runStudioSession(const StudioSessionCommand& o) { return runSessionProcess(o.fd, o.parent); }

}  // namespace deco
