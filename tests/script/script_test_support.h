// Shared fixture of the script-layer tests (tests/script/*_test.cpp): an Engine and a
// ScriptRuntime whose log is captured, a fresh temporary folder per test for scriptal files, and
// helpers to write and load a scriptal, read a JS value, run a step into a Scene and count what
// it drew. Expected error positions are marked in the scriptal text with '@' (removed before
// the file is written), so a test states where the message must point instead of counting
// columns by hand.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/engine.h"
#include "render/command_list.h"
#include "render/scene.h"
#include "script/js_handles.h"
#include "script/runtime.h"
#include "../support/test_folder.h"

namespace deco::test {

class ScriptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = makeTestFolder();
    start();
  }
  void TearDown() override {
    runtime_.reset();
    engine_.reset();
    std::filesystem::remove_all(dir_);
  }

  // (Re)creates the engine and the runtime; the log always lands in logs_. Unless a test turned
  // grantTestFolder_ off, the scriptals may read and write the whole test folder, and read the
  // source tree (the shipped scriptals, tests/fixtures).
  void start(RuntimeOptions options = {}, EngineLimits limits = {}) {
    runtime_.reset();
    engine_ = std::make_unique<Engine>(limits);
    logs_.clear();
    if (grantTestFolder_) {
      options.files.allowReadingFolder(dir_);
      options.files.allowReadingFolder(DECO_SOURCE_DIR);
      options.files.allowWritingFolder(dir_);
    }
    options.log = [this](LogLevel level, const std::string& text) { logs_.emplace_back(level, text); };
    runtime_ = std::make_unique<ScriptRuntime>(*engine_, std::move(options));
  }

  static RuntimeOptions stepLimit(double seconds) {
    RuntimeOptions options;
    options.stepTimeLimitSeconds = seconds;
    return options;
  }

  Engine& engine() { return *engine_; }
  ScriptRuntime& runtime() { return *runtime_; }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes `text` to `name` in the test folder (creating subfolders); '@' marks the position an
  // error message must name, which where(name) then returns as "path:line:column" (1-based).
  std::string write(const std::string& name, std::string text) {
    size_t at = text.find('@');
    if (at != std::string::npos) {
      text.erase(at, 1);
      size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
      size_t lineStart = newline == std::string::npos ? 0 : newline + 1;
      int line = 1;
      for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
      marks_[name] = path(name) + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1);
    }
    std::filesystem::path file = dir_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string where(const std::string& name) const { return marks_.at(name); }

  void load(const std::string& name, const std::string& text) { runtime().load(write(name, text)); }
  // Runs statements as the file `inline.js` of the test folder (through the operator rewrite).
  void run(const std::string& source) { runtime().evaluate(source, path("inline.js")); }

  // The value of a JS expression (evaluated through the rewrite), as String(value) / a number.
  std::string eval(const std::string& expression) { return js::toString(ctx(), value(expression)); }
  double number(const std::string& expression) { return js::toNumber(ctx(), value(expression)); }

  // One engine step, drawn into scene_ (a new frame each step).
  void step() {
    recorder_.beginFrame();
    engine().step(recorder_);
  }
  // The opcodes of the last frame, in order, as recorded (a planar form as itself).
  std::vector<Op> frameOps() const {
    std::vector<Op> ops;
    const auto& d = scene_.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i)) ops.push_back(static_cast<Op>(static_cast<int>(d[i])));
    return ops;
  }
  // How many commands `op` the last frame holds (Op::BeginModule: the modules drawn), in either
  // spelling (Op::Line: Line and Line2D).
  size_t count(Op op) const {
    size_t n = 0;
    for (Op o : frameOps()) n += longForm(o) == op;
    return n;
  }

  // The message of the `E` that `f` throws; fails the test when it throws none.
  template <class E, class F>
  std::string failure(F&& f) {
    try {
      f();
    } catch (const E& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an exception";
    return "";
  }
  // The message of the exception the statement `statement` throws in JS, "" if none.
  std::string errorOf(const std::string& statement) {
    run("var caught = ''; try { " + statement + " } catch (e) { caught = String(e) }");
    return eval("caught");
  }
  static std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

  // After an error the host drops the failed modules; the same runtime must then load and run
  // another scriptal.
  void expectUsable() {
    engine().clearModules();
    load("after.js",
         "function After() {}\n"
         "After.prototype.produce = function () { return kDontCallAgain; };\n"
         "After.prototype.render = function (api) { api.Line(0, 0, 1, 1); };\n"
         "Engine.addModule(new After);\n");
    step();
    EXPECT_EQ(count(Op::Line), 1u) << "the runtime is not usable after the error";
  }

  std::vector<std::pair<LogLevel, std::string>> logs_;
  Scene scene_;
  bool grantTestFolder_ = true;

 private:
  JSContextRef ctx() { return runtime().context(); }
  JSValueRef value(const std::string& expression) {
    run("__decoTestValue = (" + expression + "\n);");
    return js::property(ctx(), JSContextGetGlobalObject(ctx()), "__decoTestValue");
  }

  std::filesystem::path dir_;
  std::map<std::string, std::string> marks_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<ScriptRuntime> runtime_;
  SceneRecorder recorder_{scene_};
};

}  // namespace deco::test
