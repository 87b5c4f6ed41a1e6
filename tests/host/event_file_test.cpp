// The events file (src/host/event_file.h): every field read with its default, the format's
// round trip, and each kind of error naming the event index and the field.
#include "host/event_file.h"

#include <gtest/gtest.h>

namespace deco {
namespace {

using Type = InputEvent::Type;

std::string errorOf(const std::string& json) {
  try {
    parseEvents(json, "e.json");
  } catch (const EventFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EventFile, ReadsEveryTypeWithItsDefaults) {
  EventLog log = parseEvents(R"({"deco-events": 1, "seed": 9, "events": [
    {"type": "pointerdown", "x": 1, "y": 2, "pressure": 0.5, "tiltX": 10, "tiltY": 20, "shift": true, "t": 5},
    {"type": "pointermove", "x": 1.5, "y": 2},
    {"type": "pointerup", "x": 2, "y": 2, "steps": 40},
    {"type": "click", "x": 3, "y": 4},
    {"type": "menu", "owner": "Module", "name": "fLength", "value": 0.5},
    {"type": "menu", "owner": "Module", "name": "vColor", "value": [1, 0, 0]},
    {"type": "undo"}, {"type": "redo"},
    {"type": "key", "key": "a", "ctrl": true},
    {"type": "symbol", "index": 1, "file": "leaf.svg", "color": [0, 0.5, 1]},
    {"type": "symbol", "index": 0, "file": null},
    {"type": "enable", "index": 1, "enabled": false},
    {"type": "step", "steps": 3},
    {"type": "shapes", "file": "shapes.svg"},
    {"type": "symbol", "index": 0, "svg": "<svg/>"}
  ]})", "e.json");
  EXPECT_EQ(log.seed, 9u);
  ASSERT_EQ(log.events.size(), 15u);
  EXPECT_EQ(log.events[13].type, Type::Shapes);
  EXPECT_EQ(log.events[13].file, std::optional<std::string>("shapes.svg"));
  EXPECT_EQ(log.events[14].svg, std::optional<std::string>("<svg/>"));
  EXPECT_FALSE(log.events[14].file.has_value());
  const auto& down = log.events[0];
  EXPECT_EQ(down.type, Type::PointerDown);
  EXPECT_EQ(down.position.x, 1);
  EXPECT_EQ(down.position.y, 2);
  EXPECT_EQ(down.pressure, 0.5);
  EXPECT_EQ(down.tiltX, 10);
  EXPECT_EQ(down.tiltY, 20);
  EXPECT_TRUE(down.shift);
  EXPECT_FALSE(down.ctrl);
  EXPECT_EQ(down.t, 5);
  EXPECT_EQ(down.steps, 1u);  // pointer events: 1 step by default
  EXPECT_EQ(log.events[1].pressure, 1);
  EXPECT_EQ(log.events[2].steps, 40u);
  EXPECT_EQ(log.events[3].type, Type::Click);
  EXPECT_EQ(log.events[3].steps, 0u);  // the others: none
  EXPECT_EQ(log.events[4].owner, "Module");
  EXPECT_EQ(log.events[4].value, Variant(0.5));
  EXPECT_EQ(log.events[5].value, Variant(VectorValue{{1, 0, 0, 0}, 3}));
  EXPECT_EQ(log.events[6].type, Type::Undo);
  EXPECT_EQ(log.events[7].type, Type::Redo);
  EXPECT_EQ(log.events[8].key, "a");
  EXPECT_TRUE(log.events[8].ctrl);
  EXPECT_EQ(log.events[9].index, 1u);
  EXPECT_EQ(log.events[9].file, std::optional<std::string>("leaf.svg"));
  EXPECT_EQ(log.events[9].color, (Color{0, 0.5, 1, 1}));
  EXPECT_FALSE(log.events[10].file.has_value());
  EXPECT_FALSE(log.events[11].enabled);
  EXPECT_EQ(log.events[12].steps, 3u);
}

TEST(EventFile, FormatThenParseGivesTheSameLogAndTheSameBytes) {
  EventLog log = parseEvents(R"({"deco-events": 1, "events": [
    {"type": "pointerdown", "x": 0.1, "y": 1e-7, "pressure": 0.3}, {"type": "pointerup", "x": 2, "y": 3, "steps": 7},
    {"type": "menu", "owner": "o", "name": "sName", "value": "text"}, {"type": "key", "key": "z"},
    {"type": "symbol", "index": 2}, {"type": "enable", "index": 0, "enabled": true}, {"type": "undo", "steps": 2},
    {"type": "shapes", "svg": "<svg xmlns=\"http://www.w3.org/2000/svg\"/>"}
  ]})", "e.json");
  std::string text = formatEvents(log);
  EventLog again = parseEvents(text, "formatted");
  EXPECT_EQ(formatEvents(again), text);
  ASSERT_EQ(again.events.size(), log.events.size());
  EXPECT_EQ(again.seed, 1u);
  EXPECT_EQ(again.events[0].position.y, 1e-7);
  EXPECT_EQ(again.events[1].steps, 7u);
  EXPECT_EQ(again.events[2].value, Variant(std::string("text")));
  EXPECT_EQ(again.events[6].steps, 2u);
  EXPECT_EQ(again.events[7].svg, log.events[7].svg);
}

// The pointer in 3D: an optional "z" (default 0), written back only when it is not 0, so that
// recordings of 2D sessions keep their bytes.
TEST(EventFile, PointerEventsTakeAnOptionalZWrittenOnlyWhenNotZero) {
  EventLog log = parseEvents(R"({"deco-events": 1, "events": [
    {"type": "pointerdown", "x": 1, "y": 2, "z": -1.5}, {"type": "pointermove", "x": 1, "y": 2},
    {"type": "pointerup", "x": 1, "y": 2, "z": 0}]})", "e.json");
  EXPECT_EQ(log.events[0].position, (Vector3{1, 2, -1.5}));
  EXPECT_EQ(log.events[1].position.z, 0);
  EXPECT_EQ(log.events[2].position.z, 0);
  std::string text = formatEvents(log);
  EXPECT_NE(text.find(R"("z":-1.5)"), std::string::npos) << text;
  EXPECT_EQ(text.find(R"("z")"), text.rfind(R"("z")")) << text;  // only the event off the plane
  EXPECT_EQ(parseEvents(text, "formatted").events[0].position.z, -1.5);
  EXPECT_EQ(errorOf(R"({"deco-events": 1, "events": [{"type": "pointermove", "x": 1, "y": 2, "z": "deep"}]})"),
            "e.json: event 0: field \"z\": expected a number, got \"deep\"");
  EXPECT_EQ(errorOf(R"({"deco-events": 1, "events": [{"type": "click", "x": 1, "y": 2, "z": 1}]})"),
            "e.json: event 0: field \"z\": not a field of a click event");
}

TEST(EventFile, ErrorsNameTheEventAndTheField) {
  auto events = [](const std::string& list) { return R"({"deco-events": 1, "events": [)" + list + "]}"; };
  EXPECT_EQ(errorOf(events(R"({"type": "undo"}, {"type": "wiggle"})")),
            "e.json: event 1: field \"type\": unknown event type \"wiggle\"");
  EXPECT_EQ(errorOf(events(R"({"type": "pointerdown", "x": 1, "y": 2, "colour": 3})")),
            "e.json: event 0: field \"colour\": not a field of a pointerdown event");
  EXPECT_EQ(errorOf(events(R"({"type": "click", "x": 1})")), "e.json: event 0: field \"y\": missing");
  EXPECT_EQ(errorOf(events(R"({"type": "pointermove", "x": "1", "y": 2})")),
            "e.json: event 0: field \"x\": expected a number, got \"1\"");
  EXPECT_EQ(errorOf(events(R"({"type": "step", "steps": -1})")),
            "e.json: event 0: field \"steps\": expected a whole number from 0 to 10000 (the most steps an event may "
            "run: deco run --max-steps), got -1");
  EXPECT_EQ(errorOf(events(R"({"type": "menu", "owner": "o", "name": "n", "value": {}})")),
            "e.json: event 0: field \"value\": expected a number, a boolean, a string or a vector [x, y, z], got {}");
  EXPECT_EQ(errorOf(events(R"({"type": "enable", "index": 0})")), "e.json: event 0: field \"enabled\": missing");
  EXPECT_EQ(errorOf(events(R"({"type": "symbol"})")), "e.json: event 0: field \"index\": missing");
  EXPECT_EQ(errorOf(events(R"({"type": "symbol", "index": 0, "color": [1, 2]})")),
            "e.json: event 0: field \"color\": expected [r, g, b], each from 0 to 1, got [1,2]");
  EXPECT_EQ(errorOf(events(R"({"type": "key", "key": ""})")), "e.json: event 0: field \"key\": expected one character, got \"\"");
  EXPECT_EQ(errorOf(events(R"({"type": "key", "key": "ab"})")), "e.json: event 0: field \"key\": expected one character, got \"ab\"");
  EXPECT_EQ(errorOf(events(R"({"type": "shapes"})")), "e.json: event 0: field \"file\": missing (or \"svg\")");
  EXPECT_EQ(errorOf(events(R"({"type": "symbol", "index": 0, "file": "a.svg", "svg": "<svg/>"})")),
            "e.json: event 0: field \"svg\": give either \"file\" or \"svg\", not both");
  EXPECT_EQ(errorOf(events(R"(3)")), "e.json: event 0: expected an object {\"type\": …}, got 3");
  EXPECT_EQ(errorOf(events(R"({"x": 1})")), "e.json: event 0: field \"type\": missing");
}

TEST(EventFile, ErrorsOfTheDocument) {
  EXPECT_EQ(errorOf(R"({"events": []})"), "e.json: field \"deco-events\": expected 1 (the format's version)");
  EXPECT_EQ(errorOf(R"({"deco-events": 2, "events": []})"), "e.json: field \"deco-events\": expected 1 (the format's version)");
  EXPECT_EQ(errorOf(R"({"deco-events": 1})"), "e.json: field \"events\": expected an array of events");
  EXPECT_EQ(errorOf(R"({"deco-events": 1, "events": [], "extra": 1})"), "e.json: unknown field \"extra\"");
  EXPECT_EQ(errorOf(R"({"deco-events": 1, "seed": -3, "events": []})"),
            "e.json: field \"seed\": expected a whole number in [0, 4294967295]");
  EXPECT_EQ(errorOf("[1, 2]"), "e.json: expected an object {\"deco-events\": 1, \"events\": […]}");
  std::string notJson = errorOf("{\"deco-events\": 1,\n \"events\": [,]}");
  EXPECT_EQ(notJson.rfind("e.json: not valid JSON: ", 0), 0u) << notJson;
  EXPECT_NE(notJson.find("line 2"), std::string::npos) << notJson;
}

// Issue 12, items 8 and 9: every number in its range, nesting limited, values quoted short.
TEST(EventFile, NumbersOutOfRangeAreErrorsNamingTheField) {
  auto events = [](const std::string& event) { return R"({"deco-events": 1, "events": [)" + event + "]}"; };
  // 2^53 + 1 steps ran past any --max-steps: the limit is the caller's (deco run passes --max-steps).
  EXPECT_EQ(errorOf(events(R"({"type": "step", "steps": 9007199254740993})")),
            "e.json: event 0: field \"steps\": expected a whole number from 0 to 10000 (the most steps an event may "
            "run: deco run --max-steps), got 9007199254740993");
  EXPECT_EQ(parseEvents(events(R"({"type": "step", "steps": 50})"), "e.json", 50).events[0].steps, 50u);
  EXPECT_THROW(parseEvents(events(R"({"type": "step", "steps": 51})"), "e.json", 50), EventFileError);
  EXPECT_EQ(errorOf(events(R"({"type": "step", "steps": 2.5})")).rfind("e.json: event 0: field \"steps\": expected a whole", 0), 0u);
  EXPECT_EQ(errorOf(events(R"({"type": "pointerdown", "x": 0, "y": 0, "pressure": 1.5})")),
            "e.json: event 0: field \"pressure\": expected a number from 0 to 1, got 1.5");
  EXPECT_EQ(errorOf(events(R"({"type": "pointerdown", "x": 0, "y": 0, "pointerType": "touch"})")),
            "e.json: event 0: field \"pointerType\": expected \"mouse\" or \"pen\", got \"touch\"");
  EXPECT_EQ(errorOf(events(R"({"type": "pointerdown", "x": 0, "y": 0, "tiltX": -91})")),
            "e.json: event 0: field \"tiltX\": expected a number from -90 to 90, got -91");
  EXPECT_EQ(errorOf(events(R"({"type": "pointerup", "x": 0, "y": 0, "tiltY": 90.5})")),
            "e.json: event 0: field \"tiltY\": expected a number from -90 to 90, got 90.5");
  EXPECT_EQ(errorOf(events(R"({"type": "undo", "t": -1})")),
            "e.json: event 0: field \"t\": expected a number from 0 to 1e+15, got -1");
  EXPECT_EQ(errorOf(events(R"({"type": "enable", "index": 1000001, "enabled": true})")),
            "e.json: event 0: field \"index\": expected a whole number from 0 to 1000000, got 1000001");
  EXPECT_EQ(errorOf(events(R"({"type": "symbol", "index": 0, "color": [0, 2, 0]})")),
            "e.json: event 0: field \"color\": expected [r, g, b], each from 0 to 1, got [0,2,0]");
  // A number out of double's range escaped as nlohmann's out_of_range, naming no file.
  std::string overflow = errorOf(events(R"({"type": "click", "x": 1e400, "y": 0})"));
  EXPECT_EQ(overflow.rfind("e.json: not valid JSON: ", 0), 0u) << overflow;
  EXPECT_NE(overflow.find("1e400"), std::string::npos) << overflow;
}

TEST(EventFile, NestingIsLimitedAndValuesAreQuotedShort) {
  // 100 000 deep: the message used to dump the value recursively (SIGSEGV).
  std::string deep = R"({"deco-events": 1, "events": [{"type": "undo", "t": )" + std::string(100'000, '[') +
                     std::string(100'000, ']') + "}]}";
  EXPECT_EQ(errorOf(deep), "e.json: nested deeper than 64 levels");
  std::string long_ = errorOf(R"({"deco-events": 1, "events": [{"type": "undo", "t": ")" + std::string(5000, 'x') + "\"}]}");
  EXPECT_EQ(long_, "e.json: event 0: field \"t\": expected a number from 0 to 1e+15, got \"" + std::string(79, 'x') + "…");
}

TEST(EventFile, KeysAreOneUtf8Character) {
  EXPECT_EQ(singleCharacter("a"), std::optional<uint32_t>('a'));
  EXPECT_EQ(singleCharacter("é"), std::optional<uint32_t>(0xE9));
  EXPECT_EQ(singleCharacter("€"), std::optional<uint32_t>(0x20AC));
  EXPECT_EQ(singleCharacter("😀"), std::optional<uint32_t>(0x1F600));
  EXPECT_FALSE(singleCharacter("ab"));
  EXPECT_FALSE(singleCharacter("\xC3"));  // cut short
  for (uint32_t c : {0x41u, 0xE9u, 0x20ACu, 0x1F600u}) EXPECT_EQ(singleCharacter(utf8(c)), std::optional<uint32_t>(c));
}

TEST(EventFile, AMissingFileIsNamed) {
  try {
    readEventFile("/nonexistent/events.json");
    FAIL() << "no error";
  } catch (const EventFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/events.json: cannot read the events file: No such file or directory");
  }
}

}  // namespace
}  // namespace deco
