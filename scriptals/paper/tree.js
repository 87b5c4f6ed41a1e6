// tree.js — the paper's Listing 1 (Mech & Miller 2012, Section 4.4), whole: a branching
// structure in which every ModuleLine, once produced, adds two new lines at its end — one
// turned 25° to the left (rotateDeg(-25)), one 35° to the right (rotateDeg(35): Deco's positive
// angles turn clockwise, from +y towards +x) — and never produces again (kDontCallAgain).
// Each new line is drawn into the Collision environment (environmentCollision, called after
// each produce pass) and removed when it collides with a line already stored or leaves the
// scene box, so the tree stops growing where its branches would cross (Figure 4). Lines that
// meet end to end (a branch and its parent, two siblings, two branches closing a cell) do not
// collide; a line that crosses another or ends on its side does.
//
// What it shows: a module with a `frame` (applied automatically before render, kApplyFrame,
// and before environmentCollision), produce creating modules with Engine.addModule, render
// with renderapi.Line() (the line from (0,0) to (0,1) in the module's frame),
// Engine.addEnvironment, environment.collides() (which also stores the line) with
// engine.removeModule, and Engine.setSceneBBox, whose box the Collision environment treats as
// a wall.
//
// The tree without the collision test, doubling every step, is tree-unpruned.js.
//
// Run: deco run scriptals/paper/tree.js -o tree.svg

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

ModuleLine.prototype.environmentCollision =
function (engine, environment) {
  this.render (environment)
  if (environment.collides ())
    engine.removeModule (this)
  return kDontCallAgain
}

// Initialization
var initialModule1 = new ModuleLine (new Frame2())
Engine.addModule (initialModule1)
Engine.addEnvironment ("Collision")
Engine.setSceneBBox (-5, 5, 0, 10)
