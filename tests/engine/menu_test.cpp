// The menu model's value checks (src/engine/menu.h): what each item type takes from a host
// (checkMenuValue) and from text (parseMenuValue, the CLI's --set), the errors naming the item,
// and formatMenuValue / menuPresets reading back to the same values.
#include "engine/menu.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace deco {
namespace {

MenuItem item(MenuItem::Type type, const char* name, Variant value, Variant lo = {}, Variant hi = {}) {
  MenuItem m;
  m.type = type;
  m.name = name;
  m.label = "Label:";
  m.value = std::move(value);
  m.minimum = std::move(lo);
  m.maximum = std::move(hi);
  return m;
}

MenuItem choice() {
  MenuItem m = item(MenuItem::Type::Choice, "iShape", 1.0, 1.0, 3.0);
  m.choices = {"Round", " Square", "Star "};
  return m;
}

std::string error(const MenuItem& m, const Variant& v) {
  try {
    checkMenuValue(m, v, "Initial");
  } catch (const MenuError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string textError(const MenuItem& m, const std::string& text) {
  try {
    parseMenuValue(m, text, "Initial");
  } catch (const MenuError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MenuValue, TypeNamesRoundTrip) {
  for (auto type : {MenuItem::Type::Integer, MenuItem::Type::Float, MenuItem::Type::Vector, MenuItem::Type::Boolean,
                    MenuItem::Type::String, MenuItem::Type::Divider, MenuItem::Type::Choice})
    EXPECT_EQ(menuItemType(menuItemTypeName(type)), type);
  EXPECT_THROW(menuItemType("slider"), MenuError);
}

TEST(MenuValue, IntegerTakesWholeNumbersInItsRange) {
  MenuItem m = item(MenuItem::Type::Integer, "iangle", 30.0, -180.0, 180.0);
  EXPECT_EQ(checkMenuValue(m, 45, "Initial"), Variant(45.0));
  EXPECT_EQ(checkMenuValue(m, -180, "Initial"), Variant(-180.0));
  EXPECT_EQ(error(m, 181), "Initial.iangle (\"Label:\"): takes an integer in [-180, 180], got 181");
  EXPECT_EQ(error(m, 2.5), "Initial.iangle (\"Label:\"): takes an integer in [-180, 180], got 2.5");
  EXPECT_EQ(error(m, "ten"), "Initial.iangle (\"Label:\"): takes an integer in [-180, 180], got \"ten\"");
  EXPECT_EQ(parseMenuValue(m, " +12 ", "Initial"), Variant(12.0));
  EXPECT_EQ(textError(m, "12px"), "Initial.iangle (\"Label:\"): takes an integer in [-180, 180], got \"12px\"");
}

TEST(MenuValue, FloatRangeAppliesOnlyWhenMinBelowMax) {
  MenuItem bounded = item(MenuItem::Type::Float, "flength", 1.0, 0.0, 5.0);
  EXPECT_EQ(checkMenuValue(bounded, 2.25, ""), Variant(2.25));
  EXPECT_NE(error(bounded, 5.5).find("takes a number in [0, 5], got 5.5"), std::string::npos);
  EXPECT_NE(error(bounded, std::numeric_limits<double>::infinity()).find("got inf"), std::string::npos);
  MenuItem open = item(MenuItem::Type::Float, "fscale", 1.0, 0.0, 0.0);  // [0, 0]: no range
  EXPECT_EQ(checkMenuValue(open, -1e9, ""), Variant(-1e9));
  EXPECT_EQ(parseMenuValue(open, "1e-3", ""), Variant(0.001));
  MenuItem unlabelled = item(MenuItem::Type::Float, "f", 1.0);
  unlabelled.label = "  ";
  EXPECT_EQ(error(unlabelled, true), "Initial.f: takes a number, got true");
}

TEST(MenuValue, BooleanTakesTrueFalseAndOneZero) {
  MenuItem m = item(MenuItem::Type::Boolean, "iAnimate", false);
  EXPECT_EQ(checkMenuValue(m, true, ""), Variant(true));
  EXPECT_EQ(checkMenuValue(m, 0, ""), Variant(false));
  EXPECT_EQ(checkMenuValue(m, 1, ""), Variant(true));
  EXPECT_NE(error(m, 2).find("takes true or false (or 1 or 0), got 2"), std::string::npos);
  for (const char* yes : {"true", "1", "YES", "on"}) EXPECT_EQ(parseMenuValue(m, yes, ""), Variant(true)) << yes;
  for (const char* no : {"false", "0", "No", "off"}) EXPECT_EQ(parseMenuValue(m, no, ""), Variant(false)) << no;
  EXPECT_NE(textError(m, "maybe").find("got \"maybe\""), std::string::npos);
}

TEST(MenuValue, StringTakesStringsOnly) {
  MenuItem m = item(MenuItem::Type::String, "sName", "a");
  EXPECT_EQ(checkMenuValue(m, "b c", ""), Variant("b c"));
  EXPECT_NE(error(m, 3).find("takes a string, got 3"), std::string::npos);
  EXPECT_EQ(parseMenuValue(m, " 3 ", ""), Variant(" 3 ")) << "text is taken as it is";
}

TEST(MenuValue, ChoiceTakesItsOneBasedNumberOrALabel) {
  MenuItem m = choice();
  EXPECT_EQ(checkMenuValue(m, 3, ""), Variant(3.0));
  EXPECT_EQ(checkMenuValue(m, "Square", ""), Variant(2.0)) << "labels compare without surrounding spaces";
  EXPECT_EQ(parseMenuValue(m, "Star", ""), Variant(3.0));
  EXPECT_EQ(parseMenuValue(m, "1", ""), Variant(1.0));
  EXPECT_EQ(error(m, 0), "Initial.iShape (\"Label:\"): takes one of \"Round\", \"Square\" or \"Star\" (or its number, "
                         "1 to 3), got 0");
  EXPECT_NE(error(m, 4).find("got 4"), std::string::npos);
  EXPECT_NE(textError(m, "Hexagon").find("got \"Hexagon\""), std::string::npos);
}

TEST(MenuValue, VectorTakesThreeOrFourComponentsInRange) {
  MenuItem m = item(MenuItem::Type::Vector, "vcolor", VectorValue{{0, 0, 0, 0}, 3}, 0.0, 1.0);
  EXPECT_EQ(checkMenuValue(m, VectorValue{{0.5, 0.25, 1, 0}, 3}, ""), Variant(VectorValue{{0.5, 0.25, 1, 0}, 3}));
  EXPECT_EQ(checkMenuValue(m, Args{0.1, 0.2, 0.3, 0.4}, ""), Variant(VectorValue{{0.1, 0.2, 0.3, 0.4}, 4}));
  EXPECT_NE(error(m, Args{0.1, 0.2}).find("takes a colour: 3 or 4 components in [0, 1], got a list of 2"),
            std::string::npos);
  EXPECT_NE(error(m, Args{0.1, 1.5, 0.2}).find("got component 2 = 1.5"), std::string::npos);
  EXPECT_NE(error(m, VectorValue{{0.1, 0.2, 0, 0}, 2}).find("got a vector (0.1, 0.2)"), std::string::npos);
  EXPECT_EQ(parseMenuValue(m, "#ff8000", ""), Variant(VectorValue{{1, 128 / 255.0, 0, 0}, 3}));
  EXPECT_EQ(parseMenuValue(m, "#FF800080", ""), Variant(VectorValue{{1, 128 / 255.0, 0, 128 / 255.0}, 4}));
  EXPECT_EQ(parseMenuValue(m, "0.5, 0.25,1", ""), Variant(VectorValue{{0.5, 0.25, 1, 0}, 3}));
  EXPECT_EQ(textError(m, "#ff80"), "Initial.vcolor (\"Label:\"): takes a colour as #rrggbb or r,g,b (components in "
                                   "[0, 1]), got \"#ff80\"");
  EXPECT_NE(textError(m, "red").find("got \"red\""), std::string::npos);
  EXPECT_NE(textError(m, "255,0,0").find("got component 1 = 255"), std::string::npos);
}

TEST(MenuValue, DividerHoldsNoValue) {
  MenuItem m = item(MenuItem::Type::Divider, "sdiv", Variant{});
  EXPECT_NE(error(m, 1).find("is a divider"), std::string::npos);
  EXPECT_NE(textError(m, "1").find("is a divider"), std::string::npos);
}

TEST(MenuValue, FormatReadsBackToTheSameValue) {
  MenuItem f = item(MenuItem::Type::Float, "f", 0.1 + 0.2);
  MenuItem v = item(MenuItem::Type::Vector, "v", VectorValue{{1.0 / 3, 0.5, 0, 0.25}, 4}, 0.0, 1.0);
  MenuItem b = item(MenuItem::Type::Boolean, "b", true);
  MenuItem s = item(MenuItem::Type::String, "s", "x, y");
  MenuItem c = choice();
  c.value = 2.0;
  for (const MenuItem* m : {&f, &v, &b, &s, &c})
    EXPECT_EQ(parseMenuValue(*m, formatMenuValue(*m), ""), m->value) << m->name << " " << formatMenuValue(*m);
  EXPECT_EQ(formatMenuValue(c), "2");
  EXPECT_EQ(formatMenuValue(b), "true");
}

TEST(MenuValue, PresetsCoverTheScriptalsPanelsOnly) {
  MenuPanel initial{"Initial parameters", "Initial", {item(MenuItem::Type::Integer, "iangle", 30.0),
                                                      item(MenuItem::Type::Divider, "sdiv", Variant{})}};
  MenuPanel parameters{"Fill", "modelParameters", {item(MenuItem::Type::Float, "spacing", 2.5)},
                       MenuPanel::Kind::ModelParameters};
  MenuPanel env{"EnvironmentEcho", "EnvironmentEcho", {item(MenuItem::Type::Float, "gain", 1.0)},
                MenuPanel::Kind::Environment};
  auto presets = menuPresets({initial, parameters, env});
  ASSERT_EQ(presets.size(), 2u);
  EXPECT_EQ(presets[0], (std::pair<std::string, std::string>{"Initial.iangle", "30"}));
  EXPECT_EQ(presets[1], (std::pair<std::string, std::string>{"modelParameters.spacing", "2.5"}));
}

}  // namespace
}  // namespace deco
