// Issue 16, start-up: the rewrite cache (script/rewrite_cache.h) runs what its files say, so a
// cache folder is untrusted input. Only a folder and entries of this user, writable by no one
// else, no links, well-formed and for the very file name, rewriter and text asked about, are
// used; anything else is a miss (the file is rewritten) or turns the cache off. Each test first
// shows that the entry is found as planted, so that the refusal is the defence's doing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "../support/read_file.h"
#include "../support/test_folder.h"
#include "script/rewrite_cache.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kName = "/scriptals/tree.js";
constexpr const char* kSource = "var a = b + c;\n";
const RewrittenFile kForged{"globalThis.forged = true;\n", "[]"};

class HostileRewriteCache : public ::testing::Test {
 protected:
  void SetUp() override { root_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(root_); }
  fs::path folder() const { return root_ / "opendeco"; }
  // The one entry in the folder (after a store).
  fs::path entry() const {
    for (const auto& e : fs::directory_iterator(folder()))
      if (e.path().extension() == ".rewrite") return e.path();
    ADD_FAILURE() << "no entry";
    return {};
  }
  // Plants kForged as the entry of kName and kSource, and checks that it is found as it is.
  fs::path plant() {
    RewriteCache cache(folder());
    cache.store(kName, kSource, kForged);
    std::optional<RewrittenFile> found = cache.find(kName, kSource);
    EXPECT_TRUE(found && found->code == kForged.code && found->map == kForged.map) << "the planted entry is found";
    return entry();
  }
  bool found() const { return RewriteCache(folder()).find(kName, kSource).has_value(); }
  fs::path root_;
};

TEST_F(HostileRewriteCache, AnEntryOthersMayWriteIsNotUsed) {
  fs::path e = plant();
  fs::permissions(e, fs::perms::others_write, fs::perm_options::add);
  EXPECT_FALSE(found());
  fs::permissions(e, fs::perms::others_write | fs::perms::group_write, fs::perm_options::replace);
  EXPECT_FALSE(found());
}

TEST_F(HostileRewriteCache, AnEntryThatIsALinkIsNotFollowed) {
  fs::path e = plant();
  fs::rename(e, root_ / "elsewhere");
  fs::create_symlink(root_ / "elsewhere", e);
  EXPECT_FALSE(found());
}

TEST_F(HostileRewriteCache, AnEntryOfAnotherUserIsNotUsed) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a file to another user needs root";
  fs::path e = plant();
  ASSERT_EQ(::chown(e.c_str(), 65534, 65534), 0);
  EXPECT_FALSE(found());
}

TEST_F(HostileRewriteCache, AFolderOthersMayWriteTurnsTheCacheOff) {
  plant();
  fs::permissions(folder(), fs::perms::others_write, fs::perm_options::add);
  RewriteCache cache(folder());
  EXPECT_FALSE(cache.enabled());
  EXPECT_FALSE(cache.find(kName, kSource));
  cache.store("/other.js", kSource, kForged);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(folder())) files += !e.is_directory();
  EXPECT_EQ(files, 1u) << "nothing is written into it either";
}

TEST_F(HostileRewriteCache, AFolderThatIsALinkTurnsTheCacheOff) {
  plant();
  fs::rename(folder(), root_ / "real");
  fs::create_symlink(root_ / "real", folder());
  EXPECT_FALSE(RewriteCache(folder()).enabled());
  EXPECT_FALSE(found());
}

TEST_F(HostileRewriteCache, AFolderOfAnotherUserTurnsTheCacheOff) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a folder to another user needs root";
  plant();
  ASSERT_EQ(::chown(folder().c_str(), 65534, 65534), 0);
  EXPECT_FALSE(RewriteCache(folder()).enabled());
}

TEST_F(HostileRewriteCache, AnEntryForAnotherTextOrAnotherFileIsAMiss) {
  fs::path e = plant();
  RewriteCache cache(folder());
  EXPECT_FALSE(cache.find(kName, "var a = b - c;\n")) << "the file changed";
  // Another file's entry put under this file's name (its header names the other key).
  cache.store("/scriptals/other.js", kSource, kForged);
  fs::path other;
  for (const auto& f : fs::directory_iterator(folder()))
    if (f.path() != e) other = f.path();
  ASSERT_FALSE(other.empty());
  fs::rename(other, e);
  EXPECT_FALSE(cache.find(kName, kSource));
}

TEST_F(HostileRewriteCache, AMalformedEntryIsAMissAndIsReplacedByTheNextStore) {
  fs::path e = plant();
  const std::string good = readFile(e);
  // The magic line, then "KEY SOURCE-SHA256 CODE-BYTES MAP-BYTES", then code and map.
  size_t lineStart = good.find('\n') + 1, lineEnd = good.find('\n', lineStart);
  std::string line = good.substr(lineStart, lineEnd - lineStart);
  std::string digests = line.substr(0, line.find(' ', line.find(' ') + 1));
  auto withSizes = [&](const std::string& sizes) {
    return good.substr(0, lineStart) + digests + " " + sizes + good.substr(lineEnd);
  };
  const std::string code = std::to_string(kForged.code.size()), map = std::to_string(kForged.map.size());
  ASSERT_EQ(withSizes(code + " " + map), good);
  for (const std::string& bad : {
           good.substr(0, good.size() - 1),                    // truncated
           good + "x",                                         // trailing bytes
           "X" + good.substr(1),                               // another magic
           good.substr(0, lineEnd + 1),                        // no body
           std::string(),                                      // empty
           withSizes("99999999999999999999 " + map),           // an absurd length
           withSizes("-1 " + map),                             // not a number
           withSizes(code + map),                              // one number
           withSizes(code + " " + std::to_string(kForged.map.size() + 1)),  // more than there is
       }) {
    { std::ofstream(e, std::ios::binary | std::ios::trunc) << bad; }
    fs::permissions(e, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    EXPECT_FALSE(found()) << "entry: " << bad;
  }
  RewriteCache(folder()).store(kName, kSource, kForged);
  EXPECT_EQ(readFile(e), good);
}

TEST_F(HostileRewriteCache, AnEntryLargerThanItsCapIsNotRead) {
  fs::path e = plant();
  fs::resize_file(e, 200u << 20);  // sparse: past the cap, whatever its header says
  EXPECT_FALSE(found());
}

// The variables, set for one test and put back after it.
class CacheVariables : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kNames)
      if (const char* v = std::getenv(name)) saved_[name] = v;
  }
  void TearDown() override {
    for (const char* name : kNames) {
      auto it = saved_.find(name);
      if (it == saved_.end()) ::unsetenv(name);
      else ::setenv(name, it->second.c_str(), 1);
    }
  }
  static constexpr const char* kNames[] = {"XDG_CACHE_HOME", "HOME", "DECO_NO_CACHE"};
  std::map<std::string, std::string> saved_;
};

TEST_F(CacheVariables, OnlyAnAbsoluteCacheHomeCounts) {
  ::unsetenv("DECO_NO_CACHE");
  ::setenv("XDG_CACHE_HOME", "relative/cache", 1);
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(RewriteCache::userFolder(), fs::path("/home/someone/.cache/opendeco"));
  ::setenv("XDG_CACHE_HOME", "/var/cache/me", 1);
  EXPECT_EQ(RewriteCache::userFolder(), fs::path("/var/cache/me/opendeco"));
  ::setenv("HOME", "relative", 1);
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(RewriteCache::userFolder(), std::nullopt);
  ::setenv("HOME", "/home/someone", 1);
  ::setenv("DECO_NO_CACHE", "1", 1);
  EXPECT_EQ(RewriteCache::userFolder(), std::nullopt);
}

}  // namespace
}  // namespace deco::test
