// incremental.js — rendering only what changed (paper Section 7.3, Appendix A; docs/scriptal-api.md
// "Names and spellings").
//
// A vine climbs, leaving stem segments and leaves that unfurl over a few steps. In the paper's
// Flash host every render call adds shapes to the document, so a module should be rendered
// again only when it changes. What it shows:
//   - Engine.setParameter(kIncrementalRender, 1): a module's render is called once, and again
//     only after setModuleParameter(module, kCall, kRender, 1), whatever it returns;
//   - between those calls the engine replays what the render drew last time
//     (kModuleSaveRenderCalls, on by default); the counts printed every ten steps show how few
//     render calls the picture took;
//   - a render that returns kDontCallAgain (the stem segments) needs no second call even
//     without kIncrementalRender;
//   - a leaf asks to be redrawn while it unfurls, with the string spelling
//     Engine.setModuleParameter(this, "call", "render", 1), the same as (kCall, kRender, 1);
//   - the tip is redrawn every step anyway, so it turns off saving its calls with
//     setModuleParameter(tip, "save render calls", 0) (= kModuleSaveRenderCalls);
//   - Engine.setParameter("apply frame", 1) is kApplyFrame spelled as a string (1 is the
//     default: the engine applies each module's frame before its render).
//
// Run: deco run scriptals/api/incremental.js --steps 40 -o incremental.png

Engine.setParameter(kIncrementalRender, 1)
Engine.setParameter("apply frame", 1)

var renderCalls = 0, modules = 1   // counted for the message

// Segment: a piece of stem; drawn once.
function Segment(frame, width) { this.frame = frame; this.width = width }
Segment.prototype.render = function (api) {
  renderCalls++
  api.Color(kStrokeColor, 0.3, 0.45, 0.15)
  api.lineWidth(this.width)
  api.Line(0, 0, 0, 0.5)   // as long as the tip advances
  return kDontCallAgain
}

// Leaf: unfurls over six steps, asking to be redrawn at each.
function Leaf(frame) { this.frame = frame; this.growth = 0 }
Leaf.prototype.produce = function (engine) {
  this.growth++
  engine.setModuleParameter(this, "call", "render", 1)
  return this.growth < 6 ? kCallAgain : kDontCallAgain
}
Leaf.prototype.render = function (api) {
  renderCalls++
  var s = 0.25 + 0.15 * this.growth
  api.scale(s * 0.6, s)            // opening: it widens faster than it lengthens
  api.Color(kStrokeColor, 0.1, 0.35, 0.1)
  api.Color(kFillColor, 0.55 - 0.05 * this.growth, 0.8 - 0.03 * this.growth, 0.3)   // darker as it grows
  api.lineWidth(1)
  api.Polygon([new Vector2(0, 0), new Vector2(0.6, 0.5), new Vector2(0.5, 1.2), new Vector2(0, 1.8),
               new Vector2(-0.5, 1.2), new Vector2(-0.6, 0.5)])
  api.Line(0, 0, 0, 1.5)
  return kDontCallAgain
}

// Tip: the growing end of the vine, drawn as a bud.
function Tip() {
  this.frame = new Frame2()
  this.age = 0
}
Tip.prototype.produce = function (engine) {
  this.age++
  engine.addModule(new Segment(new Frame2(this.frame), Math.max(1.5, 7 - 0.14 * this.age)))
  modules++
  if (this.age % 3 == 0) {
    var leaf = new Frame2(this.frame)
    leaf.rotateDeg(this.age % 6 == 0 ? -55 : 55)
    engine.addModule(new Leaf(leaf))
    modules++
  }
  this.frame.advance(0.5)
  this.frame.rotateDeg(-12 * Math.cos(this.age * 0.3))   // sway left and right
  engine.setModuleParameter(this, kCall, kRender, 1)   // it moved: draw it again
  if (this.age % 10 == 0)
    Engine.message("step ", this.age, ": ", modules, " modules, ", renderCalls, " render calls so far")
}
Tip.prototype.render = function (api) {
  renderCalls++
  api.Color(kStrokeColor, 0.45, 0.2, 0.1)
  api.Color(kFillColor, 0.85, 0.45, 0.3)
  api.lineWidth(1)
  api.Circle(0.22)
}

var tip = Engine.addModule(new Tip())
Engine.setModuleParameter(tip, "save render calls", 0)
Engine.setSceneBBox(-5, 5, -0.5, 19.5)
