// Listing 1's tree without a render method: the engine skips the render pass for every module,
// so a run costs load + produce passes (+ writing an empty drawing). A cross-check of the
// in-scriptal produce timing by whole-process wall time (bench/growth, "produce-only").
Engine.evalFile("timing.js")

function ModuleLine(frame) {
  this.frame = frame
}

ModuleLine.prototype.produce = function (engine) {
  var newframe1 = new Frame2(this.frame)
  newframe1.advance(1.0)
  newframe1.rotateDeg(-25)
  engine.addModule(new ModuleLine(newframe1))

  var newframe2 = new Frame2(this.frame)
  newframe2.advance(1.0)
  newframe2.rotateDeg(35)
  engine.addModule(new ModuleLine(newframe2))

  return kDontCallAgain
}

Engine.addModule(new ModuleLine(new Frame2()))
Engine.setSceneBBox(-5, 5, 0, 10)
