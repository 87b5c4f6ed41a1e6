// Menus in scriptals (src/script/js/menu.js, script_menus.cpp; paper Section 8.1): both
// declaration styles parsed into panels for every item type, the variables they assign, host
// changes through ScriptRuntime::setMenuValue with variableUpdated, menus made again, preset
// values (the CLI's --set), environment menus (the Echo fixture library, found through
// DECO_ENV_PATH), and the errors of malformed items naming the item and the field.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "script_test_support.h"

namespace deco::test {
namespace {

// The paper's Section 8.1 menu, with an item of every type.
constexpr const char* kFlashMenu = R"(function Initial() {}
Initial.vcolor = new Vector3(0.2, 0.5, 0.1)
Initial.iangle = 30
function ModuleLine() {}
var menu1 = ["$$$/Deco/Initial=Initial parameters",
  ["vcolor", Initial.vcolor, "", [0, 1]],
  ["iangle", Initial.iangle, "Branch angle:", [-180, 180], "CW"],
  ["sdiv", "divider", " ", [0, 0]],
  ["fsceneScale", 1, "$$$/Deco/Scale=Pattern scale:", [0.5, 3], "%"],
  ["iShape", 2, "Shape:", ["Round", "$$$/Deco/Square=Square", "Star"]],
  ["vtint", [1, 0.5, 0.25, 1], "Tint:", [0, 1]]]
var menu2 = ["Module Line parameters",
  ["flength", 1, "Segment length:", [0, 5], 2, "px"],
  ["iAnimatePattern", 0, "Animate Pattern", [0, 1]],
  ["bVisible", true, "Visible"],
  ["sName", "vine", "Name:"],
  ["iframeStep", 3, "Frame step:", [0, 100]]]
var updates = []
Initial.variableUpdated = function (name) { updates.push((this === Initial ? "Initial." : "?.") + name) }
ModuleLine.variableUpdated = function (name) { updates.push("ModuleLine." + name) }
Engine.makeMenu("Initial", menu1, "ModuleLine", menu2)
var seenAtTop = [Initial.iangle, Initial.iShape, ModuleLine.flength].join()
)";

const MenuItem& itemOf(const std::vector<MenuPanel>& panels, const std::string& owner, const std::string& name) {
  for (const MenuPanel& p : panels)
    for (const MenuItem& i : p.items)
      if (p.owner == owner && i.name == name) return i;
  throw std::runtime_error("no item " + owner + "." + name);
}

class Menus : public ScriptTest {
 protected:
  std::string setError(const std::string& owner, const std::string& name, const Variant& value) {
    return failure<MenuError>([&] { runtime().setMenuValue(owner, name, value); });
  }
  // The message of the error that loading `text` gives.
  std::string loadError(const std::string& text) {
    return firstLine(failure<ScriptError>([&] { load("bad.js", text); }));
  }
};

TEST_F(Menus, FlashStyleParsesEveryItemType) {
  load("menu.js", kFlashMenu);
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].title, "Initial parameters");
  EXPECT_EQ(panels[0].owner, "Initial");
  EXPECT_EQ(panels[0].kind, MenuPanel::Kind::Scriptal);
  EXPECT_EQ(panels[1].title, "Module Line parameters");
  EXPECT_EQ(panels[1].owner, "ModuleLine");
  ASSERT_EQ(panels[0].items.size(), 6u);
  ASSERT_EQ(panels[1].items.size(), 5u);

  const MenuItem& color = panels[0].items[0];
  EXPECT_EQ(color.type, MenuItem::Type::Vector);
  EXPECT_EQ(color.value, Variant(VectorValue{{0.2, 0.5, 0.1, 0}, 3}));
  EXPECT_EQ(color.minimum, Variant(0.0));
  EXPECT_EQ(color.maximum, Variant(1.0));

  const MenuItem& angle = panels[0].items[1];
  EXPECT_EQ(angle.type, MenuItem::Type::Integer);
  EXPECT_EQ(angle.label, "Branch angle:");
  EXPECT_EQ(angle.unit, "CW");
  EXPECT_EQ(angle.value, Variant(30.0));
  EXPECT_EQ(angle.minimum, Variant(-180.0));
  EXPECT_EQ(angle.maximum, Variant(180.0));
  EXPECT_EQ(angle.step, Variant(1.0));

  const MenuItem& divider = panels[0].items[2];
  EXPECT_EQ(divider.type, MenuItem::Type::Divider);
  EXPECT_TRUE(divider.value.isNull());

  const MenuItem& scale = panels[0].items[3];
  EXPECT_EQ(scale.type, MenuItem::Type::Float);
  EXPECT_EQ(scale.label, "Pattern scale:") << "a $$$/Key=Text label shows its text";
  EXPECT_EQ(scale.unit, "%");
  EXPECT_EQ(scale.precision, -1);
  EXPECT_TRUE(scale.step.isNull()) << "no precision: the host chooses the step";

  const MenuItem& shape = panels[0].items[4];
  EXPECT_EQ(shape.type, MenuItem::Type::Choice);
  EXPECT_EQ(shape.choices, (std::vector<std::string>{"Round", "Square", "Star"}));
  EXPECT_EQ(shape.value, Variant(2.0)) << "a drop-down's value is 1-based";
  EXPECT_EQ(shape.minimum, Variant(1.0));
  EXPECT_EQ(shape.maximum, Variant(3.0));

  const MenuItem& tint = panels[0].items[5];
  EXPECT_EQ(tint.type, MenuItem::Type::Vector);
  EXPECT_EQ(tint.value, Variant(VectorValue{{1, 0.5, 0.25, 1}, 4}));

  const MenuItem& length = panels[1].items[0];
  EXPECT_EQ(length.type, MenuItem::Type::Float);
  EXPECT_EQ(length.precision, 2);
  EXPECT_EQ(length.unit, "px");
  EXPECT_EQ(length.step, Variant(0.01));

  EXPECT_EQ(panels[1].items[1].type, MenuItem::Type::Boolean) << "an integer with range [0, 1] is a checkbox";
  EXPECT_EQ(panels[1].items[1].value, Variant(false));
  EXPECT_EQ(panels[1].items[2].type, MenuItem::Type::Boolean);
  EXPECT_EQ(panels[1].items[2].value, Variant(true));
  EXPECT_TRUE(panels[1].items[2].minimum.isNull());
  EXPECT_EQ(panels[1].items[3].type, MenuItem::Type::String);
  EXPECT_EQ(panels[1].items[3].value, Variant("vine"));
  EXPECT_EQ(panels[1].items[4].type, MenuItem::Type::Integer);
}

TEST_F(Menus, MakingTheMenuAssignsTheInitialValuesInTheirOwnForm) {
  load("menu.js", kFlashMenu);
  EXPECT_EQ(eval("[ModuleLine.flength, ModuleLine.iAnimatePattern, ModuleLine.bVisible, ModuleLine.sName]"),
            "1,0,true,vine");
  EXPECT_EQ(eval("Initial.iShape"), "2");
  EXPECT_EQ(eval("Initial.vcolor instanceof Vector3"), "true");
  EXPECT_EQ(eval("Array.isArray(Initial.vtint) && Initial.vtint.join()"), "1,0.5,0.25,1");
  EXPECT_EQ(eval("updates.length"), "0") << "making the menu calls no variableUpdated";
}

TEST_F(Menus, SetMenuValueAssignsAndCallsTheOwnersVariableUpdated) {
  load("menu.js", kFlashMenu);
  runtime().setMenuValue("Initial", "iangle", 45);
  runtime().setMenuValue("Initial", "iShape", "Star");
  runtime().setMenuValue("Initial", "vcolor", Args{1, 0, 0.5});
  runtime().setMenuValue("Initial", "vtint", VectorValue{{0, 0, 1, 0}, 3});
  runtime().setMenuValue("ModuleLine", "iAnimatePattern", true);
  runtime().setMenuValue("ModuleLine", "bVisible", 0);
  runtime().setMenuValue("ModuleLine", "sName", "ivy");
  runtime().setMenuValue("ModuleLine", "flength", 2.5);
  EXPECT_EQ(eval("updates.join()"),
            "Initial.iangle,Initial.iShape,Initial.vcolor,Initial.vtint,ModuleLine.iAnimatePattern,"
            "ModuleLine.bVisible,ModuleLine.sName,ModuleLine.flength");
  EXPECT_EQ(eval("[Initial.iangle, Initial.iShape, Initial.vcolor, ModuleLine.flength]"), "45,3,(1, 0, 0.5),2.5");
  EXPECT_EQ(eval("Initial.vcolor instanceof Vector3"), "true");
  EXPECT_EQ(eval("Array.isArray(Initial.vtint) && Initial.vtint.join()"), "0,0,1,1")
      << "an array stays an array; a missing alpha keeps the old one";
  EXPECT_EQ(eval("[ModuleLine.iAnimatePattern, ModuleLine.bVisible, ModuleLine.sName]"), "1,false,ivy")
      << "a checkbox of an integer variable holds 1/0";
  auto panels = runtime().menus();
  EXPECT_EQ(itemOf(panels, "Initial", "iShape").value, Variant(3.0));
  EXPECT_EQ(itemOf(panels, "ModuleLine", "iAnimatePattern").value, Variant(true));
  EXPECT_EQ(itemOf(panels, "Initial", "vtint").value, Variant(VectorValue{{0, 0, 1, 1}, 4}));
}

TEST_F(Menus, PanelsShowTheVariablesCurrentValues) {
  load("menu.js", kFlashMenu + std::string("Initial.iangle = -90\nModuleLine.bVisible = false\n"));
  auto panels = runtime().menus();
  EXPECT_EQ(itemOf(panels, "Initial", "iangle").value, Variant(-90.0));
  EXPECT_EQ(itemOf(panels, "ModuleLine", "bVisible").value, Variant(false));
}

TEST_F(Menus, SetMenuValueChecksTypeAndRangeNamingTheItem) {
  load("menu.js", kFlashMenu);
  EXPECT_EQ(setError("Initial", "iangle", 200),
            "Initial.iangle (\"Branch angle:\"): takes an integer in [-180, 180], got 200");
  EXPECT_EQ(setError("ModuleLine", "flength", "long"),
            "ModuleLine.flength (\"Segment length:\"): takes a number in [0, 5], got \"long\"");
  EXPECT_NE(setError("Initial", "iShape", "Hexagon").find("takes one of \"Round\", \"Square\" or \"Star\""),
            std::string::npos);
  EXPECT_NE(setError("Initial", "vcolor", Args{2, 0, 0}).find("got component 1 = 2"), std::string::npos);
  EXPECT_NE(setError("ModuleLine", "sName", 3).find("takes a string"), std::string::npos);
  EXPECT_NE(setError("Initial", "sdiv", 1).find("no menu item Initial.sdiv"), std::string::npos)
      << "dividers are not variables";
  std::string unknown = setError("Initial", "flength", 1);
  EXPECT_NE(unknown.find("no menu item Initial.flength (the menus have Initial.vcolor, Initial.iangle"),
            std::string::npos)
      << unknown;
  EXPECT_EQ(eval("[Initial.iangle, updates.length]"), "30,0") << "a refused value changes nothing";
}

TEST_F(Menus, AVariableUpdatedThatThrowsIsAScriptError) {
  load("menu.js", kFlashMenu + std::string("ModuleLine.variableUpdated = function (name) { null@.x }\n"));
  std::string e = failure<ScriptError>([&] { runtime().setMenuValue("ModuleLine", "flength", 2); });
  EXPECT_EQ(e.rfind(where("menu.js"), 0), 0u) << e;
  EXPECT_EQ(eval("ModuleLine.flength"), "2") << "the value was assigned before the call";
}

TEST_F(Menus, ObjectOwnersAndTheSameOwnerTwice) {
  load("objects.js", R"(function Brush(size) { this.size = size; this.seen = [] }
Brush.prototype.variableUpdated = function (name) { this.seen.push(name + "=" + this[name]) }
var a = new Brush(1), b = new Brush(2), plain = {}
Engine.makeMenu(a, ["Brush A", ["fsize", 1, "Size:", [0, 10]]],
                b, ["Brush B", ["fsize", 2, "Size:", [0, 10]]],
                a, ["Brush A, more", ["iCount", 4, "Count:", [1, 9]]],
                plain, ["Plain", ["sTag", "x", "Tag:"]],
                "Brush", ["Static", ["fscale", 1, "Scale:", [0, 2]]])
)");
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 5u);
  EXPECT_EQ(panels[0].owner, "Brush#2") << "a class name given as owner keeps its name";
  EXPECT_EQ(panels[1].owner, "Brush#3");
  EXPECT_EQ(panels[2].owner, "Brush#2") << "the same object twice: two panels of one owner";
  EXPECT_EQ(panels[3].owner, "object");
  EXPECT_EQ(panels[4].owner, "Brush");
  runtime().setMenuValue("Brush#3", "fsize", 7);
  runtime().setMenuValue("Brush#2", "iCount", 5);
  EXPECT_EQ(eval("[a.fsize, b.fsize, a.iCount, Brush.fscale]"), "1,7,5,1");
  EXPECT_EQ(eval("a.seen.join() + '|' + b.seen.join()"), "iCount=5|fsize=7") << "the object's own method, this = it";
}

TEST_F(Menus, MakingTheMenuAgainReplacesIt) {
  load("again.js", R"(function Initial() {}
Engine.makeMenu("Initial", ["First", ["iA", 1, "A", [0, 9]], ["iB", 2, "B", [0, 9]]])
Initial.variableUpdated = function (name) {
  if (name == "iA") Engine.makeMenu("Initial", ["Second", ["iA", Initial.iA, "A", [0, 9]], ["fC", 0.5, "C", [0, 1]]])
}
)");
  runtime().setMenuValue("Initial", "iA", 7);
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 1u);
  EXPECT_EQ(panels[0].title, "Second");
  ASSERT_EQ(panels[0].items.size(), 2u);
  EXPECT_EQ(panels[0].items[0].value, Variant(7.0));
  EXPECT_EQ(panels[0].items[1].name, "fC");
  EXPECT_NE(setError("Initial", "iB", 1).find("no menu item Initial.iB"), std::string::npos);
}

TEST_F(Menus, PresetsReplaceInitialValuesWhereAMenuDeclaresThem) {
  runtime().presetMenuValues({{"iangle", "45"},
                              {"Initial.iShape", "Star"},
                              {"vcolor", "#ff0000"},
                              {"vtint", "0.5,0.5,0.5"},
                              {"ModuleLine.iAnimatePattern", "on"},
                              {"flength", "9"},  // overridden by the later one
                              {"flength", "2.5"},
                              {"Other.iangle", "1"},
                              {"order", "7"}});
  load("menu.js", kFlashMenu);
  EXPECT_EQ(eval("seenAtTop"), "45,3,2.5") << "top-level code after makeMenu sees the presets";
  EXPECT_EQ(eval("[Initial.vcolor, Initial.vtint, ModuleLine.iAnimatePattern]"), "(1, 0, 0),0.5,0.5,0.5,1,1");
  auto unused = runtime().takeUnusedPresets();
  EXPECT_EQ(unused, (std::vector<std::pair<std::string, std::string>>{{"Other.iangle", "1"}, {"order", "7"}}));
  EXPECT_TRUE(runtime().takeUnusedPresets().empty());
}

TEST_F(Menus, APresetIsUsedUpByTheMenuThatTookIt) {
  runtime().presetMenuValues({{"iA", "5"}});
  load("again.js", R"(function Initial() {}
function make(title) { Engine.makeMenu("Initial", [title, ["iA", 1, "A", [0, 9]]]) }
make("First")
var first = Initial.iA
make("Second")
)");
  EXPECT_EQ(eval("[first, Initial.iA]"), "5,1") << "a menu made again later starts from its own values";
  EXPECT_TRUE(runtime().takeUnusedPresets().empty());
}

TEST_F(Menus, APresetTheItemDoesNotTakeNamesThePresetAndTheItem) {
  runtime().presetMenuValues({{"iShape", "Hexagon"}});
  std::string e = failure<ScriptError>([&] { load("menu.js", kFlashMenu); });
  EXPECT_NE(e.find("preset iShape=Hexagon: Initial.iShape (\"Shape:\"): takes one of \"Round\", \"Square\" or "
                   "\"Star\" (or its number, 1 to 3), got \"Hexagon\""),
            std::string::npos)
      << e;
}

TEST_F(Menus, LocalizeShowsTheTextOfAZString) {
  EXPECT_EQ(eval("localize('$$$/DecoScripts/Flame/Quality0= Draft (Fast)')"), " Draft (Fast)");
  EXPECT_EQ(eval("localize('$$$/A/B=Copy %1 of %2', 3, 'x')"), "Copy 3 of x");
  EXPECT_EQ(eval("localize('plain = text')"), "plain = text");
}

// ---- malformed menus: the error names the argument, the element and the field -------------

struct BadMenu {
  const char* call;
  const char* message;
};

class MalformedMenus : public Menus, public ::testing::WithParamInterface<BadMenu> {};

TEST_P(MalformedMenus, NameTheItemAndTheField) {
  std::string call = GetParam().call;
  call.insert(call.find('('), "@");  // JSC places a call's error at its "("
  std::string e = loadError("function Initial() {}\n" + call + "\n");
  EXPECT_EQ(e, where("bad.js") + ": TypeError: " + GetParam().message) << GetParam().call;
}

constexpr const char* kPrefix = "Engine.makeMenu: argument 2 (the menu of Initial), element 1";

INSTANTIATE_TEST_SUITE_P(
    Items, MalformedMenus,
    ::testing::Values(
        BadMenu{"Engine.makeMenu(\"Initial\")",
                "Engine.makeMenu: expected (owner, items) pairs — a class name or object, then [title, item, …] — got "
                "1 argument"},
        BadMenu{"Engine.makeMenu(\"Nowhere\", [\"T\"])",
                "Engine.makeMenu: argument 1: \"Nowhere\" names no global class or object (the menu's static "
                "variables live on it)"},
        BadMenu{"Engine.makeMenu(3, [\"T\"])",
                "Engine.makeMenu: argument 1: expected the owner, a class name or an object, got 3"},
        BadMenu{"Engine.makeMenu(\"Initial\", [[\"iA\", 1, \"A\"]])",
                "Engine.makeMenu: argument 2: expected the menu [title, item, …], got an array whose first element "
                "(the title) is an array"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", 5])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1: expected an item [varName, initial, "
                "label, range, precisionOrUnit?, unit?], got 5"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [7, 1, \"A\"]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1, field 0 (variable name): expected the "
                "variable's name, a string, got 7"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"xA\", 1, \"A\"]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"xA\"), field 0 (variable name): the "
                "first letter gives the type — i (integer), f (float), v (colour vector), s (string), b (boolean) — "
                "or \"sdiv\" a divider; \"xA\" starts with \"x\""},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"iA\", 1.5, \"A\", [0, 9]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"iA\"), field 1 (initial value): an "
                "integer variable starts with a whole number, got 1.5"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"fA\", Initial.fA, \"A\", [0, 9]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"fA\"), field 1 (initial value): a "
                "float variable starts with a number, got undefined"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"iA\", 4, \"A\", [\"x\", \"y\"]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"iA\"), field 1 (initial value): a "
                "drop-down starts with the 1-based number of an entry, 1 to 2, got 4"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"iA\", 2, \"A\", [0, 1]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"iA\"), field 1 (initial value): a "
                "checkbox starts with true or false (or 1 or 0), got 2"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"sA\", 2, \"A\"]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"sA\"), field 1 (initial value): a "
                "string variable starts with a string, got 2"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"vA\", new Vector2(1, 0), \"A\", [0, 1]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"vA\"), field 1 (initial value): a "
                "vector variable starts with a colour: a Vector3, a Vector4 or an array of 3 or 4 numbers, got an "
                "object"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"iA\", 1, 5, [0, 9]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"iA\"), field 2 (label): expected a "
                "string, got 5"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"iA\", 1, \"A\", [9, 0]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"iA\"), field 3 (range): expected "
                "[min, max] (two numbers, min ≤ max) or an array of labels, got an array"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"sA\", \"a\", \"A\", [\"x\", \"y\"]]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"sA\"), field 3 (range): a list of "
                "labels (a drop-down) needs an i or f variable, \"sA\" is string"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"fA\", 1, \"A\", [0, 9], -1]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"fA\"), field 4 (precision or unit): "
                "expected a precision (digits after the point, 0 to 20) or a unit (a string), got -1"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"fA\", 1, \"A\", [0, 9], \"px\", \"cm\"]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"fA\"), field 5 (unit): the unit "
                "was given already by field 4"},
        BadMenu{"Engine.makeMenu(\"Initial\", [\"T\", [\"fA\", 1, \"A\", [0, 9], 2, 3]])",
                "Engine.makeMenu: argument 2 (the menu of Initial), element 1 (\"fA\"), field 5 (unit): expected a "
                "string, got 3"}));

TEST_F(Menus, AMalformedItemLeavesTheMenuAndTheVariablesAsTheyWere) {
  load("menu.js", kFlashMenu);
  EXPECT_THROW(run("Engine.makeMenu('Initial', ['New', ['iangle', 5, 'A', [0, 9]], ['iBad', 'x', 'B']])"), ScriptError);
  EXPECT_EQ(eval("Initial.iangle"), "30");
  EXPECT_EQ(runtime().menus().size(), 2u);
}

// ---- environment menus --------------------------------------------------------------------

class EnvironmentMenus : public Menus {
 protected:
  void SetUp() override {
    ::setenv("DECO_ENV_PATH", DECO_FIXTURE_ENV_DIR, 1);
    Menus::SetUp();
  }
  void TearDown() override {
    Menus::TearDown();
    ::unsetenv("DECO_ENV_PATH");
  }
};

TEST_F(EnvironmentMenus, EachEnvironmentsMenuIsAPanelAfterTheScriptals) {
  load("env.js", std::string(kFlashMenu) + "Engine.addEnvironment('Echo')\nEngine.addEnvironment('Echo', 'Quiet')\n");
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[2].owner, "EnvironmentEcho");
  EXPECT_EQ(panels[2].title, "EnvironmentEcho");
  EXPECT_EQ(panels[2].kind, MenuPanel::Kind::Environment);
  EXPECT_EQ(panels[3].owner, "Quiet");
  const auto& items = panels[2].items;
  ASSERT_EQ(items.size(), 6u);
  EXPECT_EQ(items[0].unit, "dB");
  EXPECT_EQ(items[0].precision, 1);
  EXPECT_EQ(items[1].type, MenuItem::Type::Divider);
  EXPECT_EQ(items[2].choices, (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(eval("EnvironmentEcho.getMenu()[2].choices.join() + '/' + EnvironmentEcho.getMenu()[0].precision"),
            "first,second/1");
}

TEST_F(EnvironmentMenus, SetMenuValueReachesSetParamValueAfterTheChecks) {
  load("env.js", "Engine.addEnvironment('Echo')\n");
  runtime().setMenuValue("EnvironmentEcho", "gain", 2.5);
  runtime().setMenuValue("EnvironmentEcho", "mode", "first");
  runtime().setMenuValue("EnvironmentEcho", "on", 0);
  runtime().setMenuValue("EnvironmentEcho", "tint", Args{0, 0, 1});
  runtime().setMenuValue("EnvironmentEcho", "name", "x");
  EXPECT_EQ(eval("(function (p) { return [p.gain, p.mode, p.on, p.tint, p.name].join('|') })(EnvironmentEcho.params())"),
            "2.5|1|false|(0, 0, 1)|x");
  EXPECT_EQ(setError("EnvironmentEcho", "gain", 11),
            "EnvironmentEcho.gain (\"gain\"): takes a number in [0, 10], got 11");
  EXPECT_NE(setError("EnvironmentEcho", "mode", 3).find("takes one of \"first\" or \"second\""), std::string::npos);
  EXPECT_NE(setError("EnvironmentEcho", "volume", 1).find("no menu item EnvironmentEcho.volume"), std::string::npos);
  EXPECT_EQ(runtime().menus()[0].items[0].value, Variant(2.5));
}

// ---- Photoshop CC style -------------------------------------------------------------------

constexpr const char* kDecoMenu = R"(modelParameters = {
  patternScale : 1, spacing : 0, quality : 2, flat : false, tintOn : 1, name : "leaf", count : 4,
  flameColor : [1, 0.5, 0.25],
}
var runs = []
function run(api, parameters, scale) {
  runs.push([parameters === modelParameters, parameters == previewParameters, scale, parameters.quality,
             parameters.flat, parameters.spacing].join())
  api.Line(0, 0, parameters.spacing, 1)
}
var decoMenu = {
  menuTitle : localize("$$$/DecoScripts/Test/Title=Test Fill"),
  menuBackground : [0.93, 0.93, 0.93, 1],
  panels : [
    { panelName : "", leftColumnWidth : 180, panelMenu : [
      { itemName : localize("$$$/DecoScripts/PatternScale=Pattern Scale:"), itemUnit : "", itemType : 'slider',
        itemValue : modelParameters.patternScale, itemMin : 0.1, itemMax : 1.25, itemStep : 0.01, varName : 'patternScale' },
      { itemName : "Spacing:", itemUnit : localize("$$$/DecoScripts/Units/pixels=pixels"), itemType : 'slider',
        itemValue : modelParameters.spacing, itemMin : -10, itemMax : 100, itemStep : 1, varName : 'spacing' },
      { itemName : "Quality:", itemUnit : "", itemType : 'dropdownlist',
        itemList : [ { item : localize("$$$/Q0= Draft"), image : "q0.png" }, "Low", "Medium", "High" ],
        itemValue : modelParameters.quality, itemMin : 0, itemMax : 3, varName : 'quality' } ] },
    { panelName : "Advanced", panelMenu : [
      { itemName : "Flat shading", itemType : 'checkbox', itemValue : modelParameters.flat, itemMin : 0, itemMax : 0,
        varName : 'flat', disableItems : [ [true, [1]] ] },
      { itemName : "Tint", itemType : 'checkbox', itemValue : modelParameters.tintOn, varName : 'tintOn' },
      { itemName : "Name:", itemType : 'edittext', itemValue : modelParameters.name, varName : 'name' },
      { itemName : "Count:", itemUnit : "copies", itemType : 'edittext', itemValue : modelParameters.count,
        itemMin : 1, itemMax : 10, varName : 'count' },
      { itemName : "Flame colour:", itemType : 'colorpicker', itemValue : modelParameters.flameColor, varName : 'flameColor' } ] }
  ]
}
livePreview = 0
Engine.evalFile("_Deco Menu.jsx")
if (typeof skipRun == 'undefined' || !skipRun)
  run(RenderAPI, modelParameters, 1)
)";

constexpr const char* kInclude = "Engine.evalFile@('_Deco Menu.jsx')\n";

TEST_F(Menus, PhotoshopStyleReadsDecoMenuIntoPanels) {
  load("fill.jsx", kDecoMenu);
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].title, "Test Fill") << "an unnamed panel takes the menu's title";
  EXPECT_EQ(panels[1].title, "Advanced");
  for (const auto& p : panels) {
    EXPECT_EQ(p.owner, "modelParameters");
    EXPECT_EQ(p.kind, MenuPanel::Kind::ModelParameters);
  }
  ASSERT_EQ(panels[0].items.size(), 3u);
  ASSERT_EQ(panels[1].items.size(), 5u);
  const MenuItem& scale = panels[0].items[0];
  EXPECT_EQ(scale.type, MenuItem::Type::Float);
  EXPECT_EQ(scale.label, "Pattern Scale:");
  EXPECT_EQ(scale.minimum, Variant(0.1));
  EXPECT_EQ(scale.maximum, Variant(1.25));
  EXPECT_EQ(scale.step, Variant(0.01));
  EXPECT_EQ(scale.precision, 2);
  EXPECT_EQ(panels[0].items[1].unit, "pixels");
  EXPECT_EQ(panels[0].items[1].precision, 0);
  const MenuItem& quality = panels[0].items[2];
  EXPECT_EQ(quality.type, MenuItem::Type::Choice);
  EXPECT_EQ(quality.choices, (std::vector<std::string>{" Draft", "Low", "Medium", "High"}));
  EXPECT_EQ(quality.value, Variant(3.0)) << "Photoshop's 0-based index 2 is entry 3";
  EXPECT_EQ(panels[1].items[0].type, MenuItem::Type::Boolean);
  EXPECT_EQ(panels[1].items[0].value, Variant(false));
  EXPECT_EQ(panels[1].items[1].value, Variant(true));
  EXPECT_EQ(panels[1].items[2].type, MenuItem::Type::String);
  EXPECT_EQ(panels[1].items[3].type, MenuItem::Type::Float);
  EXPECT_EQ(panels[1].items[3].minimum, Variant(1.0));
  EXPECT_EQ(panels[1].items[3].unit, "copies");
  EXPECT_EQ(panels[1].items[4].type, MenuItem::Type::Vector);
  EXPECT_EQ(panels[1].items[4].value, Variant(VectorValue{{1, 0.5, 0.25, 0}, 3}));
}

TEST_F(Menus, PhotoshopStyleRunsTheModelWithTheParameters) {
  load("fill.jsx", kDecoMenu);
  EXPECT_EQ(eval("runs.join('/')"), "true,false,1,2,false,0") << "run(RenderAPI, modelParameters, 1), not a preview";
  EXPECT_EQ(eval("[previewParameters !== modelParameters, previewParameters.flameColor !== modelParameters.flameColor,"
                 " JSON.stringify(previewParameters) == JSON.stringify(modelParameters), restart, skipRun]"),
            "true,true,true,false,false");
  step();
  EXPECT_EQ(count(Op::Line), 1u) << "run drew through the global RenderAPI";
}

TEST_F(Menus, PhotoshopStylePresetsAndChangesGoToModelParameters) {
  runtime().presetMenuValues({{"quality", "High"}, {"flat", "true"}, {"modelParameters.spacing", "12"},
                              {"flameColor", "#0000ff"}, {"tintOn", "0"}});
  load("fill.jsx", kDecoMenu);
  EXPECT_EQ(eval("runs.join('/')"), "true,false,1,3,true,12") << "the preset values reach run()";
  EXPECT_EQ(eval("[modelParameters.flameColor, Array.isArray(modelParameters.flameColor), modelParameters.tintOn]"),
            "0,0,1,true,0");
  runtime().setMenuValue("modelParameters", "quality", 1);
  runtime().setMenuValue("modelParameters", "name", "petal");
  EXPECT_EQ(eval("[modelParameters.quality, modelParameters.name]"), "0,petal");
  EXPECT_EQ(setError("modelParameters", "spacing", 101),
            "modelParameters.spacing (\"Spacing:\"): takes a number in [-10, 100], got 101");
  EXPECT_TRUE(runtime().takeUnusedPresets().empty());
}

TEST_F(Menus, TheHostsSkipRunIsKept) {
  run("skipRun = true");
  load("fill.jsx", kDecoMenu);
  EXPECT_EQ(eval("runs.length"), "0");
  EXPECT_EQ(runtime().menus().size(), 2u);
}

TEST_F(Menus, PhotoshopStyleErrorsNameThePanelTheItemAndTheField) {
  auto withItem = [](const std::string& item) {
    return "modelParameters = { a : 1 }\nvar decoMenu = { menuTitle : 'T', panels : [ { panelMenu : [\n"
           "  { itemName : 'A', itemType : 'slider', itemValue : 1, itemMin : 0, itemMax : 2, varName : 'a' },\n" +
           item + " ] } ] }\n" + kInclude;
  };
  // The message of loading `text` in a fresh runtime, which must point at the include.
  auto error = [&](const std::string& text) {
    start();
    std::string e = loadError(text);
    std::string prefix = where("bad.js") + ": TypeError: Engine.evalFile(\"_Deco Menu.jsx\"): ";
    EXPECT_EQ(e.rfind(prefix, 0), 0u) << e;
    return e.substr(std::min(e.size(), prefix.size()));
  };
  const std::string at = "decoMenu.panels[0].panelMenu[1]";
  EXPECT_EQ(error(withItem("{ itemType : 'knob', varName : 'a' }")),
            at + " (\"a\").itemType: expected \"slider\", \"checkbox\", \"dropdownlist\", \"edittext\" or "
                 "\"colorpicker\", got \"knob\"");
  EXPECT_EQ(error(withItem("{ itemType : 'slider', itemMin : 0, itemMax : 1 }")),
            at + ".varName: expected the name of a modelParameters field, got undefined");
  EXPECT_EQ(error(withItem("{ itemType : 'dropdownlist', itemList : ['x'], itemValue : 1, varName : 'q' }")),
            at + " (\"q\").itemValue: a dropdownlist's value is the 0-based index of an entry, 0 to 0, got 1");
  EXPECT_EQ(error(withItem("{ itemType : 'slider', itemMin : 5, itemMax : 1, varName : 's', itemValue : 2 }")),
            at + " (\"s\").itemMin: a slider needs itemMin ≤ itemMax, got 5 and 1");
  EXPECT_EQ(error(withItem("{ itemType : 'colorpicker', varName : 'a' }")),
            at + " (\"a\").itemValue (modelParameters.a): a colorpicker's value is [r, g, b] in [0, 1], got 1");
  EXPECT_EQ(error(withItem("{ itemType : 'dropdownlist', itemList : [3], itemValue : 0, varName : 'q' }")),
            at + " (\"q\").itemList[0]: expected a string or {item: string}, got 3");
  EXPECT_EQ(error(kInclude),
            "the scriptal defines no decoMenu object (the menu this include shows), got undefined");
  EXPECT_EQ(error(std::string("var decoMenu = { panels : [] }\n") + kInclude),
            "the scriptal defines no modelParameters object (the values decoMenu's items are bound to), got undefined");
  EXPECT_EQ(error(std::string("modelParameters = {}\nvar decoMenu = { panels : [ { panelName : 'P' } ] }\n") + kInclude),
            "decoMenu.panels[0].panelMenu: expected an array of items, got undefined");
}

// ---- the example scriptals (scriptals/api/menus.js, photoshop-menu.js) ---------------------

TEST_F(Menus, TheFlashStyleExampleRespondsToMenuChanges) {
  runtime().load(std::string(DECO_SOURCE_DIR) + "/scriptals/api/menus.js");
  auto grow = [&] {
    for (int i = 0; i < 40 && engine().active(); ++i) step();
    return engine().moduleCount();
  };
  size_t one = grow();
  EXPECT_EQ(one, 16u) << "one module per letter of sPath";
  runtime().setMenuValue("ModuleLine", "bMirror", true);
  EXPECT_EQ(grow(), 2 * one) << "variableUpdated grew the vine again, mirrored";
  runtime().setMenuValue("Initial", "sPath", "LLRS");
  EXPECT_EQ(grow(), 8u);
  std::string e = failure<ScriptError>([&] { runtime().setMenuValue("Initial", "sPath", "LRX"); });
  EXPECT_NE(e.find("sPath: 'X' is not L, R or S (at position 3)"), std::string::npos) << e;
  std::vector<MenuItem::Type> types;
  for (const MenuPanel& p : runtime().menus())
    for (const MenuItem& i : p.items) types.push_back(i.type);
  using T = MenuItem::Type;
  EXPECT_EQ(types, (std::vector<T>{T::Vector, T::Integer, T::Divider, T::Float, T::Choice, T::String, T::Float,
                                   T::Boolean, T::Boolean, T::Integer}));
}

TEST_F(Menus, ThePhotoshopStyleExampleDeclaresEveryItemType) {
  runtime().presetMenuValues({{"bond", "Stack"}, {"rows", "3"}});
  runtime().load(std::string(DECO_SOURCE_DIR) + "/scriptals/api/photoshop-menu.js");
  std::vector<MenuItem::Type> types;
  auto panels = runtime().menus();
  for (const MenuPanel& p : panels)
    for (const MenuItem& i : p.items) types.push_back(i.type);
  using T = MenuItem::Type;
  EXPECT_EQ(types, (std::vector<T>{T::Float, T::Float, T::Choice, T::Float, T::String, T::Float, T::Vector,
                                   T::Boolean, T::Float, T::Vector}));
  EXPECT_EQ(itemOf(panels, "modelParameters", "bond").value, Variant(2.0));
  EXPECT_EQ(eval("[modelParameters.bond, modelParameters.rows]"), "1,3");
  step();
  EXPECT_EQ(count(Op::Polygon), 1u + 3 * 10) << "the mortar, then three stack-bond rows of ten bricks";
}

TEST_F(Menus, BothStylesTogetherListFlashPanelsFirst) {
  load("both.js", std::string(kDecoMenu) + kFlashMenu);
  auto panels = runtime().menus();
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[0].owner, "Initial");
  EXPECT_EQ(panels[2].owner, "modelParameters");
}

}  // namespace
}  // namespace deco::test
