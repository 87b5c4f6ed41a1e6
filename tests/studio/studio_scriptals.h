// Small scriptals the studio's server tests open: grow.js (one line more every step, up to 300)
// and loop.js (a produce that never ends: a runaway).
#pragma once

namespace deco::test {

inline constexpr const char* kGrow = R"(// grow.js — one line more every step, up to 300
function Seg(i) { this.i = i }
Seg.prototype.produce = function (engine) {
  if (this.i < 300) engine.addModule(new Seg(this.i + 1))
  return kDontCallAgain
}
Seg.prototype.render = function (api) { api.Line(this.i, 0, this.i, 1) }
Engine.addModule(new Seg(0))
Engine.setSceneBBox(0, 300, 0, 1)
)";

inline constexpr const char* kLoop = R"(// loop.js — a produce that never ends
function M() {}
M.prototype.produce = function () { for (;;) {} }
M.prototype.render = function (api) { api.Line() }
Engine.addModule(new M())
)";

}  // namespace deco::test
