// ModelAPI.chooseModel("X") must never load libdeco-model-X.so from the scriptal's own folder (a
// downloaded tool could bring its own native code): the example model library beside the page
// that chooses it is not found, while a folder the user chose (--env-path) loads it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSun = fs::path(DECO_EXAMPLE_MODEL_DIR) / "libdeco-model-Sun.so";

TEST(ModelLibrary, ALibraryBesideTheScriptalIsNeverLoaded) {
  fs::path root = makeTestFolder(), tool = root / "tool";
  fs::create_directories(tool);
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "examples/models/sun.js", tool / "sun.js");
  fs::copy_file(kSun, tool / kSun.filename());
  std::string fill = "fill sun.js --pattern '" + (fs::path(DECO_SOURCE_DIR) / "scriptals/patterns/leaf.png").string() +
                     "' --size 64x64 -o out.png";
  CliRun r = runDeco(tool, fill, root, 60, "env -u DECO_ENV_PATH");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("sun.js: no Sun model"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tool / "out.png"));

  r = runDeco(tool, fill + " --env-path '" + kSun.parent_path().string() + "'", root, 60, "env -u DECO_ENV_PATH");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(tool / "out.png")) << "a folder the user chose is searched (so the test above can fail)";
  fs::remove_all(root);
}

}  // namespace
}  // namespace deco::test
