// The binary tree of the paper's Listing 1 (Section 4.4), without the collision environment:
// every module draws one line and, in its first produce, adds two children at its tip turned by
// -25 and +35 degrees. After N steps the list holds 2^(N+1) - 1 modules, 2^N of them new.
// Used by bench/growth (see bench/README.md); keep it identical in meaning to
// bench/baseline/tree.mjs.

function ModuleLine(frame) {
  this.frame = frame
}

ModuleLine.prototype.produce = function (engine) {
  // branch 1
  var newframe1 = new Frame2(this.frame)
  newframe1.advance(1.0)
  newframe1.rotateDeg(-25)
  engine.addModule(new ModuleLine(newframe1))

  // branch 2
  var newframe2 = new Frame2(this.frame)
  newframe2.advance(1.0)
  newframe2.rotateDeg(35)
  engine.addModule(new ModuleLine(newframe2))

  return kDontCallAgain
}

ModuleLine.prototype.render = function (renderapi) {
  renderapi.Line()
}

// Initialization
var initialModule1 = new ModuleLine(new Frame2())
Engine.addModule(initialModule1)
Engine.setSceneBBox(-5, 5, 0, 10)
