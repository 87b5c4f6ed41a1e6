// The model registry (src/models/model_loader.h, builtin_models.h): built-ins first, then
// libdeco-model-<Name>.so from the folders the user chose, under the environment loader's trust
// rules — the example library (examples/models, "Sun") loads from a trusted folder and runs, and
// is refused from a folder or as a file that other users could replace.
#include "models/model_loader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "models/builtin_models.h"
#include "render/command_list.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
const fs::path kExampleLibrary = fs::path(DECO_EXAMPLE_MODEL_DIR) / "libdeco-model-Sun.so";

class ModelLoader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }
  // A folder holding a copy of the example library under `file`.
  fs::path folderWith(const std::string& folder, const std::string& file = "libdeco-model-Sun.so") {
    fs::path f = dir_ / folder;
    fs::create_directories(f);
    fs::copy_file(kExampleLibrary, f / file, fs::copy_options::overwrite_existing);
    ::chmod(f.c_str(), 0755);
    ::chmod((f / file).c_str(), 0755);
    return f;
  }
  std::string failure(const std::string& name, const std::vector<fs::path>& path) {
    try {
      loadModel(name, path, builtinModels());
    } catch (const ModelError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loading " << name << " did not fail";
    return "";
  }
  fs::path dir_;
};

TEST_F(ModelLoader, BuiltInsComeFirst) {
  auto tree = loadModel("Tree", std::vector<fs::path>{}, builtinModels());
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->origin, "built-in");
  EXPECT_EQ(tree->name, "Tree");
  EXPECT_TRUE(tree->model);
  EXPECT_FALSE(tree->library);
}

TEST_F(ModelLoader, AnUnknownNameOrANameThatIsAPathIsNoModel) {
  std::vector<fs::path> path{folderWith("trusted")};
  EXPECT_FALSE(loadModel("Nope", path, builtinModels()));
  EXPECT_FALSE(loadModel("../trusted/Sun", path, builtinModels()));
  EXPECT_FALSE(loadModel("", path, builtinModels()));
  EXPECT_FALSE(loadModel("Sun", std::vector<fs::path>{}, builtinModels())) << "not in a folder searched";
}

TEST_F(ModelLoader, TheExampleLibraryLoadsFromATrustedFolderAndRuns) {
  fs::path folder = folderWith("trusted");
  auto sun = loadModel("Sun", std::vector<fs::path>{dir_ / "empty", folder}, builtinModels());
  ASSERT_TRUE(sun);
  EXPECT_EQ(sun->origin, (folder / "libdeco-model-Sun.so").string());
  EXPECT_TRUE(sun->library);
  CommandList drawn;
  Recorder api(drawn);
  ModelContext context;
  context.size = {200, 100, 0};
  sun->model->run({{"rays", 8.0}}, context, api);
  size_t polygons = 0, circles = 0;
  for (size_t i = 0; i < drawn.data.size(); i += commandLength(drawn.data, i)) {
    polygons += static_cast<Op>(static_cast<int>(drawn.data[i])) == Op::Polygon;
    circles += static_cast<Op>(static_cast<int>(drawn.data[i])) == Op::Circle;
  }
  EXPECT_EQ(polygons, 8u);
  EXPECT_EQ(circles, 1u);
  // The SDK's parameter readers work inside the library too.
  try {
    sun->model->run({{"rays", 2.0}}, context, api);
    ADD_FAILURE() << "rays 2 was accepted";
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "rays: expected a number from 3 to 64, got 2");
  }
}

TEST_F(ModelLoader, ALibraryOthersCouldReplaceIsRefused) {
  fs::path shared = folderWith("shared");
  ::chmod(shared.c_str(), 0757);
  std::string e = failure("Sun", {shared});
  EXPECT_NE(e.find("model Sun: " + (shared / "libdeco-model-Sun.so").string() + " is not loaded"), std::string::npos) << e;
  EXPECT_NE(e.find(shared.string() + " is writable by other users"), std::string::npos) << e;

  fs::path open = folderWith("open");
  ::chmod((open / "libdeco-model-Sun.so").c_str(), 0757);
  e = failure("Sun", {open});
  EXPECT_NE(e.find("libdeco-model-Sun.so is writable by other users"), std::string::npos) << e;
}

TEST_F(ModelLoader, ALibraryOfAnotherNameOrNoLibraryIsNamed) {
  fs::path folder = folderWith("renamed", "libdeco-model-Moon.so");
  std::string e = failure("Moon", {folder});
  EXPECT_NE(e.find("provides the model Sun, not Moon"), std::string::npos) << e;

  fs::path junk = dir_ / "junk";
  fs::create_directories(junk);
  fs::copy_file(fs::path(DECO_SOURCE_DIR) / "README.md", junk / "libdeco-model-Junk.so");
  e = failure("Junk", {junk});
  EXPECT_NE(e.find("model Junk: cannot load " + (junk / "libdeco-model-Junk.so").string()), std::string::npos) << e;
}

}  // namespace
}  // namespace deco
