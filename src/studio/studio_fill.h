// StudioFill: the studio's pattern-fill mode (docs/studio-protocol.md, "Pattern fill"; issue 6):
// one `fill` request — a pattern scriptal of a library root, the pattern image (a file of the same
// root, or a dropped PNG as a data URL), the area's size and the menu values — run the way
// `deco fill` runs it (host/pattern_fill_run.h's recordPatternFill, then renderPatternFill onto transparency), so the PNG
// is byte for byte the one `deco fill SCRIPTAL --pattern P --size WxH --set owner.name=V… --seed S`
// writes. Runs on the calling (session) thread with the session's step time budget.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/menu.h"
#include "host/model_runner.h"
#include "studio/client_message.h"
#include "studio/library_roots.h"

namespace deco {

struct StudioFillResult {
  int width = 0, height = 0;
  std::string png;               // the fill's bytes, as deco fill writes them
  std::vector<MenuPanel> menus;  // the scriptal's panels with the values the run used
};

struct StudioFillContext {
  const LibraryRoots* roots = nullptr;
  // The session's model options (its step budget, log, file policy — studioFilePolicy — and
  // environment folders); the seed is the request's.
  ModelOptions model;
  // Writes bytes as a file of the session's own folder (a dropped pattern); returns its path.
  std::function<std::filesystem::path(const std::string& name, const std::string& bytes)> writeFile;
};

// Throws MessageError naming the field (root, path, pattern, width/height, values) for what the
// request gets wrong, and what recordPatternFill and renderPatternFill throw (ScriptError with
// file:line:col) for what the scriptal does.
StudioFillResult runStudioFill(const msg::Fill& request, const StudioFillContext& context);

// "owner.name" = text presets for recordPatternFill from wire values (engine/menu.h's text form).
std::vector<std::pair<std::string, std::string>> fillPresets(const std::vector<msg::Menu>& values);

}  // namespace deco
