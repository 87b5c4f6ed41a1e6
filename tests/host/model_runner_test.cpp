// ModelRunner (src/host/model_runner.h), the one way every host runs a model, and the pattern-fill
// run on it (host/pattern_fill_run.h): the stop rule of run() (--steps, kNumSimulationSteps,
// until idle, the max-steps stop and its warning, the initial state of a run of no step, every
// step drawn into the memory of the frame before it), the
// one preset rule for every host (a menu first, ENVIRONMENT.NAME to that environment's menu —
// also in a fill —, the rest as globals), and a scriptal written the way the shipped Photoshop
// patterns are (tests/fixtures/patterns/shipped-style.js) running unchanged.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/constants.h"
#include "host/model_runner.h"
#include "host/pattern_fill_run.h"
#include "image/image.h"
#include "render/command_list.h"
#include "script/runtime.h"
#include "../support/resident_pages.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = fs::path(DECO_SOURCE_DIR) / "tests" / "fixtures" / "patterns";

// Each step adds one module, forever.
constexpr const char* kGrowForever = R"(function G() {}
G.prototype.produce = function () { Engine.addModule(new G); return kDontCallAgain; };
G.prototype.render = function (api) { api.Circle(1); };
Engine.addModule(new G);
)";

class Runner : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  ModelOptions options() {
    ModelOptions o;
    o.log = [this](LogLevel level, const std::string& text) { logs_.emplace_back(level, text); };
    return o;
  }
  // The circles in a scene's frame.
  static size_t circles(const Scene& scene) {
    size_t n = 0;
    const auto& d = scene.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i)) n += static_cast<int>(d[i]) == static_cast<int>(Op::Circle);
    return n;
  }

  // The number an item of `owner`'s panel holds (nullopt: no such item).
  static std::optional<double> menuNumber(const std::vector<MenuPanel>& panels, const std::string& owner,
                                          const std::string& name) {
    for (const MenuPanel& panel : panels)
      for (const MenuItem& item : panel.items)
        if (panel.owner == owner && item.name == name) return std::get<double>(item.value.value);
    return std::nullopt;
  }

  fs::path dir_;
  std::vector<std::pair<LogLevel, std::string>> logs_;
};

TEST_F(Runner, UntilIdleStopsAtMaxStepsWithTheWarning) {
  ModelRunner runner(options());
  runner.load(write("grow.js", kGrowForever));
  Scene scene;
  std::vector<uint64_t> seen;
  EXPECT_EQ(runner.run(scene, RunLength{std::nullopt, 5, " (hint)"}, [&](uint64_t step, const Scene&) { seen.push_back(step); }),
            5u);
  EXPECT_EQ(seen, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_FALSE(runner.idle());
  ASSERT_EQ(logs_.size(), 1u);
  EXPECT_EQ(logs_[0].first, LogLevel::Warning);
  EXPECT_EQ(logs_[0].second, (dir_ / "grow.js").string() + ": still growing after 5 steps; stopped (hint)");
  EXPECT_EQ(circles(scene), 6u);  // the last frame: the first module and the five added
}

TEST_F(Runner, GivenStepsOrTheScriptalsStepCountRunExactlyWithoutWarning) {
  ModelRunner given(options());
  given.load(write("grow.js", kGrowForever));
  Scene scene;
  EXPECT_EQ(given.run(scene, RunLength{3, 5, ""}), 3u);
  ModelRunner counted(options());
  counted.load(write("counted.js", std::string(kGrowForever) + "Engine.setParameter(kNumSimulationSteps, 2);\n"));
  EXPECT_EQ(counted.run(scene, RunLength{std::nullopt, 5, ""}), 2u);
  EXPECT_TRUE(logs_.empty());
}

TEST_F(Runner, ARunOfNoStepDrawsTheInitialState) {
  ModelRunner runner(options());
  runner.load(write("still.js", "function M() {}\nM.prototype.produce = function () { return kDontCallAgain; };\n"
                                "M.prototype.render = function (api) { api.Circle(2); };\nEngine.addModule(new M);\n"
                                "Engine.setSceneBBox(0, 4, 0, 4);\n"));
  Scene scene;
  EXPECT_EQ(runner.run(scene, RunLength{0, 5, ""}), 0u);
  EXPECT_EQ(circles(scene), 1u);
  ASSERT_TRUE(scene.sceneBBox);
  EXPECT_EQ(scene.sceneBBox->max.x, 4);
}

// A tree whose modules are drawn anew in every step keeps their calls in the frame only: the
// engine's store of saved calls stays empty. A module whose render stops asking to be called
// (Still, from step 2 on) has its calls copied there, and is drawn from them in the later steps,
// whose frames go on in the memory of the one its calls were first drawn into.
TEST_F(Runner, ModulesDrawnAnewEveryStepKeepNoCopyOfTheirCalls) {
  ModelRunner runner(options());
  runner.load(write("tree.js", R"(function T() {}
T.prototype.produce = function (engine) { engine.addModule(new T); engine.addModule(new T); return kDontCallAgain }
T.prototype.render = function (api) { api.Point(1, 2) }
Engine.addModule(new T)
)"));
  Scene scene;
  runner.run(scene, RunLength{6, 10, ""});
  EXPECT_EQ(runner.engine().moduleCount(), 127u);
  EXPECT_EQ(runner.engine().savedCallsSize(), 0u);

  ModelRunner still(options());
  still.load(write("still.js", R"(Engine.setParameter(kInsertModule, kKeepInPlace)
function Grow() {}
Grow.prototype.produce = function (engine) { engine.addModule(new T); return kCallAgain }
function T() {}
T.prototype.render = function (api) { api.Point(1, 2) }
function Still() { this.n = 0 }
Still.prototype.render = function (api) { this.n = this.n + 1; api.Circle(this.n); return this.n < 2 ? kCallAgain : kDontCallAgain }
Engine.addModule(new Grow)
Engine.addModule(new Still)
)"));
  std::vector<double> radii;
  still.run(scene, RunLength{5, 10, ""}, [&](uint64_t, const Scene& s) {
    const auto& d = s.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i))
      if (static_cast<int>(d[i]) == static_cast<int>(Op::Circle)) radii.push_back(d[i + 4]);
  });
  EXPECT_EQ(radii, (std::vector<double>{1, 2, 2, 2, 2}));
  EXPECT_GT(still.engine().savedCallsSize(), 0u);
}

// Module Late renders in every step until step 3, where the render of Early, before it in the
// list, stops Late's render calls: Late then draws what it drew in step 2, though the fillers
// that Early adds before it in every step have drawn the frame of step 3 (in the memory of step
// 2's) past where Late's calls of step 2 were. A module's saved calls must outlive the frame
// they were first drawn into, whoever stops its render and when.
TEST_F(Runner, RenderStoppedByAnEarlierModuleMidPassReplaysTheLastCallsPastTheReusedFrame) {
  ModelRunner runner(options());
  runner.load(write("stopped.js", R"(Engine.setParameter(kInsertModule, kKeepInPlace)
var step = 0, late = null
function StartEach() { step = step + 1 }
function Filler() {}
Filler.prototype.render = function (api) { for (var i = 0; i < 64; i++) api.Point(i, 0) }
function Early() {}
Early.prototype.produce = function (engine) { engine.addModule(new Filler); return kCallAgain }
Early.prototype.render = function (api) { if (step == 3) Engine.setModuleParameter(late, kCall, kRender, 0) }
function Late() { this.n = 0 }
Late.prototype.render = function (api) { this.n = this.n + 1; api.Circle(this.n) }
Engine.addModule(new Early)
late = new Late
Engine.addModule(late)
)"));
  Scene scene;
  std::vector<double> radii;  // Late's circle in each step's frame
  runner.run(scene, RunLength{4, 10, ""}, [&](uint64_t, const Scene& s) {
    const auto& d = s.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i))
      if (static_cast<int>(d[i]) == static_cast<int>(Op::Circle)) radii.push_back(d[i + 4]);
  });
  EXPECT_EQ(radii, (std::vector<double>{1, 2, 2, 2}));
}

// A tree of modules that draw 64 points each, doubling every step: when step 14's modules start
// drawing (Probe, first in the list, tells the host), the memory its frame is about to grow
// into past the last frame's 17 MB is resident already — populated by another thread during the
// produce pass (CommandData::populateAhead) — not left for the writer to fault in.
TEST_F(Runner, AGrowingFramesNextPagesAreResidentBeforeItsModulesDraw) {
  constexpr size_t kHugePage = size_t{2} << 20, kProbe = 1000;
  Scene scene;
  size_t lastSize = 0, passes = 0;
  bool asked = false, resident = false;
  ModelRunner runner(options(), [&](int which, double) {
    if (which != static_cast<int>(kProbe) || ++passes != 14) return;
    const CommandData& d = scene.frame.data;
    size_t from = (lastSize * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;  // past the last frame's pages
    asked = d.capacity() * sizeof(double) >= from + 4 * kHugePage;
    resident = asked && test::becomeResident(reinterpret_cast<const char*>(d.data()) + from, 4 * kHugePage);
  });
  runner.load(write("points.js", R"(function Probe() {}
Probe.prototype.render = function (api) { api.command(1000, 0) }
function T() {}
T.prototype.produce = function (engine) { engine.addModule(new T); engine.addModule(new T); return kDontCallAgain }
T.prototype.render = function (api) { for (var i = 0; i < 64; i++) api.Point(i, 0, 0) }
Engine.addModule(new Probe)
Engine.addModule(new T)
)"));
  runner.run(scene, RunLength{14, 20, ""}, [&](uint64_t, const Scene& s) { lastSize = s.frame.data.size(); });
  EXPECT_EQ(passes, 14u);
  EXPECT_GT(lastSize * sizeof(double), 32 * (size_t{1} << 20));  // 16,383 modules of 259 doubles
  EXPECT_TRUE(asked) << "the frame's capacity did not reach past the last frame";
  EXPECT_TRUE(resident) << "the pages past the last frame are not resident when its modules start drawing";
}

// A frame that grows 100,000-fold in one step (one module, then 100,000 that draw every step):
// the next frame's size is not guessed by that ratio again (its square would be terabytes, and
// the run stopped on std::bad_alloc), and what was populated ahead past the frame is given back.
TEST_F(Runner, ASuddenGrowthIsNotGuessedToGoOnAtItsRate) {
  Scene scene;
  ModelRunner runner(options(), [](int, double) {});
  runner.load(write("sudden.js", R"(function Seed() { this.n = 0 }
Seed.prototype.produce = function (engine) {
  if (this.n++ === 1) for (var i = 0; i < 100000; i++) engine.addModule(new Dot(i))
  return kCallAgain
}
Seed.prototype.render = function (api) { api.Point(0, 0, 0); return kCallAgain }
function Dot(i) { this.i = i }
Dot.prototype.render = function (api) { api.Point(this.i, 0, 0); api.Point(this.i, 1, 0); return kCallAgain }
Engine.addModule(new Seed)
)"));
  size_t size = 0;
  ASSERT_NO_THROW(runner.run(scene, RunLength{4, 20, ""}, [&](uint64_t, const Scene& s) { size = s.frame.data.size(); }));
  EXPECT_GT(size, 100000u * 8);
  const CommandData& d = scene.frame.data;
  constexpr size_t kPageDoubles = (size_t{2} << 20) / sizeof(double);
  size_t pageEnd = (size + kPageDoubles - 1) / kPageDoubles * kPageDoubles;
  ASSERT_GE(d.capacity(), pageEnd);
  EXPECT_EQ(test::residentPages(d.data() + pageEnd, (d.capacity() - pageEnd) * sizeof(double)), 0u)
      << "pages past the frame's last stay resident";
}

// The one preset rule: a menu item takes its value when it is made, ENVIRONMENT.NAME goes to
// that environment's menu, any other name is a global.
TEST_F(Runner, EveryStepDrawsIntoTheMemoryOfTheFrameBeforeIt) {
  // 200 modules that draw the same every step: the frame of each step takes over the last one's
  // buffer (touched already) once its modules draw, instead of a second buffer taking turns.
  ModelRunner runner(options());
  runner.load(write("same.js", "function C() {}\nC.prototype.render = function (api) { api.Circle(1) }\n"
                               "for (var i = 0; i < 200; i++) Engine.addModule(new C)\n"));
  Scene scene;
  std::vector<const double*> buffers;
  runner.run(scene, RunLength{4, 10, ""}, [&](uint64_t, const Scene& s) { buffers.push_back(s.frame.data.data()); });
  ASSERT_EQ(buffers.size(), 4u);
  EXPECT_EQ(buffers, std::vector<const double*>(4, buffers[0]));
  EXPECT_EQ(circles(scene), 200u);
}

TEST_F(Runner, PresetsGoToMenusThenEnvironmentMenusThenGlobals) {
  ModelRunner runner(options());
  runner.load(write("presets.js", R"(Engine.addEnvironment("BiggestCircle")
function Initial() {}
Engine.makeMenu("Initial", ["Dots", ["icount", 2, "Count:", [1, 9]]])
var seen = Initial.icount
var gap = 1
)"),
              {{"icount", "5"}, {"EnvironmentBiggestCircle.tolerance", "0.25"}, {"gap", "3"}});
  ScriptRuntime& rt = runner.runtime();
  rt.evaluate("Engine.message(seen + ' ' + gap)", "test");
  ASSERT_FALSE(logs_.empty());
  EXPECT_EQ(logs_.back().second, "5 3");
  EXPECT_EQ(menuNumber(rt.menus(), "EnvironmentBiggestCircle", "tolerance"), 0.25);
}

// A fill takes presets by the same rule: ENVIRONMENT.NAME reaches the environment's menu (it
// used to be assigned as a global, and fail).
TEST_F(Runner, AFillRoutesEnvironmentPresetsToTheEnvironmentsMenu) {
  PatternFillRun run;
  run.model = options();
  run.scriptal = write("fill.js", "Engine.addEnvironment(\"BiggestCircle\")\n"
                                  "RenderAPI.getParameter(kpsPattern).render(RenderAPI)\n");
  run.area.width = run.area.height = 8;
  run.pattern = std::make_shared<const Image>(1, 1);
  run.sets = {{"EnvironmentBiggestCircle.tolerance", "0.75"}};
  PatternFillResult result = recordPatternFill(run);
  EXPECT_EQ(menuNumber(result.menus, "EnvironmentBiggestCircle", "tolerance"), 0.75);
}

// Our scriptal in the shipped scripts' style (sloppy ES3, decoMenu, the "_Deco Menu.jsx" include,
// run() called by the script, restart and previewParameters tested) runs unchanged; --set reaches
// modelParameters through the menu; what it reports of the fill is what the host gave.
TEST(ShippedStylePattern, RunsUnchanged) {
  PatternFillRun run;
  run.scriptal = kFixtures / "shipped-style.js";
  run.area.width = 200;
  run.area.height = 150;
  run.area.originX = 13;
  run.area.originY = 7;
  run.pattern = std::make_shared<const Image>(Image::load(std::filesystem::path(DECO_SOURCE_DIR) / "scriptals" /
                                                          "patterns" / "tile.png"));
  run.sets = {{"spacing", "8"}};
  std::vector<std::string> messages;
  run.model.log = [&](LogLevel, const std::string& text) { messages.push_back(text); };
  PatternFillResult result = recordPatternFill(run);
  const Scene& scene = result.scene;
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0], "shipped-style: OpenDeco 200x150 at 13,7 visible 200x150 at 13,7 gl 0 fg 0,0,0 paths 0 "
                         "box 200x150 preview false");
  size_t images = 0;
  const auto& d = scene.frame.data;
  for (size_t i = 0; i < d.size(); i += commandLength(d, i)) images += static_cast<int>(d[i]) == static_cast<int>(Op::Image);
  // Cells of 40 pixels (the 32-pixel tile and spacing 8): (200/40 + 1) × (150/40 + 1) copies.
  EXPECT_EQ(images, 6u * 5u);
  ASSERT_TRUE(scene.images);
  EXPECT_EQ(scene.images->size(), 1u);
  // The decoMenu panel, with the value --set gave.
  ASSERT_EQ(result.menus.size(), 1u);
  EXPECT_EQ(result.menus[0].title, "Shipped Style");
  ASSERT_EQ(result.menus[0].items.size(), 3u);
  EXPECT_EQ(result.menus[0].items[0].name, "spacing");
  const double* spacing = std::get_if<double>(&result.menus[0].items[0].value.value);
  ASSERT_TRUE(spacing);
  EXPECT_EQ(*spacing, 8);
}

}  // namespace
}  // namespace deco::test
