// The studio server against real sockets (docs/studio-protocol.md): the server runs in this
// process on a free port; a Beast client speaks HTTP and WebSocket to it. Also `deco studio
// --port 0` as a process.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/base64.h"
#include "studio/http_server.h"
#include "studio/client_message.h"
#include "studio/scene_diff.h"
#include "studio/studio_fill.h"
#include "studio/studio_session.h"
#include "studio_client.h"
#include "studio_scriptals.h"
#include "studio_test_server.h"
#include "../support/ffprobe.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::kGrow;
using test::readFile;
using test::kLoop;
using test::WsClient;
namespace beast = boost::beast;

uint32_t u32At(const std::string& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

class StudioServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::makeTestFolder();
    fs::create_directories(root_ / "sub");
    write("grow.js", kGrow);
    write("loop.js", kLoop);
    write("sub/shape.svg", "<svg xmlns='http://www.w3.org/2000/svg'><rect width='1' height='1'/></svg>");
    outside_ = root_.string() + "-outside.txt";
    std::ofstream(outside_) << "secret";
    fs::create_symlink(outside_, root_ / "out-link.txt");
    fs::create_symlink(root_ / "grow.js", root_ / "in-link.js");

    studio_.emplace(std::vector<fs::path>{fs::path(DECO_SOURCE_DIR) / "scriptals", root_},
                    [](StudioServerOptions& o) { o.stepTimeLimitSeconds = 0.5; });
  }
  void TearDown() override {
    studio_.reset();
    fs::remove_all(root_);
    fs::remove(outside_);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(root_ / name) << text; }
  uint16_t port() const { return studio_->port(); }
  const std::string& token() const { return studio_->token(); }
  // An HTTP request with this server's token.
  test::HttpAnswer request(const std::string& target, beast::http::verb verb = beast::http::verb::get) const {
    return test::httpRequest(port(), target, {.verb = verb, .token = token()});
  }
  // Opens `path` of root 1 and reads up to its first `state`; returns the `opened` message.
  json open(WsClient& ws, const std::string& path) {
    ws.send({{"type", "open"}, {"root", 1}, {"path", path}});
    auto opened = ws.until("opened");
    EXPECT_TRUE(opened) << "no opened for " << path;
    return opened ? *opened : json();
  }

  fs::path root_;
  std::string outside_;
  std::optional<test::TestStudio> studio_;
};

TEST_F(StudioServerTest, ServesTheLibraryAndItsFiles) {
  auto library = request("/api/library");
  EXPECT_EQ(library.status, 200);
  EXPECT_EQ(library.contentType, "application/json");
  json j = json::parse(library.body);
  ASSERT_EQ(j["roots"].size(), 2u);
  bool tree = false, grow = false;
  for (auto& s : j["scriptals"]) {
    tree |= s["root"] == 0 && s["path"] == "paper/tree.js";
    if (s["root"] == 1 && s["path"] == "grow.js") {
      grow = true;
      EXPECT_EQ(s["title"], "One line more every step, up to 300");  // the first sentence, without "grow.js — "
      EXPECT_EQ(s["group"], j["roots"][1]["name"]);
    }
  }
  EXPECT_TRUE(tree);
  EXPECT_TRUE(grow);
  auto file = request("/files/1/grow.js");
  EXPECT_EQ(file.status, 200);
  EXPECT_EQ(file.body, kGrow);
  EXPECT_EQ(file.contentType, "text/javascript; charset=utf-8");
  EXPECT_EQ(request("/files/1/sub/shape.svg").contentType, "image/svg+xml");
  EXPECT_EQ(request("/files/1/in-link.js").status, 200) << "a link inside the root is served";
}

// The start page's pictures: the scriptal run headless into a small PNG, under the access rules
// of /files; one that cannot be drawn (an endless produce, killed) is a 204 with the reason.
TEST_F(StudioServerTest, ServesThumbnailsOfTheLibrary) {
  auto png = request("/api/thumbnail?root=1&path=grow.js");
  ASSERT_EQ(png.status, 200) << png.body;
  EXPECT_EQ(png.contentType, "image/png");
  ASSERT_GT(png.body.size(), 24u);
  EXPECT_EQ(png.body.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) { return uint32_t(uint8_t(png.body[at])) << 24 | uint32_t(uint8_t(png.body[at + 1])) << 16 |
                                      uint32_t(uint8_t(png.body[at + 2])) << 8 | uint8_t(png.body[at + 3]); };
  EXPECT_EQ(be32(16), 240u);
  EXPECT_EQ(be32(20), 180u);
  EXPECT_EQ(request("/api/thumbnail?root=1&path=grow.js").body, png.body) << "from the cache";
  EXPECT_EQ(test::httpRequest(port(), "/api/thumbnail?root=1&path=grow.js", {}).status, 403) << "needs the token";
  EXPECT_EQ(request("/api/thumbnail?root=1&path=..%2Fgrow.js").status, 403);
  EXPECT_EQ(request("/api/thumbnail?root=1&path=missing.js").status, 404);
  EXPECT_EQ(request("/api/thumbnail?root=1&path=sub%2Fshape.svg").status, 404) << "scriptals only";
  EXPECT_EQ(request("/api/thumbnail?root=1").status, 404);
  EXPECT_EQ(request("/api/thumbnail?root=1&path=loop.js").status, 204);
}

// A pattern scriptal (a patterns/ folder, run by `deco fill`) has a thumbnail too: the fill of a
// thumbnail-sized area with the pattern its leading comment's `deco fill` line names — the
// same bytes as that `deco fill` — or the first PNG beside it.
TEST_F(StudioServerTest, ServesThumbnailsOfPatternScriptals) {
  auto bricks = request("/api/thumbnail?root=0&path=patterns%2Fbrick-fill.js");
  ASSERT_EQ(bricks.status, 200) << bricks.body;
  EXPECT_EQ(bricks.contentType, "image/png");
  fs::path expected = root_ / "bricks.png";
  std::string fill = std::string("'") + DECO_BINARY + "' fill '" + DECO_SOURCE_DIR + "/scriptals/patterns/brick-fill.js' --pattern '" +
                     DECO_SOURCE_DIR + "/scriptals/patterns/brick.png' --size 240x180 -q -o '" + expected.string() + "'";
  ASSERT_EQ(std::system(fill.c_str()), 0);
  EXPECT_EQ(bricks.body, readFile(expected)) << "as deco fill draws it";
  fs::create_directories(root_ / "patterns");
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "scriptals/patterns/tile.png", root_ / "patterns/tile.png");
  write("patterns/one.js", "// one.js — one copy of the pattern in the middle.\n"
                           "var size = RenderAPI.getParameter(kpsSize)\n"
                           "RenderAPI.translate(size.x / 2, size.y / 2)\n"
                           "RenderAPI.getParameter(kpsPattern).render(RenderAPI)\n");
  auto one = request("/api/thumbnail?root=1&path=patterns%2Fone.js");
  ASSERT_EQ(one.status, 200) << one.body;
  EXPECT_EQ(one.body.substr(1, 3), "PNG");
}

TEST_F(StudioServerTest, RefusesPathTraversal) {
  for (const char* target : {"/files/1/../grow.js", "/files/1/sub/../grow.js", "/files/1/%2e%2e/grow.js",
                             "/files/1/%2E%2E%2Fgrow.js", "/files/1/sub/%2e%2e/%2e%2e/etc/passwd",
                             "/files/1//etc/passwd", "/files/1/%2fetc%2fpasswd", "/files/1/grow.js%00.svg",
                             "/files/1/sub%5c..%5cgrow.js", "/files/1/out-link.txt", "/files/1/./grow.js",
                             "/files/1/%zz"}) {
    auto a = request(target);
    EXPECT_EQ(a.status, 403) << target;
    EXPECT_EQ(a.body.find("secret"), std::string::npos) << target;
  }
}

TEST_F(StudioServerTest, AnswersUnknownPathsAndMethods) {
  EXPECT_EQ(request("/files/1/missing.js").status, 404);
  EXPECT_EQ(request("/files/1/sub").status, 404);
  EXPECT_EQ(request("/files/7/grow.js").status, 404);
  EXPECT_EQ(request("/nothing").status, 404);
  EXPECT_EQ(request("/static/nothing.js").status, 404);
  EXPECT_EQ(request("/ws").status, 426);
  EXPECT_EQ(request("/api/library", beast::http::verb::post).status, 405);
  EXPECT_EQ(request("/", beast::http::verb::delete_).status, 405);
}

TEST_F(StudioServerTest, RefusesWebSocketsFromOtherOrigins) {
  EXPECT_THROW(WsClient(port(), token(), "http://evil.example"), boost::system::system_error);
  WsClient same(port(), token(), "http://127.0.0.1:" + std::to_string(port()));
  EXPECT_TRUE(same.until("hello"));
}

TEST_F(StudioServerTest, OpensAScriptalAndSendsAFullScene) {
  WsClient ws(port(), token());
  auto hello = ws.until("hello");
  ASSERT_TRUE(hello);
  EXPECT_EQ((*hello)["version"], 1);
  json opened = open(ws, "grow.js");
  EXPECT_EQ(opened["path"], "grow.js");
  EXPECT_EQ(opened["root"], 1);
  EXPECT_EQ(opened["sceneBBox"], json::array({0, 0, 300, 1}));
  EXPECT_TRUE(ws.until("menus"));
  auto update = ws.update();
  ASSERT_TRUE(update);
  EXPECT_EQ(u32At(*update, 0), kSceneUpdateMagic);
  EXPECT_EQ(u32At(*update, 8), kSceneUpdateFull);
  EXPECT_EQ(u32At(*update, 12), 1u) << "one module drawn before the first step";
}

TEST_F(StudioServerTest, AStrokeSendsOnlyTheNewModules) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ASSERT_TRUE(ws.update());  // the full scene
  ws.send({{"type", "pointer"}, {"phase", "down"}, {"x", 1}, {"y", 0.5}});
  // While the stroke lasts the model steps (~60 Hz), each frame adding one module.
  for (int i = 0; i < 3; ++i) {
    auto update = ws.update();
    ASSERT_TRUE(update);
    EXPECT_EQ(u32At(*update, 8), 0u) << "not a full update";
    EXPECT_EQ(u32At(*update, 12), 1u) << "one module changed";
    EXPECT_EQ(u32At(*update, 16), 0u) << "none removed";
    EXPECT_EQ(u32At(*update, 20), 0u) << "order unchanged";
  }
  ws.send({{"type", "pointer"}, {"phase", "up"}, {"x", 2}, {"y", 0.5}});
  auto state = ws.until("state");
  ASSERT_TRUE(state);
  // After the stroke ends nothing more is sent: the model is not running.
  EXPECT_FALSE((*state)["running"]);
  while (auto m = ws.next(0.4)) EXPECT_FALSE(m->binary) << "an update after the stroke ended";
  ws.send({{"type", "step"}});
  auto update = ws.update();
  ASSERT_TRUE(update);
  EXPECT_EQ(u32At(*update, 12), 1u);
}

TEST_F(StudioServerTest, MalformedMessagesGetErrorsAndTheSessionGoesOn) {
  WsClient ws(port(), token());
  ASSERT_TRUE(ws.until("hello"));
  struct Case {
    std::string text;
    std::optional<std::string> field;
  };
  std::vector<Case> cases = {
      {"not json", std::nullopt},
      {"[1, 2]", std::nullopt},
      {R"({"kind": "open"})", "type"},
      {R"({"type": 7})", "type"},
      {R"({"type": "fly"})", "type"},
      {R"({"type": "pointer", "phase": "down", "y": 1})", "x"},
      {R"({"type": "pointer", "phase": "sideways", "x": 1, "y": 1})", "phase"},
      {R"({"type": "pointer", "phase": "down", "x": "1", "y": 1})", "x"},
      {R"({"type": "pointer", "phase": "down", "x": 1, "y": 1, "pressure": 3})", "pressure"},
      {R"({"type": "open", "root": -1, "path": "grow.js"})", "root"},
      {R"({"type": "open", "root": 1, "path": "../grow.js"})", "path"},
      {R"({"type": "open", "root": 1, "path": "missing.js"})", "path"},
      {R"({"type": "open", "root": 9, "path": "grow.js"})", "root"},
      {R"({"type": "export", "format": "bmp"})", "format"},
      {R"({"type": "menu", "owner": "M", "name": "x", "value": {}})", "value"},
  };
  for (const auto& c : cases) {
    ws.sendText(c.text);
    auto error = ws.until("error");
    ASSERT_TRUE(error) << c.text;
    EXPECT_FALSE((*error)["message"].get<std::string>().empty());
    if (c.field) EXPECT_EQ((*error)["field"], *c.field) << c.text;
    else EXPECT_FALSE(error->contains("field")) << c.text;
  }
  ws.sendBinary("\x01\x02");
  EXPECT_TRUE(ws.until("error"));
  ws.sendText(std::string(kMaxClientMessageBytes + 10, ' '));
  auto big = ws.until("error");
  ASSERT_TRUE(big);
  EXPECT_NE((*big)["message"].get<std::string>().find("over the limit"), std::string::npos);
  // Still the same session, still answering.
  open(ws, "grow.js");
}

// Issue 12, item 9: within the 1 MiB cap a message can nest 500 000 levels deep.
TEST_F(StudioServerTest, DeeplyNestedMessagesGetAnErrorAndTheSessionGoesOn) {
  WsClient ws(port(), token());
  ASSERT_TRUE(ws.until("hello"));
  open(ws, "grow.js");
  const size_t depth = 100'000;
  for (std::string text : {std::string(depth, '[') + std::string(depth, ']'),
                           R"({"type": "menu", "owner": "M", "name": "x", "value": )" + std::string(depth, '[') +
                               std::string(depth, ']') + "}",
                           std::string(kMaxClientMessageBytes - 1, '[')}) {
    ws.sendText(text);
    auto error = ws.until("error");
    ASSERT_TRUE(error) << text.substr(0, 60);
    EXPECT_EQ((*error)["message"], "message: nested deeper than 64 levels");
    EXPECT_FALSE(error->contains("field"));
  }
  // Still the same session: a step runs on the open model.
  ws.send({{"type", "step"}});
  std::optional<json> state;
  while ((state = ws.until("state")) && (*state)["step"] == 0) {
  }
  ASSERT_TRUE(state);
  EXPECT_EQ((*state)["step"], 1);
}

TEST_F(StudioServerTest, ScriptErrorsAreLoggedWithTheirPositionAndTheSceneStays) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ASSERT_TRUE(ws.update());
  ws.send({{"type", "open"}, {"name", "broken.js"}, {"source", "var a = 1\nvar b = (\n"}});
  auto log = ws.until("log");
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_EQ((*log)["line"], 3);
  EXPECT_TRUE(log->contains("col"));
  EXPECT_NE((*log)["file"].get<std::string>().find("broken.js"), std::string::npos);
  // The model is still grow.js: a step adds its next module.
  ws.send({{"type", "step"}});
  auto update = ws.update();
  ASSERT_TRUE(update);
  EXPECT_EQ(u32At(*update, 12), 1u);
}

TEST_F(StudioServerTest, AScriptErrorsStackIsSentAsFieldsAndATextLikeAPositionIsNone) {
  WsClient ws(port(), token());
  ws.send({{"type", "open"}, {"name", "boom.js"},
           {"source", "function boom() {\n  throw new Error(\"boom\");\n}\nEngine.message(\"x.js:3:4: only text\");\nboom();\n"}});
  auto said = ws.until("log");
  ASSERT_TRUE(said);
  EXPECT_EQ((*said)["text"], "x.js:3:4: only text");
  EXPECT_FALSE(said->contains("file")) << said->dump();
  EXPECT_FALSE(said->contains("line")) << said->dump();
  auto log = ws.until("log");
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  std::string file = (*log)["file"];
  EXPECT_TRUE(file.ends_with("boom.js")) << file;
  EXPECT_EQ((*log)["line"], 2);
  ASSERT_TRUE((*log)["col"].is_number_integer()) << log->dump();
  // The text shows the same place first.
  std::string place = file + ":2:" + std::to_string((*log)["col"].get<int>()) + ": Error: boom";
  EXPECT_EQ((*log)["text"].get<std::string>().rfind(place, 0), 0u) << log->dump();
  ASSERT_EQ((*log)["stack"].size(), 2u) << log->dump();
  EXPECT_EQ((*log)["stack"][0], (json{{"function", "boom"}, {"file", file}, {"line", 2}, {"col", (*log)["col"]}}));
  EXPECT_EQ((*log)["stack"][1]["function"], "");
  EXPECT_EQ((*log)["stack"][1]["file"], file);
  EXPECT_EQ((*log)["stack"][1]["line"], 5);
}

TEST_F(StudioServerTest, ARunawayStepIsStopped) {
  WsClient ws(port(), token());
  open(ws, "loop.js");
  ws.send({{"type", "step"}});
  auto log = ws.until("log", 10);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_NE((*log)["text"].get<std::string>().find("runaway"), std::string::npos);
  EXPECT_EQ((*log)["line"], 3);
  EXPECT_FALSE(log->contains("col")) << "a runaway's position has only a line";
  ASSERT_FALSE((*log)["stack"].empty());
  EXPECT_EQ((*log)["stack"][0]["line"], 3);
  ws.send({{"type", "export"}, {"format", "svg"}});
  EXPECT_TRUE(ws.until("file")) << "the session goes on";
}

TEST_F(StudioServerTest, ExportSendsTheFile) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  for (const char* format : {"svg", "png", "pdf"}) {
    ws.send({{"type", "export"}, {"format", format}});
    auto file = ws.until("file");
    ASSERT_TRUE(file) << format;
    EXPECT_EQ((*file)["format"], format);
    EXPECT_EQ((*file)["name"], std::string("grow.") + format);
    std::string b64 = (*file)["base64"];
    EXPECT_GT(b64.size(), 100u);
    // The first bytes: "<?xm", "\x89PNG", "%PDF".
    std::string head = format == std::string("svg") ? "PD94bW" : format == std::string("png") ? "iVBORw" : "JVBERi";
    EXPECT_EQ(b64.substr(0, 6), head) << format;
  }
}

// Export ▸ WebM / GIF (host/animation.h): a frame per step the session ran, its recording
// replayed from the start, as ffprobe reads the file.
TEST_F(StudioServerTest, ExportSendsAnAnimationOfTheSessionsSteps) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  for (int i = 0; i < 4; ++i) ws.send({{"type", "step"}});
  std::optional<json> state;
  while ((state = ws.until("state")) && (*state)["step"] < 4) {
  }
  ASSERT_TRUE(state);
  int steps = (*state)["step"];
  fs::path folder = root_ / "exported";
  fs::create_directories(folder);
  for (auto [format, codec] : {std::pair{"webm", "vp9"}, {"gif", "gif"}}) {
    ws.send({{"type", "export"}, {"format", format}});
    auto file = ws.until("file", 60);
    std::string said;
    for (const json& m : ws.seen)
      if (m["type"] == "log" || m["type"] == "error") said += m.dump() + "\n";
    ASSERT_TRUE(file) << format << "\n" << said;
    EXPECT_EQ((*file)["name"], std::string("grow.") + format);
    EXPECT_EQ((*file)["mime"], format == std::string("gif") ? "image/gif" : "video/webm");
    fs::path saved = folder / (std::string("grow.") + format);
    std::ofstream(saved, std::ios::binary) << base64Decode((*file)["base64"].get<std::string>());
    test::VideoProbe probe = test::probeVideo(saved);
    EXPECT_EQ(probe.codec, codec) << format;
    EXPECT_EQ(probe.frames, steps) << format;
    EXPECT_GT(probe.width, 0) << format;
  }
}

TEST_F(StudioServerTest, TwoSessionsAreIndependent) {
  WsClient a(port(), token()), b(port(), token());
  auto ha = a.until("hello"), hb = b.until("hello");
  ASSERT_TRUE(ha && hb);
  EXPECT_NE((*ha)["session"], (*hb)["session"]);
  open(a, "grow.js");
  open(b, "grow.js");
  ASSERT_TRUE(a.update());
  ASSERT_TRUE(b.update());
  a.send({{"type", "play"}});
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(a.update());
  // b's model did not move.
  while (auto m = b.next(0.3)) EXPECT_FALSE(m->binary) << "b received a scene update";
  b.send({{"type", "step"}});
  auto update = b.update();
  ASSERT_TRUE(update);
  EXPECT_EQ(u32At(*update, 12), 1u) << "b's first step adds its module 2 only";
}

TEST_F(StudioServerTest, EditingTheOpenFileReloadsIt) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ASSERT_TRUE(ws.update());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  write("grow.js", std::string(kGrow) + "Engine.setSceneBBox(0, 10, 0, 1)\n");
  auto opened = ws.until("opened", 5);
  ASSERT_TRUE(opened);
  EXPECT_EQ((*opened)["sceneBBox"], json::array({0, 0, 10, 1}));
  auto update = ws.update();
  ASSERT_TRUE(update);
  EXPECT_EQ(u32At(*update, 8), kSceneUpdateFull);
  auto reloaded = ws.until("log", 5);
  ASSERT_TRUE(reloaded);
  EXPECT_EQ((*reloaded)["level"], "message");
  EXPECT_EQ((*reloaded)["text"], "reloaded grow.js");
  // A broken edit: a log with the position, no reload.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  write("grow.js", "var x = (\n");
  auto log = ws.until("log", 5);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_TRUE(log->contains("line"));
}

// A model that was playing goes on playing after a live reload, and says so.
TEST_F(StudioServerTest, AReloadKeepsAPlayingModelPlaying) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ws.send({{"type", "play"}});
  std::optional<json> state;
  while ((state = ws.until("state", 5)) && (*state)["step"] < 3) {
  }
  ASSERT_TRUE(state);
  write("grow.js", std::string(kGrow) + "Engine.setSceneBBox(0, 10, 0, 1)\n");
  auto reloaded = ws.until("log", 5);
  ASSERT_TRUE(reloaded);
  EXPECT_EQ((*reloaded)["text"], "reloaded grow.js (playing)");
  while ((state = ws.until("state", 5)) && (*state)["step"] < 3) {
    EXPECT_TRUE((*state)["running"]) << state->dump();
  }
  ASSERT_TRUE(state) << "the reloaded model grows on";
  EXPECT_TRUE((*state)["running"]);
}

// While the model runs, `state` follows its steps (the page's status line), at most 10 a second.
TEST_F(StudioServerTest, StateIsSentWhileTheModelPlays) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ws.send({{"type", "play"}});
  auto start = std::chrono::steady_clock::now();
  std::vector<int> steps;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(1500))
    if (auto state = ws.until("state", 2)) steps.push_back((*state)["step"].get<int>());
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_GE(steps.size(), 4u) << "states during 1.5 s of play";
  EXPECT_LE(steps.size(), static_cast<size_t>(seconds * 10) + 3) << "throttled to about 10 a second";
  EXPECT_TRUE(std::is_sorted(steps.begin(), steps.end()));
  EXPECT_GT(steps.back(), steps.front());
}

TEST_F(StudioServerTest, UndoRedoAndTheRecording) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  ASSERT_TRUE(ws.update());  // the full scene
  ws.send({{"type", "pointer"}, {"phase", "down"}, {"x", 1}, {"y", 0.5}, {"t", 0}});
  ASSERT_TRUE(ws.update());  // a step of the stroke
  ws.send({{"type", "pointer"}, {"phase", "up"}, {"x", 2}, {"y", 0.5}, {"t", 40}});
  json state;
  while (auto s = ws.until("state", 1)) state = *s;
  EXPECT_EQ(state["canUndo"], true);
  EXPECT_EQ(state["canRedo"], false);
  size_t modules = state["modules"];
  ws.send({{"type", "undo"}});
  while (auto s = ws.until("state", 1)) state = *s;
  EXPECT_EQ(state["canRedo"], true);
  EXPECT_LT(state["modules"].get<size_t>(), modules);
  ws.send({{"type", "redo"}});
  while (auto s = ws.until("state", 1)) state = *s;
  EXPECT_EQ(state["modules"], modules);
  ws.send({{"type", "recording"}});
  auto recording = ws.until("recording");
  ASSERT_TRUE(recording);
  const json& events = (*recording)["events"]["events"];
  ASSERT_GE(events.size(), 4u);
  EXPECT_EQ(events[0]["type"], "pointerdown");
  EXPECT_EQ(events[1]["type"], "pointerup");
  EXPECT_EQ(events[2]["type"], "undo");
  EXPECT_EQ(events[3]["type"], "redo");
}

TEST_F(StudioServerTest, MenusArriveAndAChangeIsAnUndoPoint) {
  WsClient ws(port(), token());
  ws.send({{"type", "open"}, {"root", 0}, {"path", "api/menus.js"}});
  ASSERT_TRUE(ws.until("opened"));
  auto menus = ws.until("menus");
  ASSERT_TRUE(menus);
  ASSERT_GE((*menus)["panels"].size(), 2u);
  json first = (*menus)["panels"][0];
  EXPECT_EQ(first["owner"], "Initial");
  EXPECT_EQ(first["kind"], "scriptal");
  json angle;
  for (auto& item : first["items"])
    if (item["name"] == "iangle") angle = item;
  EXPECT_EQ(angle["type"], "integer");
  EXPECT_EQ(angle["value"], 25);
  EXPECT_EQ(angle["min"], -180);
  EXPECT_EQ(angle["max"], 180);
  EXPECT_EQ(angle["unit"], "°");
  ws.send({{"type", "menu"}, {"owner", "Initial"}, {"name", "iangle"}, {"value", 40}});
  auto changed = ws.until("menus");
  ASSERT_TRUE(changed);
  for (auto& item : (*changed)["panels"][0]["items"]) {
    if (item["name"] == "iangle") EXPECT_EQ(item["value"], 40);
  }
  json state;
  while (auto s = ws.until("state", 2)) state = *s;
  EXPECT_EQ(state["canUndo"], true);
  ws.send({{"type", "menu"}, {"owner", "Initial"}, {"name", "iangle"}, {"value", "wide"}});
  auto error = ws.until("error");
  ASSERT_TRUE(error);
  EXPECT_EQ((*error)["field"], "value");
  ws.send({{"type", "menu"}, {"owner", "Nobody"}, {"name", "iangle"}, {"value", 1}});
  EXPECT_TRUE(ws.until("error"));
}

TEST_F(StudioServerTest, AReloadKeepsTheMenuValues) {
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "scriptals" / "api" / "menus.js", root_ / "menus.js");
  WsClient ws(port(), token());
  open(ws, "menus.js");
  ASSERT_TRUE(ws.until("menus"));
  ws.send({{"type", "menu"}, {"owner", "Initial"}, {"name", "iangle"}, {"value", 40}});
  ASSERT_TRUE(ws.until("menus"));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::ofstream(root_ / "menus.js", std::ios::app) << "\n// edited\n";
  ASSERT_TRUE(ws.until("opened", 5));
  auto menus = ws.until("menus");
  ASSERT_TRUE(menus);
  bool found = false;
  for (auto& item : (*menus)["panels"][0]["items"])
    if (item["name"] == "iangle") {
      found = true;
      EXPECT_EQ(item["value"], 40);
    }
  EXPECT_TRUE(found);
}

// What `deco fill` writes for the same scriptal, pattern, size, values and seed.
std::string decoFill(const std::string& scriptal, const std::string& pattern, const std::string& size,
                     const std::vector<std::string>& sets, const fs::path& output) {
  std::string command = std::string(DECO_BINARY) + " fill -q " + scriptal + " --pattern " + pattern + " --size " + size +
                        " --seed 3 -o " + output.string();
  for (const std::string& set : sets) command += " --set " + set;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return readFile(output);
}

// The studio's pattern-fill mode: the PNG is the one deco fill writes; a menu change (the values)
// runs it again; the panels come with it; bad requests are error replies naming the field.
TEST_F(StudioServerTest, PatternFillIsDecoFillAndAMenuChangeRerunsIt) {
  WsClient ws(port(), token());
  const fs::path scriptals = fs::path(DECO_SOURCE_DIR) / "scriptals";
  json request = {{"type", "fill"}, {"root", 0}, {"path", "patterns/brick-fill.js"}, {"pattern", "patterns/brick.png"},
                  {"width", 160}, {"height", 100}, {"seed", 3}};
  ws.send(request);
  auto fill = ws.until("fill", 30);
  ASSERT_TRUE(fill);
  EXPECT_EQ((*fill)["width"], 160);
  EXPECT_EQ((*fill)["height"], 100);
  EXPECT_EQ((*fill)["path"], "patterns/brick-fill.js");
  std::string png = base64Decode((*fill)["png"].get<std::string>());
  std::string expected = decoFill((scriptals / "patterns/brick-fill.js").string(), (scriptals / "patterns/brick.png").string(),
                                  "160x100", {}, root_ / "expected.png");
  EXPECT_EQ(png, expected) << "the fill's PNG is deco fill's, byte for byte";
  json offset;
  for (auto& panel : (*fill)["panels"])
    for (auto& item : panel["items"])
      if (item["name"] == "offset") offset = item, offset["owner"] = panel["owner"];
  ASSERT_FALSE(offset.is_null()) << (*fill)["panels"].dump();
  EXPECT_EQ(offset["owner"], "modelParameters");
  EXPECT_EQ(offset["value"], 50);

  // A menu change: the same request with the value, a different picture — deco fill's with --set.
  request["values"] = json::array({{{"owner", "modelParameters"}, {"name", "offset"}, {"value", 20}}});
  ws.send(request);
  auto changed = ws.until("fill", 30);
  ASSERT_TRUE(changed);
  std::string moved = base64Decode((*changed)["png"].get<std::string>());
  EXPECT_NE(moved, png);
  EXPECT_EQ(moved, decoFill((scriptals / "patterns/brick-fill.js").string(), (scriptals / "patterns/brick.png").string(),
                            "160x100", {"modelParameters.offset=20"}, root_ / "moved.png"));
  for (auto& item : (*changed)["panels"][0]["items"]) {
    if (item["name"] == "offset") {
      EXPECT_EQ(item["value"], 20);
    }
  }

  // A dropped PNG (a data URL) fills as the library file does.
  json dropped = request;
  dropped["pattern"] = "data:image/png;base64," + base64(readFile(scriptals / "patterns/brick.png"));
  ws.send(dropped);
  auto fromDrop = ws.until("fill", 30);
  ASSERT_TRUE(fromDrop);
  EXPECT_EQ(base64Decode((*fromDrop)["png"].get<std::string>()), moved);

  struct Case {
    json change;
    std::string field;
  };
  for (const Case& c : std::vector<Case>{
           {{{"pattern", "patterns/nothing.png"}}, "pattern"},
           {{{"pattern", "../patterns/brick.png"}}, "pattern"},
           {{{"pattern", "patterns/brick-fill.js"}}, "pattern"},  // not an image
           {{{"pattern", "data:image/png;base64,@@@@"}}, "pattern"},
           {{{"path", "patterns/none.js"}}, "path"},
           {{{"root", 7}}, "root"},
           {{{"width", 0}}, "width"},
           {{{"height", 9000}}, "height"},
           {{{"values", 3}}, "values"},
       }) {
    json bad = request;
    bad.update(c.change);
    ws.send(bad);
    auto error = ws.until("error", 30);
    ASSERT_TRUE(error) << c.change.dump();
    EXPECT_EQ((*error)["field"], c.field) << c.change.dump() << ": " << (*error)["message"];
    EXPECT_EQ((*error)["request"], "fill");
  }
  // A value its item does not take is refused where the menu takes it (a log error naming the
  // item, at the scriptal's position); a name no variable has, when the run ends (a log error).
  json far = request;
  far["values"] = json::array({{{"owner", "modelParameters"}, {"name", "offset"}, {"value", "far"}}});
  ws.send(far);
  auto log = ws.until("log", 30);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_NE((*log)["text"].get<std::string>().find("modelParameters.offset"), std::string::npos) << (*log)["text"];
  EXPECT_TRUE(log->contains("line"));
  EXPECT_NE((*log)["file"].get<std::string>().find("brick-fill.js"), std::string::npos);
  json unknown = request;
  unknown["values"] = json::array({{{"owner", "modelParameters"}, {"name", "nothing"}, {"value", 1}}});
  ws.send(unknown);
  log = ws.until("log", 30);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_NE((*log)["text"].get<std::string>().find("modelParameters.nothing"), std::string::npos) << (*log)["text"];
  for (const json& m : ws.seen) EXPECT_NE(m["type"], "fill") << "no fill for a failed request";
}

// A model that draws an Image: the picture goes out once as an `image` message before the update
// whose op 8 names it (the session's scene holds the runtime's image library).
TEST_F(StudioServerTest, AnImageTheModelDrawsIsSentOnce) {
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "scriptals/patterns/tile.png", root_ / "tile.png");
  write("picture.js", "// picture\nvar tile = new Image(\"tile.png\")\nfunction P() {}\n"
                      "P.prototype.render = function (api) { tile.render(api) }\nEngine.addModule(new P())\n");
  WsClient ws(port(), token());
  open(ws, "picture.js");
  auto image = ws.until("image");
  ASSERT_TRUE(image);
  EXPECT_EQ((*image)["width"], 32);
  EXPECT_EQ((*image)["height"], 32);
  EXPECT_EQ(base64Decode((*image)["png"].get<std::string>()).substr(1, 3), "PNG");
  auto update = ws.update();
  ASSERT_TRUE(update);
  bool hasImageOp = false;
  for (size_t at = 44; at + 4 <= update->size(); at += 4) {
    float f;
    std::memcpy(&f, update->data() + at, 4);
    hasImageOp |= f == 8.0f;
  }
  EXPECT_TRUE(hasImageOp);
  ws.send({{"type", "step"}});
  ws.send({{"type", "export"}, {"format", "svg"}});
  ASSERT_TRUE(ws.until("file")) << "the session goes on";
  for (const json& m : ws.seen) EXPECT_NE(m["type"], "image") << "the picture is sent once";
}

// A Flash-style menu (Engine.makeMenu) in the fill mode: its panel, and a change given back as
// owner.name is what deco fill --set does with it.
TEST_F(StudioServerTest, PatternFillWithAMakeMenuPanel) {
  WsClient ws(port(), token());
  const fs::path scriptals = fs::path(DECO_SOURCE_DIR) / "scriptals";
  json request = {{"type", "fill"}, {"root", 0}, {"path", "patterns/spiral.js"}, {"pattern", "patterns/leaf.png"},
                  {"width", 120}, {"height", 120}, {"seed", 3}};
  ws.send(request);
  auto fill = ws.until("fill", 30);
  ASSERT_TRUE(fill);
  json panel = (*fill)["panels"][0];
  EXPECT_EQ(panel["kind"], "scriptal");
  std::string owner = panel["owner"];
  request["values"] = json::array({{{"owner", owner}, {"name", "iArms"}, {"value", 5}}});
  ws.send(request);
  auto changed = ws.until("fill", 30);
  ASSERT_TRUE(changed);
  EXPECT_NE((*changed)["png"], (*fill)["png"]);
  EXPECT_EQ(base64Decode((*changed)["png"].get<std::string>()),
            decoFill((scriptals / "patterns/spiral.js").string(), (scriptals / "patterns/leaf.png").string(), "120x120",
                     {owner + ".iArms=5"}, root_ / "spiral.png"));
}

// A pattern scriptal that throws: a log error with its position, no fill.
TEST_F(StudioServerTest, PatternFillScriptErrorsAreLogged) {
  write("broken-fill.js", "// broken\nvar p = RenderAPI.getParameter(kpsPattern)\nnoSuchFunction()\n");
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "scriptals/patterns/brick.png", root_ / "brick.png");
  WsClient ws(port(), token());
  ws.send({{"type", "fill"}, {"root", 1}, {"path", "broken-fill.js"}, {"pattern", "brick.png"}, {"width", 50}, {"height", 40}});
  auto log = ws.until("log", 30);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_EQ((*log)["line"], 3);
  EXPECT_TRUE(log->contains("col"));
  EXPECT_NE((*log)["file"].get<std::string>().find("broken-fill.js"), std::string::npos);
  for (const json& m : ws.seen) EXPECT_NE(m["type"], "fill");

  // A fill that never ends is stopped by the session's step time budget; the session goes on.
  write("endless-fill.js", "// endless\nfunction M() {}\nM.prototype.produce = function () { for (;;) {} }\n"
                           "Engine.addModule(new M())\n");
  ws.send({{"type", "fill"}, {"root", 1}, {"path", "endless-fill.js"}, {"pattern", "brick.png"}, {"width", 50}, {"height", 40}});
  log = ws.until("log", 30);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_NE((*log)["text"].get<std::string>().find("runaway"), std::string::npos) << (*log)["text"];
  ws.send({{"type", "fill"}, {"root", 0}, {"path", "patterns/brick-fill.js"}, {"pattern", "patterns/brick.png"}, {"width", 50}, {"height", 40}});
  EXPECT_TRUE(ws.until("fill", 30)) << "the session goes on";
}

// `deco studio --port 0` prints its URL and serves the library.
TEST(StudioCommand, PrintsItsUrlAndServes) {
  test::StudioProcess studio;
  ASSERT_TRUE(studio.url().starts_with("http://127.0.0.1:")) << studio.url();
  ASSERT_NE(studio.url().find("/?token="), std::string::npos) << studio.url();
  auto library = test::httpRequest(studio.port(), "/api/library", {.token = studio.token()});
  EXPECT_EQ(library.status, 200);
  EXPECT_NE(library.body.find("paper/tree.js"), std::string::npos);
  kill(studio.pid(), SIGTERM);
  int status = studio.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a clean exit on SIGTERM";
}

}  // namespace
}  // namespace deco
