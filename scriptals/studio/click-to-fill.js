// click-to-fill.js — a click inside a shape fills it (the paper's Figure 7, left; our own
// design): discs of decreasing size packed into the shape the user clicked, none overlapping.
//
// The interaction model (docs/scriptal-api.md "Host semantics the shipped tools rely on"): the
// first exposed geometry is the obstacle — the host calls its callback, fillShape, with the shape
// the user clicked into (null when the click hit none); then the initial object's produce
// (Engine.setInitialObject) starts the fill of that shape. Each click is an undo step: undo takes
// its discs away (the Collision environment sets their shapes aside, so a redo brings them back as
// they were).
//
// - The shape becomes the Collision environment's boundary region (setBoundary), and its
//   outline is drawn (Outline).
// - A Packer tries kTriesPerStep random points of the shape's box each step, with a radius
//   that shrinks from kMaxRadius to kMinRadius over kTries tries; where a disc of that radius
//   fits (inside the boundary, clear of every disc so far, of any fill) it adds a Disc and
//   stores its circle in the environment under the Disc.
// Random choices come from the engine's generator: the same clicks give the same picture.
//
// The scene is the SVG page of the shapes (user units, y down), declared with kSceneYDown, so
// deco run and the studio draw it the way the shapes were drawn:
//   deco run scriptals/studio/click-to-fill.js --boundary scriptals/studio/shapes.svg \
//     --events scriptals/studio/events/click-to-fill.json -o filled.svg
// In the studio: load shapes.svg as the shapes to click into, then click inside them.

var kTries = 900, kTriesPerStep = 60, kMaxRadius = 28, kMinRadius = 3
var kPalettes = [[[0.93, 0.36, 0.45], [0.98, 0.72, 0.25]], [[0.25, 0.5, 0.85], [0.45, 0.8, 0.75]],
                 [[0.55, 0.35, 0.75], [0.95, 0.55, 0.7]]]

Engine.setSceneBBox(0, 600, 0, 400)
Engine.setParameter(kSceneYDown, 1)
Engine.addEnvironment("Collision")
Engine.setParameter(kRunSimulation, 1)

var shape = null
// The shape clicked into (null: none); at the start of a stroke the host hands the path being
// started instead, a point: nothing to fill.
function fillShape(geometry) {
  var box = geometry === null ? null : geometry.getValue(kGetBoundingBox)
  shape = box !== null && box[1].x > box[0].x && box[1].y > box[0].y ? geometry : null
}
Engine.exposeGeometry("Shape to fill", "fillShape")

var fills = 0

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

function Outline(geometry) { this.geometry = geometry }
Outline.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.45, 0.45, 0.5)
  api.Color(kFillColor, 0, 0, 0, 0)
  api.lineWidth(1.5)
  this.geometry.render(api)
  return kDontCallAgain
}

function Packer(box, palette) {
  this.box = box
  this.palette = palette
  this.tries = 0
}
Packer.prototype.produce = function (engine) {
  for (var i = 0; i < kTriesPerStep && this.tries < kTries; i++, this.tries++) {
    var r = kMaxRadius + (kMinRadius - kMaxRadius) * Math.sqrt(this.tries / kTries)
    var p = new Vector2(between(this.box[0].x, this.box[1].x), between(this.box[0].y, this.box[1].y))
    EnvironmentCollision.Circle(p, r)
    if (EnvironmentCollision.collides(this, null, kDontAddGeometry)) continue
    var disc = new Disc(p, r, this.palette[this.tries % 2])
    engine.addModule(disc)
    EnvironmentCollision.Circle(p, r)
    EnvironmentCollision.collides(disc)
  }
  return this.tries < kTries ? kCallAgain : kDontCallAgain
}

function Disc(p, r, color) {
  this.p = p
  this.r = r
  this.color = color
}
Disc.prototype.render = function (api) {
  var c = this.color
  api.Color(kStrokeColor, c[0] * 0.6, c[1] * 0.6, c[2] * 0.6)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.lineWidth(1)
  api.Circle(this.p, this.r * 0.92)
  return kDontCallAgain
}

Engine.setInitialObject({
  produce: function (engine) {
    if (shape === null) return  // the click hit no shape
    EnvironmentCollision.setBoundary(shape)
    engine.addModule(new Outline(shape))
    engine.addModule(new Packer(shape.getValue(kGetBoundingBox), kPalettes[fills % kPalettes.length]))
    fills++
  }
})
function GetUndoData() { return fills }
function SetUndoData(n) { fills = n }
