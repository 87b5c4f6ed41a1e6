// The page chooses a dropped file's name (open {source, name}); the session writes the file into
// its folder under that name (issue: `libdeco-env-Evil.so` was written there, a folder on the
// environment loader's search path). Only a plain file name with an extension the studio writes
// is taken; anything else is an `error` naming the field, and nothing is written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../studio/studio_client.h"
#include "../studio/studio_test_server.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kSource = "Engine.addModule({render(api) { api.Line(0, 0, 1, 1) }})\n";

// Every file in this process's session folders (temp/deco-studio-<pid>-<session>).
std::vector<std::string> sessionFiles() {
  std::vector<std::string> names;
  std::string prefix = "deco-studio-" + std::to_string(getpid()) + "-";
  std::error_code ec;
  for (const auto& dir : fs::directory_iterator(fs::temp_directory_path(), ec))
    if (dir.path().filename().string().starts_with(prefix))
      for (const auto& f : fs::directory_iterator(dir.path(), ec)) names.push_back(f.path().filename().string());
  return names;
}

TEST(StudioDroppedName, OnlyAPlainNameWithAStudioExtensionIsWritten) {
  test::TestStudio studio({});
  test::WsClient ws(studio.port(), studio.token());
  for (std::string name : {std::string("libdeco-env-Evil.so"), std::string("evil.SO"), std::string(".hidden.js"),
                           std::string("a\\b.js"), std::string("x.js\0.so", 8), std::string("noextension"),
                           std::string(".js"), std::string("tool.sh")}) {
    ws.send({{"type", "open"}, {"source", kSource}, {"name", name}});
    auto error = ws.until("error");
    ASSERT_TRUE(error) << "no error for name " << name;
    EXPECT_EQ((*error)["field"], "name") << name;
    EXPECT_EQ((*error)["request"], "open") << name;
    EXPECT_NE((*error)["message"].get<std::string>().find("refused"), std::string::npos) << (*error)["message"];
  }
  for (const std::string& f : sessionFiles()) {
    EXPECT_FALSE(f.ends_with(".so") || f.ends_with(".SO")) << f << " was written";
    EXPECT_FALSE(f.starts_with(".")) << f << " was written";
  }
  // A dropped scriptal with a plain name opens.
  ws.send({{"type", "open"}, {"source", kSource}, {"name", "dropped-tree.js"}});
  auto opened = ws.until("opened");
  ASSERT_TRUE(opened);
  EXPECT_EQ((*opened)["name"], "dropped-tree.js");
}

}  // namespace
}  // namespace deco
