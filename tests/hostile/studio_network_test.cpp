// The studio's one network thread stays responsive (issue: five HEAD requests for a 300 MB file
// stalled /api/library; at file-descriptor exhaustion the accept loop spun): files are streamed
// and HEAD reads nothing, what is not a regular file is refused without blocking, and accept()
// backs off when no descriptor is left.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

#include "../studio/studio_client.h"
#include "../studio/studio_test_server.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::httpRequest;
namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr uintmax_t kBigFile = 300u << 20;

class StudioNetworkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::makeTestFolder();
    std::ofstream(root_ / "a.js") << "// a\n";
    std::ofstream(root_ / "big.obj").close();
    fs::resize_file(root_ / "big.obj", kBigFile);  // sparse: no disk space, and fast to read
    ASSERT_EQ(mkfifo((root_ / "pipe.js").c_str(), 0600), 0);
    studio_ = std::make_unique<test::TestStudio>(std::vector<fs::path>{fs::path(DECO_SOURCE_DIR) / "scriptals", root_});
  }
  void TearDown() override {
    studio_.reset();
    fs::remove_all(root_);
  }
  uint16_t port() const { return studio_->port(); }
  const std::string& token() const { return studio_->token(); }
  // Seconds until /api/library is answered (200 expected).
  double libraryLatency() {
    auto start = Clock::now();
    EXPECT_EQ(httpRequest(port(), "/api/library", {.token = token()}).status, 200);
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  fs::path root_;
  std::unique_ptr<test::TestStudio> studio_;
};

size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

TEST_F(StudioNetworkTest, AFifoIsRefusedAndTheServerGoesOn) {
  auto start = Clock::now();
  auto a = httpRequest(port(), "/files/1/pipe.js", {.token = token()});
  EXPECT_EQ(a.status, 404);
  EXPECT_EQ(httpRequest(port(), "/files/1/pipe.js", {.verb = beast::http::verb::head, .token = token()}).status, 404);
  EXPECT_EQ(httpRequest(port(), "/files/1/a.js", {.token = token()}).status, 200) << "the next request is answered";
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 5);
}

TEST_F(StudioNetworkTest, HeadOfABigFileReadsNothing) {
  // Five HEADs on five connections, then the library: none of them may wait for a read of 300 MB.
  std::vector<std::future<test::HttpAnswer>> heads;
  for (int i = 0; i < 5; ++i)
    heads.push_back(std::async(std::launch::async, [this] {
      return httpRequest(port(), "/files/1/big.obj", {.verb = beast::http::verb::head, .token = token()});
    }));
  EXPECT_LT(libraryLatency(), 2.0) << "five HEADs held up /api/library";
  for (auto& h : heads) {
    test::HttpAnswer a = h.get();
    EXPECT_EQ(a.status, 200);
    EXPECT_EQ(a.contentLength, std::to_string(kBigFile));
    EXPECT_TRUE(a.body.empty());
  }
}

TEST_F(StudioNetworkTest, ABigFileIsStreamedToASlowReader) {
  size_t before = residentBytes();
  // A client that asks for the whole file and then reads only its first bytes.
  net::io_context ioc;
  tcp::socket slow(ioc);
  slow.connect({net::ip::make_address("127.0.0.1"), port()});
  test::setReadTimeout(slow, 10);
  int small = 4096;
  setsockopt(slow.native_handle(), SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  beast::http::request<beast::http::empty_body> req{beast::http::verb::get, test::withToken("/files/1/big.obj", token()), 11};
  req.set(beast::http::field::host, "127.0.0.1:" + std::to_string(port()));
  beast::http::write(slow, req);
  char head[1024];
  size_t got = slow.read_some(net::buffer(head));
  ASSERT_GT(got, 0u);
  EXPECT_TRUE(std::string(head, got).starts_with("HTTP/1.1 200")) << std::string(head, got);
  // While that answer is under way, the server answers others, and holds no copy of the file.
  EXPECT_LT(libraryLatency(), 5.0);
  EXPECT_EQ(httpRequest(port(), "/files/1/a.js", {.token = token()}).status, 200);
  EXPECT_LT(residentBytes(), before + (64u << 20)) << "the file was read into memory whole";
}

// Seconds of CPU (user + system) the process has used.
double cpuSeconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string skip;
  for (int i = 0; i < 11; ++i) fields >> skip;  // state … cmajflt: fields 3–13
  double user = 0, system = 0;
  fields >> user >> system;
  return (user + system) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

TEST(StudioAccept, BacksOffWhenNoFileDescriptorIsLeft) {
  test::StudioProcess studio({.maxFiles = 24});  // a few over what `deco studio` opens to start
  ASSERT_NE(studio.port(), 0) << "no URL: " << studio.url();
  // More connections than the server has descriptors for: the rest wait in the backlog.
  net::io_context ioc;
  std::vector<tcp::socket> clients;
  for (int i = 0; i < 40; ++i) {
    clients.emplace_back(ioc);
    clients.back().connect({net::ip::make_address("127.0.0.1"), studio.port()});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // accepted what it could
  double cpu = cpuSeconds(studio.pid());
  auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  double busy = (cpuSeconds(studio.pid()) - cpu) / std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_LT(busy, 0.1) << "the accept loop spins at fd exhaustion";
  // Once descriptors are free again it accepts and answers.
  clients.clear();
  auto a = httpRequest(studio.port(), "/api/library", {.token = studio.token()});
  EXPECT_EQ(a.status, 200);
}

}  // namespace
}  // namespace deco
