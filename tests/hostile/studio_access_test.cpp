// A web page on another domain must not reach `deco studio` (issue: DNS rebinding): requests
// whose Host is not the server's are refused, a WebSocket's Origin must be the server's own, and
// the WebSocket, /files and /api/library need the token of the run (docs/studio-protocol.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "studio/studio_access.h"
#include "../studio/studio_client.h"
#include "../studio/studio_test_server.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using test::httpRequest;

class StudioAccessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::makeTestFolder();
    std::ofstream(root_ / "a.js") << "// a\nEngine.addModule({render(api) { api.Line(0, 0, 1, 1) }})\n";
    studio_ = std::make_unique<test::TestStudio>(std::vector<fs::path>{fs::path(DECO_SOURCE_DIR) / "scriptals", root_});
  }
  void TearDown() override {
    studio_.reset();
    fs::remove_all(root_);
  }
  uint16_t port() const { return studio_->port(); }
  std::string at(const std::string& host) const { return host + ":" + std::to_string(port()); }
  const std::string& token() const { return studio_->token(); }

  fs::path root_;
  std::unique_ptr<test::TestStudio> studio_;
};

const char* const kPaths[] = {"/", "/static/app.js", "/files/1/a.js", "/api/library", "/ws"};

TEST_F(StudioAccessTest, AHostThatIsNotTheServerIsRefusedEverywhere) {
  for (std::string host : {std::string("evil.example"), at("evil.example"), std::string(""), at("127.0.0.2"),
                           std::string("localhost"), std::string("127.0.0.1"), at("localhost") + "0",
                           at("127.0.0.1.evil.example")}) {
    for (const char* path : kPaths) {
      auto a = httpRequest(port(), path, {.token = token(), .host = host});
      EXPECT_EQ(a.status, 403) << "Host \"" << host << "\" " << path;
      EXPECT_NE(a.body.find("does not name this server"), std::string::npos) << a.body;
      EXPECT_EQ(a.body.find("addModule"), std::string::npos) << "no file content for Host " << host;
    }
    EXPECT_EQ(httpRequest(port(), "/ws", {.token = token(), .host = host, .upgrade = true}).status, 403) << host;
  }
}

TEST_F(StudioAccessTest, NoHostHeaderIsRefused) {
  for (const char* path : kPaths) EXPECT_EQ(httpRequest(port(), path, {.token = token(), .noHost = true}).status, 403) << path;
  EXPECT_EQ(httpRequest(port(), "/ws", {.token = token(), .noHost = true, .upgrade = true}).status, 403);
}

TEST_F(StudioAccessTest, TheServersOwnNamesAreAccepted) {
  for (std::string host : {at("127.0.0.1"), at("localhost"), at("LocalHost"), at("[::1]")}) {
    EXPECT_EQ(httpRequest(port(), "/api/library", {.token = token(), .host = host}).status, 200) << host;
    EXPECT_EQ(httpRequest(port(), "/files/1/a.js", {.token = token(), .host = host}).status, 200) << host;
    EXPECT_EQ(httpRequest(port(), "/ws", {.token = token(), .host = host, .upgrade = true}).status, 101) << host;
  }
}

TEST_F(StudioAccessTest, AWebSocketFromAnotherOriginIsRefused) {
  // A rebinding page: its Host and Origin agree, and are not this server.
  EXPECT_EQ(httpRequest(port(), "/ws", {.token = token(), .host = at("evil.example"), .origin = "http://" + at("evil.example"),
                                       .upgrade = true}).status, 403);
  for (std::string origin : {"http://" + at("evil.example"), std::string("http://evil.example"), std::string("null"),
                             "https://" + at("127.0.0.1"), "http://" + at("127.0.0.1") + ".evil.example",
                             "http://" + at("127.0.0.1") + "/", std::string("http://127.0.0.1")}) {
    auto a = httpRequest(port(), "/ws", {.token = token(), .origin = origin, .upgrade = true});
    EXPECT_EQ(a.status, 403) << "Origin " << origin;
  }
  // The accepted list decides, not the request's Host: the page opened as localhost, the socket to 127.0.0.1.
  for (std::string origin : {"http://" + at("127.0.0.1"), "http://" + at("localhost"), "http://" + at("[::1]")})
    EXPECT_EQ(httpRequest(port(), "/ws", {.token = token(), .origin = origin, .upgrade = true}).status, 101) << origin;
}

TEST_F(StudioAccessTest, TheWebSocketFilesAndLibraryNeedTheToken) {
  std::string wrong = token();
  wrong[0] = wrong[0] == '0' ? '1' : '0';
  for (const char* path : {"/files/1/a.js", "/api/library", "/ws"}) {
    for (const std::string& target : {std::string(path), test::withToken(path, wrong), test::withToken(path, ""),
                                      test::withToken(path, token().substr(1)), test::withToken(path, token() + "0"),
                                      std::string(path) + "?tokens=" + token()}) {
      auto a = httpRequest(port(), target);
      EXPECT_EQ(a.status, 403) << target;
      EXPECT_NE(a.body.find("open the URL that `deco studio` printed"), std::string::npos) << a.body;
      auto upgrade = httpRequest(port(), target, {.origin = "http://" + at("127.0.0.1"), .upgrade = true});
      EXPECT_EQ(upgrade.status, 403) << target;
    }
  }
  EXPECT_EQ(httpRequest(port(), "/files/1/a.js", {.token = token()}).status, 200);
  EXPECT_EQ(httpRequest(port(), "/api/library", {.token = token()}).status, 200);
  EXPECT_EQ(httpRequest(port(), "/api/library?x=1", {.token = token()}).status, 200) << "among other parameters";
  // A client that is no browser (no Origin) with the token gets its session.
  test::WsClient ws(port(), token());
  EXPECT_TRUE(ws.until("hello"));
}

TEST_F(StudioAccessTest, ThePageAndItsScriptsNeedNoToken) {
  EXPECT_EQ(httpRequest(port(), "/").status, 200);
  EXPECT_EQ(httpRequest(port(), "/static/app.js").status, 200);
  EXPECT_EQ(httpRequest(port(), "/static/access-token.js").status, 200);
}

TEST(StudioToken, IsLongRandomAndInTheUrl) {
  std::set<std::string> seen;
  for (int i = 0; i < 20; ++i) {
    std::string t = randomToken();
    EXPECT_EQ(t.size(), 32u) << "128 bits";
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 20u);
  test::TestStudio a({}), b({});
  EXPECT_NE(a.token(), b.token()) << "a token per run";
}

TEST(StudioToken, DecoStudioTokenFixesIt) {
  std::string fixed = "restart-keeps-this-token-0123456789";
  test::StudioProcess studio({.token = fixed});
  EXPECT_TRUE(studio.url().ends_with("/?token=" + fixed)) << studio.url();
  EXPECT_EQ(httpRequest(studio.port(), "/api/library", {.token = fixed}).status, 200);
  for (std::string bad : {"short", "has space in it but is long enough to pass", "ünicode-0123456789-0123456789-0123456789"}) {
    test::StudioProcess refused({.token = bad});
    EXPECT_EQ(refused.url(), "") << bad;
    int status = refused.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << bad << ": a usage error";
  }
}

TEST(StudioToken, ComparesWholeStrings) {
  EXPECT_TRUE(constantTimeEqual("abc", "abc"));
  EXPECT_FALSE(constantTimeEqual("abc", "abd"));
  EXPECT_FALSE(constantTimeEqual("abc", "ab"));
  EXPECT_FALSE(constantTimeEqual("", "a"));
}

TEST(StudioAccessHosts, NamesWithThePortAndBareOnlyOnPort80) {
  StudioAccess access("127.0.0.1", 8080, std::string(32, 'a'));
  EXPECT_TRUE(access.acceptsHost("127.0.0.1:8080"));
  EXPECT_TRUE(access.acceptsHost("localhost:8080"));
  EXPECT_TRUE(access.acceptsHost("[::1]:8080"));
  EXPECT_FALSE(access.acceptsHost("localhost"));
  EXPECT_FALSE(access.acceptsHost("127.0.0.1:80"));
  StudioAccess web("127.0.0.1", 80, std::string(32, 'a'));
  EXPECT_TRUE(web.acceptsHost("localhost"));
  EXPECT_TRUE(web.acceptsHost("localhost:80"));
  EXPECT_TRUE(web.acceptsOrigin("http://localhost"));
  StudioAccess v6("::1", 9000, std::string(32, 'a'));
  EXPECT_TRUE(v6.acceptsHost("[::1]:9000"));
  StudioAccess given("10.1.2.3", 9000, std::string(32, 'a'));
  EXPECT_TRUE(given.acceptsHost("10.1.2.3:9000")) << "the --host given";
  EXPECT_TRUE(given.acceptsOrigin("http://10.1.2.3:9000"));
  EXPECT_FALSE(given.acceptsHost("10.1.2.4:9000"));
  StudioAccess any("0.0.0.0", 9000, std::string(32, 'a'));
  EXPECT_TRUE(any.acceptsHost("127.0.0.1:9000")) << "an interface address of a wildcard listener";
  EXPECT_FALSE(any.acceptsHost("evil.example:9000"));
}

}  // namespace
}  // namespace deco
