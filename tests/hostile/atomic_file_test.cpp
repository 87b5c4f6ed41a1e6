// Issue 12, item 11: the temporary file behind an output (`<out>.tmp-…`) was opened following
// symlinks, so a link planted at its predictable name made a run overwrite another file. It is
// now created exclusively, never through a link, under a name not taken yet.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/test_folder.h"
#include "core/atomic_file.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = makeTestFolder();
    std::ofstream(victim()) << "precious";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path victim() const { return dir_ / "victim"; }
  fs::path dir_;
};

TEST_F(AtomicOutput, ALinkPlantedAtTheOldTemporaryNameIsNotWrittenThrough) {
  fs::path out = dir_ / "out.svg";
  fs::create_symlink(victim(), out.string() + ".tmp-" + std::to_string(::getpid()));  // the name it used to take
  writeFileAtomically(out, "new");
  EXPECT_EQ(slurp(victim()), "precious");
  EXPECT_EQ(slurp(out), "new");
  EXPECT_TRUE(fs::is_symlink(out.string() + ".tmp-" + std::to_string(::getpid()))) << "the planted link is left alone";
}

TEST_F(AtomicOutput, TheTemporaryFileIsNewAndNoLink) {
  fs::path out = dir_ / "out.png";
  AtomicFile file(out);
  fs::path tmp = file.temporaryPath();
  EXPECT_EQ(tmp.parent_path(), dir_);
  EXPECT_TRUE(tmp.filename().string().starts_with("out.png.tmp-" + std::to_string(::getpid()) + "-")) << tmp;
  EXPECT_FALSE(fs::is_symlink(tmp));
  EXPECT_TRUE(fs::is_regular_file(tmp));
  EXPECT_EQ(fs::file_size(tmp), 0u);
  // Another at the same path gets another name.
  AtomicFile second(out);
  EXPECT_NE(second.temporaryPath(), tmp);
}

TEST_F(AtomicOutput, ALinkAtTheOutputItselfIsReplacedNotFollowed) {
  fs::path out = dir_ / "out.svg";
  fs::create_symlink(victim(), out);
  writeFileAtomically(out, "new");
  EXPECT_EQ(slurp(victim()), "precious");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_EQ(slurp(out), "new");
}

TEST_F(AtomicOutput, TheModeIs0666LessTheUmaskAndAFailureLeavesNothing) {
  mode_t old = ::umask(027);
  writeFileAtomically(dir_ / "a.txt", "x");
  ::umask(old);
  EXPECT_EQ(fs::status(dir_ / "a.txt").permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  {
    AtomicFile abandoned(dir_ / "b.txt");
    abandoned.write("half");
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2) << "victim and a.txt only";
  EXPECT_THROW(writeFileAtomically(dir_ / "no-folder" / "c.txt", "x"), std::runtime_error);
}

// The watchdog ends a runaway with _exit, destructors unrun: it removes the temporary file of an
// output being written first (removeUnfinishedOutputs), so not even a <out>.tmp-* is left.
TEST_F(AtomicOutput, UnfinishedOutputsAreRemovedBeforeAnAbruptExit) {
  AtomicFile writing(dir_ / "out.svg");
  writing.write("<svg");
  AtomicFile done(dir_ / "done.svg");
  done.write("<svg/>");
  done.commit();
  ASSERT_TRUE(fs::exists(writing.temporaryPath()));
  removeUnfinishedOutputs();
  EXPECT_FALSE(fs::exists(writing.temporaryPath()));
  EXPECT_EQ(slurp(dir_ / "done.svg"), "<svg/>");  // a committed output stays
  EXPECT_FALSE(fs::exists(dir_ / "out.svg"));
}

}  // namespace
}  // namespace deco::test
