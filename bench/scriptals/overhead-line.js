// Breakdown variant (bench/growth --breakdown): overhead-frames.js plus the Line() of render.
// The frame is still kept as `f`, so no pushMatrix / multMatrix / popMatrix surrounds the line;
// tree-timed.js adds exactly that.
Engine.evalFile("timing.js")

function ModuleLineNoFrame(frame) {
  this.f = frame
}

ModuleLineNoFrame.prototype.produce = function (engine) {
  var newframe1 = new Frame2(this.f)
  newframe1.advance(1.0)
  newframe1.rotateDeg(-25)
  engine.addModule(new ModuleLineNoFrame(newframe1))

  var newframe2 = new Frame2(this.f)
  newframe2.advance(1.0)
  newframe2.rotateDeg(35)
  engine.addModule(new ModuleLineNoFrame(newframe2))

  return kDontCallAgain
}

ModuleLineNoFrame.prototype.render = function (renderapi) {
  renderapi.Line()
}

Engine.addModule(new ModuleLineNoFrame(new Frame2()))
