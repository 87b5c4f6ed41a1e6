// Issue 12, items 7 and 10: an input that is no regular file — a FIFO (which blocked a plain open
// forever), /dev/zero (read past 6 GB), a directory (`deco run /tmp` exited 0) — or one over its
// kind's size cap is refused at once with a message naming it: exit code 2 for the command
// line's inputs, a scriptal error for the scriptal's own calls. Every run here is ended by
// timeout(1) after 20 s, and each must finish in a few.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"
#include "core/regular_file.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

constexpr int kTimeout = 20;

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = makeTestFolder();
    fs::create_directories(work());
    // FIFOs without a writer, and /dev/zero under a shape's name (the extension picks the reader).
    for (const char* name : {"fifo", "fifo.svg", "fifo.obj"}) ASSERT_EQ(::mkfifo((work() / name).c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", work() / "zero.svg");
    std::ofstream(work() / "t.js") << "Engine.message('ran');\n";
    std::ofstream(work() / "fill.js") << "Engine.message('ran');\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path work() const { return root_ / "work"; }

  // Runs deco and checks that it failed with `exitCode` within a few seconds, naming `part`.
  void refused(const std::string& args, int exitCode, const std::string& part) {
    auto start = std::chrono::steady_clock::now();
    CliRun r = runDeco(work(), args, root_, kTimeout);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, exitCode) << "deco " << args << "\n" << r.err;
    EXPECT_LT(seconds, 10) << "deco " << args;
    EXPECT_TRUE(contains(r.err, part)) << "deco " << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(work() / "out.svg") || fs::exists(work() / "out.png")) << "deco " << args;
  }

  fs::path root_;
};

TEST_F(InputFile, AFifoOrADeviceAsTheScriptal) {
  refused("run fifo -o out.svg", 2, "fifo: is a FIFO (named pipe), not a regular file (a scriptal must be one)");
  refused("check fifo", 2, "fifo: is a FIFO (named pipe)");
  refused("run /dev/zero -o out.svg", 2, "/dev/zero: is a character device, not a regular file (a scriptal must be one)");
  refused("check /dev/zero", 2, "/dev/zero: is a character device");
}

TEST_F(InputFile, ADirectoryAsTheScriptal) {
  refused("run /tmp -o out.svg", 2, "/tmp: is a directory, not a scriptal");
  refused("check /tmp", 2, "/tmp: is a directory, not a scriptal");
  refused("check .", 2, ".: is a directory, not a scriptal");
}

TEST_F(InputFile, AFifoOrADeviceAsAnInputOfTheCommandLine) {
  for (const char* file : {"fifo", "/dev/zero"}) {
    std::string f = file;
    refused("fill fill.js --pattern " + f + " --size 4x4 -o out.png", 2, "--pattern " + f + ": is a");
    refused("run t.js -o out.svg --events " + f, 2, f + ": is a");
  }
  std::ofstream(work() / "events.json") << R"({"deco-events": 1, "seed": 1, "events": []})";
  for (const char* shape : {"fifo.svg", "zero.svg"}) {
    std::string f = shape;
    refused("run t.js -o out.svg --boundary " + f, 2, "--boundary " + f);
    refused("run t.js -o out.svg --events events.json --boundary " + f, 2, f + ": is a");
  }
}

TEST_F(InputFile, AFifoOrADeviceInTheScriptalsCalls) {
  const std::pair<std::string, std::string> calls[] = {
      {"Engine.evalFile('fifo')", "fifo: is a FIFO (named pipe)"},
      {"Engine.loadGeometry('fifo.svg')", "fifo.svg: is a FIFO (named pipe)"},
      {"new Geometry().load('fifo.obj')", "fifo.obj: is a FIFO (named pipe)"},
      {"new Image('fifo')", "fifo: is a FIFO (named pipe)"},
      {"Engine.loadUserObject('MeshLoader'); MeshLoader.load('fifo.obj', 'V', Engine, Topology)", "fifo.obj: is a FIFO"},
      {"Engine.evalFile('/dev/zero')", "/dev/zero: is a character device"},
      {"new Image('/dev/zero')", "/dev/zero: is a character device"},
      {"Engine.loadGeometry('zero.svg')", "zero.svg: is a character device"}};
  for (const auto& [call, part] : calls) {
    std::ofstream(work() / "t.js") << "function V() {}\n" << call << ";\n";
    // /dev may be read, so what stops the call is the file's kind, not the file policy.
    refused("run t.js -o out.svg --allow-read /dev", 1, part);
  }
}

TEST_F(InputFile, AFolderInTheScriptalsCalls) {
  fs::create_directories(work() / "lib");
  std::ofstream(work() / "t.js") << "Engine.evalFile('lib');\n";
  refused("run t.js -o out.svg", 1, "lib: is a directory, not a scriptal");
  std::ofstream(work() / "t.js") << "Engine.evalFile('/tmp');\n";
  refused("run t.js -o out.svg --allow-read /tmp", 1, "/tmp: is a directory, not a scriptal");
}

TEST(RegularFile, ReadsARegularFileAndRefusesTheRest) {
  fs::path dir = makeTestFolder();
  std::ofstream(dir / "a.svg") << "<svg/>";
  EXPECT_EQ(readRegularFile(dir / "a.svg", kSvgFile), "<svg/>");
  ASSERT_EQ(::mkfifo((dir / "p").c_str(), 0600), 0);
  auto problem = [&](const fs::path& p, const FileKind& kind) {
    try {
      readRegularFile(p, kind);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(problem(dir / "p", kEventsFile), (dir / "p").string() + ": is a FIFO (named pipe), not a regular file (an events file must be one)");
  EXPECT_EQ(problem("/dev/zero", kImageFile), "/dev/zero: is a character device, not a regular file (an image must be one)");
  EXPECT_EQ(problem(dir, kObjFile), dir.string() + ": is a directory, not an OBJ file");
  EXPECT_EQ(problem(dir / "none.js", kScriptalFile), (dir / "none.js").string() + ": cannot read the scriptal: No such file or directory");
  // Over the cap: a sparse file one byte longer than a scriptal may be (no disk space used).
  { std::ofstream(dir / "big.js"); }
  fs::resize_file(dir / "big.js", kScriptalFile.maxBytes + 1);
  EXPECT_EQ(problem(dir / "big.js", kScriptalFile), (dir / "big.js").string() + ": the scriptal is larger than the 16 MiB a scriptal may have");
  std::string why;
  auto head = readRegularFile(dir / "big.js", FileKind{"scriptal", "a", 10}, why, true);
  ASSERT_TRUE(head) << why;
  EXPECT_EQ(head->size(), 10u) << "a prefix read stops at the cap";
  fs::remove_all(dir);
}

TEST(RegularFile, AFileOfProcWithoutASizeIsReadToItsEnd) {
  EXPECT_FALSE(readRegularFile("/proc/self/status", kEventsFile).empty());
}

}  // namespace
}  // namespace deco::test
