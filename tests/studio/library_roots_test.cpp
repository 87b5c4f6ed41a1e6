// LibraryRoots (src/studio/library_roots.h): the one way a request path becomes a file, its
// percent-decoding and the library listing's titles.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "studio/library_roots.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

TEST(PercentDecode, DecodesOnceAndRefusesMalformedEscapes) {
  std::string out;
  EXPECT_TRUE(percentDecode("a%20b%2Fc", out));
  EXPECT_EQ(out, "a b/c");
  EXPECT_TRUE(percentDecode("%252e", out));
  EXPECT_EQ(out, "%2e") << "decoded once only";
  EXPECT_TRUE(percentDecode("%00", out));
  EXPECT_EQ(out, std::string(1, '\0'));
  EXPECT_FALSE(percentDecode("%2", out));
  EXPECT_FALSE(percentDecode("%", out));
  EXPECT_FALSE(percentDecode("%g0", out));
}

class LibraryRootsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("deco-roots-test-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "a" / "_private");
    fs::create_directories(root_ / ".hidden");
    std::ofstream(root_ / "a" / "one.js") << "// one.js — the first tool (an aside; with a semicolon), of a sentence that\n"
                                             "// goes on over a line. And a second sentence.\n//\n// More.\nvar x\n";
    std::ofstream(root_ / "a" / "four.js") << "// four.js — a long sentence\n// title: Four Ways\nvar w\n";
    std::ofstream(root_ / "a" / "_include.js") << "var included\n";
    fs::create_directories(root_ / "a" / "lib");
    std::ofstream(root_ / "a" / "lib" / "shared.js") << "// shared.js — included by one.js\nvar shared\n";
    std::ofstream(root_ / "a" / "_private" / "p.js") << "var p\n";
    std::ofstream(root_ / ".hidden" / "h.js") << "var h\n";
    std::ofstream(root_ / "two.js") << "\n  //   Two  \nvar y\n";
    std::ofstream(root_ / "three.js") << "var z // not a title\n";
    std::ofstream(root_ / "notes.txt") << "text\n";
    std::ofstream(root_ / "a" / "tile.png") << "not checked here";
    std::ofstream(root_ / "a" / "_private" / "hidden.png") << "";
    fs::create_symlink("/etc", root_ / "etc-link");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(LibraryRootsTest, ListsScriptalsWithTheirTitles) {
  LibraryRoots roots({root_});
  nlohmann::json library = roots.library();
  ASSERT_EQ(library["roots"].size(), 1u);
  std::vector<std::pair<std::string, std::string>> listed;
  for (auto& s : library["scriptals"]) listed.emplace_back(s["path"], s["title"]);
  EXPECT_EQ(listed, (std::vector<std::pair<std::string, std::string>>{
                        {"a/four.js", "Four Ways"},
                        {"a/one.js", "The first tool, of a sentence that goes on over a line"},
                        {"three.js", "three.js"},
                        {"two.js", "Two"}}));
  EXPECT_EQ(library["images"], nlohmann::json::parse(R"([{"path": "a/tile.png", "root": 0}])"));
}

TEST_F(LibraryRootsTest, GroupsTheLibraryByFolder) {
  LibraryRoots roots({root_, root_ / "a"});
  EXPECT_EQ(libraryGroup(roots, 0, "tools/vine-fill.js"), "Tools");
  EXPECT_EQ(libraryGroup(roots, 0, "tools/flower-brush.js"), "Tools");
  EXPECT_EQ(libraryGroup(roots, 0, "symmetry/wallpaper.js"), "Tools");
  EXPECT_EQ(libraryGroup(roots, 0, "fill/flower-fill.js"), "Fills");
  EXPECT_EQ(libraryGroup(roots, 0, "patterns/brick-fill.js"), "Patterns");
  EXPECT_EQ(libraryGroup(roots, 0, "paper/tree.js"), "Paper");
  EXPECT_EQ(libraryGroup(roots, 0, "api/menus.js"), "API");
  EXPECT_EQ(libraryGroup(roots, 0, "api/lib/spiral-helpers.js"), "API");
  EXPECT_EQ(libraryGroup(roots, 1, "one.js"), "a");
  EXPECT_EQ(roots.library()["scriptals"][0]["group"], "API");
}

TEST_F(LibraryRootsTest, AFillToolOpensWithTheShapesBesideItOrTheBlob) {
  fs::create_directories(root_ / "shapes");
  LibraryRoots roots({root_});
  EXPECT_EQ(defaultShapes(roots, 0, "a/one.js"), std::nullopt);
  std::ofstream(root_ / "shapes" / "blob.svg") << "<svg/>";
  EXPECT_EQ(defaultShapes(roots, 0, "a/one.js"), (std::pair<size_t, std::string>{0, "shapes/blob.svg"}));
  std::ofstream(root_ / "a" / "shapes.svg") << "<svg/>";
  EXPECT_EQ(defaultShapes(roots, 0, "a/one.js"), (std::pair<size_t, std::string>{0, "a/shapes.svg"}));
}

TEST_F(LibraryRootsTest, ResolvesInsideAndRefusesTheRest) {
  LibraryRoots roots({root_});
  EXPECT_EQ(roots.resolve(0, "a/one.js").status, Lookup::Found);
  EXPECT_EQ(roots.resolve(0, "a/one.js").file, fs::canonical(root_ / "a" / "one.js"));
  EXPECT_EQ(roots.resolve(0, "a/_include.js").status, Lookup::Found) << "left out of the list, still served";
  EXPECT_EQ(roots.resolve(0, "a/lib/shared.js").status, Lookup::Found) << "left out of the list, still served";
  EXPECT_EQ(roots.resolve(0, "a").status, Lookup::NotFound);
  EXPECT_EQ(roots.resolve(0, "a/none.js").status, Lookup::NotFound);
  EXPECT_EQ(roots.resolve(1, "a/one.js").status, Lookup::NotFound);
  for (const char* bad : {"", "/etc/passwd", "../x", "a/../a/one.js", "./two.js", "a//one.js", "a/", "a\\one.js",
                          "etc-link/passwd", "etc-link"})
    EXPECT_EQ(roots.resolve(0, bad).status, Lookup::Refused) << bad;
  EXPECT_EQ(roots.resolve(0, std::string("two.js\0.svg", 11)).status, Lookup::Refused);
}

TEST_F(LibraryRootsTest, ARootMustBeAFolder) {
  EXPECT_THROW(LibraryRoots({root_ / "two.js"}), std::invalid_argument);
  EXPECT_THROW(LibraryRoots({root_ / "missing"}), std::invalid_argument);
}

}  // namespace
}  // namespace deco
