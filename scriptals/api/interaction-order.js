// interaction-order.js — the order in which the host runs a tool (src/host/session.h;
// docs/scriptal-api.md "Host semantics the shipped tools rely on": Interaction order). Click
// anywhere: a puff of smoke rises from where you clicked, as Flash's Smoke and Fire tools do.
//
// What the host does, in order, and what this tool does with it:
//   1. Before the first click (or stroke) it runs one simulation step with the button up. The
//      Watcher, added at the top level, sees !buttondown in its produce and sets makeNewGroup —
//      the shipped tools set their state up this way; a click that finds it unset starts nothing.
//   2. A click first updates the Brush (mousepos: the click, buttondown: 1), then calls the
//      first exposed geometry's callback (`clicked`: the shape clicked into, null here, since
//      there are no shapes) — and that is where the tool reads the click's position, from
//      EnvironmentBrush.query(kBrushGetMouseInfo), as the shipped Fire and Smoke do.
//   3. Then the initial object's produce starts a Puff at that position: an ember and a column
//      of wisps, each wisp higher, larger and paler than the one before, drifting a little.
//   After the click the button is up again, so the Watcher sets makeNewGroup for the next one:
//   each puff is a new group (its own shade of grey).
//
// Run: deco run scriptals/api/interaction-order.js --events scriptals/api/events/interaction-order.json -o puff.svg
// (in the studio: load it and click).

Engine.addEnvironment("Brush")
Engine.setSceneBBox(0, 30, 0, 16)
Engine.setParameter(kRunSimulation, 1)
Engine.setParameter(kNumSimulationSteps, 1)  // without clicks there is nothing to run

var kWisps = 26, kRise = 0.4

var makeNewGroup = false, groups = 0, clickedAt = null

// Set up while the button is up (step 1).
function Watcher() {}
Watcher.prototype.produce = function () {
  if (!EnvironmentBrush.query(kBrushGetMouseInfo).buttondown) makeNewGroup = true
  return kCallAgain
}
Engine.addModule(new Watcher())

// The click's position, read from the Brush inside the callback (step 2).
function clicked(shape) { clickedAt = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos }
Engine.exposeGeometry("Where the smoke starts", "clicked")

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

function Ember(at) { this.at = at }
Ember.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.75, 0.2, 0.05)
  api.Color(kFillColor, 0.98, 0.55, 0.1)
  api.Circle(this.at, 0.35)
  api.Color(kFillColor, 1, 0.85, 0.3)
  api.Circle(this.at + new Vector2(0, 0.08), 0.16)
}

function Wisp(at, radius, grey, alpha) {
  this.at = at
  this.radius = radius
  this.grey = grey
  this.alpha = alpha
}
Wisp.prototype.render = function (api) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, this.grey, this.grey, this.grey, this.alpha)
  api.Circle(this.at, this.radius)
}

// One wisp a step, each higher than the last, drifting sideways as it rises.
function Puff(origin, grey) {
  this.origin = origin
  this.grey = grey
  this.age = 0
  this.drift = 0
}
Puff.prototype.produce = function (engine) {
  var t = this.age / kWisps
  this.drift += between(-0.25, 0.3)
  var at = this.origin + new Vector2(this.drift * t, 0.5 + kRise * this.age)
  engine.addModule(new Wisp(at, 0.35 + 1.2 * t, this.grey + 0.3 * t, 0.75 - 0.55 * t))
  return ++this.age < kWisps ? kCallAgain : kDontCallAgain
}

// Step 3: a new group (makeNewGroup, set with the button up) starts a puff where the click was.
Engine.setInitialObject({
  produce: function (engine) {
    if (!makeNewGroup || clickedAt === null) return
    makeNewGroup = false
    engine.addModule(new Puff(clickedAt, 0.3 + 0.12 * (groups++ % 3)))
    engine.addModule(new Ember(clickedAt))
  }
})
function GetUndoData() { return groups }
function SetUndoData(n) { groups = n }
