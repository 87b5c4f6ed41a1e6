// `deco studio --strict` (StudioServerOptions::strict, carried to every session process in its
// start message): a NaN coordinate is a scriptal error at its line, as with `deco run --strict`;
// without it the call draws nothing, with one warning naming the line (README "--strict").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "studio/http_server.h"
#include "studio_client.h"
#include "studio_test_server.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using test::WsClient;

constexpr const char* kNaN = "function M() {}\n"
                             "M.prototype.render = function (api) { api.Line(0, 0, NaN, 1) }\n"
                             "Engine.addModule(new M())\n";

// The first log the session sends for opening nan.js, as "level: text".
std::string logOfOpening(const fs::path& root, bool strict) {
  test::TestStudio studio({root}, [&](StudioServerOptions& o) { o.strict = strict; });
  WsClient ws(studio.port(), studio.token());
  ws.send({{"type", "open"}, {"root", 0}, {"path", "nan.js"}});
  auto log = ws.until("log", 20);
  if (!log) return "no log";
  return (*log)["level"].get<std::string>() + ": " + (*log)["text"].get<std::string>();
}

TEST(StudioStrict, ANaNCoordinateIsAnErrorOnlyWithStrict) {
  fs::path root = test::makeTestFolder();
  std::ofstream(root / "nan.js") << kNaN;
  std::string lenient = logOfOpening(root, false), strict = logOfOpening(root, true);
  fs::remove_all(root);
  EXPECT_EQ(lenient.rfind("warning: ", 0), 0u) << lenient;
  EXPECT_NE(lenient.find("nan.js:2:"), std::string::npos) << lenient;
  EXPECT_EQ(strict.rfind("error: ", 0), 0u) << strict;
  EXPECT_NE(strict.find("nan.js:2:"), std::string::npos) << strict;
}

}  // namespace
}  // namespace deco
