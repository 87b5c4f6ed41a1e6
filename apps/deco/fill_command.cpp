#include "fill_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>

#include "command_line.h"
#include "core/atomic_file.h"
#include "core/option_range.h"
#include "core/subcommand_on_use.h"
#include "image/blend.h"
#include "image/image.h"
#include "render/export.h"
#include "render/pattern_bands.h"
#include "render/pattern_canvas.h"
#include "host/pattern_fill_run.h"

namespace deco {
namespace {

// "--size 2048x1536" within Image's limits.
std::pair<int, int> parseFillSize(const std::string& text) {
  auto [w, h] = parseSize(text);
  Image::checkSize(w, h, "--size: the fill");
  return {w, h};
}

// "--origin X,Y": the fill area's top-left corner in the document, each at most 9 digits before
// and after the point (stod would throw for a value out of double's range, or too small for it).
std::pair<double, double> parseOrigin(const std::string& text) {
  static const std::regex form(R"(\s*(-?\d{1,9}(?:\.\d{1,9})?)\s*,\s*(-?\d{1,9}(?:\.\d{1,9})?)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw std::invalid_argument("--origin " + text + ": expected X,Y (each at most 9 digits before and after the point), e.g. 120,80");
  return {std::stod(m[1]), std::stod(m[2])};
}

Color parseForeground(const std::string& text) {
  std::optional<Color> c = parseHexColor(text);
  if (!c) throw std::invalid_argument("--foreground " + text + ": expected #rrggbb");
  return *c;
}

Image loadInput(const std::string& option, const std::string& file) {
  try {
    return Image::load(file);
  } catch (const std::exception& e) {
    throw std::runtime_error(option + " " + e.what());
  }
}

void requireSize(const Image& image, const std::string& option, const std::string& file, int width, int height) {
  if (image.width() != width || image.height() != height)
    throw std::invalid_argument(option + " " + file + " is " + std::to_string(image.width()) + "x" +
                                std::to_string(image.height()) + ", the fill is " + std::to_string(width) + "x" +
                                std::to_string(height) + ": it must have the fill's size");
}

void outputFormatCheck(const std::string& output) {
  try {
    exportFormatOf(output, ExportKind::Image);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("-o ") + e.what());
  }
  std::filesystem::path folder = std::filesystem::path(output).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    throw std::invalid_argument("-o " + output + ": cannot write: the folder " + folder.string() + " does not exist");
}

}  // namespace

CLI::App* addFillCommand(CLI::App& app, FillOptions& o) {
  const char* help = "Fill an area with a pattern image placed by a scriptal (Photoshop's scripted patterns)";
  return addSubcommandOnUse(app, "fill", help, [&o](CLI::App& cmd) {
    cmd.add_option("scriptal", o.scriptal, "The pattern scriptal (.js)")->required();
    cmd.add_option("--pattern", o.pattern, "The pattern image: PNG (8 or 16 bits) or TGA")->required();
    cmd.add_option("--size", o.size, "The fill area WIDTHxHEIGHT in pixels")->required();
    cmd.add_option("-o,--output", o.output, "Output image: .png or .tga")->required();
    cmd.add_option("--mask", o.mask, "A selection of the fill's size: white fills, black does not, grey in part");
    cmd.add_option("--into", o.into, "An image of the fill's size to blend the fill into (default: transparent)");
    cmd.add_option("--mode", o.mode, "Blend mode of the fill onto --into (normal, multiply, … or kpsBlend…)")->capture_default_str();
    cmd.add_option("--opacity", o.opacity, "Opacity of the fill in percent")->capture_default_str()->check(numberIn(0, 100));
    cmd.add_option("--origin", o.origin, "The area's top-left corner in the document, X,Y (kpsOrigin; default 0,0)");
    cmd.add_option("--foreground", o.foreground, "The foreground colour #rrggbb (kpsForegroundColor; default black)");
    cmd.add_option("--path", o.paths, "An SVG (or OBJ) path in the area's pixels, a selected path (kpsSelectedPaths; repeatable)")
        ->allow_extra_args(false);
    cmd.add_option("--set", o.sets, "Set a scriptal parameter: NAME=VALUE (repeatable)")->allow_extra_args(false);
    cmd.add_option("--seed", o.seed, "Seed of the engine's random generator")->capture_default_str()
        ->check(wholeNumberIn(0, kMaxSeedOption));
    cmd.add_option("--max-steps", o.maxSteps, "Steps after which modules still growing are stopped")->capture_default_str()
        ->check(wholeNumberIn(1, kMaxStepsOption));
    cmd.add_option("--step-timeout", o.stepTimeout, "Seconds a step may run before it is stopped as a runaway")->capture_default_str()
        ->check(numberIn(kMinStepTimeout, kMaxStepTimeout));
    cmd.add_option("--max-memory", o.maxMemory, kMaxMemoryHelp)->transform(memorySize());
    cmd.add_flag("-q,--quiet", o.quiet, "No Engine.message output");
    cmd.add_flag("--strict", o.strict, kStrictHelp);
    o.access.addOptions(cmd);
  });
}

void runFill(const FillOptions& o) {
  // Every argument is checked before the scriptal runs.
  PatternFillRun run;
  run.scriptal = o.scriptal;
  std::tie(run.area.width, run.area.height) = parseFillSize(o.size);
  if (!o.origin.empty()) std::tie(run.area.originX, run.area.originY) = parseOrigin(o.origin);
  if (!o.foreground.empty()) run.area.foreground = parseForeground(o.foreground);
  BlendMode mode = [&] {
    try {
      return parseBlendMode(o.mode);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--mode: ") + e.what());
    }
  }();
  outputFormatCheck(o.output);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.scriptal, ec)) throw std::invalid_argument(o.scriptal + ": no such scriptal");
  for (const auto& p : o.paths) {
    if (!std::filesystem::is_regular_file(p, ec)) throw std::invalid_argument("--path " + p + ": no such file");
    run.area.selectedPaths.push_back(p);
  }
  run.sets = parseSets(o.sets);
  run.pattern = std::make_shared<const Image>(loadInput("--pattern", o.pattern));
  std::optional<Image> mask, into;
  if (!o.mask.empty()) {
    mask = loadInput("--mask", o.mask);
    requireSize(*mask, "--mask", o.mask, run.area.width, run.area.height);
  }
  if (!o.into.empty()) {
    into = loadInput("--into", o.into);
    requireSize(*into, "--into", o.into, run.area.width, run.area.height);
  }
  run.maxSteps = o.maxSteps;
  std::unique_ptr<Watchdog> watchdog = startWatchdog(o.scriptal, o.maxMemory);
  std::vector<std::string> inputs{o.pattern, o.mask, o.into};
  inputs.insert(inputs.end(), o.paths.begin(), o.paths.end());
  run.model = modelOptions(o.seed, o.stepTimeout, o.quiet, o.strict, *watchdog, o.access, o.access.filePolicy(o.scriptal, inputs));

  Scene scene = std::move(recordPatternFill(run).scene);
  // Section 4.3: the placements are drawn into a scratch layer, which is then blended into the
  // document's layer — here --into or transparency — with the fill's mode and opacity, through
  // the selection.
  std::optional<std::vector<float>> coverage;
  if (mask) coverage = selectionCoverage(*mask);
  // Onto transparency every mode but Dissolve (which dithers partial alpha) leaves the fill as is:
  // a PNG is encoded as the fill is drawn (render/pattern_bands.h).
  bool asDrawn = !into && o.opacity == 100 && mode != BlendMode::kDissolve;
  if (asDrawn && exportFormatOf(o.output, ExportKind::Image) == ExportFormat::Png) {
    writeFileAtomically(o.output, encodePatternFillPng(scene, run.area.width, run.area.height, coverage ? &*coverage : nullptr, o.seed));
    return;
  }
  Image fill(run.area.width, run.area.height);
  renderPatternFill(scene, fill, coverage ? &*coverage : nullptr, o.seed);
  if (asDrawn) {
    fill.save(o.output);
    return;
  }
  Image result = into ? std::move(*into) : Image(run.area.width, run.area.height);
  blendImage(result, fill, 0, 0, mode, static_cast<float>(o.opacity / 100), o.seed);
  result.save(o.output);
}

}  // namespace deco
