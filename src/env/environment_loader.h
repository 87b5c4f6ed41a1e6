// Finding and creating environments by name (paper Section 6: Engine.addEnvironment("Name")).
//
// A name is first looked up among the built-ins, then as the shared library
// `libdeco-env-<Name>.so` in each folder of the search path, in order — only places the user
// chose, never the scriptal's folder or a studio session's (a library's constructors run as soon
// as it is loaded, before any check, and a scriptal comes from anywhere):
//   1. each folder given with --env-path, in order,
//   2. each folder of the colon-separated DECO_ENV_PATH (empty entries are skipped),
//   3. the install folder, <prefix>/lib/opendeco/environments, where <prefix> is the folder above
//      the running executable's (<prefix>/bin/deco), so an installed tree can be moved.
// A library that other users could replace — the file or its folder writable by others, or
// owned by a user other than root and the one running deco — is refused, not loaded.
// A library exports DECO_ENVIRONMENT_ENTRY; its entry must carry kEnvironmentAbiVersion and
// the name that was asked for. Every failure throws EnvironmentError naming the environment,
// the library and (when nothing was found) every path tried.
//
// Loading one library twice (two object names) calls its factory twice: two independent
// environments sharing the library's code, which stays loaded while either lives.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "deco/environment.h"

namespace deco {

struct LoadedEnvironment {
  std::shared_ptr<void> library;  // the dlopen handle (null for a built-in); outlives `environment`
  std::unique_ptr<Environment> environment;
  std::string origin;             // "built-in" or the library's path, for messages
};

// Whether `name` may name a library (letters, digits and _ only: never a path).
bool isLibraryName(const std::string& name);

// A shared library opened under the rules above (also those of model libraries,
// models/model_loader.h): the first folder of `searchPath` holding `file` is the one; the
// library is refused when others could replace it. nullopt when no folder holds it (each
// candidate tried is appended to `tried`, one a line). Throws EnvironmentError starting with
// `what` ("environment Name") when the file is found but refused or cannot be loaded.
struct TrustedLibrary {
  std::shared_ptr<void> handle;  // the dlopen handle; dlclose when the last copy goes
  std::string path;              // as found, for messages
};
std::optional<TrustedLibrary> openTrustedLibrary(const std::string& what, const std::string& file,
                                                 std::span<const std::filesystem::path> searchPath, std::string& tried);

// The library file name for an environment name: libdeco-env-<Name>.so.
std::string environmentLibraryName(const std::string& name);

// The search path above: the --env-path folders, then `envPath`, the value of DECO_ENV_PATH
// (null: unset), then the install folder.
std::vector<std::filesystem::path> environmentSearchPath(std::span<const std::filesystem::path> chosenFolders,
                                                         const char* envPath);

// The install folder (<prefix>/lib/opendeco/environments, from the running executable's path; core/install_prefix.h).
std::filesystem::path environmentInstallFolder();

LoadedEnvironment loadEnvironment(const std::string& name, const std::string& objectName, EnvironmentHost& host,
                                  std::span<const std::filesystem::path> searchPath,
                                  std::span<const EnvironmentEntry> builtins);

}  // namespace deco
