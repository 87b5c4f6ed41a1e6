// document.js — drawings stay in the document (README, `--frames`; src/host/model_runner.h):
// a scriptal that sets an initial object (Engine.setInitialObject, the Flash tools' entry point)
// runs with kIncrementalRender on unless it sets the parameter itself, and what a module's render
// drew stays in the picture after the module is removed — as it stays in a Flash document.
//
// Each click starts a Fountain where the pointer went down (the Brush's mousepos). For a few
// steps the fountain throws Sparks upwards; a spark flies under gravity and, every step, adds a
// Dot at its position. A Dot renders one disc and removes itself in that same render
// (Engine.removeModule(this), as the shipped particle tool's ParticleDraw does): its disc stays,
// so each spark leaves the trail of its fall. A spark that reaches the ground removes itself too.
// The modules alive are only the sparks in flight; the picture holds every dot.
//
// Undo takes a click's drawings away, also those of dots removed long before (the events file
// clicks three times and undoes the last click).
//
// Headless: deco run scriptals/api/document.js --events scriptals/api/events/document.json -o document.svg
// Interactive: deco studio, pick api/document.js and click.

var kSparks = 9, kGravity = 0.045, kGround = 0.5
var kColors = [[0.95, 0.45, 0.15], [0.98, 0.75, 0.2], [0.85, 0.25, 0.35]]

Engine.setSceneBBox(0, 20, 0, 14)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

var clicks = 0

function Fountain(at, color) {
  this.at = at
  this.color = color
  this.thrown = 0
}
Fountain.prototype.produce = function (engine) {
  if (this.thrown === kSparks) {
    engine.removeModule(this)
    return kDontCallAgain
  }
  var angle = between(-35, 35) * Math.PI / 180, speed = between(0.32, 0.45)
  engine.addModule(new Spark(this.at, new Vector3(speed * Math.sin(angle), speed * Math.cos(angle), 0), this.color))
  this.thrown++
  return kCallAgain
}

function Spark(at, velocity, color) {
  this.p = new Vector3(at.x, at.y, 0)
  this.v = velocity
  this.color = color
  this.age = 0
}
Spark.prototype.produce = function (engine) {
  this.v = new Vector3(this.v.x, this.v.y - kGravity, 0)
  this.p = this.p + this.v
  if (this.p.y < kGround) {
    engine.removeModule(this)
    return kDontCallAgain
  }
  engine.addModule(new Dot(this.p, 0.16 * Math.max(0.4, 1 - ++this.age / 40), this.color))
  return kCallAgain
}

function Dot(p, r, color) {
  this.p = p
  this.r = r
  this.color = color
}
Dot.prototype.render = function (api) {
  var c = this.color
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.Circle(this.p, this.r)
  Engine.removeModule(this)  // drawn once: the disc stays in the document
  return kDontCallAgain
}

// The ground, drawn once by the top level.
RenderAPI.Color(kStrokeColor, 0.4, 0.35, 0.3)
RenderAPI.lineWidth(2)
RenderAPI.Line(new Vector3(0, kGround, 0), new Vector3(20, kGround, 0))

Engine.setInitialObject({
  produce: function (engine) {
    var info = EnvironmentBrush.query(kBrushGetMouseInfo)
    engine.addModule(new Fountain(info.mousepos, kColors[clicks++ % kColors.length]))
  }
})
