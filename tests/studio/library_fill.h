// The studio's pattern-fill mode run on a scriptal of the library shipped with deco (scriptals/),
// and the same fill made by `deco fill`: the model pages' tests (tree_fill_test, flame_fill_test)
// compare the two and look at where the model drew.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/image.h"
#include "studio/studio_fill.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco::test {

inline std::filesystem::path libraryFolder() { return std::filesystem::path(DECO_SOURCE_DIR) / "scriptals"; }

// runStudioFill of `request` (paths relative to the library) with the library as its only root.
inline StudioFillResult fillFromLibrary(const msg::Fill& request) {
  LibraryRoots roots({libraryFolder()});
  StudioFillContext context;
  context.roots = &roots;
  context.model.files.allowReadingFolder(libraryFolder());
  context.model.stepTimeLimitSeconds = 20;
  return runStudioFill(request, context);
}

// The PNG `deco fill` makes of `request` (its scriptal, pattern, size and seed) with `options`
// (the --set of its menu values); empty, and a test failure, when deco fill fails.
inline std::string decoFillOf(const msg::Fill& request, const std::string& options) {
  std::filesystem::path folder = makeTestFolder(), out = folder / "fill.png";
  std::string command = std::string(DECO_BINARY) + " fill -q " + (libraryFolder() / request.path).string() +
                        " --pattern " + (libraryFolder() / request.pattern).string() + " --size " +
                        std::to_string(request.width) + "x" + std::to_string(request.height) + " --seed " +
                        std::to_string(request.seed) + " " + options + " -o " + out.string();
  std::string png;
  if (std::system(command.c_str()) == 0) png = readFile(out);
  else ADD_FAILURE() << command;
  std::filesystem::remove_all(folder);
  return png;
}

// How many pixels of [x0, x1) × [y0, y1) are more than half opaque.
inline int painted(const Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += image.at(x, y).a > 0.5f;
  return n;
}

// The item `name` of the fill's panel; null when there is none.
inline const MenuItem* panelItem(const StudioFillResult& result, const std::string& name) {
  for (const MenuPanel& panel : result.menus)
    for (const MenuItem& item : panel.items)
      if (item.name == name) return &item;
  return nullptr;
}

}  // namespace deco::test
