// parseClientMessage's refusals (studio/client_message.h): a MessageError is a std::exception
// whose what() is the `error` reply's text, and it names the field and the request.
#include <gtest/gtest.h>

#include "studio/client_message.h"

namespace deco {
namespace {

// What parsing `text` threw, caught the way a host catches everything.
std::string refusal(const std::string& text, std::string* field = nullptr, std::string* request = nullptr) {
  try {
    parseClientMessage(text);
  } catch (const std::exception& e) {
    if (auto* m = dynamic_cast<const MessageError*>(&e)) {
      if (field) *field = m->field;
      if (request) *request = m->request;
    }
    return e.what();
  }
  ADD_FAILURE() << text << ": accepted";
  return "";
}

TEST(ClientMessage, ARefusalIsAStdExceptionNamingTheFieldAndTheRequest) {
  std::string field, request;
  EXPECT_EQ(refusal(R"({"type": "pointer", "phase": "down", "x": "left", "y": 0})", &field, &request),
            "pointer: field \"x\" must be a finite number");
  EXPECT_EQ(field, "x");
  EXPECT_EQ(request, "pointer");
  EXPECT_EQ(refusal(R"({"type": "nope"})", &field, &request), "unknown message type \"nope\"");
  EXPECT_EQ(field, "type");
}

TEST(ClientMessage, TheErrorReplyCarriesWhatTheRefusalSays) {
  try {
    parseClientMessage(R"({"type": "nope"})");
    FAIL() << "accepted";
  } catch (const MessageError& e) {
    EXPECT_EQ(errorReply(e), (nlohmann::json{{"type", "error"}, {"message", "unknown message type \"nope\""},
                                             {"field", "type"}, {"request", "nope"}}));
  }
  // A NUL in what was refused ends what() (a C string), not the reply.
  try {
    parseClientMessage(R"({"type": "a\u0000b"})");
    FAIL() << "accepted";
  } catch (const MessageError& e) {
    EXPECT_STREQ(e.what(), "unknown message type \"a");
    EXPECT_EQ(errorReply(e)["message"], std::string("unknown message type \"a\0b\"", 26));
  }
}

// A pointer says whether it is a mouse (the default) or a pen: the Brush reports a pen's pressure
// on the tools' scale and 0 for a mouse.
TEST(ClientMessage, APointerIsAMouseUnlessItSaysPen) {
  auto pointerOf = [](const std::string& text) { return std::get<msg::Pointer>(parseClientMessage(text)).event; };
  GuiEvent mouse = pointerOf(R"({"type": "pointer", "phase": "down", "x": 1, "y": 2})");
  EXPECT_EQ(mouse.pointer, GuiEvent::Pointer::Mouse);
  GuiEvent pen = pointerOf(R"({"type": "pointer", "phase": "move", "x": 1, "y": 2, "pointerType": "pen", "pressure": 0.4})");
  EXPECT_EQ(pen.pointer, GuiEvent::Pointer::Pen);
  EXPECT_EQ(pen.pressure, 0.4);
  std::string field;
  EXPECT_NE(refusal(R"({"type": "pointer", "phase": "up", "x": 1, "y": 2, "pointerType": "finger"})", &field).find("pointerType"),
            std::string::npos);
  EXPECT_EQ(field, "pointerType");
}

}  // namespace
}  // namespace deco

namespace deco {
namespace {

// The 3D view brushes on a plane in the scene: a pointer may carry z (default 0).
TEST(ClientMessage, APointerTakesAnOptionalZ) {
  auto positionOf = [](const std::string& text) { return std::get<msg::Pointer>(parseClientMessage(text)).event.position; };
  EXPECT_EQ(positionOf(R"({"type": "pointer", "phase": "down", "x": 1, "y": 2})").z, 0);
  Vector3 p = positionOf(R"({"type": "pointer", "phase": "move", "x": 1, "y": 2, "z": -3.5})");
  EXPECT_EQ(p.x, 1);
  EXPECT_EQ(p.y, 2);
  EXPECT_EQ(p.z, -3.5);
  std::string field;
  EXPECT_EQ(refusal(R"({"type": "pointer", "phase": "move", "x": 1, "y": 2, "z": "up"})", &field),
            "pointer: field \"z\" must be a finite number");
  EXPECT_EQ(field, "z");
}

TEST(ClientMessage, ExportTakesTheFormatsOf3DScenes) {
  for (const char* format : {"glb", "obj"})
    EXPECT_EQ(std::get<msg::Export>(parseClientMessage(std::string(R"({"type": "export", "format": ")") + format + "\"}")).format,
              format);
  std::string field;
  refusal(R"({"type": "export", "format": "stl"})", &field);
  EXPECT_EQ(field, "format");
}

}  // namespace
}  // namespace deco
