#include "env/environment_loader.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <string_view>
#include <system_error>

#include "core/install_prefix.h"

namespace deco {
namespace {

std::unique_ptr<Environment> create(const EnvironmentEntry& entry, const std::string& name,
                                    const std::string& objectName, EnvironmentHost& host, const std::string& origin) {
  std::unique_ptr<Environment> environment;
  try {
    environment = entry.create(objectName, host);
  } catch (const std::exception& e) {
    throw EnvironmentError("environment " + name + " (" + origin + "): creating " + objectName +
                           " failed: " + e.what());
  } catch (...) {
    throw EnvironmentError("environment " + name + " (" + origin + "): creating " + objectName +
                           " failed with an unknown exception");
  }
  if (!environment)
    throw EnvironmentError("environment " + name + " (" + origin + "): its factory returned no environment");
  return environment;
}

// Why other users could replace the library at `file` (resolved), or empty when they cannot.
std::string replaceableBy(const std::filesystem::path& file) {
  for (const std::filesystem::path& p : {file, file.parent_path()}) {
    struct stat info {};
    if (::stat(p.c_str(), &info) != 0) return p.string() + ": cannot stat: " + std::strerror(errno);
    if (info.st_mode & S_IWOTH) return p.string() + " is writable by other users";
    if (info.st_uid != 0 && info.st_uid != ::geteuid())
      return p.string() + " belongs to another user (uid " + std::to_string(info.st_uid) + ")";
  }
  return {};
}

}  // namespace

bool isLibraryName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::optional<TrustedLibrary> openTrustedLibrary(const std::string& what, const std::string& file,
                                                 std::span<const std::filesystem::path> searchPath, std::string& tried) {
  for (const auto& folder : searchPath) {
    std::filesystem::path candidate = folder / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(candidate, ec)) {
      tried += "\n  " + candidate.string();
      continue;
    }
    std::string origin = candidate.string();
    std::filesystem::path real = std::filesystem::canonical(candidate, ec);
    if (ec) throw EnvironmentError(what + ": cannot resolve " + origin + ": " + ec.message());
    if (std::string why = replaceableBy(real); !why.empty())
      throw EnvironmentError(what + ": " + origin + " is not loaded: " + why +
                             " (a library others can replace would run their code)");
    void* handle = dlopen(origin.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw EnvironmentError(what + ": cannot load " + origin + ": " + dlerror());
    return TrustedLibrary{std::shared_ptr<void>(handle, [](void* h) { dlclose(h); }), origin};
  }
  return std::nullopt;
}

std::string environmentLibraryName(const std::string& name) { return "libdeco-env-" + name + ".so"; }

std::filesystem::path environmentInstallFolder() { return installPrefix() / kInstalledEnvironments; }

std::vector<std::filesystem::path> environmentSearchPath(std::span<const std::filesystem::path> chosenFolders,
                                                         const char* envPath) {
  std::vector<std::filesystem::path> path(chosenFolders.begin(), chosenFolders.end());
  if (envPath) {
    std::string_view rest(envPath);
    while (!rest.empty()) {
      size_t colon = rest.find(':');
      std::string_view folder = rest.substr(0, colon);
      if (!folder.empty()) path.emplace_back(folder);
      rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    }
  }
  path.push_back(environmentInstallFolder());
  return path;
}

LoadedEnvironment loadEnvironment(const std::string& name, const std::string& objectName, EnvironmentHost& host,
                                  std::span<const std::filesystem::path> searchPath,
                                  std::span<const EnvironmentEntry> builtins) {
  if (!isLibraryName(name))
    throw EnvironmentError("\"" + name + "\" is not an environment name (letters, digits and _ only)");
  for (const EnvironmentEntry& entry : builtins)
    if (name == entry.name) return {nullptr, create(entry, name, objectName, host, "built-in"), "built-in"};

  std::string file = environmentLibraryName(name), tried;
  if (std::optional<TrustedLibrary> found = openTrustedLibrary("environment " + name, file, searchPath, tried)) {
    const std::string& origin = found->path;
    using EntryFunction = const EnvironmentEntry* (*)();
    auto function = reinterpret_cast<EntryFunction>(dlsym(found->handle.get(), kEnvironmentEntrySymbol));
    if (!function)
      throw EnvironmentError("environment " + name + ": " + origin + " has no " + kEnvironmentEntrySymbol +
                             " function (define it with DECO_ENVIRONMENT_ENTRY)");
    const EnvironmentEntry* entry = function();
    if (!entry) throw EnvironmentError("environment " + name + ": " + origin + " returned no entry");
    if (entry->abiVersion != kEnvironmentAbiVersion)
      throw EnvironmentError("environment " + name + ": " + origin + " was built for environment ABI " +
                             std::to_string(entry->abiVersion) + ", this deco has ABI " +
                             std::to_string(kEnvironmentAbiVersion) + ": rebuild it against this deco's SDK");
    if (!entry->name || name != entry->name)
      throw EnvironmentError("environment " + name + ": " + origin + " provides the environment " +
                             (entry->name ? entry->name : "(unnamed)") + ", not " + name);
    if (!entry->create) throw EnvironmentError("environment " + name + ": " + origin + " has no factory");
    auto environment = create(*entry, name, objectName, host, origin);
    return {std::move(found->handle), std::move(environment), origin};
  }
  throw EnvironmentError("unknown environment " + name + ": it is not built in, and no " + file +
                         " is in the folders searched (--env-path, DECO_ENV_PATH, the install folder; never the scriptal's "
                         "folder):" + tried);
}

}  // namespace deco
