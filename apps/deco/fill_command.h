// `deco fill`: Photoshop's Fill ▸ Scripted Patterns on the command line (issue 6). The scriptal
// places the pattern image in the fill area (script/pattern_fill.h); the result is blended into
// an existing image (--into) or onto transparency, limited to a selection (--mask), and written
// as PNG (or TGA) atomically: a failed fill leaves no file.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "scriptal_access.h"

namespace deco {

struct FillOptions {
  std::string scriptal, pattern, size, output, mask, into, origin, foreground, mode = "normal";
  std::vector<std::string> sets, paths;
  double opacity = 100;
  uint32_t seed = 1;
  uint64_t maxSteps = 10000;
  double stepTimeout = 20;
  size_t maxMemory = 0;  // --max-memory, bytes; 0: the default
  bool quiet = false;
  bool strict = false;  // --strict (ModelOptions::strict)
  ScriptalAccess access;
};

// Declares the subcommand and its options (bound to `options`).
CLI::App* addFillCommand(CLI::App& app, FillOptions& options);
// Runs the fill and writes the output. Bad arguments and I/O errors throw std::runtime_error or
// std::invalid_argument naming the option and the file; scriptal errors throw ScriptError.
void runFill(const FillOptions& options);

}  // namespace deco
