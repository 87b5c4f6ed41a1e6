// lsystem.js — the paper's Listing 2 (Section 9.1.1): the L-system
//
//     Axiom: F A(0)
//     A(n) -> [ -(25) F A(n+1) ] +(35) F A(n+1)
//
// written as a scriptal. Every L-system symbol becomes a module object; the productions of a
// symbol become its produce method, and its turtle interpretation its render method. The engine
// keeps the modules in a list, like an L-system string: with kInsertModule = kKeepInPlace a
// module's successors are inserted where it stood (instead of at the end of the list), and the
// render pass walks the list in order, so the RenderAPI's current transform plays the turtle.
// Symbols without a produce (F, +, -, [, ]) are never rewritten.
//
// What it shows: modules without a frame, the transform carried from module to module during
// one render pass (rotate, pushMatrix/popMatrix as the brackets [ ]), engine.removeModule(this)
// as "this symbol is replaced by its successors", and Engine.setParameter(kInsertModule,
// kKeepInPlace).
//
// Two corrections to the printed listing, so that it is what the paper says it is, "the same
// procedural model" as Listing 1 (Section 9.1.1) and so draws the same tree
// (tests/scriptals/golden_test.cpp checks that both give the same line segments):
//   1. ModuleF's render also moves the turtle to the end of the line it drew
//      (api.translateRel(0, 1) after api.Line(0, 0, 0, 1)); printed, every F starts at the
//      same point and the "tree" is a fan of unit lines around the origin.
//   2. The axiom is F A(0), not A(0): Listing 1 starts with a trunk line.
// Also added, after the listing: a window (Engine.setSceneBBox) that holds the whole tree of
// kNumSimulationSteps = 8 steps (it spreads to x = -7.3…6.9 and curls down to y = -2.7), the
// same as tree-unpruned.js's so that both map the scene alike; and those 8 steps, so that a run
// without --steps stops there rather than doubling the tree until the module limit.
//
// Run: deco run scriptals/paper/lsystem.js -o lsystem.svg

// Modules
function ModuleMinus (a) { this.angle = a }
function ModulePlus (a) { this.angle = a }
function ModuleF () {}
function ModuleLeftBr () {}
function ModuleRightBr () {}
function ModuleA (n) { this.n = n }

// Produce methods
ModuleA.prototype.produce = function (engine) {
  engine.addModule (new ModuleLeftBr ())
  engine.addModule (new ModuleMinus (25))
  engine.addModule (new ModuleF ())
  engine.addModule (new ModuleA (this.n + 1))
  engine.addModule (new ModuleRightBr())

  engine.addModule (new ModulePlus (35))
  engine.addModule (new ModuleF ())
  engine.addModule (new ModuleA (this.n + 1))
  engine.removeModule (this);
}

// Render methods
ModuleMinus.prototype.render =
  function (api) { api.rotate (-this.angle, 0,0,1) }
ModulePlus.prototype.render =
  function (api) { api.rotate (this.angle, 0,0,1) }
ModuleLeftBr.prototype.render =
  function (api) { api.pushMatrix() }
ModuleRightBr.prototype.render =
  function (api) { api.popMatrix() }
ModuleF.prototype.render =
  function (api) {
    api.Line (0,0, 0,1)
    api.translateRel (0, 1)   // correction 1: the turtle moves to the end of the line
  }

// The axiom F A(0) (correction 2: the trunk F)
Engine.addModule (new ModuleF ())
Engine.addModule (new ModuleA (0))

Engine.setParameter (kInsertModule, kKeepInPlace)

// Added (see the top): the whole tree of 8 steps.
Engine.setSceneBBox (-8, 8, -3, 9)
Engine.setParameter (kNumSimulationSteps, 8)
