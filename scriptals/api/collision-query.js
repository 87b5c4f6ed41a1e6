// collision-query.js — a vine fill in the way of the shipped Vine Fill (src/env/
// collision_environment.h; docs/scriptal-api.md "Host semantics the shipped tools rely on":
// Collision). Click into a shape: a vine grows from the click and fills the shape, never
// leaving it.
//
// - The first exposed geometry's callback gets the shape clicked into and adds it with
//   EnvironmentCollision.addObstacle(shape): an obstacle is its outlines, walls — a closed shape
//   is no solid region, so the vine grows inside it with its edge as the wall
//   (kDontRenderGeometry: a module draws the shape under the vine; the environment would draw
//   it over).
// - The initial object starts the vine at the click (the Brush's mousepos, updated before the
//   callback and the initial object run).
// - Each new piece of the vine — a stem segment, a leaf — renders itself into the environment
//   in its environmentCollision method and asks EnvironmentCollision.query(): 1 when that
//   drawing collides (with the wall, another piece, the scene box), and then the piece removes
//   itself; 0 when it fits, and then it stays (query() stored it) and the vine grows on from it.
//   A stem meets its parent only at their joint, which does not count.
// - A stem grows one segment a step, turning a little, now and then branching off a side shoot
//   or a leaf; a stem whose segment is removed has reached a wall and stops.
// Directions are angles turned with cos/sin, not frames: no rotateDeg.
//
// The scene is the SVG page (1920 × 1080 user units, y down), declared with kSceneYDown:
//   deco run scriptals/api/collision-query.js --boundary scriptals/shapes/blob.svg \
//     --events scriptals/api/events/collision-query.json -o vine.svg
// In the studio: load blob.svg as the shapes to click into, then click inside.

Engine.addEnvironment("Brush")
Engine.addEnvironment("Collision")
Engine.setSceneBBox(0, 1920, 0, 1080)
Engine.setParameter(kSceneYDown, 1)
Engine.setParameter(kRunSimulation, 1)

var kLength = 16, kTurn = 0.35, kBranch = 0.25, kLeaf = 0.35, kLeafRadius = 6

var shape = null
// The shape clicked into (null: none); at the start of a stroke the host hands the path being
// started instead, a point: nothing to fill.
function fillShape(geometry) {
  var box = geometry === null ? null : geometry.getValue(kGetBoundingBox)
  shape = box !== null && box[1].x > box[0].x && box[1].y > box[0].y ? geometry : null
  if (shape !== null) EnvironmentCollision.addObstacle(shape, kDontRenderGeometry)
}
Engine.exposeGeometry("Shape to fill", "fillShape")

function Shape(geometry) { this.geometry = geometry }
Shape.prototype.render = function (api) { this.geometry.render(api) }

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function heading(angle) { return new Vector2(Math.cos(angle), Math.sin(angle)) }

// A piece stays when its drawing fits, and removes itself when query() says it collides.
function fitsOrGoes(piece, engine, environment) {
  piece.render(environment)
  if (environment.query()) engine.removeModule(piece)
  return kDontCallAgain
}

// One segment of a stem, from `from` in direction `angle`; it grows the next one a step later.
function Stem(from, angle, width) {
  this.from = from
  this.angle = angle
  this.width = width
  this.to = from + heading(angle) * kLength
}
Stem.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.22, 0.42, 0.16)
  api.lineWidth(this.width)
  api.Line(this.from, this.to)
}
Stem.prototype.environmentCollision = function (engine, environment) { return fitsOrGoes(this, engine, environment) }
Stem.prototype.produce = function (engine) {
  var width = Math.max(1.2, this.width * 0.995)
  engine.addModule(new Stem(this.to, this.angle + between(-kTurn, kTurn), width))
  var side = Math.random() < 0.5 ? -1 : 1
  if (Math.random() < kBranch) engine.addModule(new Stem(this.to, this.angle + side * between(0.7, 1.3), width * 0.8))
  else if (Math.random() < kLeaf) engine.addModule(new Leaf(this.to, this.angle + side * 1.2))
  return kDontCallAgain
}

// A leaf beside the stem on a stalk: a disc one leaf radius and a gap away, clear of the stem.
// The stalk joins the stem (a joint) and makes a leaf beyond a wall collide with it.
function Leaf(from, angle) {
  this.from = from
  this.at = from + heading(angle) * (kLeafRadius + 3)
}
Leaf.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.2, 0.4, 0.15)
  api.Color(kFillColor, 0.45, 0.7, 0.3)
  api.lineWidth(1)
  api.Line(this.from, this.at)
  api.Circle(this.at, kLeafRadius)
}
Leaf.prototype.environmentCollision = function (engine, environment) { return fitsOrGoes(this, engine, environment) }

Engine.setInitialObject({
  produce: function (engine) {
    if (shape === null) return  // the click hit no shape
    var start = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos
    engine.addModule(new Shape(shape))
    var first = between(0, 2 * Math.PI)
    for (var i = 0; i < 3; i++) engine.addModule(new Stem(new Vector2(start.x, start.y), first + i * 2.1, 3.5))
  }
})
