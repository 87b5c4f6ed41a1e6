// Issue 12, item 2: Engine.addEnvironment("X") must never load libdeco-env-X.so from the
// scriptal's own folder (a library's constructor runs as soon as it is loaded, before any ABI
// check). The fixture library Planted (tests/fixtures/environments) writes a marker file from its
// constructor: placed beside a scriptal it must stay unloaded, while the folders the user chose
// (--env-path, DECO_ENV_PATH) still load it — unless others could replace it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

const fs::path kPlanted = fs::path(DECO_FIXTURE_ENV_DIR) / "libdeco-env-Planted.so";

class NativeLibrary : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = makeTestFolder();
    fs::create_directories(tool());
    std::ofstream(tool() / "t.js") << "Engine.addEnvironment('Planted');\nEngine.message('echo ' + EnvironmentPlanted.echo(7));\n";
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path tool() const { return root_ / "tool"; }  // the downloaded tool: a scriptal and a library beside it
  fs::path marker() const { return root_ / "marker"; }
  CliRun deco(const std::string& args) {
    return runDeco(tool(), args, root_, 60, "env -u DECO_ENV_PATH DECO_PLANTED_MARKER='" + marker().string() + "'");
  }

  fs::path root_;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(NativeLibrary, ALibraryBesideTheScriptalIsNeverLoaded) {
  fs::copy_file(kPlanted, tool() / kPlanted.filename());
  for (const char* command : {"run t.js -o out.svg", "check t.js"}) {
    CliRun r = deco(command);
    EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.err;
    EXPECT_FALSE(fs::exists(marker())) << command << ": the library beside the scriptal ran its constructor";
    EXPECT_TRUE(contains(r.err, "unknown environment Planted")) << r.err;
    EXPECT_TRUE(contains(r.err, "never the scriptal's folder")) << r.err;
    EXPECT_TRUE(contains(r.err, "lib/opendeco/environments/libdeco-env-Planted.so")) << "the folders searched are listed\n" << r.err;
    EXPECT_FALSE(contains(r.err, (tool() / "libdeco-env-Planted.so").string())) << r.err;
  }
  EXPECT_FALSE(fs::exists(tool() / "out.svg"));
}

TEST_F(NativeLibrary, TheScriptalsFolderNamedAsDotIsNotSearchedEither) {
  fs::copy_file(kPlanted, tool() / kPlanted.filename());
  CliRun r = deco("run ./t.js -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(fs::exists(marker()));
}

TEST_F(NativeLibrary, FoldersTheUserChoseAreSearched) {
  CliRun r = deco("run t.js -o out.svg --env-path '" + std::string(DECO_FIXTURE_ENV_DIR) + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "echo 7")) << r.err;
  EXPECT_TRUE(fs::exists(marker())) << "the fixture's constructor runs when the library is loaded (so the test above can fail)";
  fs::remove(marker());
  r = runDeco(tool(), "check t.js", root_, 60,
              "DECO_ENV_PATH='" + std::string(DECO_FIXTURE_ENV_DIR) + "' DECO_PLANTED_MARKER='" + marker().string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(marker()));
}

TEST_F(NativeLibrary, AnEnvPathThatIsNoFolderIsAUsageError) {
  CliRun r = deco("run t.js -o out.svg --env-path nowhere");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--env-path nowhere: not a folder")) << r.err;
}

TEST_F(NativeLibrary, ALibraryOthersCanReplaceIsRefused) {
  fs::path libs = root_ / "libs";
  fs::create_directories(libs);
  fs::copy_file(kPlanted, libs / kPlanted.filename());
  ::chmod((libs / kPlanted.filename()).c_str(), 0757);  // writable by other users
  CliRun r = deco("run t.js -o out.svg --env-path '" + libs.string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(fs::exists(marker()));
  EXPECT_TRUE(contains(r.err, "libdeco-env-Planted.so is writable by other users")) << r.err;

  ::chmod((libs / kPlanted.filename()).c_str(), 0755);
  ::chmod(libs.c_str(), 0777);  // the folder: anyone may put another file there
  r = deco("run t.js -o out.svg --env-path '" + libs.string() + "'");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(fs::exists(marker()));
  EXPECT_TRUE(contains(r.err, libs.string() + " is writable by other users")) << r.err;

  ::chmod(libs.c_str(), 0755);
  r = deco("run t.js -o out.svg --env-path '" + libs.string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(marker()));
}

}  // namespace
}  // namespace deco::test
