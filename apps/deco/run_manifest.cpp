#include "run_manifest.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "core/regular_file.h"
#include "core/sha256.h"

namespace deco {

namespace {

// A file of the run: its path as given, its size and SHA-256.
nlohmann::json fileEntry(const std::string& path) {
  std::optional<std::string> digest = fileSha256Hex(path);
  std::error_code error;
  uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!digest || error) throw std::runtime_error(path + ": cannot read it back for --manifest");
  return {{"path", path}, {"bytes", bytes}, {"sha256", *digest}};
}

}  // namespace

RunManifest::RunManifest(const std::string& path, RunRecord record)
    : path_(path), record_(std::move(record)), file_(std::make_unique<AtomicFile>(path)) {}

void RunManifest::finish(int exitStatus) {
  if (!file_) return;
  std::unique_ptr<AtomicFile> file = std::move(file_);
  nlohmann::json outputs = nlohmann::json::array();
  if (exitStatus == 0)
    for (const std::string& output : outputs_) outputs.push_back(fileEntry(output));
  std::string problem;
  std::optional<std::string> source = readRegularFile(record_.scriptal, kScriptalFile, problem);
  nlohmann::json manifest = {
      {"deco", DECO_VERSION},
      {"scriptal", {{"path", record_.scriptal}, {"sha256", source ? nlohmann::json(sha256Hex(*source)) : nlohmann::json()}}},
      {"seed", record_.seed},
      {"set", record_.sets},
      {"steps", steps_ ? nlohmann::json(*steps_) : nlohmann::json()},
      {"events", record_.events.empty() ? nlohmann::json() : nlohmann::json(record_.events)},
      {"outputs", outputs},
      {"exitStatus", exitStatus},
  };
  file->write(manifest.dump(1) + "\n");
  file->commit();
}

}  // namespace deco
