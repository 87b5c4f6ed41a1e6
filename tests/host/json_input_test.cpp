// JSON from outside (host/json_input.h): the nesting limit and the short quotes of values.
#include "host/json_input.h"

#include <gtest/gtest.h>

namespace deco {
namespace {

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string errorOf(const std::string& text) {
  try {
    parseJsonInput(text);
  } catch (const JsonInputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonInput, NestingUpTo64LevelsIsRead) {
  nlohmann::json v = parseJsonInput(nested(kMaxJsonDepth));
  EXPECT_TRUE(v.is_array());
  EXPECT_EQ(parseJsonInput(R"({"a": [{"b": [1]}]})")["a"][0]["b"][0], 1);
}

TEST(JsonInput, DeeperIsAnErrorAtAnyDepth) {
  EXPECT_EQ(errorOf(nested(kMaxJsonDepth + 1)), "nested deeper than 64 levels");
  std::string objects;
  for (int i = 0; i < 100'000; ++i) objects += "{\"a\": ";
  EXPECT_EQ(errorOf(objects), "nested deeper than 64 levels");  // before the text's end
  EXPECT_EQ(errorOf(std::string(100'000, '[')), "nested deeper than 64 levels");
  EXPECT_EQ(errorOf("{\"a\": " + nested(1'000'000) + "}"), "nested deeper than 64 levels");
}

TEST(JsonInput, TextThatIsNotJsonIsNamedWithItsPosition) {
  std::string e = errorOf("[1,\n 2,,]");
  EXPECT_EQ(e.rfind("not valid JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  // nlohmann throws out_of_range, not parse_error, for a number past double's range.
  e = errorOf("[1e400]");
  EXPECT_EQ(e.rfind("not valid JSON: ", 0), 0u) << e;
  // The parser's message quotes the token it read: a megabyte of it is cut.
  e = errorOf("\"" + std::string(1 << 20, 'x') + "\x01\"");
  EXPECT_LE(e.size(), 16 + 200 + 3) << e.size();
}

TEST(JsonInput, ExcerptsAreCutOnCharacterBoundaries) {
  EXPECT_EQ(excerpt("short"), "short");
  EXPECT_EQ(excerpt(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(excerpt(std::string(81, 'a')), std::string(80, 'a') + "…");
  // "é" is two bytes: a cut between them moves before it.
  EXPECT_EQ(excerpt(std::string(78, 'a') + "é"), std::string(78, 'a') + "é");
  EXPECT_EQ(excerpt(std::string(79, 'a') + "é"), std::string(79, 'a') + "…");
  EXPECT_EQ(excerptJson(nlohmann::json(std::string(100, 'b'))), "\"" + std::string(79, 'b') + "…");
}

}  // namespace
}  // namespace deco
