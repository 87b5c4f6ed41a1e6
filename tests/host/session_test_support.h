// Shared fixture of the plug-in layer's tests (tests/host/*_test.cpp): a fresh temporary folder
// per test for scriptal and shape files, a Session whose log is captured, pointer-event
// helpers (a stroke as a list of events) and the scene as SVG bytes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host/session.h"
#include "script/js_handles.h"
#include "script/runtime.h"
#include "render/svg_target.h"
#include "../support/test_folder.h"

namespace deco::test {

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = makeTestFolder();
  }
  void TearDown() override {
    session_.reset();
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  Session& open(const std::string& source, SessionOptions options = {}) {
    options.log = [this](LogLevel, const std::string& text) { logs_.push_back(text); };
    session_ = std::make_unique<Session>(std::move(options));
    session_->load(write("model.js", source));
    return *session_;
  }
  Session& session() { return *session_; }

  static GuiEvent event(GuiEvent::Type type, double x, double y, double pressure = 1) {
    GuiEvent e;
    e.type = type;
    e.position = {x, y, 0};
    e.pressure = pressure;
    return e;
  }
  // A straight stroke from (x0, y0) to (x1, y1): down, `moves` moves, up, with `steps`
  // simulation steps after each event.
  void stroke(double x0, double y0, double x1, double y1, int moves = 4, int steps = 1) {
    auto run = [&] {
      for (int i = 0; i < steps; ++i) session().step();
    };
    session().pointer(event(GuiEvent::Type::PointerDown, x0, y0));
    run();
    for (int i = 1; i <= moves; ++i) {
      double t = double(i) / moves;
      session().pointer(event(GuiEvent::Type::PointerMove, x0 + (x1 - x0) * t, y0 + (y1 - y0) * t));
      run();
    }
    session().pointer(event(GuiEvent::Type::PointerUp, x1, y1));
    run();
  }
  // The value of a JS expression in the session's context, as JSON.
  std::string js(const std::string& expression) const {
    JSContextRef ctx = session_->runtime().context();
    js::String code("JSON.stringify(" + expression + ")");
    JSValueRef exception = nullptr;
    JSValueRef v = JSEvaluateScript(ctx, code, nullptr, nullptr, 1, &exception);
    if (exception) return "exception: " + js::toString(ctx, exception);
    return js::toString(ctx, v);
  }
  std::string svg() const { return renderSvg(session_->scene(), OutputOptions{}); }

  std::filesystem::path dir_;
  std::unique_ptr<Session> session_;
  std::vector<std::string> logs_;
};

// A brush: the initial object adds a Tracer at each stroke, which adds a Dot at the Brush's
// mousepos each step while the button is down (z carries the pressure), then stops.
inline const char* kDotBrush = R"JS(
Engine.addEnvironment("Brush")
Engine.setSceneBBox(0, 10, 0, 10)
Engine.setParameter(kRunSimulation, 1)
var strokes = 0
function Dot(p, r) { this.p = p; this.r = r }
Dot.prototype.render = function (api) { api.Circle(this.p, this.r) }
function Tracer() {}
Tracer.prototype.produce = function () {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  if (!info.buttondown) return kDontCallAgain
  Engine.addModule(new Dot(new Vector3(info.mousepos.x, info.mousepos.y, 0), 0.1 + 0.05 * Math.random()))
}
Engine.setInitialObject({ produce: function () { strokes++; Engine.addModule(new Tracer()) } })
function GetUndoData() { return { strokes: strokes } }
function SetUndoData(data) { strokes = data.strokes }
)JS";

}  // namespace deco::test
