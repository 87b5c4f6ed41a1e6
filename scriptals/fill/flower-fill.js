// flower-fill.js — fills a closed shape with waving stems, leaves and flowers that never
// overlap (the paper's Figure 7, left, and Figure 11; our own design).
//
// The shape comes from the command line and is the first exposed geometry, the fill boundary:
//   deco run scriptals/fill/flower-fill.js --boundary scriptals/shapes/blob.svg -o fill.svg
// Everything random is drawn from the engine's generator, so a --seed gives one picture, byte
// for byte.
//
// How it works (paper Sections 4.4, 6, 7.1):
// - A Seeder tries kSeedsPerStep random points of the shape's box each step, kSeedTries in
//   all. A point where a small disc fits (inside the boundary, clear of everything grown so far)
//   starts a plant: its first Stem.
// - A Stem is one straight piece of a stem, kStemStep long. Its produce adds the next piece,
//   turned by a slow wave, now and then a Leaf on alternate sides, and at the plant's age a
//   Flower instead. A new Stem, Leaf or Flower is drawn into EnvironmentCollision in its
//   environmentCollision method (render(api, 1): its bounding shape) and removed if it
//   collides — so a plant stops where it would touch another one or the boundary, and a stem
//   that stops ends in a flower when one fits there.
// - Bounding shapes keep a gap between parts of one plant, so nothing ever needs to ignore its
//   parent: a stem piece is its centre line (pieces meet end to end at joints, which the
//   Collision environment does not count) and a rectangle kStemHalf wide each side that stops
//   kStemHalf short of both ends; a leaf's lens starts 3 × kStemHalf + kGap out along its
//   axis, clear of the stem; a flower's disc starts kGap beyond the stem's tip. Only the
//   drawing joins them up.
// - A Flower tries its radius straight on and turned to either side, then smaller radii,
//   testing with kDontAddGeometry, and keeps the first disc that fits.

var kStemStep = 14, kStemHalf = 2, kGap = 1
var kLeafLength = 24, kLeafHalfWidth = 6.5
var kFlowerRadius = 20, kFlowerMinRadius = 5, kFlowerTurns = [0, 40, -40, 80, -80]
var kSeedsPerStep = 12, kSeedTries = 420, kSeedRadius = 18
var kPalettes = [[0.93, 0.36, 0.45], [0.98, 0.72, 0.25], [0.62, 0.45, 0.86], [0.96, 0.55, 0.70], [0.98, 0.95, 0.92]]

var boundary = null  // the Geometry given with --boundary
var boundaryBox = null

Engine.addEnvironment("Collision")
Engine.exposeGeometry("Boundary", "setFillBoundary")

// At the start of a stroke the host hands the path being started, a point: no shape to fill, so
// the boundary stays what it was.
function setFillBoundary(geometry) {
  if (!geometry) throw new Error("flower-fill.js needs a closed shape: deco run flower-fill.js --boundary shape.svg")
  var box = geometry.getValue(kGetBoundingBox)
  if (!(box[1].x > box[0].x && box[1].y > box[0].y)) return
  boundary = geometry
  boundaryBox = box
  EnvironmentCollision.addObstacle(geometry, kDontRenderGeometry, "boundary")
  Engine.setSceneBBox(boundaryBox[0].x, boundaryBox[1].x, boundaryBox[0].y, boundaryBox[1].y)
}

// A point in [lo, hi).
function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// --- the seeder ---

function Seeder() { this.tries = 0 }

Seeder.prototype.produce = function (engine) {
  if (!boundary) throw new Error("flower-fill.js needs a closed shape: deco run flower-fill.js --boundary shape.svg")
  for (var i = 0; i < kSeedsPerStep && this.tries < kSeedTries; i++, this.tries++) {
    var p = new Vector2(between(boundaryBox[0].x, boundaryBox[1].x), between(boundaryBox[0].y, boundaryBox[1].y))
    EnvironmentCollision.Circle(p, kSeedRadius)
    if (EnvironmentCollision.collides(this, null, kDontAddGeometry)) continue
    var frame = new Frame2()
    frame.setPosition(p.x, p.y, 0)
    frame.rotateDeg(between(0, 360))
    var plant = { age: Math.floor(between(14, 34)), wave: between(0, 2 * Math.PI), speed: between(0.25, 0.5),
                  swing: between(8, 16), palette: Math.floor(between(0, kPalettes.length)) }
    engine.addModule(new Stem(frame, plant, 0))
  }
  return this.tries < kSeedTries ? kCallAgain : kDontCallAgain
}

// --- stems ---

function Stem(frame, plant, index) {
  this.frame = frame
  this.plant = plant
  this.index = index
}

Stem.prototype.produce = function (engine) {
  var tip = new Frame2(this.frame)
  tip.advance(kStemStep)
  if (this.index + 1 >= this.plant.age) {
    engine.addModule(new Flower(tip, this.plant))
    return kDontCallAgain
  }
  var next = new Frame2(tip)
  next.rotateDeg(this.plant.swing * Math.sin(this.plant.wave + this.plant.speed * this.index) + between(-4, 4))
  engine.addModule(new Stem(next, this.plant, this.index + 1))
  if (this.index % 3 === 1) {
    var side = this.index % 6 === 1 ? 1 : -1
    var leaf = new Frame2(this.frame)
    leaf.advance(kStemStep / 2)
    leaf.rotateDeg(side * between(40, 55))
    engine.addModule(new Leaf(leaf, between(0.8, 1.1)))
  }
  return kDontCallAgain
}

Stem.prototype.render = function (api, byEnvironment) {
  if (byEnvironment) {
    api.Line(0, 0, 0, kStemStep)
    api.Polygon([new Vector2(-kStemHalf, kStemHalf), new Vector2(kStemHalf, kStemHalf),
                 new Vector2(kStemHalf, kStemStep - kStemHalf), new Vector2(-kStemHalf, kStemStep - kStemHalf)])
    return
  }
  api.Color(kStrokeColor, 0.22, 0.45, 0.2)
  api.lineWidth(2.5)
  api.Line(0, 0, 0, kStemStep)
}

Stem.prototype.environmentCollision = function (engine, environment) {
  this.render(environment, 1)
  if (environment.collides()) {
    engine.removeModule(this)
    if (this.index > 0) engine.addModule(new Flower(this.frame, this.plant))  // end the stem in a flower
  }
  return kDontCallAgain
}

// --- leaves: a lens from the stem, its stored outline starting clear of the stem ---

function Leaf(frame, size) {
  this.frame = frame
  this.size = size
}

Leaf.prototype.outline = function (start) {
  var length = kLeafLength * this.size, width = kLeafHalfWidth * this.size, points = []
  for (var i = 0; i <= 8; i++) points.push(new Vector2(width * Math.sin(Math.PI * i / 8), start + (length - start) * i / 8))
  for (var j = 7; j > 0; j--) points.push(new Vector2(-width * Math.sin(Math.PI * j / 8), start + (length - start) * j / 8))
  return points
}

Leaf.prototype.render = function (api, byEnvironment) {
  if (byEnvironment) {
    api.Polygon(this.outline(3 * kStemHalf + kGap))
    return
  }
  api.Color(kStrokeColor, 0.15, 0.35, 0.15)
  api.Color(kFillColor, 0.4, 0.68, 0.3)
  api.lineWidth(1)
  api.Polygon(this.outline(0))
}

Leaf.prototype.environmentCollision = function (engine, environment) {
  this.render(environment, 1)
  if (environment.collides()) engine.removeModule(this)
  return kDontCallAgain
}

// --- flowers: petals round a centre, kGap beyond the stem's tip ---

function Flower(frame, plant) {
  this.frame = frame
  this.plant = plant
  this.radius = kFlowerRadius
  this.turn = 0
  this.petals = 5 + Math.floor(between(0, 4))
}

// The disc's centre: kGap + radius from the stem's tip, turned by this.turn degrees.
Flower.prototype.centre = function () {
  var a = this.turn * Math.PI / 180, d = kGap + this.radius
  return new Vector2(-d * Math.sin(a), d * Math.cos(a))
}

Flower.prototype.render = function (api, byEnvironment) {
  var centre = this.centre()
  if (byEnvironment) {
    api.Circle(centre, this.radius)
    return
  }
  var c = kPalettes[this.plant.palette], r = this.radius
  api.Color(kStrokeColor, 0.22, 0.45, 0.2)
  api.lineWidth(2.5)
  api.Line(new Vector2(0, 0), centre * (1 - 0.7 * r / (kGap + r)))
  api.Color(kStrokeColor, c[0] * 0.6, c[1] * 0.6, c[2] * 0.6)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.lineWidth(0.8)
  for (var i = 0; i < this.petals; i++) {
    var a = 2 * Math.PI * i / this.petals
    api.Circle(new Vector2(centre.x + 0.55 * r * Math.cos(a), centre.y + 0.55 * r * Math.sin(a)), 0.42 * r)
  }
  api.Color(kStrokeColor, 0.55, 0.38, 0.05)
  api.Color(kFillColor, 0.98, 0.82, 0.2)
  api.Circle(centre, 0.3 * r)
}

Flower.prototype.environmentCollision = function (engine, environment) {
  // Straight on, then turned to either side, then smaller: keep the first disc that fits.
  for (; this.radius >= kFlowerMinRadius; this.radius *= 0.75) {
    for (var i = 0; i < kFlowerTurns.length; i++) {
      this.turn = kFlowerTurns[i]
      this.render(environment, 1)
      if (!environment.collides(this, null, kDontAddGeometry)) {
        this.render(environment, 1)
        environment.collides()
        return kDontCallAgain
      }
    }
  }
  engine.removeModule(this)
  return kDontCallAgain
}

Engine.addModule(new Seeder())
