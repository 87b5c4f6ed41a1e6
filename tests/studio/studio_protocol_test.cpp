// The studio server against real sockets (docs/studio-protocol.md): the server runs in this
// process on a free port; a Beast client speaks HTTP and WebSocket to it. Also `deco studio
// --port 0` as a process.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "studio/http_server.h"
#include "studio/client_message.h"
#include "studio/scene_diff.h"
#include "studio_client.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::WsClient;
namespace beast = boost::beast;

const char* kGrow = R"(// grow.js — one line more every step, up to 300
function Seg(i) { this.i = i }
Seg.prototype.produce = function (engine) {
  if (this.i < 300) engine.addModule(new Seg(this.i + 1))
  return kDontCallAgain
}
Seg.prototype.render = function (api) { api.Line(this.i, 0, this.i, 1) }
Engine.addModule(new Seg(0))
Engine.setSceneBBox(0, 300, 0, 1)
)";

const char* kLoop = R"(// loop.js — a produce that never ends
function M() {}
M.prototype.produce = function () { for (;;) {} }
M.prototype.render = function (api) { api.Line() }
Engine.addModule(new M())
)";

uint32_t u32At(const std::string& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

class StudioServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("deco-studio-test-" + std::to_string(getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "sub");
    write("grow.js", kGrow);
    write("loop.js", kLoop);
    write("sub/shape.svg", "<svg xmlns='http://www.w3.org/2000/svg'><rect width='1' height='1'/></svg>");
    outside_ = root_.string() + "-outside.txt";
    std::ofstream(outside_) << "secret";
    fs::create_symlink(outside_, root_ / "out-link.txt");
    fs::create_symlink(root_ / "grow.js", root_ / "in-link.js");

    StudioServerOptions options;
    options.port = 0;
    options.roots = {fs::path(DECO_SOURCE_DIR) / "scriptals", root_};
    options.stepTimeLimitSeconds = 0.5;
    server_ = std::make_unique<StudioServer>(options);
    thread_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
    server_.reset();
    fs::remove_all(root_);
    fs::remove(outside_);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(root_ / name) << text; }
  uint16_t port() const { return server_->port(); }
  // Opens `path` of root 1 and reads up to its first `state`; returns the `opened` message.
  json open(WsClient& ws, const std::string& path) {
    ws.send({{"type", "open"}, {"root", 1}, {"path", path}});
    auto opened = ws.until("opened");
    EXPECT_TRUE(opened) << "no opened for " << path;
    return opened ? *opened : json();
  }

  fs::path root_;
  std::string outside_;
  std::unique_ptr<StudioServer> server_;
  std::thread thread_;
};

TEST_F(StudioServerTest, ServesTheLibraryAndItsFiles) {
  auto library = test::httpRequest(port(), "/api/library");
  EXPECT_EQ(library.status, 200);
  EXPECT_EQ(library.contentType, "application/json");
  json j = json::parse(library.body);
  ASSERT_EQ(j["roots"].size(), 2u);
  bool tree = false, grow = false;
  for (auto& s : j["scriptals"]) {
    tree |= s["root"] == 0 && s["path"] == "paper/tree.js";
    if (s["root"] == 1 && s["path"] == "grow.js") {
      grow = true;
      EXPECT_EQ(s["title"], "grow.js — one line more every step, up to 300");
    }
  }
  EXPECT_TRUE(tree);
  EXPECT_TRUE(grow);
  auto file = test::httpRequest(port(), "/files/1/grow.js");
  EXPECT_EQ(file.status, 200);
  EXPECT_EQ(file.body, kGrow);
  EXPECT_EQ(file.contentType, "text/javascript; charset=utf-8");
  EXPECT_EQ(test::httpRequest(port(), "/files/1/sub/shape.svg").contentType, "image/svg+xml");
  EXPECT_EQ(test::httpRequest(port(), "/files/1/in-link.js").status, 200) << "a link inside the root is served";
}

TEST_F(StudioServerTest, RefusesPathTraversal) {
  for (const char* target : {"/files/1/../grow.js", "/files/1/sub/../grow.js", "/files/1/%2e%2e/grow.js",
                             "/files/1/%2E%2E%2Fgrow.js", "/files/1/sub/%2e%2e/%2e%2e/etc/passwd",
                             "/files/1//etc/passwd", "/files/1/%2fetc%2fpasswd", "/files/1/grow.js%00.svg",
                             "/files/1/sub%5c..%5cgrow.js", "/files/1/out-link.txt", "/files/1/./grow.js",
                             "/files/1/%zz"}) {
    auto a = test::httpRequest(port(), target);
    EXPECT_EQ(a.status, 403) << target;
    EXPECT_EQ(a.body.find("secret"), std::string::npos) << target;
  }
}

TEST_F(StudioServerTest, AnswersUnknownPathsAndMethods) {
  EXPECT_EQ(test::httpRequest(port(), "/files/1/missing.js").status, 404);
  EXPECT_EQ(test::httpRequest(port(), "/files/1/sub").status, 404);
  EXPECT_EQ(test::httpRequest(port(), "/files/7/grow.js").status, 404);
  EXPECT_EQ(test::httpRequest(port(), "/nothing").status, 404);
  EXPECT_EQ(test::httpRequest(port(), "/static/nothing.js").status, 404);
  EXPECT_EQ(test::httpRequest(port(), "/ws").status, 426);
  EXPECT_EQ(test::httpRequest(port(), "/api/library", beast::http::verb::post).status, 405);
  EXPECT_EQ(test::httpRequest(port(), "/", beast::http::verb::delete_).status, 405);
}

TEST_F(StudioServerTest, RefusesWebSocketsFromOtherOrigins) {
  EXPECT_THROW(WsClient(port(), "http://evil.example"), boost::system::system_error);
  WsClient same(port(), "http://127.0.0.1:" + std::to_string(port()));
  EXPECT_TRUE(same.until("hello"));
}

TEST_F(StudioServerTest, OpensAScriptalAndSendsAFullScene) {
  WsClient ws(port());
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
  WsClient ws(port());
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
  WsClient ws(port());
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
      {R"({"type": "export", "format": "gif"})", "format"},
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

TEST_F(StudioServerTest, ScriptErrorsAreLoggedWithTheirPositionAndTheSceneStays) {
  WsClient ws(port());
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

TEST_F(StudioServerTest, ARunawayStepIsStopped) {
  WsClient ws(port());
  open(ws, "loop.js");
  ws.send({{"type", "step"}});
  auto log = ws.until("log", 10);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_NE((*log)["text"].get<std::string>().find("runaway"), std::string::npos);
  EXPECT_EQ((*log)["line"], 3);
  ws.send({{"type", "export"}, {"format", "svg"}});
  EXPECT_TRUE(ws.until("file")) << "the session goes on";
}

TEST_F(StudioServerTest, ExportSendsTheFile) {
  WsClient ws(port());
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

TEST_F(StudioServerTest, TwoSessionsAreIndependent) {
  WsClient a(port()), b(port());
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
  WsClient ws(port());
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
  // A broken edit: a log with the position, no reload.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  write("grow.js", "var x = (\n");
  auto log = ws.until("log", 5);
  ASSERT_TRUE(log);
  EXPECT_EQ((*log)["level"], "error");
  EXPECT_TRUE(log->contains("line"));
}

// `deco studio --port 0` prints its URL and serves the library.
TEST(StudioCommand, PrintsItsUrlAndServes) {
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    execl(DECO_BINARY, DECO_BINARY, "studio", "--port", "0", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::string line;
  char c;
  while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
  close(out[0]);
  ASSERT_TRUE(line.starts_with("http://127.0.0.1:")) << line;
  uint16_t p = static_cast<uint16_t>(std::stoi(line.substr(17)));
  auto library = test::httpRequest(p, "/api/library");
  EXPECT_EQ(library.status, 200);
  EXPECT_NE(library.body.find("paper/tree.js"), std::string::npos);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a clean exit on SIGTERM";
}

}  // namespace
}  // namespace deco
