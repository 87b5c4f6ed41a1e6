// The studio's scriptals (scriptals/studio) under undo and redo, replaying their own events
// files one interaction at a time: undoing each interaction gives, byte for byte, the SVG from
// before it; redoing them all gives the SVG from before the undos; an interaction after an
// undo drops the redo branch. An interaction that creates no module is no undo step.
#include <gtest/gtest.h>

#include "host/session.h"
#include "render/svg_target.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = DECO_SOURCE_DIR;

struct Case {
  const char* scriptal;
  const char* events;
  const char* shapes;  // --boundary, or null
  bool yDown;
};

class StudioScriptals : public ::testing::TestWithParam<Case> {};

// The events of the file grouped by interaction: each pointerdown or click starts a group.
std::vector<EventLog> interactions(const EventLog& log) {
  std::vector<EventLog> groups;
  for (const InputEvent& e : log.events) {
    bool starts = e.type == InputEvent::Type::PointerDown || e.type == InputEvent::Type::Click;
    if (starts || groups.empty()) groups.push_back({log.seed, {}});
    groups.back().events.push_back(e);
  }
  return groups;
}

TEST_P(StudioScriptals, UndoAndRedoOfEachInteractionAreByteIdentical) {
  const Case& c = GetParam();
  EventLog log = readEventFile(kSource / c.events);
  // The strokes and clicks only: the tools' menu changes between strokes (scriptals/tools) are
  // undo points of their own, which this grouping by pointer-down does not count.
  std::erase_if(log.events, [](const InputEvent& e) {
    return e.type == InputEvent::Type::Undo || e.type == InputEvent::Type::Redo || e.type == InputEvent::Type::Menu;
  });
  SessionOptions options;
  options.seed = log.seed;
  options.files.allowReadingFolder(kSource / "scriptals");  // as the studio allows its library (the tools' svg/ and lib/)
  Session session(options);
  session.load(kSource / c.scriptal);
  if (c.shapes) session.loadShapes(kSource / c.shapes);
  OutputOptions out;
  out.yUp = !c.yDown;
  auto svg = [&] { return renderSvg(session.scene(), out); };
  std::vector<std::string> before{svg()};
  std::vector<EventLog> groups = interactions(log), steps;
  for (const EventLog& group : groups) {
    ModuleId end = session.engine().idEnd();
    session.replay(group, kSource / c.events);
    if (session.engine().idEnd() == end) continue;  // created nothing (a click outside): no undo step
    steps.push_back(group);
    before.push_back(svg());
  }
  ASSERT_GE(steps.size(), 2u);
  groups = steps;
  for (size_t i = groups.size(); i > 0; --i) {
    ASSERT_TRUE(session.undo()) << "interaction " << i;
    EXPECT_EQ(svg(), before[i - 1]) << "undo of interaction " << i;
  }
  for (size_t i = 1; i <= groups.size(); ++i) {
    ASSERT_TRUE(session.redo()) << "interaction " << i;
    EXPECT_EQ(svg(), before[i]) << "redo of interaction " << i;
  }
  ASSERT_TRUE(session.undo());
  session.replay(groups.front(), kSource / c.events);
  EXPECT_FALSE(session.canRedo());
}

INSTANTIATE_TEST_SUITE_P(
    Scriptals, StudioScriptals,
    ::testing::Values(Case{"scriptals/tools/flower-brush.js", "scriptals/tools/events/flower-brush.json", nullptr, false},
                      Case{"scriptals/studio/click-to-fill.js", "scriptals/studio/events/click-to-fill.json",
                           "scriptals/studio/shapes.svg", true},
                      Case{"scriptals/studio/grow-near-brush.js", "scriptals/studio/events/grow-near-brush.json", nullptr, false},
                      Case{"scriptals/tools/symmetry-brush.js", "scriptals/tools/events/symmetry-brush.json", nullptr, false}),
    [](const auto& info) {
      std::string name = fs::path(info.param.scriptal).stem().string();
      std::erase(name, '-');
      return name;
    });

}  // namespace
}  // namespace deco
