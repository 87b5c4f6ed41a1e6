// Where an installed deco finds what is installed with it (CMakeLists.txt, "Install"): the
// prefix is the folder above the running executable's (<prefix>/bin/deco), so an installed tree
// works wherever `cmake --install --prefix` or the .deb put it, and can be moved.
#pragma once

#include <filesystem>

namespace deco {

// <prefix>, from /proc/self/exe with every link resolved (/usr/local when that cannot be read).
std::filesystem::path installPrefix();

// The folders below <prefix> (relative; CMakeLists.txt installs into the same ones).
inline const std::filesystem::path kInstalledScriptals = "share/opendeco/scriptals";      // the scriptal library
inline const std::filesystem::path kInstalledEnvironments = "lib/opendeco/environments";  // libdeco-env-*.so, libdeco-model-*.so

}  // namespace deco
