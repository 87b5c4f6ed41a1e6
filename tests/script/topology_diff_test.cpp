// The JS Topology (src/script/js/topology.js) against its C++ reference model (tests/reference/topology.h):
// random sequences of every change and query (both label kinds, delayed updates switched on
// and off mid-step, …Old queries across steps, move, the remove variants, module removals
// deferred by kDelayedUpdates, calls that must fail) run on both, the JS one inside a module's
// produce through real engine passes, and every answer is compared. After each step the whole
// topology (current and Old) is compared too, and an __observe mirror of the JS one must hold
// exactly its connections. The last seeds point most connections at one module, so that its
// sources outgrow the small array topology.js keeps for a few.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reference/topology.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

constexpr int kSteps = 10;
constexpr int kOpsPerStep = 30;
const std::vector<Label> kLabels = {int64_t{1}, std::string("1"), std::string("vertex"), int64_t{-7}};

std::string js(const Label& label) {
  if (const auto* text = std::get_if<std::string>(&label)) return "\"" + *text + "\"";
  return std::to_string(std::get<int64_t>(label));
}
std::string js(ModuleId m) { return "M[" + std::to_string(m) + "]"; }
std::string text(const Topology::Neighbours& ids) {
  std::string s;
  for (ModuleId m : ids) s += (s.empty() ? "" : ",") + std::to_string(m);
  return s;
}
std::string text(std::optional<ModuleId> m) { return m ? std::to_string(*m) : "none"; }
std::string text(ModuleId m) { return std::to_string(m); }
std::string text(bool b) { return b ? "true" : "false"; }

// Builds the scriptal and the answers the C++ Topology gives, operation by operation.
class Sequence {
 public:
  // `modules` modules, ids 2 … modules + 1 (id 1 is the driver module); with a hub, three in
  // four connections made go to module 2, so that it gets many sources, and it stays.
  Sequence(unsigned seed, int modules, bool hub) : rng_(seed), modules_(modules), hub_(hub) {
    for (ModuleId m = 2; m <= static_cast<ModuleId>(modules) + 1; ++m) live_.push_back(m);
  }

  std::string scriptal() {
    std::ostringstream s;
    s << "var out = [], T = new Topology, M = [null, Engine.addModule({ produce: function () { steps[step](); } })];\n"
         "for (var k = 2; k <= " << modules_ + 1 << "; k++) M[k] = Engine.addModule({ n: k });\n"
         "if (Engine.__idOf(M[2]) !== 2) throw new Error('unexpected ids');\n"
         "function ids(a) { return a.map(function (m) { return m.n; }).join(','); }\n"
         "function id(m) { return m === undefined ? 'none' : String(m.n); }\n"
         "function q(f) { try { out.push(String(f())); } catch (e) { out.push('E'); } }\n"
         // The observer mirror: connections by 'm1|label', as multisets of ids.
         "var mirror = {};\n"
         "[" << labelList() << "].forEach(function (L) {\n"
         "  T.__observe(L, function (m1, m2, added) {\n"
         "    var key = m1.n + '|' + JSON.stringify(L), list = mirror[key] || (mirror[key] = []);\n"
         "    if (added) list.push(m2.n); else list.splice(list.indexOf(m2.n), 1);\n"
         "  });\n"
         "});\n"
         "function checkMirror(live) {\n"
         "  Object.keys(mirror).forEach(function (key) {\n"
         "    var parts = key.split('|'), n = +parts[0], L = JSON.parse(parts[1]);\n"
         "    var want = live.indexOf(n) >= 0 ? T.getAll(M[n], L).map(function (m) { return m.n; }) : [];\n"
         "    if (want.sort().join(',') !== mirror[key].slice().sort().join(',')) out.push('observer mirror differs at ' + key);\n"
         "  });\n"
         "}\n"
         "function dump(live) {\n"
         "  live.forEach(function (k) {\n"
         "    [" << labelList() << "].forEach(function (L) { out.push(ids(T.getAll(M[k], L)) + ' / ' + ids(T.getAllOld(M[k], L))); });\n"
         "  });\n"
         "  checkMirror(live);\n"
         "}\n"
         "var steps = [], step = 0;\n";
    for (int k = 0; k < kSteps; ++k) {
      s << "steps.push(function () {\n" << stepBody() << "});\n";
      s << "q(function () { Engine.produce(); return 'pass'; });\n" << endOfStep();
      s << "step++;\n";
    }
    return s.str();
  }

  const std::vector<std::string>& expected() const { return expected_; }

 private:
  template <class T>
  T pick(const std::vector<T>& from) { return from[std::uniform_int_distribution<size_t>(0, from.size() - 1)(rng_)]; }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  ModuleId module() { return pick(live_); }
  // A module to connect to: often the hub, when there is one and it is still there.
  ModuleId target() {
    bool hub = hub_ && below(4) != 0 && std::find(live_.begin(), live_.end(), ModuleId{2}) != live_.end();
    return hub ? ModuleId{2} : module();
  }
  std::string labelList() const {
    std::string s;
    for (const Label& l : kLabels) s += (s.empty() ? "" : ", ") + js(l);
    return s;
  }
  // A neighbour m1 has under `label` most of the time, else any module.
  ModuleId neighbour(ModuleId m1, const Label& label) {
    Topology::Neighbours all = t_.getAll(m1, label);
    return all.empty() || below(4) == 0 ? module() : pick(all);
  }

  // One JS statement and the C++ answer it must give.
  template <class F>
  void op(std::ostringstream& s, const std::string& call, F&& cpp) {
    s << "q(function () { return " << call << "; });\n";
    try {
      expected_.push_back(cpp());
    } catch (const EngineError&) {
      expected_.push_back("E");
    }
  }

  std::string stepBody() {
    std::ostringstream s;
    t_.beginStep();
    for (int i = 0; i < kOpsPerStep; ++i) randomOp(s);
    return s.str();
  }

  void randomOp(std::ostringstream& s) {
    ModuleId m1 = module(), m2 = target();
    Label label = pick(kLabels);
    std::string a = js(m1) + ", " + js(label);
    auto done = [] { return std::string("ok"); };
    switch (below(22)) {
      case 0: case 1: case 2:
        op(s, "T.add(" + a + ", " + js(m2) + "), 'ok'", [&] { t_.add(m1, label, m2); return done(); });
        break;
      case 3:
        op(s, "T.addFirst(" + a + ", " + js(m2) + "), 'ok'", [&] { t_.addFirst(m1, label, m2); return done(); });
        break;
      case 4:
        op(s, "T.addLast(" + a + ", " + js(m2) + "), 'ok'", [&] { t_.addLast(m1, label, m2); return done(); });
        break;
      case 5: case 6: {
        ModuleId existing = neighbour(m1, label);
        bool before = below(2) == 0;
        op(s, std::string("T.") + (before ? "addBefore(" : "addAfter(") + a + ", " + js(existing) + ", " + js(m2) + "), 'ok'",
           [&] {
             before ? t_.addBefore(m1, label, existing, m2) : t_.addAfter(m1, label, existing, m2);
             return done();
           });
        break;
      }
      case 7: {
        Topology::Neighbours list;
        std::string args;
        for (int n = below(4); n > 0; --n) {
          list.push_back(target());
          args += (args.empty() ? "" : ", ") + js(list.back());
        }
        bool asArray = below(2) == 0;
        op(s, "T.setAll(" + a + (asArray ? ", [" + args + "]" : args.empty() ? "" : ", " + args) + "), 'ok'",
           [&] { t_.setAll(m1, label, list); return done(); });
        break;
      }
      case 8: {
        int form = below(3);
        ModuleId m = neighbour(m1, label);
        if (form == 0) op(s, "T.remove(" + js(m1) + "), 'ok'", [&] { t_.remove(m1); return done(); });
        if (form == 1) op(s, "T.remove(" + a + "), 'ok'", [&] { t_.remove(m1, label); return done(); });
        if (form == 2) op(s, "T.remove(" + a + ", " + js(m) + "), 'ok'", [&] { t_.remove(m1, label, m); return done(); });
        break;
      }
      case 9: {
        ModuleId old = neighbour(m1, label);
        op(s, "T.replace(" + a + ", " + js(old) + ", " + js(m2) + "), 'ok'",
           [&] { t_.replace(m1, label, old, m2); return done(); });
        break;
      }
      case 10:
        if (hub_ && m2 == 2) break;  // the hub keeps its place
        op(s, "T.move(" + js(m1) + ", " + js(m2) + "), 'ok'", [&] { t_.move(m1, m2); return done(); });
        break;
      case 11: {
        bool on = below(2) == 0;
        op(s, std::string("T.setParameter(kDelayedUpdates, ") + (on ? "1" : "0") + "), T.getParameter(kDelayedUpdates)",
           [&] { t_.setDelayedUpdates(on); return std::string(t_.delayedUpdates() ? "1" : "0"); });
        break;
      }
      case 12:
        if (live_.size() <= 3 || below(3) != 0 || (hub_ && m1 == 2)) break;  // keep enough to connect
        removeModule(s, m1);
        break;
      default:
        randomQuery(s, m1, label);
    }
  }

  void removeModule(std::ostringstream& s, ModuleId m) {
    s << "Engine.removeModule(" << js(m) << ");\n";
    if (t_.delayedUpdates()) {
      t_.delayRemoval(m);  // the module stays in the engine till the end of the pass
    } else {
      t_.removeModule(m);
      std::erase(live_, m);
    }
  }

  void randomQuery(std::ostringstream& s, ModuleId m1, const Label& label) {
    bool old = below(2) == 0;
    std::string suffix = old ? "Old(" : "(", a = js(m1) + ", " + js(label);
    ModuleId m2 = neighbour(m1, label);
    switch (below(7)) {
      case 0: op(s, "id(T.get" + suffix + a + "))", [&] { return text(old ? t_.getOld(m1, label) : t_.get(m1, label)); }); break;
      case 1: op(s, "id(T.getFirst" + suffix + a + "))", [&] { return text(old ? t_.getFirstOld(m1, label) : t_.getFirst(m1, label)); }); break;
      case 2: op(s, "id(T.getLast" + suffix + a + "))", [&] { return text(old ? t_.getLastOld(m1, label) : t_.getLast(m1, label)); }); break;
      case 3:
        op(s, "id(T.getPrevious" + suffix + a + ", " + js(m2) + "))",
           [&] { return text(old ? t_.getPreviousOld(m1, label, m2) : t_.getPrevious(m1, label, m2)); });
        break;
      case 4:
        op(s, "id(T.getNext" + suffix + a + ", " + js(m2) + "))",
           [&] { return text(old ? t_.getNextOld(m1, label, m2) : t_.getNext(m1, label, m2)); });
        break;
      case 5: op(s, "ids(T.getAll" + suffix + a + "))", [&] { return text(old ? t_.getAllOld(m1, label) : t_.getAll(m1, label)); }); break;
      default:
        op(s, "T.isConnected" + suffix + a + ", " + js(m2) + ")",
           [&] { return text(old ? t_.isConnectedOld(m1, label, m2) : t_.isConnected(m1, label, m2)); });
    }
  }

  // The end of the produce pass (the delayed changes, then the removals), then every array.
  std::string endOfStep() {
    std::ostringstream s;
    try {
      t_.applyDelayed();
      for (ModuleId m : t_.takeDelayedRemovals()) {
        t_.removeModule(m);
        std::erase(live_, m);
      }
      expected_.push_back("pass");
    } catch (const EngineError&) {
      expected_.push_back("E");  // the pass failed; its removals wait for the next one
    }
    for (ModuleId m : live_)
      for (const Label& label : kLabels) expected_.push_back(text(t_.getAll(m, label)) + " / " + text(t_.getAllOld(m, label)));
    s << "dump([" << text(live_) << "]);\n";
    return s.str();
  }

  std::mt19937 rng_;
  int modules_;
  bool hub_;
  Topology t_;
  std::vector<ModuleId> live_;
  std::vector<std::string> expected_;
};

using TopologyDifferential = ScriptTest;

TEST_F(TopologyDifferential, RandomSequencesAnswerAsTheCppTopology) {
  for (unsigned seed = 1; seed <= 26; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    start();
    bool hub = seed > 20;  // the last seeds: 16 modules, many pointing at one
    Sequence sequence(seed, hub ? 16 : 7, hub);
    std::string source = sequence.scriptal();
    run(source);
    std::vector<std::string> got;
    std::istringstream lines(eval("out.join('\\n')"));
    for (std::string line; std::getline(lines, line);) got.push_back(line);
    const auto& want = sequence.expected();
    size_t n = std::min(got.size(), want.size());
    size_t first = 0;
    while (first < n && got[first] == want[first]) ++first;
    ASSERT_TRUE(first == n && got.size() == want.size())
        << "answer " << first << ": JS " << (first < got.size() ? got[first] : "(none)") << ", C++ "
        << (first < want.size() ? want[first] : "(none)") << "\nscriptal:\n" << source;
  }
}

}  // namespace
}  // namespace deco::test
