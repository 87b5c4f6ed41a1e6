#include "scriptal_access.h"

#include <stdexcept>
#include <system_error>

#include "studio/http_server.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

fs::path existingFolder(const char* option, const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw std::invalid_argument(std::string(option) + " " + folder + ": not a folder");
  return folder;
}

}  // namespace

void ScriptalAccess::addOptions(CLI::App& command) {
  command.add_option("--env-path", envPath,
                     "A folder of environmental libraries (libdeco-env-NAME.so), searched before DECO_ENV_PATH "
                     "(repeatable); the scriptal's own folder is never searched")
      ->allow_extra_args(false);  // one folder each: `--allow-read D t.js` leaves t.js the scriptal
  command.add_option("--allow-read", allowRead,
                     "A folder the scriptal may read files from, besides its own and the files named here (repeatable)")
      ->allow_extra_args(false);
  command.add_option("--allow-write", allowWrite,
                     "A folder the scriptal may write files into (Image.save; repeatable; default: none)")
      ->allow_extra_args(false);
}

std::vector<fs::path> ScriptalAccess::environmentFolders() const {
  std::vector<fs::path> folders;
  for (const auto& folder : envPath) folders.push_back(existingFolder("--env-path", folder));
  return folders;
}

FilePolicy ScriptalAccess::filePolicy(const std::string& scriptal, const std::vector<std::string>& inputs) const {
  FilePolicy policy;
  fs::path folder = fs::path(scriptal).parent_path();
  policy.allowReadingFolder(folder.empty() ? fs::path(".") : folder);
  // The library shipped with deco (the studio's root 0): its scriptals share its shapes.
  if (fs::path library = findScriptalLibrary(); !library.empty()) policy.allowReadingFolder(library);
  for (const auto& file : inputs)
    if (!file.empty()) policy.allowReadingFile(file);
  for (const auto& dir : allowRead) policy.allowReadingFolder(existingFolder("--allow-read", dir));
  for (const auto& dir : allowWrite) policy.allowWritingFolder(existingFolder("--allow-write", dir));
  policy.setHints("use --allow-read DIR", "use --allow-write DIR");
  return policy;
}

}  // namespace deco
