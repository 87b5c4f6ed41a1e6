// flower-brush.js — direct brushing (the paper's Figure 7, middle; our own design): dragging
// the pointer grows a stem that follows it, with leaves placed procedurally along it and
// flowers at its side shoots and at its end.
//
// The interaction model of the shipped tools (docs/scriptal-api.md "Host semantics the shipped
// tools rely on"): the Brush environment reports the
// pointer (query(kBrushGetMouseInfo): mousepos in scene units, buttondown, mousedir, pressure);
// Engine.setInitialObject's produce runs at the start of each stroke and adds the stroke's Tip;
// kRunSimulation makes the host step the simulation on its own. Each stroke is an undo step.
//
// - The Tip follows the pointer: each step, while the button is down, it lays Stem pieces of
//   kStep scene units from the stem's end towards the pointer (at most kCatchUp a step, so a
//   fast drag gives a smooth stem that catches up). Every kLeafEvery pieces a Leaf on
//   alternate sides, every kShootEvery pieces a short side Shoot ending in a small Flower. The
//   pen pressure (0…100; a mouse reports 0 and draws the full width) sets the stem's width.
//   Once the button is released and the stem has caught up with the pointer, it ends in a Flower.
// - Leaves, shoots and flowers are drawn once (kDontCallAgain: saved render calls).
// Random choices come from the engine's generator: the same strokes give the same picture.
//
// Interactive: deco studio, then pick studio/flower-brush.js and drag.
// Headless (a recorded stroke, see the README's "Events files"):
//   deco run scriptals/studio/flower-brush.js --events scriptals/studio/events/flower-brush.json -o flowers.svg

var kStep = 0.35, kCatchUp = 6
var kLeafEvery = 3, kShootEvery = 7
var kPetals = [[0.93, 0.36, 0.45], [0.98, 0.72, 0.25], [0.62, 0.45, 0.86], [0.96, 0.55, 0.7]]

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// --- the stroke's tip ---

function Tip(start, palette) {
  this.end = start          // where the stem ends so far
  this.heading = null       // the direction of its last piece
  this.pieces = 0
  this.side = -1  // the first leaf to the left: negative angles turn left
  this.palette = palette
}

Tip.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var width = 0.06 + 0.1 * (info.pressure ? info.pressure / 100 : 1)  // a mouse (0): full width
  for (var i = 0; i < kCatchUp; i++) {
    var towards = info.mousepos - this.end
    if (towards.length() < kStep) break
    var heading = towards / towards.length()
    var next = this.end + heading * kStep
    engine.addModule(new Stem(this.end, next, width))
    this.pieces++
    if (this.pieces % kLeafEvery === 0) {
      engine.addModule(new Leaf(next, heading, this.side, between(0.8, 1.2)))
      this.side = -this.side
    }
    if (this.pieces % kShootEvery === 0) engine.addModule(new Shoot(next, heading, -this.side, this.palette))
    this.end = next
    this.heading = heading
  }
  // After the release the stem still catches up with where the pointer left it.
  if (info.buttondown || (info.mousepos - this.end).length() >= kStep) return kCallAgain
  if (this.heading !== null) engine.addModule(new Flower(this.end, 0.55, this.palette))
  return kDontCallAgain
}

// --- stem pieces, leaves, shoots, flowers ---

function Stem(a, b, width) {
  this.a = a
  this.b = b
  this.width = width
}
Stem.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.2, 0.45, 0.18)
  api.lineWidth(this.width * 40)
  api.Line(this.a, this.b)
  return kDontCallAgain
}

// A frame at `p` whose heading is `direction` turned by `degrees`.
function frameAt(p, direction, degrees) {
  var f = new Frame2()
  f.setPosition(p.x, p.y, 0)
  f.setHeading(direction)
  f.rotateDeg(degrees)
  return f
}

function Leaf(p, heading, side, size) {
  this.frame = frameAt(p, heading, side * between(45, 60))
  this.size = size
}
Leaf.prototype.render = function (api) {
  var s = this.size
  api.Color(kStrokeColor, 0.15, 0.35, 0.12)
  api.Color(kFillColor, 0.35, 0.65, 0.25)
  api.lineWidth(1)
  api.Polygon([new Vector3(0, 0, 0), new Vector3(0.22 * s, 0.35 * s, 0), new Vector3(0.12 * s, 0.8 * s, 0),
               new Vector3(0, 1.0 * s, 0), new Vector3(-0.12 * s, 0.8 * s, 0), new Vector3(-0.22 * s, 0.35 * s, 0)])
  return kDontCallAgain
}

function Shoot(p, heading, side, palette) {
  this.frame = frameAt(p, heading, side * between(35, 55))
  this.length = between(0.6, 1.1)
  this.palette = palette
}
Shoot.prototype.produce = function (engine) {
  var tip = new Frame2(this.frame)
  tip.advance(this.length)
  engine.addModule(new Flower(tip.position(), between(0.3, 0.42), this.palette))
  return kDontCallAgain
}
Shoot.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.2, 0.45, 0.18)
  api.lineWidth(2)
  api.Line(new Vector3(0, 0, 0), new Vector3(0, this.length, 0))
  return kDontCallAgain
}

function Flower(p, radius, palette) {
  this.p = p
  this.radius = radius
  this.petals = 5 + Math.floor(Math.random() * 3)
  this.turn = between(0, 360)
  this.color = kPetals[palette]
}
Flower.prototype.render = function (api) {
  var c = this.color
  api.Color(kStrokeColor, c[0] * 0.7, c[1] * 0.7, c[2] * 0.7)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.lineWidth(1)
  for (var i = 0; i < this.petals; i++) {
    var a = (this.turn + 360 * i / this.petals) * Math.PI / 180
    var d = this.radius * 0.55
    api.Circle(new Vector3(this.p.x + d * Math.cos(a), this.p.y + d * Math.sin(a), 0), this.radius * 0.45)
  }
  api.Color(kFillColor, 0.99, 0.85, 0.3)
  api.Circle(this.p, this.radius * 0.3)
  return kDontCallAgain
}

// Each stroke: a Tip at the pointer, with a palette of its own.
Engine.setInitialObject({
  produce: function (engine) {
    var info = EnvironmentBrush.query(kBrushGetMouseInfo)
    engine.addModule(new Tip(info.mousepos, Math.floor(Math.random() * kPetals.length)))
  }
})
