// Test support for the engine tests (tests/engine/*_test.cpp): a native module whose produce and
// render are scripted per test and logged, a RenderAPI that writes every call as readable text
// (with line end points in world coordinates, so applied frames show), and a fixture that steps
// an engine and reports what happened.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/constants.h"
#include "engine/engine.h"
#include "engine/module.h"
#include "render/command_list.h"
#include "render/render_state.h"

namespace deco::test {

using Log = std::vector<std::string>;

class ProbeModule;

// What a ProbeModule does. Without a function, produce and render do nothing else than being
// logged and return produceResult / renderResult.
struct Behaviour {
  std::function<CallResult(Engine&, ProbeModule&)> produce = {};
  std::function<CallResult(RenderAPI&)> draw = {};
  CallResult produceResult = CallResult::CallAgain;
  CallResult renderResult = CallResult::CallAgain;
  bool hasProduce = true;
  bool hasRender = true;
  std::optional<Frame> frame = {};
};

// Logs "produce <label>" and "render <label>" into a shared log, then does its Behaviour.
class ProbeModule : public NativeModule {
 public:
  ProbeModule(std::string label, Log& log, Behaviour behaviour)
      : label_(std::move(label)), log_(&log), b_(std::move(behaviour)) {
    frame = b_.frame;
  }

  ModuleId id = 0;  // set by the fixture's add/spawn
  int produceCalls = 0;
  int renderCalls = 0;

  bool hasProduce() const override { return b_.hasProduce; }
  bool hasRender() const override { return b_.hasRender; }
  std::string name() const override { return label_; }
  CallResult produce(Engine& engine) override {
    ++produceCalls;
    log_->push_back("produce " + label_);
    return b_.produce ? b_.produce(engine, *this) : b_.produceResult;
  }

 protected:
  CallResult draw(RenderAPI& api, const RenderCall&) override {
    ++renderCalls;
    log_->push_back("render " + label_);
    return b_.draw ? b_.draw(api) : b_.renderResult;
  }

 private:
  std::string label_;
  Log* log_;
  Behaviour b_;
};

// Adds a ProbeModule to `engine` (from a test, or from inside another module's produce).
inline ModuleId spawn(Engine& engine, Log& log, const std::string& label, Behaviour b = {}) {
  auto module = std::make_unique<ProbeModule>(label, log, std::move(b));
  ProbeModule* raw = module.get();
  raw->id = engine.addModule(std::move(module));
  return raw->id;
}

// A number as text, rounded to 1e-9 so that rotations read as the values one expects.
inline std::string num(double v) {
  double r = std::round(v * 1e9) / 1e9;
  if (r == 0) r = 0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", r);
  return buf;
}

inline std::string xy(Vector3 p) { return "(" + num(p.x) + "," + num(p.y) + ")"; }

// Writes each call as one line of text. Lines are given by their end points in world
// coordinates (through the transform this API tracks); the other calls by name.
class TextAPI : public RenderAPI {
 public:
  explicit TextAPI(Log& out) : out_(&out) {}

  void line(Vector3 a, Vector3 b) override {
    put("line " + xy(state_.ctm().applyToPoint(a)) + "-" + xy(state_.ctm().applyToPoint(b)));
  }
  void circle(Vector3 c, double r) override { put("circle " + xy(state_.ctm().applyToPoint(c)) + " " + num(r)); }
  void point(Vector3 p) override { put("point " + xy(state_.ctm().applyToPoint(p))); }
  void polygon(std::span<const Vector3> pts) override { put("polygon " + std::to_string(pts.size())); }
  void arc(double r, double deg) override { put("arc " + num(r) + " " + num(deg)); }
  void bezier(Vector3, Vector3, Vector3, Vector3, double, double) override { put("bezier"); }
  void multMatrix(const Frame& f) override {
    put("mult");
    state_.multMatrix(f);
  }
  void translate(Vector3 v) override {
    put("translate");
    state_.translate(v);
  }
  void loadIdentity() override {
    put("identity");
    state_.loadIdentity();
  }
  void pushMatrix() override {
    put("push");
    state_.pushMatrix();
  }
  void popMatrix() override {
    put("pop");
    state_.popMatrix();
  }
  Frame currentFrame() const override { return state_.ctm(); }
  void color(ColorKind, Color) override { put("color"); }
  void lineWidth(double w) override { put("width " + num(w)); }
  void setParameter(int key, double value) override { put("parameter " + num(key) + " " + num(value)); }
  void beginInstance(const std::string& id) override { put("beginInstance " + id); }
  void endInstance() override { put("endInstance"); }
  void drawInstance(const std::string& id) override { put("drawInstance " + id); }
  void beginModule(ModuleId id) override { put("begin " + std::to_string(id)); }
  void endModule() override { put("end"); }

 private:
  void put(std::string s) { out_->push_back(std::move(s)); }
  Log* out_;
  RenderState state_;
};

// The calls of a recorded CommandList as TextAPI text.
inline Log decode(const CommandList& list) {
  Log text;
  TextAPI api(text);
  replay(list, api);
  return text;
}

inline std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// An engine, the log its ProbeModules write, and the frame its last step rendered.
class EngineFixture : public ::testing::Test {
 protected:
  ModuleId add(const std::string& label, Behaviour b = {}) { return spawn(engine, log, label, std::move(b)); }
  ProbeModule& probe(ModuleId id) { return static_cast<ProbeModule&>(engine.module(id)); }

  // One step rendered into `frame`; returns the log of the step.
  Log step() {
    log.clear();
    frame.clear();
    Recorder recorder(frame);
    engine.step(recorder);
    return log;
  }
  // One step; returns the labels of the modules produced in it, in call order.
  std::vector<std::string> producedInStep() { return withPrefix(step(), "produce "); }
  // One step; returns the labels of the modules whose render was called, in call order.
  std::vector<std::string> renderedInStep() { return withPrefix(step(), "render "); }

  // Labels of the modules in list order.
  std::vector<std::string> listNames() {
    std::vector<std::string> names;
    for (ModuleId id : engine.moduleIds()) names.push_back(engine.module(id).name());
    return names;
  }

  static std::vector<std::string> withPrefix(const Log& entries, const std::string& prefix) {
    std::vector<std::string> out;
    for (const auto& e : entries)
      if (e.rfind(prefix, 0) == 0) out.push_back(e.substr(prefix.size()));
    return out;
  }

  Engine engine;
  Log log;
  CommandList frame;
};

using Labels = std::vector<std::string>;

constexpr CallResult kAgain = CallResult::CallAgain;
constexpr CallResult kDont = CallResult::DontCallAgain;

// The L-system of paper Listing 2: A → [ -(25) F A ] +(35) F A, where A removes itself. Only A
// has a produce and it has no render; brackets push and pop the matrix, the turns rotate about
// z, and F draws the unit line along its heading and moves to its end.
inline Behaviour listingTwoSymbol(const std::string& label) {
  auto renders = [](std::function<void(RenderAPI&)> draw) {
    return Behaviour{.draw = [draw](RenderAPI& api) { return draw(api), kAgain; }, .hasProduce = false};
  };
  if (label == "[") return renders([](RenderAPI& api) { api.pushMatrix(); });
  if (label == "]") return renders([](RenderAPI& api) { api.popMatrix(); });
  if (label == "-") return renders([](RenderAPI& api) { api.multMatrix(Frame::rotation(-25, {0, 0, 1})); });
  if (label == "+") return renders([](RenderAPI& api) { api.multMatrix(Frame::rotation(35, {0, 0, 1})); });
  if (label == "F")
    return renders([](RenderAPI& api) {
      api.line({0, 0, 0}, {0, 1, 0});
      api.multMatrix(Frame::translation({0, 1, 0}));
    });
  ADD_FAILURE() << "no symbol " << label << " in Listing 2";
  return {};
}

inline Behaviour listingTwoA(Log& log) {
  return {.produce =
              [&log](Engine& e, ProbeModule& self) {
                for (std::string s : {"[", "-", "F", "A", "]", "+", "F", "A"})
                  spawn(e, log, s, s == "A" ? listingTwoA(log) : listingTwoSymbol(s));
                e.removeModule(self.id);
                return kDont;
              },
          .hasRender = false};
}

inline ModuleId addListingTwoAxiom(Engine& engine, Log& log) { return spawn(engine, log, "A", listingTwoA(log)); }

}  // namespace deco::test
