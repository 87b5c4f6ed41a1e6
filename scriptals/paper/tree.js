// tree.js — the paper's Listing 1 (Mech & Miller 2012, Section 4.4): a branching structure in
// which every ModuleLine, once produced, adds two new lines at its end — one turned 25° to the
// right, one 35° to the left — and never produces again (kDontCallAgain). Each step adds one
// generation, so after N steps the tree has 2^(N+1) - 1 lines (Figure 4 of the paper). Give
// --steps: the newest lines always produce, so left to run until it stops, the tree would
// double every step until the module limit (--max-modules) ends the run.
//
// What it shows: a module with a `frame` (applied automatically before render, kApplyFrame),
// produce creating modules with Engine.addModule, render with renderapi.Line() (the line from
// (0,0) to (0,1) in the module's frame), and Engine.setSceneBBox.
//
// Difference from the listing: the paper's environmentCollision method and the
// Engine.addEnvironment("Collision") line are left out, because environments are not
// implemented yet (a separate issue); without collision pruning the branches overlap.
//
// Run: deco run scriptals/paper/tree.js --steps 8 -o tree.svg

function ModuleLine(frame) {
  this.frame = frame
}

ModuleLine.prototype.produce = function (engine) {
  // branch 1
  var newframe1 = new Frame2 (this.frame)
  newframe1.advance (1.0)
  newframe1.rotateDeg (-25)
  engine.addModule (new ModuleLine (newframe1))

  // branch 2
  var newframe2 = new Frame2 (this.frame)
  newframe2.advance (1.0)
  newframe2.rotateDeg (35)
  engine.addModule (new ModuleLine (newframe2))

  return kDontCallAgain
}

ModuleLine.prototype.render = function (renderapi) {
  renderapi.Line ()
}

// Initialization
var initialModule1 = new ModuleLine (new Frame2())
Engine.addModule (initialModule1)
Engine.setSceneBBox (-5, 5, 0, 10)
