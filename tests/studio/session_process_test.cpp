// Studio sessions in processes of their own (src/studio/session_process.h, docs/studio-protocol.md
// "Session processes"): a session is a child process; one that crashes or passes the memory cap
// is restored from its journal (same scene, same undo history); closing the tab ends it; the
// server ends its sessions on SIGTERM even when one is in an endless loop, and a session does
// not outlive its server.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "studio/http_server.h"
#include "studio_client.h"
#include "studio_scriptals.h"
#include "studio_test_server.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::kGrow;
using test::kLoop;
using test::WsClient;
using Clock = std::chrono::steady_clock;

// Its fourth step holds on to 20 × 80 MB (touched, so resident): past a 300 MB cap within a few
// hundred ms, and bounded should the cap fail.
const char* kHog = R"(// hog.js — the fourth step allocates without letting go
var keep = []
function Seg(i) { this.i = i }
Seg.prototype.produce = function (engine) {
  if (this.i == 3) for (var k = 0; k < 20; ++k) keep.push(new Float64Array(1e7).fill(k + 0.5))
  engine.addModule(new Seg(this.i + 1))
  return kDontCallAgain
}
Seg.prototype.render = function (api) { api.Line(this.i, 0, this.i, 1) }
Engine.addModule(new Seg(0))
Engine.setSceneBBox(0, 10, 0, 1)
)";

// The processes whose parent is `parent` and whose command line has `studio-session`.
std::vector<pid_t> sessionProcesses(pid_t parent = getpid()) {
  std::vector<pid_t> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent || state == 'Z') continue;
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string args((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    if (args.find("studio-session") != std::string::npos) found.push_back(std::stoi(name));
  }
  return found;
}

// Waits up to `seconds` for exactly one session process of `parent`.
std::optional<pid_t> theSessionProcess(pid_t parent = getpid(), double seconds = 5) {
  auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  do {
    auto pids = sessionProcesses(parent);
    if (pids.size() == 1) return pids[0];
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (Clock::now() < deadline);
  return std::nullopt;
}

// Ended (a zombie counts: a server killed with -9 is not there to reap it).
bool gone(pid_t pid, double seconds) {
  auto alive = [pid] {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line) || line.rfind(')') == std::string::npos) return false;
    return line.substr(line.rfind(')') + 2, 1) != "Z";
  };
  auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (alive()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

class SessionProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::makeTestFolder();
    std::ofstream(root_ / "grow.js") << kGrow;
    std::ofstream(root_ / "hog.js") << kHog;
    studio_.emplace(std::vector<fs::path>{fs::path(DECO_SOURCE_DIR) / "scriptals", root_}, [](StudioServerOptions& o) {
      o.stepTimeLimitSeconds = 10;  // the cap, not the step budget, is to stop hog.js
      o.maxMemoryBytes = size_t{300} << 20;
    });
  }
  void TearDown() override {
    studio_.reset();
    fs::remove_all(root_);
  }
  uint16_t port() const { return studio_->port(); }
  const std::string& token() const { return studio_->token(); }
  void open(WsClient& ws, const std::string& path) {
    ws.send({{"type", "open"}, {"root", 1}, {"path", path}});
    ASSERT_TRUE(ws.until("opened")) << path;
    ASSERT_TRUE(ws.update()) << "the full scene of " << path;
  }
  // The SVG export of the scene, and the `state` as of then: the reply comes after every input
  // sent before it is handled, and their states before it (WsClient::until keeps them in `seen`).
  static std::pair<std::string, json> exportSvg(WsClient& ws) {
    ws.send({{"type", "export"}, {"format", "svg"}});
    auto file = ws.until("file", 60);
    json state;
    for (const json& m : ws.seen)
      if (m["type"] == "state") state = m;
    return {file ? (*file)["base64"].get<std::string>() : "", state};
  }
  // The `log` error of a restart and a full scene update among what came with it.
  static json restartLog(WsClient& ws) {
    ws.updates.clear();
    auto log = ws.until("log", 60);  // a slow, busy machine allocates slowly too
    if (!log) return nullptr;
    EXPECT_EQ((*log)["level"], "error");
    bool full = false;
    for (const std::string& u : ws.updates) full |= u.size() >= 12 && (static_cast<unsigned char>(u[8]) & 1);
    if (!full) {
      auto u = ws.update(5);
      full = u && (static_cast<unsigned char>((*u)[8]) & 1);
    }
    EXPECT_TRUE(full) << "a full scene update";
    return *log;
  }

  fs::path root_;
  std::optional<test::TestStudio> studio_;
};

TEST_F(SessionProcessTest, EachSessionIsAProcessOfItsOwn) {
  WsClient a(port(), token());
  ASSERT_TRUE(a.until("hello"));
  auto first = theSessionProcess();
  ASSERT_TRUE(first) << "one session process, a child of the server";
  EXPECT_NE(*first, getpid());
  WsClient b(port(), token());
  ASSERT_TRUE(b.until("hello"));
  std::vector<pid_t> both;
  for (int i = 0; i < 100 && both.size() != 2; ++i, std::this_thread::sleep_for(std::chrono::milliseconds(20)))
    both = sessionProcesses();
  ASSERT_EQ(both.size(), 2u) << "two tabs, two processes";
  EXPECT_NE(both[0], both[1]);
}

TEST_F(SessionProcessTest, ACrashedSessionComesBackWithItsSceneAndUndoHistory) {
  WsClient ws(port(), token());
  open(ws, "grow.js");
  for (int stroke = 0; stroke < 3; ++stroke) {
    ws.send({{"type", "pointer"}, {"phase", "down"}, {"x", 1 + stroke}, {"y", 0.5}});
    for (int i = 0; i < 4; ++i) {
      ws.send({{"type", "pointer"}, {"phase", "move"}, {"x", 1.5 + stroke + i}, {"y", 0.5}});
      ASSERT_TRUE(ws.update());
    }
    ws.send({{"type", "pointer"}, {"phase", "up"}, {"x", 2 + stroke}, {"y", 0.5}});
  }
  auto [scene, before] = exportSvg(ws);
  ASSERT_FALSE(scene.empty());
  ASSERT_EQ(before["canUndo"], true);

  auto pid = theSessionProcess();
  ASSERT_TRUE(pid);
  ASSERT_EQ(kill(*pid, SIGKILL), 0);
  json log = restartLog(ws);
  ASSERT_FALSE(log.is_null()) << "a log error tells the user";
  std::string text = log["text"];
  EXPECT_NE(text.find("the session was stopped"), std::string::npos) << text;
  EXPECT_NE(text.find("signal 9"), std::string::npos) << text;
  EXPECT_NE(text.find("restored the last good scene"), std::string::npos) << text;

  auto [restored, after] = exportSvg(ws);
  EXPECT_EQ(restored, scene) << "the same scene, byte for byte";
  EXPECT_EQ(after["modules"], before["modules"]);
  EXPECT_EQ(after["step"], before["step"]);
  EXPECT_EQ(after["canUndo"], true);
  auto again = theSessionProcess();
  ASSERT_TRUE(again);
  EXPECT_NE(*again, *pid) << "a new process";

  ws.send({{"type", "undo"}});
  json undone = exportSvg(ws).second;
  EXPECT_EQ(undone["canRedo"], true);
  EXPECT_LT(undone["modules"].get<size_t>(), before["modules"].get<size_t>()) << "the undo history came back too";
  ws.send({{"type", "recording"}});
  auto recording = ws.until("recording");
  ASSERT_TRUE(recording);
  EXPECT_EQ((*recording)["events"]["events"].back()["type"], "undo") << "and the recording goes on";
}

// After a reset the recording starts anew from the menu values of that moment: a restore opens
// the scriptal with them.
TEST_F(SessionProcessTest, AfterAResetARestoreKeepsTheMenuValues) {
  WsClient ws(port(), token());
  ws.send({{"type", "open"}, {"root", 0}, {"path", "api/menus.js"}});
  ASSERT_TRUE(ws.until("opened"));
  ws.send({{"type", "menu"}, {"owner", "Initial"}, {"name", "iangle"}, {"value", 40}});
  ws.send({{"type", "reset"}});
  for (int i = 0; i < 5; ++i) ws.send({{"type", "step"}});
  auto [scene, before] = exportSvg(ws);
  ASSERT_EQ(before["step"], 5);
  auto pid = theSessionProcess();
  ASSERT_TRUE(pid);
  ASSERT_EQ(kill(*pid, SIGKILL), 0);
  auto menus = ws.until("menus", 20);
  ASSERT_TRUE(menus);
  json angle;
  for (auto& item : (*menus)["panels"][0]["items"])
    if (item["name"] == "iangle") angle = item["value"];
  EXPECT_EQ(angle, 40);
  ASSERT_FALSE(restartLog(ws).is_null());
  auto [restored, after] = exportSvg(ws);
  EXPECT_EQ(after["step"], 5);
  EXPECT_EQ(restored, scene);
}

TEST_F(SessionProcessTest, AnAllocationRunawayIsStoppedAtTheCapAndThePreviousSceneComesBack) {
  WsClient ws(port(), token());
  open(ws, "hog.js");
  for (int i = 0; i < 3; ++i) {
    ws.send({{"type", "step"}});
    ASSERT_TRUE(ws.update());
  }
  auto [scene, before] = exportSvg(ws);
  ASSERT_EQ(before["step"], 3);
  auto pid = theSessionProcess();
  ASSERT_TRUE(pid);

  ws.send({{"type", "step"}});  // the one that allocates
  json log = restartLog(ws);
  ASSERT_FALSE(log.is_null());
  std::string text = log["text"];
  EXPECT_NE(text.find("over the limit of 300 MB"), std::string::npos) << "the cap stopped it, not the step budget: " << text;
  EXPECT_NE(text.find("restored the last good scene"), std::string::npos) << text;
  EXPECT_TRUE(gone(*pid, 1));

  auto [restored, after] = exportSvg(ws);
  EXPECT_EQ(after["step"], 3) << "without the step that ran away";
  EXPECT_EQ(after["running"], false);
  EXPECT_EQ(restored, scene);
  auto again = theSessionProcess();
  ASSERT_TRUE(again);
  auto resident = [](pid_t p) {
    std::ifstream statm("/proc/" + std::to_string(p) + "/statm");
    size_t size = 0, pages = 0;
    statm >> size >> pages;
    return pages * static_cast<size_t>(sysconf(_SC_PAGESIZE));
  };
  EXPECT_LT(resident(*again), size_t{300} << 20);
}

// A process that cannot answer (stopped here; a native loop the step budget cannot end is the
// same to the server) is killed after the step budget and the grace, and restored.
TEST(StudioSessionWatchdog, ASessionThatDoesNotAnswerIsRestored) {
  fs::path root = test::makeTestFolder();
  std::ofstream(root / "grow.js") << kGrow;
  {
    test::TestStudio studio({root}, [](StudioServerOptions& o) { o.stepTimeLimitSeconds = 0.5; });
    WsClient ws(studio.port(), studio.token());
    ws.send({{"type", "open"}, {"root", 0}, {"path", "grow.js"}});
    ASSERT_TRUE(ws.until("opened"));
    ws.send({{"type", "step"}});
    ws.send({{"type", "step"}});
    auto stepIs2 = [&ws] {
      for (auto s = ws.until("state", 30); s; s = ws.until("state", 30))
        if ((*s)["step"] == 2) return true;
      return false;
    };
    ASSERT_TRUE(stepIs2());
    auto pid = theSessionProcess();
    ASSERT_TRUE(pid);
    // The journal reaches the server just after the state the page sees: let it arrive, so that
    // what is stopped is a session whose step 2 is journaled.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(kill(*pid, SIGSTOP), 0);
    auto stopped = Clock::now();
    size_t passed = ws.seen.size();  // the restored session's state may come before its log
    auto log = ws.until("log", 15);
    double seconds = std::chrono::duration<double>(Clock::now() - stopped).count();
    ASSERT_TRUE(log);
    std::string text = (*log)["text"];
    EXPECT_NE(text.find("s without answering"), std::string::npos) << text;
    EXPECT_NE(text.find("restored the last good scene"), std::string::npos) << text;
    EXPECT_GT(seconds, 5) << "not before the step budget (0.5 s) and the grace (5 s)";
    EXPECT_LT(seconds, 12);
    bool restoredAtStep2 = std::any_of(ws.seen.begin() + static_cast<std::ptrdiff_t>(passed), ws.seen.end(),
                                       [](const json& m) { return m["type"] == "state" && m["step"] == 2; });
    EXPECT_TRUE(restoredAtStep2 || stepIs2()) << "the restored scene is that of step 2";
    EXPECT_TRUE(gone(*pid, 1));
  }
  fs::remove_all(root);
}

TEST_F(SessionProcessTest, ClosingTheTabEndsItsProcess) {
  pid_t pid;
  {
    WsClient ws(port(), token());
    open(ws, "grow.js");
    auto found = theSessionProcess();
    ASSERT_TRUE(found);
    pid = *found;
  }
  EXPECT_TRUE(gone(pid, 1)) << "the session process outlived its WebSocket";
}

// The arguments of `deco studio` that open FOLDER/NAME (written with `text`), and ARGS; by default
// a session in an endless loop (loop.js with a 60 s step budget).
std::vector<std::string> opening(const fs::path& folder, const std::string& name = "loop.js", const char* text = kLoop,
                                 std::vector<std::string> args = {"--step-timeout", "60"}) {
  std::ofstream(folder / name) << text;
  args.insert(args.begin(), {"--open", (folder / name).string()});
  return args;
}

// Steps the session of `studio` that `ws` opened into its endless loop: its process.
pid_t runaway(const test::StudioProcess& studio, WsClient& ws) {
  EXPECT_TRUE(ws.until("opened"));
  ws.send({{"type", "step"}});
  auto session = theSessionProcess(studio.pid());
  EXPECT_TRUE(session);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // well into the loop
  return session ? *session : -1;
}

// `deco studio` whose session spins in loop.js: the server's process, the page's connection and
// the session's process.
struct SpinningStudio {
  fs::path folder = test::makeTestFolder();
  test::StudioProcess studio{{.args = opening(folder)}};
  WsClient ws{studio.port(), studio.token()};
  pid_t session = runaway(studio, ws);
  ~SpinningStudio() { fs::remove_all(folder); }
};

TEST(StudioSessionProcesses, SigtermEndsTheServerAndARunawaySessionPromptly) {
  SpinningStudio s;
  ASSERT_GT(s.session, 0);
  auto sent = Clock::now();
  ASSERT_EQ(kill(s.studio.pid(), SIGTERM), 0);
  auto status = s.studio.waitFor(5);
  ASSERT_TRUE(status) << "deco studio did not exit on SIGTERM";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 2);
  EXPECT_TRUE(gone(s.session, 1)) << "the runaway session outlived the server";
}

TEST(StudioSessionProcesses, ASessionDoesNotOutliveItsServer) {
  SpinningStudio s;
  ASSERT_GT(s.session, 0);
  ASSERT_EQ(kill(s.studio.pid(), SIGKILL), 0);  // no chance to clean up
  ASSERT_TRUE(s.studio.waitFor(5));
  EXPECT_TRUE(gone(s.session, 1)) << "the session process outlived a killed server";
}

// --max-memory of the command line is the cap of every session.
TEST(StudioSessionProcesses, MaxMemoryCapsTheSessionsOfDecoStudio) {
  fs::path folder = test::makeTestFolder();
  test::StudioProcess studio({.args = opening(folder, "hog.js", kHog, {"--max-memory", "300M", "--step-timeout", "10"})});
  ASSERT_NE(studio.port(), 0) << studio.url();
  WsClient ws(studio.port(), studio.token());
  ASSERT_TRUE(ws.until("opened"));
  for (int i = 0; i < 4; ++i) ws.send({{"type", "step"}});
  auto log = ws.until("log", 60);
  ASSERT_TRUE(log);
  std::string text = (*log)["text"];
  EXPECT_NE(text.find("over the limit of 300 MB (deco studio --max-memory)"), std::string::npos) << text;
  kill(studio.pid(), SIGTERM);
  auto status = studio.waitFor(5);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  fs::remove_all(folder);
}

// A --max-memory that is not a size, or is out of the range of `deco run`'s (64M to 1T: one
// parser, core/option_range.h), is a usage error.
TEST(StudioSessionProcesses, MaxMemoryIsChecked) {
  for (auto [value, why] : {std::pair{"lots", "lots: expected a size such as 512M or 4G"},
                            {"1M", "1M must be between 64M and 1T"}, {"2T", "2T must be between 64M and 1T"},
                            {"-5G", "-5G: expected a size such as 512M or 4G"}}) {
    std::string err = (test::makeTestFolder() / "stderr").string();
    std::string command = std::string("'" DECO_BINARY "' studio --port 0 --max-memory ") + value + " >/dev/null 2>'" + err + "' </dev/null";
    int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << value;
    std::ifstream in(err);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("--max-memory"), std::string::npos) << text;
    EXPECT_NE(text.find(why), std::string::npos) << text;
    fs::remove_all(fs::path(err).parent_path());
  }
}

}  // namespace
}  // namespace deco
