// Issue 12, item 3: a scriptal reads only under its own folder, the files named on the command
// line and the folders allowed (--allow-read; the studio: its library roots and the session's
// folder), and writes only where the user allowed (--allow-write; the studio: the session's
// folder). Paths are checked with every symlink resolved: absolute paths, `../` and links out of
// a folder are refused, with a message naming the call, the path and the rule. Each of the
// scriptal's file calls is tried: Engine.evalFile, Engine.loadGeometry, Geometry.load, Image.load,
// Image.save, MeshLoader.load, EnvironmentCollision.setBoundary(file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../script/script_test_support.h"
#include "../support/deco_cli.h"
#include "core/file_policy.h"
#include "image/image.h"
#include "studio/library_roots.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

constexpr const char* kSvg = R"(<svg xmlns="http://www.w3.org/2000/svg"><rect width="1" height="1"/></svg>)";
constexpr const char* kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// A folder of the tool (tool/: the scriptal's folder) and a folder outside it (secret/) with the
// same files in each: s.js, s.svg, s.obj, s.png; tool/out/ is where writing is allowed; links
// from inside tool/ lead out to secret/.
void writeFiles(const fs::path& folder) {
  fs::create_directories(folder);
  std::ofstream(folder / "s.js") << "var evaluated = (typeof evaluated === 'number' ? evaluated : 0) + 1;\n";
  std::ofstream(folder / "s.svg") << kSvg;
  std::ofstream(folder / "s.obj") << kObj;
  Image(2, 2).save(folder / "s.png");
}

void plantTree(const fs::path& root) {
  writeFiles(root / "tool");
  writeFiles(root / "secret");
  fs::create_directories(root / "tool" / "out");
  for (const char* name : {"s.js", "s.svg", "s.obj", "s.png"})
    fs::create_symlink(root / "secret" / name, root / "tool" / (std::string("link-") + name));
  fs::create_directory_symlink(root / "secret", root / "tool" / "linkdir");
  fs::create_symlink(root / "secret" / "victim.png", root / "tool" / "out" / "link.png");
}

// Each call that reads: the JS before and after the file name, the extension of the file it
// reads, and the call as its refusal names it.
struct ReadCall {
  const char *before, *after, *extension, *name;
  std::string js(const std::string& file) const { return before + ("'" + file + "'") + after; }
};
const ReadCall kReadCalls[] = {
    {"Engine.evalFile(", ")", ".js", "Engine.evalFile"},
    {"Engine.loadGeometry(", ")", ".svg", "Geometry.load"},  // Engine.loadGeometry is new Geometry().load
    {"new Geometry().load(", ")", ".obj", "Geometry.load"},
    {"new Image(", ")", ".png", "Image.load"},
    {"MeshLoader.load(", ", 'V', Engine, Topology)", ".obj", "MeshLoader.load"},
    {"EnvironmentCollision.setBoundary(", ")", ".svg", "EnvironmentCollision.setBoundary"}};
constexpr const char* kPrelude =
    "function V(p) { this.frame = new Frame3(); }\n"
    "Engine.loadUserObject('MeshLoader');\n"
    "Engine.addEnvironment('Collision');\n";

class FilePolicyScript : public ScriptTest {
 protected:
  void SetUp() override {
    grantTestFolder_ = false;
    ScriptTest::SetUp();
    root_ = fs::path(path("root"));
    plantTree(root_);
    RuntimeOptions options;
    options.files.allowReadingFolder(root_ / "tool");
    options.files.allowWritingFolder(root_ / "tool" / "out");
    options.files.setHints("use --allow-read DIR", "use --allow-write DIR");
    start(options);
    runtime().load(write("root/tool/t.js", kPrelude));
  }
  // The message of the scriptal error `code` raises (run as tool/inline code).
  std::string error(const std::string& code) {
    return firstLine(failure<ScriptError>([&] { runtime().evaluate(code, (root_ / "tool" / "inline.js").string()); }));
  }
  void works(const std::string& code) {
    EXPECT_NO_THROW(runtime().evaluate(code, (root_ / "tool" / "inline.js").string())) << code;
  }
  fs::path root_;
};

TEST_F(FilePolicyScript, EachReadingCallRefusesPathsOutOfTheScriptalsFolder) {
  for (const ReadCall& call : kReadCalls) {
    std::string ext = call.extension;
    std::string secret = (root_ / "secret" / ("s" + ext)).string();
    for (const std::string& file : {secret, "../secret/s" + ext, "link-s" + ext, "linkdir/s" + ext, "./../tool/../secret/s" + ext}) {
      std::string message = error(call.js(file));
      EXPECT_TRUE(contains(message, std::string(call.name) + ": ")) << call.name << " " << file << ": " << message;
      EXPECT_TRUE(contains(message, file)) << "names the path as given\n" << message;
      EXPECT_TRUE(contains(message, secret)) << "names where it leads\n" << message;
      EXPECT_TRUE(contains(message, "not in a folder or file this scriptal may read (allowed: " +
                                        (root_ / "tool").string() + "; use --allow-read DIR)"))
          << message;
    }
    works(call.js("s" + ext));  // its own folder
    works(call.js((root_ / "tool" / ("s" + ext)).string()));
  }
}

TEST_F(FilePolicyScript, SystemFilesAreRefused) {
  EXPECT_TRUE(contains(error("Engine.evalFile('/etc/passwd')"), "Engine.evalFile: /etc/passwd: not in a folder"));
  EXPECT_TRUE(contains(error("new Image('/usr/share/pixmaps/debian-logo.png')"), "Image.load: /usr/share/pixmaps/debian-logo.png: not in"));
}

TEST_F(FilePolicyScript, ImageSaveWritesOnlyIntoAllowedFolders) {
  works("var img = new Image('s.png');");
  const std::string rule = "not in a folder this scriptal may write (allowed: " + (root_ / "tool" / "out").string() +
                           "; use --allow-write DIR)";
  for (const std::string& file : {std::string("/tmp/deco-file-policy.png"), std::string("s2.png"),
                                  std::string("out/../s2.png"), std::string("out/link.png"), std::string("linkdir/x.png")}) {
    std::string message = error("img.save('" + file + "')");
    EXPECT_TRUE(contains(message, "Image.save: ")) << message;
    EXPECT_TRUE(contains(message, file)) << message;
    EXPECT_TRUE(contains(message, rule)) << message;
  }
  EXPECT_FALSE(fs::exists("/tmp/deco-file-policy.png"));
  EXPECT_FALSE(fs::exists(root_ / "secret" / "victim.png")) << "not written through the link";
  EXPECT_TRUE(contains(error("img.save('out')"), "Image.save: " + (root_ / "tool" / "out").string() + ": not in"))
      << "the folder itself is no file to write";
  works("img.save('out/copy.png');");
  EXPECT_TRUE(fs::is_regular_file(root_ / "tool" / "out" / "copy.png"));
}

TEST_F(FilePolicyScript, ADefaultPolicyGrantsNothing) {
  grantTestFolder_ = false;
  start();
  std::string file = (root_ / "tool" / "s.svg").string();
  std::string message = firstLine(failure<ScriptError>([&] { run("Engine.loadGeometry('" + file + "')"); }));
  EXPECT_TRUE(contains(message, "Geometry.load: " + file + ": not in a folder or file this scriptal may read (allowed: none)"))
      << message;
}

TEST(FilePolicy, FoldersFilesAndLinks) {
  fs::path root = makeTestFolder();
  plantTree(root);
  FilePolicy policy;
  policy.allowReadingFolder(root / "tool" / "");  // a trailing separator is the same folder
  policy.allowReadingFile(root / "secret" / "s.svg");
  EXPECT_TRUE(policy.mayRead(root / "tool" / "s.js"));
  EXPECT_TRUE(policy.mayRead(root / "tool" / "out" / "none-yet.png"));
  EXPECT_TRUE(policy.mayRead(root / "tool"));
  EXPECT_TRUE(policy.mayRead(root / "secret" / "s.svg"));
  EXPECT_TRUE(policy.mayRead(root / "tool" / "linkdir" / "s.svg")) << "leads to a file granted by name";
  EXPECT_FALSE(policy.mayRead(root / "secret" / "s.js"));
  EXPECT_FALSE(policy.mayRead(root / "tool" / "link-s.js"));
  EXPECT_FALSE(policy.mayRead(root / "tool" / ".." / "secret" / "s.obj"));
  EXPECT_FALSE(policy.mayRead(root / "tool-sibling" / "s.js")) << "a name that begins like the folder's is not in it";
  EXPECT_FALSE(policy.mayWrite(root / "tool" / "s.png")) << "reading grants no writing";
  policy.allowWritingFolder(root / "tool" / "out");
  EXPECT_TRUE(policy.mayWrite(root / "tool" / "out" / "new.png"));
  EXPECT_FALSE(policy.mayWrite(root / "tool" / "out"));
  EXPECT_FALSE(policy.mayWrite(root / "tool" / "out" / "link.png"));
  try {
    policy.checkWrite(root / "tool" / "out" / "link.png", "Image.save");
    ADD_FAILURE() << "no refusal";
  } catch (const FileRefused& e) {
    EXPECT_EQ(std::string(e.what()), "Image.save: " + (root / "tool" / "out" / "link.png").string() + " (that is " +
                                         (root / "secret" / "victim.png").string() +
                                         "): not in a folder this scriptal may write (allowed: " +
                                         (root / "tool" / "out").string() + ")");
  }
  fs::remove_all(root);
}

// ---- the hosts ---------------------------------------------------------------------------------

TEST(FilePolicy, TheStudioReadsItsRootsAndTheSessionFolderAndWritesOnlyThere) {
  fs::path root = makeTestFolder();
  plantTree(root);
  LibraryRoots roots({root / "tool"});
  fs::path session = root / "session-not-made-yet";
  FilePolicy policy = studioFilePolicy(roots, session);
  EXPECT_TRUE(policy.mayRead(root / "tool" / "s.svg"));
  EXPECT_TRUE(policy.mayRead(session / "dropped.js"));
  EXPECT_FALSE(policy.mayRead(root / "secret" / "s.svg"));
  EXPECT_FALSE(policy.mayRead(root / "tool" / "link-s.png"));
  EXPECT_TRUE(policy.mayWrite(session / "saved.png"));
  EXPECT_FALSE(policy.mayWrite(root / "tool" / "saved.png")) << "the library is not written";
  try {
    policy.checkWrite("/tmp/x.png", "Image.save");
    ADD_FAILURE() << "no refusal";
  } catch (const FileRefused& e) {
    EXPECT_TRUE(contains(e.what(), "the studio writes only in the session's folder " + session.string())) << e.what();
  }
  fs::remove_all(root);
}

class FilePolicyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = makeTestFolder();
    plantTree(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void scriptal(const std::string& text) { std::ofstream(root_ / "tool" / "t.js") << text; }
  CliRun deco(const std::string& args) { return runDeco(root_ / "tool", args, root_, 120); }
  fs::path root_;
};

TEST_F(FilePolicyCli, ImageSaveNeedsAllowWrite) {
  scriptal("new Image('s.png').save('/tmp/deco-cli-policy.png');\n");
  CliRun r = deco("run t.js -o out/t.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "Image.save: /tmp/deco-cli-policy.png: not in a folder this scriptal may write "
                              "(allowed: none; use --allow-write DIR)"))
      << r.err;
  EXPECT_FALSE(fs::exists("/tmp/deco-cli-policy.png"));
  EXPECT_FALSE(fs::exists(root_ / "tool" / "out" / "t.svg")) << "no output after a failed run";

  fs::create_directories(root_ / "allowed");
  scriptal("new Image('s.png').save('" + (root_ / "allowed" / "copy.png").string() + "');\n");
  r = deco("run t.js -o out/t.svg --allow-write ../allowed");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(root_ / "allowed" / "copy.png"));
  r = deco("run t.js -o out/t.svg --allow-write ../nowhere");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--allow-write ../nowhere: not a folder")) << r.err;
}

TEST_F(FilePolicyCli, ReadingOutsideNeedsAllowReadOrTheFileNamedOnTheCommandLine) {
  scriptal("Engine.evalFile('../secret/s.js');\n");
  for (const char* command : {"run t.js -o out/t.svg", "check t.js"}) {
    CliRun r = deco(command);
    EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "Engine.evalFile: ../secret/s.js (that is " + (root_ / "secret" / "s.js").string() +
                                    "): not in a folder or file this scriptal may read (allowed: " +
                                    (root_ / "tool").string() + ", " +
                                    fs::canonical(fs::path(DECO_SOURCE_DIR) / "scriptals").string() +
                                    "; use --allow-read DIR)"))
        << r.err;
  }
  EXPECT_EQ(deco("run t.js -o out/t.svg --allow-read ../secret").exitCode, 0);
  EXPECT_EQ(deco("check --allow-read ../secret --allow-read . t.js").exitCode, 0) << "one folder per option";

  // --boundary names a file outside the folder: the scriptal is handed it.
  scriptal("Engine.exposeGeometry('shape', function (g) { Engine.message('got ' + g.getValue(kGetBoundingBox)); });\n");
  CliRun r = deco("run t.js -o out/t.svg --boundary ../secret/s.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "got ")) << r.err;
}

TEST_F(FilePolicyCli, FillReadsItsNamedInputsAndTheScriptalsFolder) {
  // --path files reach the scriptal through Engine.loadGeometry: named on the command line,
  // they are readable; the pattern scriptal may not read a sibling of them.
  scriptal("var p = RenderAPI.getParameter(kpsSelectedPaths); Engine.message('paths ' + p.length);\n");
  CliRun r = deco("fill t.js --pattern ../secret/s.png --size 4x4 -o out/f.png --path ../secret/s.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "paths 1")) << r.err;
  scriptal("Engine.loadGeometry('../secret/s.obj');\n");
  r = deco("fill t.js --pattern ../secret/s.png --size 4x4 -o out/f.png --path ../secret/s.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "Geometry.load: ../secret/s.obj")) << r.err;
}

}  // namespace
}  // namespace deco::test
