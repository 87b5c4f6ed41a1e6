// lsystem-context.js — the paper's Listing 2 L-system (paper/lsystem.js) with a
// context-sensitive production (Section 9.1.1, "In context-sensitive L-systems, the selection
// of a production depends on the neighboring modules ... we would connect the modules using
// the Topology object and query the neighbors using its methods"):
//
//     Axiom: F(0) A(0)
//     A(n)          -> [ -(25) F(n+1) A(n+1) ] +(35) F(n+1) A(n+1)      while n < maxDepth
//     F*(s) < F(d)  -> F*(day)                                         a flowering signal
//     F(0)          -> F*(day)                                         from day flowerDay on
//
// A flowering signal starts at the base of the tree on day `flowerDay` and climbs one segment
// a day (acropetally) into every branch: a segment F flowers when the segment below it, its
// left context, had flowered at the start of the day. A flowered segment at a tip (no right
// context) opens a flower.
//
// The topology: each segment F is connected to the segment below it with the label "left" and
// to the segments above it with the label "right". As Section 5.1 says for brackets, the right
// context of the segment before a [ is both the segment just after the [ and the one just
// after the matching ]; the brackets and turns are not connected at all (they are "ignored" in
// L-system terms), and each apex A knows its segment by "left" only. What it shows:
//   - Topology.getOld(this, "left"): the left context as it was at the start of the step, so
//     that the signal climbs exactly one segment a day whatever the order of the list;
//   - Topology.move(newModule, this): the flowered segment F* takes the place of F in the
//     arrays of the modules around it (the segments above, the apex), and takes over F's own
//     arrays, so that the production only has to create F* and remove F;
//   - Topology.add and Topology.getAll for the connections of new segments; Topology.get(this,
//     "right") === undefined tells a tip.
// With kInsertModule = kKeepInPlace, F* takes F's place in the list (the L-system string), so
// the turtle still draws the tree.
//
// Run: deco run scriptals/paper/lsystem-context.js --steps 10 -o lsystem-context.svg
//      (step k: the segments k - flowerDay above the base flower)

var maxDepth = 6;   // growth stops at this branching depth
var flowerDay = 3;  // the day the signal starts at the base
var day = 0;
var flowered = [];  // [depth, day] of every flowering, in order (read by the tests)

function StartEach() { day++; }

// Modules
function ModuleMinus (a) { this.angle = a }
function ModulePlus (a) { this.angle = a }
function ModuleLeftBr () {}
function ModuleRightBr () {}
function ModuleF (depth) { this.depth = depth }
function ModuleFlowering (depth, since) { this.depth = depth; this.since = since }
function ModuleA (n) { this.n = n }

// Productions
ModuleA.prototype.produce = function (engine) {
  if (this.n >= maxDepth) return kDontCallAgain;
  var below = Topology.get(this, "left");   // the segment this apex sits on
  engine.addModule (new ModuleLeftBr ())
  engine.addModule (new ModuleMinus (25))
  var f1 = engine.addModule (new ModuleF (this.n + 1))
  var a1 = engine.addModule (new ModuleA (this.n + 1))
  engine.addModule (new ModuleRightBr())
  engine.addModule (new ModulePlus (35))
  var f2 = engine.addModule (new ModuleF (this.n + 1))
  var a2 = engine.addModule (new ModuleA (this.n + 1))
  connect(below, f1, a1);
  connect(below, f2, a2);
  engine.removeModule (this);
}

// Segment f grows on segment `below` (its left context), with apex a on top of it.
function connect(below, f, a) {
  Topology.add(f, "left", below);
  Topology.add(below, "right", f);
  Topology.add(a, "left", f);
}

ModuleF.prototype.produce = function (engine) {
  var left = Topology.getOld(this, "left");   // the left context at the start of the day
  var signalled = left === undefined ? day >= flowerDay : left instanceof ModuleFlowering;
  if (!signalled) return;                     // no production applies: call again tomorrow
  var f = engine.addModule (new ModuleFlowering (this.depth, day));
  Topology.move(f, this);                     // F* takes F's place in the topology
  flowered.push([this.depth, day]);
  engine.removeModule (this);
}

// Render methods: the turtle of Listing 2
ModuleMinus.prototype.render = function (api) { api.rotate (-this.angle, 0,0,1) }
ModulePlus.prototype.render = function (api) { api.rotate (this.angle, 0,0,1) }
ModuleLeftBr.prototype.render = function (api) { api.pushMatrix() }
ModuleRightBr.prototype.render = function (api) { api.popMatrix() }
ModuleF.prototype.render = function (api) {
  api.Color (kStrokeColor, 0.35, 0.25, 0.15)
  api.Line (0,0, 0,1)
  api.translateRel (0, 1)
}
ModuleFlowering.prototype.render = function (api) {
  api.Color (kStrokeColor, 0.2, 0.6, 0.25)   // the signal has passed: green
  api.Line (0,0, 0,1)
  api.translateRel (0, 1)
  if (Topology.get(this, "right") === undefined) {   // a tip: a flower opens
    api.Color (kStrokeColor, 0.85, 0.2, 0.55)
    api.Color (kFillColor, 0.95, 0.5, 0.75)
    api.Circle (0.12)
  }
}

// The axiom F(0) A(0)
var trunk = Engine.addModule (new ModuleF (0))
Topology.add(Engine.addModule (new ModuleA (0)), "left", trunk)

Engine.setParameter (kInsertModule, kKeepInPlace)
Engine.setSceneBBox (-7.5, 7.5, -1.5, 8)
