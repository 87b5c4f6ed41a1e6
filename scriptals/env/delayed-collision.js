// delayed-collision.js — colliding siblings resolved fairly with delayed queries (paper
// Section 6.2).
//
// Two of Listing 1's trees grow towards each other, the right one the mirror image of the
// left. With environment.collides() (Listing 1) the module asked later loses every contest:
// the left tree's modules come first in the module list, so where the trees meet the left one
// wins and the picture is lopsided. Here every new line asks with delayedQuery instead; the
// Collision environment answers when all queries of the pass are in, judging each line
// against the stored lines AND every other line of the pass, so the answer does not depend on
// who asked first: where two new lines would cross, both go, and the picture stays a mirror
// image.
//
// Two ways to ask, both from the paper: the left tree's ModuleLine has its own
// environmentCollision method; the right tree's MirrorLine has none, and the environment's
// commonQuery method serves it (an environment can be added without changing the modules).
// The callback removes the module: ModuleLine.removeModule, or the environment's removeModule.
//
// Run: deco run scriptals/env/delayed-collision.js -o delayed.svg

function ModuleLine(frame, turns) {
  this.frame = frame
  this.turns = turns
}

ModuleLine.prototype.produce = function (engine) {
  for (var i = 0; i < 2; i++) {
    var f = new Frame2(this.frame)
    f.advance(1.0)
    f.rotateDeg(this.turns[i])
    engine.addModule(new this.constructor(f, this.turns))
  }
  return kDontCallAgain
}

ModuleLine.prototype.render = function (renderapi) {
  renderapi.Line()
}

ModuleLine.prototype.environmentCollision = function (engine, environment) {
  this.render(environment)
  environment.delayedQuery(this, this, "removeModule", engine)
  return kDontCallAgain
}

ModuleLine.prototype.removeModule = function (engine) {
  engine.removeModule(this)
}

// The mirrored tree's lines: the same, without an environmentCollision method of their own.
function MirrorLine(frame, turns) {
  ModuleLine.call(this, frame, turns)
}
MirrorLine.prototype.produce = ModuleLine.prototype.produce
MirrorLine.prototype.render = ModuleLine.prototype.render

Engine.addEnvironment("Collision")

EnvironmentCollision.commonQuery = function (module, engine) {
  module.render(this, 1)
  this.delayedQuery(module, this, "removeModule", engine, module)
  return kDontCallAgain
}

EnvironmentCollision.removeModule = function (engine, module) {
  engine.removeModule(module)
}

// The trees lean towards each other: the left one turns +25° and -35°, its mirror -25° and +35°
// (positive angles turn clockwise).
var left = new Frame2()
left.setPosition(-1.5, 0, 0)
left.rotateDeg(30)
var right = new Frame2()
right.setPosition(1.5, 0, 0)
right.rotateDeg(-30)
Engine.addModule(new ModuleLine(left, [25, -35]))
Engine.addModule(new MirrorLine(right, [-25, 35]))
Engine.setSceneBBox(-7, 7, 0, 10)
