// The `deco` command line (apps/deco/main.cpp) as a user meets it: each test runs the built
// binary (DECO_BINARY) in a fresh temporary folder and checks exit codes (0 ok, 1 scriptal
// error, 2 usage or I/O error), the messages on stderr, the files written — and that a failed
// run leaves no output file and no temporary file behind — plus determinism and the step
// options (--steps, kNumSimulationSteps, --max-steps, --frames).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"

namespace {

namespace fs = std::filesystem;

// A chain of four modules, each drawing one line with a random end: stops growing by itself.
constexpr const char* kChain = R"(function Seg(n) { this.n = n; }
Seg.prototype.produce = function () {
  if (this.n > 0) Engine.addModule(new Seg(this.n - 1));
  return kDontCallAgain;
};
Seg.prototype.render = function (api) { api.Line(0, 0, Math.random(), 1); api.Circle(Math.random()); };
Engine.addModule(new Seg(3));
)";

// Each step adds one module, forever.
constexpr const char* kGrowForever = R"(function G() {}
G.prototype.produce = function () { Engine.addModule(new G); return kDontCallAgain; };
G.prototype.render = function (api) { api.Circle(1); };
Engine.addModule(new G);
)";

constexpr const char* kSyntaxError = "var a = 1;\nvar b = ;\n";

constexpr const char* kThrowInProduce = R"(function M() {}
M.prototype.produce = function () { null.x; };
M.prototype.render = function (api) { api.Circle(1); };
Engine.addModule(new M);
)";

// Every module adds another in every step: the module count doubles.
constexpr const char* kCells = R"(function Cell() {}
Cell.prototype.produce = function () { Engine.addModule(new Cell); };
Engine.addModule(new Cell);
)";

// Its first step adds `count` modules (a global --set may change).
constexpr const char* kCount = R"(var count = 2;
Engine.message("the scriptal ran");
function Leaf() {}
Leaf.prototype.render = function (api) { api.Circle(1); };
function Starter() {}
Starter.prototype.produce = function () {
  for (var i = 0; i < count; i++) Engine.addModule(new Leaf);
  return kDontCallAgain;
};
Engine.addModule(new Starter);
)";

using deco::test::CliRun;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = deco::test::makeTestFolder();
    fs::create_directories(work());
  }
  void TearDown() override { fs::remove_all(root_); }

  // The folder the command runs in; stdout and stderr are captured outside it.
  fs::path work() const { return root_ / "work"; }

  void write(const std::string& name, const std::string& text) {
    fs::create_directories((work() / name).parent_path());
    std::ofstream(work() / name, std::ios::binary) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(work() / name, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  bool exists(const std::string& name) const { return fs::exists(work() / name); }

  // Every file under the working folder, as relative paths, sorted.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(work()))
      if (entry.is_regular_file()) names.push_back(entry.path().lexically_relative(work()).string());
    std::sort(names.begin(), names.end());
    return names;
  }

  // Runs `deco <args>` in work().
  CliRun deco(const std::string& args) { return deco::test::runDeco(work(), args, root_); }

  // The modules drawn in an SVG: one <g id="module-N"> per module.
  static size_t groups(const std::string& svg) {
    size_t n = 0;
    for (size_t at = svg.find("<g id=\"module-"); at != std::string::npos; at = svg.find("<g id=\"module-", at + 1)) ++n;
    return n;
  }

  fs::path root_;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- usage -----------------------------------------------------------------------------------

TEST_F(Cli, HelpExitsZero) {
  CliRun r = deco("--help");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "run")) << r.out;
  EXPECT_TRUE(contains(r.out, "check")) << r.out;
}

TEST_F(Cli, RunWithoutScriptalIsAUsageError) {
  CliRun r = deco("run");
  EXPECT_EQ(r.exitCode, 2) << r.err;
}

TEST_F(Cli, MissingScriptalIsAUsageErrorNamingIt) {
  CliRun r = deco("run missing.js -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "missing.js")) << r.err;
  EXPECT_TRUE(files().empty());
}

TEST_F(Cli, UnwritableOutputFolderIsAUsageErrorBeforeTheRun) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js -o /nonexistent-dir/x.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "/nonexistent-dir/x.svg")) << r.err;
  EXPECT_FALSE(fs::exists("/nonexistent-dir"));
  EXPECT_EQ(files(), std::vector<std::string>{"chain.js"});
  r = deco("run chain.js --frames nodir/f%03d.svg --steps 2");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "nodir")) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"chain.js"});
}

TEST_F(Cli, UnknownOutputExtensionIsAUsageError) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js -o out.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "out.txt")) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"chain.js"});
}

TEST_F(Cli, ZeroSizeIsAUsageError) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js --size 0x10 -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "--size 0x10")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

// A side of more digits than an int holds is refused as a size, not reported as "stoi".
TEST_F(Cli, OverlongSizeIsAUsageErrorNamingIt) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js --size 99999999999x10 -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "--size 99999999999x10: expected WIDTHxHEIGHT")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

TEST_F(Cli, SettingAnUnknownVariableNamesIt) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js --set nosuch=1 -o out.svg");
  EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << r.exitCode;
  EXPECT_TRUE(contains(r.err, "nosuch")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

// A name that is neither a menu item nor a variable: a usage error (deco:, exit 2) that lists
// the names there are, menu items and variables.
TEST_F(Cli, SettingAnUnknownNameListsTheNamesThereAre) {
  write("menu.js", R"(function Initial() {}
Engine.makeMenu("Initial", ["Dots", ["icount", 2, "Count:", [1, 9]]])
var gap = 1, title = "dots", shown = true, table = {};
function helper() {}
)");
  CliRun r = deco("run menu.js --set nosuch=1 -o out.svg");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("deco: --set nosuch: the scriptal has no menu item or variable of that name (menu items: "
                       "icount; variables: gap, shown, table, title)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

TEST_F(Cli, SetChangesAVariableTheScriptalReads) {
  write("count.js", kCount);
  CliRun r = deco("run count.js --set count=5 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 5u);
}

// --set NAME=VALUE through the menus (engine/menu.h): a menu variable takes the value when
// makeMenu declares it, so the top level builds the model with it; the rest stay globals.
constexpr const char* kMenuScriptal = R"(function Initial() {}
Engine.makeMenu("Initial", ["Dots",
  ["icount", 2, "Count:", [1, 9]],
  ["iShape", 1, "Shape:", ["small", "large"]],
  ["vcolor", new Vector3(0, 0, 0), "Colour:", [0, 1]],
  ["iFilled", 0, "Filled", [0, 1]]])
var gap = 1
function Dot(i) { this.i = i }
Dot.prototype.render = function (api) {
  var c = Initial.vcolor
  if (Initial.iFilled) api.Color(kFillColor, c.x, c.y, c.z)
  api.Color(kStrokeColor, c.x, c.y, c.z)
  api.Circle(new Vector3(this.i * 3 * gap, 0, 0), Initial.iShape)
}
var updated = []
function variableUpdated(name) { Engine.message("updated " + name + " = " + globalThis[name]) }
for (var i = 0; i < Initial.icount; i++) Engine.addModule(new Dot(i))
)";

TEST_F(Cli, SetOfAMenuVariableIsSeenByTheTopLevel) {
  write("dots.js", kMenuScriptal);
  CliRun r = deco("run dots.js --set icount=5 --set iShape=large --set 'vcolor=#ff8000' --set Initial.iFilled=true "
                  "--set gap=2 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string svg = read("out.svg");
  EXPECT_EQ(groups(svg), 5u) << "the top-level loop ran with the preset count";
  EXPECT_TRUE(contains(svg, "fill=\"#ff8000\"")) << svg;
  EXPECT_TRUE(contains(r.err, "updated gap = 2")) << "a --set no menu declares is a global, then variableUpdated: "
                                                  << r.err;
  EXPECT_FALSE(contains(r.err, "updated icount")) << r.err;
  CliRun byIndex = deco("run dots.js --set iShape=2 --set vcolor=1,0.5,0 --set icount=5 --set Initial.iFilled=1 "
                        "--set gap=2 -o index.svg");
  ASSERT_EQ(byIndex.exitCode, 0) << byIndex.err;
  EXPECT_EQ(read("index.svg"), svg) << "a drop-down's number and its label, r,g,b and #rrggbb: the same scene";
}

TEST_F(Cli, SetOfAMenuVariableIsCheckedAgainstTheItem) {
  write("dots.js", kMenuScriptal);
  CliRun range = deco("run dots.js --set icount=50 -o out.svg");
  EXPECT_EQ(range.exitCode, 1);
  EXPECT_TRUE(contains(range.err, "preset icount=50: Initial.icount (\"Count:\"): takes an integer in [1, 9], got 50"))
      << range.err;
  CliRun label = deco("run dots.js --set iShape=huge -o out.svg");
  EXPECT_EQ(label.exitCode, 1);
  EXPECT_TRUE(contains(label.err, "takes one of \"small\" or \"large\" (or its number, 1 to 2), got \"huge\""))
      << label.err;
  CliRun colour = deco("run dots.js --set vcolor=orange -o out.svg");
  EXPECT_EQ(colour.exitCode, 1);
  EXPECT_TRUE(contains(colour.err, "takes a colour as #rrggbb or r,g,b")) << colour.err;
  CliRun owner = deco("run dots.js --set Other.icount=3 -o out.svg");
  EXPECT_EQ(owner.exitCode, 2);
  EXPECT_TRUE(contains(owner.err, "deco: --set Other.icount: the scriptal has no menu item or variable of that name"))
      << owner.err;
  EXPECT_FALSE(exists("out.svg"));
}

TEST_F(Cli, SetOfEnvironmentNameReachesThatEnvironmentsMenu) {
  write("env.js", R"(Engine.addEnvironment("BiggestCircle")
function StartEach() {
  var menu = EnvironmentBiggestCircle.getMenu()
  Engine.message(menu[1].name + " " + menu[1].value + ", " + menu[2].name + " " + menu[2].value)
}
)");
  CliRun r = deco("run env.js --steps 1 --set EnvironmentBiggestCircle.nearDistance=2 "
                  "--set EnvironmentBiggestCircle.tolerance=0.25 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "nearDistance 2, tolerance 0.25")) << r.err;
  CliRun refused = deco("run env.js --steps 1 --set EnvironmentBiggestCircle.tolerance=0 -o bad.svg");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_TRUE(contains(refused.err, "EnvironmentBiggestCircle.tolerance: BiggestCircle: tolerance must be a number > 0"))
      << refused.err;
  CliRun text = deco("run env.js --steps 1 --set EnvironmentBiggestCircle.minRadius=small -o bad.svg");
  EXPECT_EQ(text.exitCode, 2);
  EXPECT_TRUE(contains(text.err, "EnvironmentBiggestCircle.minRadius (\"Stop below radius\"): takes a number, got "
                                 "\"small\""))
      << text.err;
  EXPECT_FALSE(exists("bad.svg"));
}

TEST_F(Cli, SetReachesPhotoshopStyleModelParameters) {
  write("fill.jsx", R"(modelParameters = { rows : 1, style : 0 }
function run(api, parameters, scale) {
  for (var i = 0; i < parameters.rows; i++) api.Circle(new Vector3(0, i, 0), 0.25 * (parameters.style + 1))
}
var decoMenu = { menuTitle : "Rows", panels : [ { panelName : "", panelMenu : [
  { itemName : "Rows:", itemType : 'slider', itemValue : modelParameters.rows, itemMin : 1, itemMax : 10, itemStep : 1,
    varName : 'rows' },
  { itemName : "Style:", itemType : 'dropdownlist', itemList : ["thin", "thick"], itemValue : 0, varName : 'style' } ] } ] }
Engine.evalFile("_Deco Menu.jsx")
if (typeof skipRun == 'undefined' || !skipRun) run(RenderAPI, modelParameters, 1)
)");
  CliRun r = deco("run fill.jsx --set rows=4 --set style=thick -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string svg = read("out.svg");
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  EXPECT_EQ(circles, 4u) << svg;
  CliRun thin = deco("run fill.jsx --set rows=4 --set style=1 -o thin.svg");
  ASSERT_EQ(thin.exitCode, 0) << thin.err;
  EXPECT_NE(read("thin.svg"), svg) << "style 1 is the first entry (thin), 2 the second";
}

// ---- scriptal errors leave nothing behind ----------------------------------------------------

TEST_F(Cli, SyntaxErrorExitsOneWithThePositionAndWritesNothing) {
  write("syn.js", kSyntaxError);
  CliRun r = deco("run syn.js -o out.svg");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "syn.js:2:9: Unexpected token")) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"syn.js"}) << "no output and no *.tmp-* file";
  r = deco("check syn.js");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "syn.js:2:9:")) << r.err;
}

TEST_F(Cli, ExceptionInProduceExitsOneAndWritesNothing) {
  for (const char* output : {"out.svg", "out.png", "out.pdf", "out.obj"}) {
    write("throw.js", kThrowInProduce);
    CliRun r = deco(std::string("run throw.js -o ") + output);
    EXPECT_EQ(r.exitCode, 1) << output;
    EXPECT_TRUE(contains(r.err, "throw.js:2:41: TypeError: null is not an object")) << r.err;
    EXPECT_EQ(files(), std::vector<std::string>{"throw.js"}) << output;
  }
}

TEST_F(Cli, ModuleRunawayExitsOneMentioningMaxModules) {
  write("cells.js", kCells);
  CliRun r = deco("run cells.js --max-modules 1000 -o out.svg");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "cells.js:2:56: Error: module limit of 1000 reached")) << r.err;
  EXPECT_TRUE(contains(r.err, "--max-modules")) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"cells.js"});
}

TEST_F(Cli, CheckAcceptsAValidScriptal) {
  write("chain.js", kChain);
  CliRun r = deco("check chain.js");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "chain.js: ok\n");
  EXPECT_EQ(files(), std::vector<std::string>{"chain.js"});
}

// ---- determinism -----------------------------------------------------------------------------

TEST_F(Cli, SameScriptalAndSeedGiveByteIdenticalOutput) {
  write("chain.js", kChain);
  for (const char* format : {"svg", "png", "pdf"}) {
    std::string a = std::string("a.") + format, b = std::string("b.") + format;
    ASSERT_EQ(deco("run chain.js --seed 7 -o " + a).exitCode, 0) << format;
    ASSERT_EQ(deco("run chain.js --seed 7 -o " + b).exitCode, 0) << format;
    EXPECT_FALSE(read(a).empty()) << format;
    EXPECT_EQ(read(a), read(b)) << format << " output differs between two identical runs";
  }
}

TEST_F(Cli, AnotherSeedChangesMathRandom) {
  write("chain.js", kChain);
  ASSERT_EQ(deco("run chain.js --seed 1 -o a.svg").exitCode, 0);
  ASSERT_EQ(deco("run chain.js --seed 2 -o b.svg").exitCode, 0);
  EXPECT_NE(read("a.svg"), read("b.svg"));
}

// ---- steps -----------------------------------------------------------------------------------

TEST_F(Cli, FramesWritesOneFilePerStep) {
  write("grow.js", kGrowForever);
  fs::create_directories(work() / "frames");
  CliRun r = deco("run grow.js --frames frames/f%03d.svg --steps 3 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"frames/f001.svg", "frames/f002.svg", "frames/f003.svg", "grow.js",
                                               "out.svg"}));
  EXPECT_EQ(groups(read("frames/f001.svg")), 2u);
  EXPECT_EQ(groups(read("frames/f003.svg")), 4u);
  EXPECT_EQ(read("frames/f003.svg"), read("out.svg"));
}

// Timeline frames (host/model_runner.h): the step images until the first kCommandNextFrame, then
// the timeline's frames in their place, numbered from 1; the step images past its last go.
TEST_F(Cli, FramesWritesTheTimelineFramesWhenTheScriptalMakesThem) {
  write("cut.js", std::string(kGrowForever) + "var n = 0;\nfunction StartEach() { if (n++ === 3) RenderAPI.command(kCommandNextFrame, kEmptyFrame); }\n");
  fs::create_directories(work() / "frames");
  CliRun r = deco("run cut.js --frames frames/f%03d.svg --steps 6 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"cut.js", "frames/f001.svg", "frames/f002.svg", "out.svg"}));
  EXPECT_EQ(groups(read("frames/f001.svg")), 4u);  // the document of step 3, where the frame ended
  EXPECT_EQ(read("frames/f002.svg"), read("out.svg"));  // -o: the last frame
}

TEST_F(Cli, StepsRunsExactlyThatManySteps) {
  write("grow.js", kGrowForever);
  for (int steps : {1, 2, 5}) {
    CliRun r = deco("run grow.js --steps " + std::to_string(steps) + " -o out.svg");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(groups(read("out.svg")), static_cast<size_t>(steps) + 1) << "--steps " << steps;  // one module per step
    EXPECT_FALSE(contains(r.err, "warning")) << r.err;
  }
}

TEST_F(Cli, WithoutStepsAScriptalThatStopsGrowingEndsByItself) {
  write("chain.js", kChain);
  CliRun r = deco("run chain.js -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 4u);
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, NumSimulationStepsSetsTheStepCount) {
  write("steps.js", std::string("Engine.setParameter(kNumSimulationSteps, 4);\n") + kGrowForever);
  CliRun r = deco("run steps.js -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 5u);
  EXPECT_EQ(r.err, "");
  r = deco("run steps.js --steps 2 -o out.svg");  // --steps wins
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 3u);
}

TEST_F(Cli, NeverStoppingScriptalEndsAtMaxStepsWithAWarning) {
  write("grow.js", kGrowForever);
  CliRun r = deco("run grow.js --max-steps 20 -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 21u);
  EXPECT_TRUE(contains(r.err, "warning: grow.js: still growing after 20 steps")) << r.err;
}

// ---- --boundary (exposed geometry) ----------------------------------------------------------

constexpr const char* kSquareSvg =
    "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect x=\"1\" y=\"2\" width=\"4\" height=\"3\"/></svg>";

TEST_F(Cli, BoundaryHandsTheShapeToTheFirstExposedGeometry) {
  write("shapes/square.svg", kSquareSvg);
  write("fill.js",
        "var shape = null;\n"
        "Engine.exposeGeometry('Shape', function (g) { shape = g; });\n"
        "function Show() {}\n"
        "Show.prototype.render = function (api) { shape.render(api); };\n"
        "var added = false;\n"
        "function StartEach() { if (!added) { added = true; Engine.message('length ', shape.getValue(kGetGeometryLength)); Engine.addModule(new Show); } }\n");
  CliRun r = deco("run fill.js --boundary shapes/square.svg --steps 1 -o out.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "length 14")) << r.err;
  EXPECT_TRUE(contains(read("out.svg"), "<path")) << read("out.svg");
}

TEST_F(Cli, BoundaryErrors) {
  write("plain.js", kChain);
  write("square.svg", kSquareSvg);
  CliRun r = deco("run plain.js --boundary square.svg -o out.svg");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "--boundary: the scriptal exposes no geometry")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
  r = deco("run plain.js --boundary nosuch.svg -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "--boundary nosuch.svg: no such file")) << r.err;
  write("notsvg.svg", "hello");
  write("exposes.js", "Engine.exposeGeometry('Shape', function (g) {});\n");
  r = deco("run exposes.js --boundary notsvg.svg -o out.svg");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "notsvg.svg:1: not an SVG file")) << r.err;
}

// --- deco run --events (src/host/session.h, src/host/event_file.h) ---

constexpr const char* kEventsBrush = R"(Engine.addEnvironment("Brush");
Engine.setSceneBBox(0, 10, 0, 10);
function Dot(p) { this.p = p; }
Dot.prototype.render = function (api) { api.Circle(this.p, 0.2 + 0.1 * Math.random()); };
function Tracer() {}
Tracer.prototype.produce = function () {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo);
  if (!info.buttondown) return kDontCallAgain;
  Engine.addModule(new Dot(info.mousepos));
};
Engine.setInitialObject({ produce: function () { Engine.addModule(new Tracer); } });
)";

TEST_F(Cli, EventsReplayAStrokeDeterministically) {
  write("brush.js", kEventsBrush);
  write("events/stroke.json", R"({"deco-events": 1, "seed": 4, "events": [
    {"type": "pointerdown", "x": 1, "y": 1}, {"type": "pointermove", "x": 3, "y": 1},
    {"type": "pointermove", "x": 5, "y": 1}, {"type": "pointerup", "x": 5, "y": 1, "steps": 2}]})");
  CliRun r = deco("run brush.js --events events/stroke.json -o a.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("a.svg")), 3u);  // a Dot per step with the button down (the Tracer draws nothing)
  ASSERT_EQ(deco("run brush.js --events events/stroke.json -o b.svg").exitCode, 0);
  EXPECT_EQ(read("a.svg"), read("b.svg"));
  // The file's seed is used unless --seed is given.
  ASSERT_EQ(deco("run brush.js --events events/stroke.json --seed 4 -o c.svg").exitCode, 0);
  EXPECT_EQ(read("c.svg"), read("a.svg"));
  ASSERT_EQ(deco("run brush.js --events events/stroke.json --seed 5 -o d.svg").exitCode, 0);
  EXPECT_NE(read("d.svg"), read("a.svg"));
}

TEST_F(Cli, EventsClickIntoTheShapesOfBoundary) {
  write("fill.js", R"(var hits = [];
function hit(g) { hits.push(g); }
Engine.exposeGeometry("Shape", "hit");
function Mark(g) { this.g = g; }
Mark.prototype.render = function (api) { this.g.render(api); };
Engine.setInitialObject({ produce: function () { var g = hits[hits.length - 1]; if (g) Engine.addModule(new Mark(g)); } });
)");
  write("shapes.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
<rect x="0" y="0" width="10" height="10"/><rect x="50" y="50" width="10" height="10"/></svg>)");
  write("clicks.json", R"({"deco-events": 1, "events": [{"type": "click", "x": 55, "y": 55}, {"type": "click", "x": 30, "y": 30}]})");
  CliRun r = deco("run fill.js --y-down --boundary shapes.svg --events clicks.json -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 1u);  // the second click hit nothing
}

TEST_F(Cli, FramesCombineWithEvents) {
  write("brush.js", kEventsBrush);
  write("events.json", R"({"deco-events": 1, "events": [{"type": "pointerdown", "x": 1, "y": 1, "steps": 2},
                           {"type": "pointerup", "x": 1, "y": 1, "steps": 1}]})");
  fs::create_directories(work() / "frames");
  CliRun r = deco("run brush.js --events events.json --frames frames/f%d.svg -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // One image a step: the idle step before the first stroke (Session::kIdleSteps), then the
  // file's three.
  EXPECT_EQ(files(), (std::vector<std::string>{"brush.js", "events.json", "frames/f1.svg", "frames/f2.svg",
                                               "frames/f3.svg", "frames/f4.svg", "out.svg"}));
  EXPECT_EQ(read("frames/f4.svg"), read("out.svg"));
}

TEST_F(Cli, EventsErrorsNameTheEventAndTheField) {
  write("brush.js", kEventsBrush);
  write("bad.json", R"({"deco-events": 1, "events": [{"type": "pointerdown", "x": 1}]})");
  CliRun r = deco("run brush.js --events bad.json -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "bad.json: event 0: field \"y\": missing")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
  write("ok.json", R"({"deco-events": 1, "events": []})");
  r = deco("run brush.js --events ok.json --steps 3 -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "--events cannot be combined with --steps")) << r.err;
  r = deco("run brush.js --events missing.json -o out.svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "missing.json: cannot read the events file")) << r.err;
}

TEST_F(Cli, EventsAScriptalErrorInAnInteractionIsReportedWithItsPosition) {
  write("throws.js", "Engine.addEnvironment(\"Brush\");\nEngine.setInitialObject({ produce: function () { null.x; } });\n");
  write("tap.json", R"({"deco-events": 1, "events": [{"type": "pointerdown", "x": 1, "y": 1}]})");
  CliRun r = deco("run throws.js --events tap.json -o out.svg");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(contains(r.err, "throws.js:2:")) << r.err;
  EXPECT_FALSE(exists("out.svg"));
}

}  // namespace

// ---- the scene's y direction --------------------------------------------------------------

// kSceneYDown declares the direction: the same picture as --y-down without it; --y-up overrides
// the declaration; both flags at once are a usage error.
TEST_F(Cli, TheScriptalDeclaresItsYDirection) {
  const std::string body = "Engine.setSceneBBox(0, 10, 0, 10)\nRenderAPI.Line(1, 1, 4, 8)\n";
  write("plain.js", body);
  write("declared.js", "Engine.setParameter(kSceneYDown, 1)\n" + body);
  ASSERT_EQ(deco("run plain.js -q -o up.svg").exitCode, 0);
  ASSERT_EQ(deco("run plain.js -q --y-down -o down.svg").exitCode, 0);
  ASSERT_EQ(deco("run declared.js -q -o declared.svg").exitCode, 0);
  ASSERT_EQ(deco("run declared.js -q --y-up -o forced-up.svg").exitCode, 0);
  EXPECT_NE(read("up.svg"), read("down.svg"));
  EXPECT_EQ(read("declared.svg"), read("down.svg"));
  EXPECT_EQ(read("forced-up.svg"), read("up.svg"));
  CliRun both = deco("run plain.js -q --y-down --y-up -o both.svg");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_TRUE(contains(both.err, "--y-down and --y-up")) << both.err;
  EXPECT_FALSE(exists("both.svg"));
}

// A module drawing two handles (an inactive line, an active disc) and then its artwork.
constexpr const char* kWithHandles = R"(Engine.setSceneBBox(-5, 5, -5, 5);
function H() {}
H.prototype.render = function (api) {
  api.setParameter(kDecoHandleFlag, 1);
  api.setParameter(kDecoInactiveHandle, 1);
  api.Line(0, 0, 2, 2);
  api.setParameter(kDecoInactiveHandle, 0);
  api.setParameter(kGeometryID, 1);
  api.Circle(new Vector3(2, 2, 0), 0.5);
  api.setParameter(kDecoHandleFlag, 0);
  api.Polygon([new Vector3(-4, -4, 0), new Vector3(-2, -4, 0), new Vector3(-3, -2, 0)], 3);
};
Engine.addModule(new H);
)";

TEST_F(Cli, HandlesAreLeftOutOfTheOutputUnlessAsked) {
  write("handles.js", kWithHandles);
  for (const char* ext : {"svg", "png", "pdf", "obj"}) {
    ASSERT_EQ(deco(std::string("run handles.js -q -o plain.") + ext).exitCode, 0) << ext;
    ASSERT_EQ(deco(std::string("run handles.js -q --handles -o all.") + ext).exitCode, 0) << ext;
  }
  std::string plain = read("plain.svg"), all = read("all.svg");
  EXPECT_FALSE(contains(plain, "<circle")) << plain;
  EXPECT_TRUE(contains(all, "<circle")) << all;
  EXPECT_EQ(std::count(plain.begin(), plain.end(), '\n') + 2, std::count(all.begin(), all.end(), '\n'));
  EXPECT_NE(read("plain.png"), read("all.png"));
  EXPECT_NE(read("plain.pdf"), read("all.pdf"));
  EXPECT_EQ(read("plain.obj"), read("all.obj"));  // the handles are no polygons
}

// scriptals/tools/symmetry-brush.js with its events: the handles (the axis line, the centre and
// axis discs) are no longer baked into the artwork.
TEST_F(Cli, SymmetryBrushExportsItsStrokesWithoutItsHandles) {
  std::string scriptal = DECO_SOURCE_DIR "/scriptals/tools/symmetry-brush.js";
  std::string events = DECO_SOURCE_DIR "/scriptals/tools/events/symmetry-brush.json";
  ASSERT_EQ(deco("run '" + scriptal + "' --events '" + events + "' -q -o art.svg").exitCode, 0);
  ASSERT_EQ(deco("run '" + scriptal + "' --events '" + events + "' -q --handles -o handles.svg").exitCode, 0);
  EXPECT_FALSE(contains(read("art.svg"), "<circle"));
  EXPECT_FALSE(contains(read("art.svg"), "#80808c"));  // the axis line's grey
  EXPECT_TRUE(contains(read("handles.svg"), "<circle"));
  EXPECT_TRUE(contains(read("handles.svg"), "#80808c"));
}

TEST_F(Cli, RenderOrderDecidesTheOrderOfTheOutput) {
  write("order.js", R"(Engine.setSceneBBox(-5, 5, -5, 5);
function M(n, order, group) { this.n = n; this.order = order; this.group = group; }
M.prototype.render = function (api) {
  if (this.group) api.setParameter(kRenderID, this.group);
  if (this.order === "top") api.setParameter(kRenderOrder, kRenderOnTop);
  if (this.order === "below") api.setParameter(kRenderOrder, kRenderBelow, 7);
  api.Circle(this.n);
};
Engine.addModule(new M(1, "top"));
Engine.addModule(new M(2));
Engine.addModule(new M(3, "", 7));
Engine.addModule(new M(4, "below"));
)");
  ASSERT_EQ(deco("run order.js -q -o out.svg").exitCode, 0);
  std::string svg = read("out.svg");
  std::vector<size_t> at;
  for (int id : {2, 4, 3, 1}) at.push_back(svg.find("<g id=\"module-" + std::to_string(id) + "\""));
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end())) << svg;
  EXPECT_EQ(std::count(at.begin(), at.end(), std::string::npos), 0);
}

TEST_F(Cli, OutputExtensionsAreMatchedWithoutRegardToCase) {
  write("chain.js", kChain);
  ASSERT_EQ(deco("run chain.js -q -o OUT.SVG").exitCode, 0);
  EXPECT_TRUE(contains(read("OUT.SVG"), "<svg"));
}

// ---- one value per option, sizes checked before the run, one --max-memory --------------------


// Each --set, --allow-read, --allow-write and --env-path takes exactly one value: the word after
// it is the scriptal, not a second value.
TEST_F(Cli, EachRepeatableOptionTakesOneValueSoTheScriptalMayFollow) {
  write("count.js", kCount);
  fs::create_directories(work() / "folder");
  CliRun r = deco("run --set count=3 count.js -o out.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(groups(read("out.svg")), 3u);
  for (const char* option : {"--allow-read folder", "--allow-write folder", "--env-path folder"}) {
    CliRun run = deco(std::string("run ") + option + " count.js -o " + std::string(option).substr(2, 5) + ".svg");
    EXPECT_EQ(run.exitCode, 0) << option << ": " << run.err;
    CliRun check = deco(std::string("check ") + option + " count.js");
    EXPECT_EQ(check.exitCode, 0) << option << ": " << check.err;
    EXPECT_TRUE(contains(check.out, "count.js: ok")) << check.out;
  }
}

// --size (with --margin) is checked against the limits of the output's target before the
// scriptal runs, for -o and for --frames, not after a long simulation.
TEST_F(Cli, OutputSizeIsCheckedBeforeTheScriptalRuns) {
  write("count.js", kCount);
  for (auto [args, why] : {std::pair{"--size 20000x20000 -o out.png", "PNG and PDF output is limited to 16384 px"},
                           {"--size 20000x10 -o out.pdf", "PNG and PDF output is limited to 16384 px"},
                           {"--size 2000000x10 -o out.svg", "output size is limited to 1000000 px"},
                           {"--size 100x100 --margin 60 -o out.svg", "leaves no drawing area"},
                           {"--size 20000x10 --frames f%d.png -o out.svg", "PNG and PDF output is limited"}}) {
    CliRun r = deco(std::string("run count.js ") + args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, why)) << args << ": " << r.err;
    EXPECT_FALSE(contains(r.err, "the scriptal ran")) << args << ": " << r.err;
    EXPECT_EQ(files(), std::vector<std::string>{"count.js"}) << args;
  }
  // A size the SVG target takes but a raster would not is not refused for SVG or OBJ.
  EXPECT_EQ(deco("run count.js --size 20000x20000 -o big.svg").exitCode, 0);
  write("triangle.js", "function T() {}\nT.prototype.render = function (api) {\n"
                       "  api.Polygon([new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0)]);\n};\n"
                       "Engine.addModule(new T);\n");  // an OBJ needs a surface (circles are none)
  EXPECT_EQ(deco("run triangle.js --size 2000000x10 -o mesh.obj").exitCode, 0);
}

// --max-memory means the same on every subcommand (core/option_range.h's memorySize): bytes or
// K, M, G, T (units of 1024, fractions allowed), from 64M to 1T. (`deco studio` stops here at an
// address it cannot listen on, after its options were read.)
TEST_F(Cli, MaxMemoryIsReadAlikeByEverySubcommand) {
  write("count.js", kCount);
  for (const char* command : {"run count.js -o out.svg", "check count.js", "studio --port 0 --host 256.1.1.1"}) {
    for (const char* refused : {"2T", "2GB", "10"}) {
      CliRun r = deco(std::string(command) + " --max-memory " + refused);
      EXPECT_EQ(r.exitCode, 2) << command << " " << refused << ": " << r.err;
      EXPECT_TRUE(contains(r.err, "--max-memory: " + std::string(refused))) << command << " " << refused << ": " << r.err;
      EXPECT_FALSE(exists("out.svg"));
    }
    CliRun r = deco(std::string(command) + " --max-memory 1.5G");
    EXPECT_FALSE(contains(r.err, "--max-memory")) << command << ": " << r.err;
    if (std::string(command).starts_with("studio")) EXPECT_TRUE(contains(r.err, "--host 256.1.1.1")) << r.err;
    else EXPECT_EQ(r.exitCode, 0) << command << ": " << r.err;
    fs::remove(work() / "out.svg");
  }
}
