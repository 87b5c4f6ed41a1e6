#include "studio/studio_command.h"

#include <filesystem>
#include <iostream>

#include "core/option_range.h"
#include "studio/http_server.h"
#include "studio/library_roots.h"

namespace deco {

namespace fs = std::filesystem;

void addStudioOptions(CLI::App& command, StudioCommand& o) {
  command.add_option("--host", o.host, "Address to listen on")->capture_default_str();
  command.add_option("--port", o.port, "Port to listen on (0: any free port)")->capture_default_str()
      ->check(wholeNumberIn(0, 65535));
  command.add_option("--open", o.open, "A scriptal every new session opens");
  command.add_option("--step-timeout", o.stepTimeout, "Seconds a step may run before it is stopped as a runaway")
      ->capture_default_str()
      ->check(numberIn(kMinStepTimeout, kMaxStepTimeout));
  command.add_option("folders", o.folders, "More folders of scriptals and shapes to serve");
}

int runStudio(const StudioCommand& o) {
  try {
    StudioServerOptions options;
    options.host = o.host;
    options.port = o.port;
    options.stepTimeLimitSeconds = o.stepTimeout;
    options.handleSignals = true;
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

}  // namespace deco
