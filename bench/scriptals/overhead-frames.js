// Breakdown variant (bench/growth --breakdown): overhead-bare.js plus Listing 1's Frame2 math in
// produce. The frame is kept as `f`, not `frame`, so the engine does not apply it in render
// (which draws nothing).
Engine.evalFile("timing.js")

function ModuleFrames(frame) {
  this.f = frame
}

ModuleFrames.prototype.produce = function (engine) {
  var newframe1 = new Frame2(this.f)
  newframe1.advance(1.0)
  newframe1.rotateDeg(-25)
  engine.addModule(new ModuleFrames(newframe1))

  var newframe2 = new Frame2(this.f)
  newframe2.advance(1.0)
  newframe2.rotateDeg(35)
  engine.addModule(new ModuleFrames(newframe2))

  return kDontCallAgain
}

ModuleFrames.prototype.render = function (renderapi) {}

Engine.addModule(new ModuleFrames(new Frame2()))
