#include "core/base64.h"
#include "studio/studio_fill.h"

#include <memory>
#include <stdexcept>

#include "image/image.h"
#include "render/pattern_canvas.h"
#include "host/pattern_fill_run.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPngDataUrl = "data:image/png;base64,";

std::shared_ptr<const Image> loadPattern(const msg::Fill& request, const StudioFillContext& context) {
  auto refuse = [](const std::string& why) { throw MessageError{"fill: pattern " + why, "pattern", "fill"}; };
  const bool dropped = request.pattern.starts_with(kPngDataUrl);
  const std::string shown = dropped ? std::string("(a dropped PNG)") : "\"" + request.pattern + "\"";
  fs::path file;
  if (dropped) {
    std::string bytes;
    try {
      bytes = base64Decode(std::string_view(request.pattern).substr(kPngDataUrl.size()));
    } catch (const std::invalid_argument& e) {
      refuse(shown + ": " + e.what());
    }
    file = context.writeFile("pattern.png", bytes);
  } else {
    LookupResult found = context.roots->resolve(request.root, request.pattern);
    if (found.status == Lookup::Refused) refuse(shown + " is refused (outside its root)");
    if (found.status == Lookup::NotFound) refuse(shown + ": no such file in root " + std::to_string(request.root));
    file = found.file;
  }
  try {
    return std::make_shared<const Image>(Image::load(file));
  } catch (const std::exception& e) {
    refuse(shown + ": " + e.what());
  }
  return nullptr;  // not reached
}

}  // namespace

std::vector<std::pair<std::string, std::string>> fillPresets(const std::vector<msg::Menu>& values) {
  std::vector<std::pair<std::string, std::string>> presets;
  for (const msg::Menu& v : values) presets.emplace_back(v.owner + "." + v.name, menuValueText(v.value));
  return presets;
}

StudioFillResult runStudioFill(const msg::Fill& request, const StudioFillContext& context) {
  if (request.root >= context.roots->size())
    throw MessageError{"fill: there is no library root " + std::to_string(request.root), "root", "fill"};
  LookupResult scriptal = context.roots->resolve(request.root, request.path);
  if (scriptal.status == Lookup::Refused)
    throw MessageError{"fill: path \"" + request.path + "\" is refused (outside its root)", "path", "fill"};
  if (scriptal.status == Lookup::NotFound)
    throw MessageError{"fill: no file \"" + request.path + "\" in root " + std::to_string(request.root), "path", "fill"};
  try {
    Image::checkSize(request.width, request.height, "fill: the area");
  } catch (const std::invalid_argument& e) {
    throw MessageError{e.what(), "width", "fill"};
  }

  PatternFillRun run;
  run.model = context.model;
  run.model.seed = request.seed;
  run.scriptal = scriptal.file;
  run.area.width = request.width;
  run.area.height = request.height;
  run.pattern = loadPattern(request, context);
  run.sets = fillPresets(request.values);
  PatternFillResult recorded;
  try {
    recorded = recordPatternFill(run);
  } catch (const MenuError& e) {
    throw MessageError{std::string("fill: values: ") + e.what(), "values", "fill"};
  }
  Image fill(request.width, request.height);
  renderPatternFill(recorded.scene, fill, nullptr, request.seed);
  return {request.width, request.height, fill.encode(ImageFileFormat::kPng), std::move(recorded.menus)};
}

}  // namespace deco
