// vine-fill.js — Vine Fill: a click into a shape grows a vine from the click that fills the
// shape densely with branching, curling stems, leaves and flowers (after Flash's Vine Fill; the
// paper's Figures 11 and 13; our own code and art).
//
// Click into a shape: its outline becomes the wall (EnvironmentCollision.addObstacle: a closed
// shape is no solid region, the vine grows inside it with its edge as the wall); a click that
// hits no shape fills the stage, the scene box being the wall. Each click is an undo step.
//
// How it grows (paper Sections 4.4, 6; API-NOTES "Collision"):
// - Three stems leave the click. A Stem is one segment; its produce adds the next one, turned
//   by the stem's bend, which drifts so that the stem meanders and now and then curls. Every
//   joint carries a Leaf on alternate sides and every third one a branch on the side away from
//   it, at the menu's branch angle (the stem itself bends away a little: a fork).
// - Each new piece renders its bounding shape into EnvironmentCollision in its
//   environmentCollision method and asks query(): 1 means it collides (with the wall, with the
//   vine), and it removes itself. A stem segment's bounding shape is its centre line and a
//   band kBand × the pattern scale wide each side that keeps other stems away; the band starts
//   where it clears the other pieces of its joint, so a vine never collides with itself where
//   it branches. A leaf's is its symbol's box, starting clear of the stem.
// - A stem whose segment collides ends at its parent's tip, which adds the ending a step later
//   (so that it is tested before it is drawn): a Flower (the menu's share of the ends; a third
//   of that share of the joints carry a flower instead of a leaf), else a curled Tendril, on a
//   short shoot a Leaf, when one fits. Flowers turn aside and shrink until they fit. Segments
//   stay dormant for a while and then sprout a branch where a probe (kDontAddGeometry) finds
//   room, so the vine fills the shape and does not stay a sparse tree.
// - The leaf and the flower are replaceable symbols (Engine.exposeGeometry; svg/vine-fill-
//   leaf.svg and svg/vine-fill-flower.svg by default, recoloured by the menu's colours).
// Random choices come from the engine's generator: the same clicks give the same picture.
//
// Menu (Engine.makeMenu "VineFill"): leaf, flower and branch colours, branch angle, pattern
// scale, segment length, flowers (the share of stem ends that flower), animate pattern (each frame step
// a timeline frame, as Flash did) and the frame step. The scene is the shapes' page
// (scriptals/shapes/: 1920 × 1080 user units, y down).
//
// Interactive: deco studio, open tools/vine-fill.js and click into the shape.
// Headless:
//   deco run scriptals/tools/vine-fill.js --boundary scriptals/shapes/blob.svg \
//     --events scriptals/tools/events/vine-fill.json -o vine.svg
//   (add -o vine.gif --set iAnimate=1 for the growth as an animation)

Engine.evalFile("lib/symbol.js")
Engine.evalFile("lib/fill-stage.js")  // the shapes' page, y down; `shape`: the shape clicked into

function VineFill() {}

Engine.makeMenu("VineFill", ["Vine Fill",
  ["vLeafColor", new Vector3(0.33, 0.6, 0.22), "Leaf colour:", [0, 1]],
  ["vFlowerColor", new Vector3(0.9, 0.36, 0.5), "Flower colour:", [0, 1]],
  ["sdiv", "divider", " ", [0, 0]],
  ["vBranchColor", new Vector3(0.25, 0.38, 0.14), "Branch colour:", [0, 1]],
  ["fBranchAngle", 45, "Branch angle:", [25, 90], 0, "°"],
  ["fPatternScale", 100, "Pattern scale:", [25, 400], 0, "%"],
  ["fSegmentLength", 16, "Segment length:", [6, 60], 1, "px"],
  ["iFlowers", 35, "Flowers:", [0, 100], "%"],
  ["sdiv", "divider", " ", [0, 0]],
  ["iAnimate", 0, "Animate pattern", [0, 1]],
  ["iFrameStep", 4, "Frame step:", [1, 20], "steps"]])

var kBand = 3.4            // a stem's band each side, at pattern scale 100 %
var kLeafLength = 26, kLeafAngle = 55, kFlowerSize = 26
var kMaxBend = 14          // degrees a segment at most, while the stem meanders
var kSprouts = 3           // a segment's late branches (tries)
var kProbe = 2.5           // segments of room a new branch needs

// The symbols, exposed after the shape to fill (lib/fill-stage.js).
var leafSymbol = new ToolSymbol("Leaf", "svg/vine-fill-leaf.svg", VineFill.vLeafColor, "base")
var flowerSymbol = new ToolSymbol("Flower", "svg/vine-fill-flower.svg", VineFill.vFlowerColor, "centre")
leafSymbol.expose(function (s) { VineFill.vLeafColor = s.colour })
flowerSymbol.expose(function (s) { VineFill.vFlowerColor = s.colour })

VineFill.variableUpdated = function (name) {
  if (name == "vLeafColor") leafSymbol.setColour(VineFill.vLeafColor)
  if (name == "vFlowerColor") flowerSymbol.setColour(VineFill.vFlowerColor)
}

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function radians(degrees) { return degrees * Math.PI / 180 }
function heading(angle) { return new Vector2(Math.cos(angle), Math.sin(angle)) }
// A frame at p whose heading is the angle (radians, in scene coordinates).
function frameAt(p, angle) {
  var f = new Frame2()
  f.setPosition(p.x, p.y, 0)
  f.setHeading(heading(angle))
  return f
}

// Where a band of half-width `band` along one direction clears a band (and a centre line) along
// another `apart` radians off it, both from one joint.
function clearance(band, apart) {
  var a = Math.max(Math.abs(apart), radians(20))
  return band * (1 + Math.cos(a)) / Math.sin(a) + 0.5 * band
}

// Whether a piece's bounding shape fits: query() answers 1 when it collides, and stores it
// either way; with kDontAddGeometry a probe, stored not.
function fits(piece, environment, probe) {
  piece.render(environment, 1)
  return probe ? !environment.collides(piece, null, probe) : !environment.query()
}

// The growth parameters of one fill, read from the menu at the click.
function Growth() {
  var k = VineFill.fPatternScale / 100
  this.scale = k
  this.length = VineFill.fSegmentLength * k
  this.band = kBand * k
  this.branch = radians(VineFill.fBranchAngle)
  this.branchColour = VineFill.vBranchColor
}

// --- stems ---

// One segment from `from` along `angle`; `bend` is the stem's turn per segment (radians), `side`
// the side of the next leaf (1 or -1), `start` where its band starts.
function Stem(growth, parent, from, angle, bend, width, side, start, index) {
  this.growth = growth
  this.parent = parent
  this.ending = null
  this.from = from
  this.angle = angle
  this.bend = bend
  this.width = width
  this.side = side
  this.start = start
  this.index = index
  this.to = from + heading(angle) * growth.length
  this.grown = false
  this.sprouts = kSprouts
  this.wait = Math.floor(between(6, 14))
}

Stem.prototype.render = function (api, byEnvironment) {
  var g = this.growth
  if (byEnvironment) {
    api.Line(this.from, this.to)
    if (this.start < g.length - g.band) {
      var d = heading(this.angle), n = new Vector2(-d.y, d.x) * g.band
      var a = this.from + d * this.start, b = this.from + d * (g.length - g.band)
      api.Polygon([a - n, b - n, b + n, a + n])
    }
    return
  }
  var c = g.branchColour
  api.Color(kStrokeColor, c.x, c.y, c.z)
  api.lineWidth(this.width)
  api.Line(this.from, this.to)
}

// A segment that collides goes; the stem ends at its parent's tip, which adds the ending a step
// later (so it is tested before it is drawn): a Flower or a Tendril, on a short shoot a Leaf.
Stem.prototype.environmentCollision = function (engine, environment) {
  if (fits(this, environment)) return kDontCallAgain
  engine.removeModule(this)
  if (this.parent === null) return kDontCallAgain
  this.parent.ending = this.index > 2 && Math.random() * 100 < VineFill.iFlowers
                       ? new Flower(this.growth, this.from, this.angle)
                       : this.index > 2 ? new Tendril(this.growth, this.from, this.angle, this.bend)
                       : new Leaf(this.growth, this.from, this.angle, between(0.6, 0.8), this.parent)
  return kDontCallAgain
}

Stem.prototype.produce = function (engine) {
  var g = this.growth
  if (this.ending !== null) engine.addModule(this.ending)
  this.ending = null
  if (!this.grown) {
    this.grown = true
    animation.grew = true
    // The bend drifts; a stem bent far turns back now and then: meanders and curls.
    var bend = this.bend + radians(between(-4, 4))
    if (Math.abs(bend) > radians(kMaxBend)) bend = Math.random() < 0.3 ? -bend * 0.5 : bend * 0.8
    var shoot = this.angle - this.side * g.branch * 0.75
    var forks = this.index % 3 == 2 && this.room(shoot)
    var width = Math.max(0.9, this.width * 0.99)
    var next = this.angle + bend + (forks ? this.side * g.branch / 4 : 0)
    engine.addModule(new Stem(g, this, this.to, next, bend, width, -this.side, clearance(g.band, g.branch * 0.75), this.index + 1))
    if (forks) engine.addModule(new Stem(g, this, this.to, shoot, -this.side * Math.abs(bend), width * 0.85, this.side,
                                         clearance(g.band, g.branch), 0))
    var aside = next + this.side * radians(kLeafAngle + between(-8, 8))
    engine.addModule(Math.random() * 300 < VineFill.iFlowers ? new Flower(g, this.to, aside, radians(kLeafAngle))
                                                            : new Leaf(g, this.to, aside, between(0.75, 1.15)))
    return kCallAgain
  }
  // Dormant, then a late branch into the room that is left beside the segment.
  if (this.sprouts == 0) return kDontCallAgain
  if (--this.wait > 0) return kCallAgain
  var side = this.sprouts % 2 ? 1 : -1, angle = this.angle + side * g.branch
  if (this.room(angle)) engine.addModule(new Stem(g, this, this.to, angle, side * radians(between(2, 8)),
                                                  Math.max(0.9, this.width * 0.8), -side, clearance(g.band, g.branch), 0))
  this.wait = Math.floor(between(8, 20))
  this.sprouts--
  return kCallAgain
}

// Whether a branch from the tip along `angle` has room to grow a few segments: a probe of its
// centre line and band (kDontAddGeometry), kProbe segments long.
Stem.prototype.room = function (angle) {
  var g = this.growth, d = heading(angle), n = new Vector2(-d.y, d.x) * g.band
  var a = this.to + d * clearance(g.band, g.branch), b = this.to + d * (kProbe * g.length)
  EnvironmentCollision.Line(this.to, b)
  EnvironmentCollision.Polygon([a - n, b - n, b + n, a + n])
  return !EnvironmentCollision.collides(this, null, kDontAddGeometry)
}

// --- leaves: the leaf symbol on a short stalk, its box starting clear of the stem ---

// A leaf at a stem's end continues the stem: `last` is the stem it ends (its box may start at
// the stalk), which gets a smaller leaf to try when this one does not fit.
function Leaf(growth, at, angle, size, last) {
  this.growth = growth
  this.at = at
  this.angle = angle
  this.last = last || null
  this.frame = frameAt(at, angle)
  this.size = size * kLeafLength * growth.scale
  this.stalk = 0.12 * this.size
}

Leaf.prototype.render = function (api, byEnvironment) {
  var g = this.growth
  if (byEnvironment) {
    // The box from where it clears the stem, and the line that joins it to the stem (so that
    // no leaf jumps over a wall).
    var lift = new Vector2(0, this.stalk)  // the symbol starts at the stalk's end
    var start = Math.max(this.last !== null ? g.band : clearance(g.band, radians(kLeafAngle - 8)), this.stalk)
    api.Line(new Vector2(0, 0), new Vector2(0, start))
    api.Polygon(leafSymbol.box(this.size, start - this.stalk).map(function (p) { return p + lift }))
    return
  }
  var c = g.branchColour
  api.Color(kStrokeColor, c.x, c.y, c.z)
  api.lineWidth(1)
  api.Line(new Vector2(0, 0), new Vector2(0, this.stalk))
  api.translateRel(0, this.stalk)
  leafSymbol.draw(api, this.size)
}

Leaf.prototype.environmentCollision = function (engine, environment) {
  if (fits(this, environment)) return kDontCallAgain
  engine.removeModule(this)
  if (this.last !== null && this.size > 0.5 * kLeafLength * this.growth.scale)
    this.last.ending = new Leaf(this.growth, this.at, this.angle, 0.7 * this.size / (kLeafLength * this.growth.scale), this.last)
  return kDontCallAgain
}

// --- flowers: the flower symbol beyond a stem's end, turned aside and shrunk until it fits ---

// `apart`: the flower's angle off its stem (a joint's flower; a stem's end: none).
function Flower(growth, at, angle, apart) {
  this.growth = growth
  this.reach = 1 / Math.max(Math.sin(apart || Math.PI / 2), 0.5)
  this.at = at
  this.angle = angle
  this.radius = kFlowerSize / 2 * growth.scale * between(0.8, 1.15)
  this.turn = 0
  this.spin = between(0, 360)
}

Flower.prototype.centre = function () {
  return this.at + heading(this.angle + this.turn) * ((this.radius + 1.2 * this.growth.band) * this.reach)
}

Flower.prototype.render = function (api, byEnvironment) {
  var centre = this.centre()
  if (byEnvironment) {
    api.Line(this.at, centre)  // the stalk: no flower beyond a wall
    api.Circle(centre, this.radius)
    return
  }
  var c = this.growth.branchColour
  api.Color(kStrokeColor, c.x, c.y, c.z)
  api.lineWidth(1)
  api.Line(this.at, centre)
  api.pushMatrix()
  api.translate(centre.x, centre.y)
  api.rotate(this.spin)
  flowerSymbol.draw(api, 2 * this.radius)
  if (flowerSymbol.replacement === null) {  // the default flower's heart
    api.Color(kStrokeColor, 0.6, 0.42, 0.08)
    api.Color(kFillColor, 0.99, 0.84, 0.3)
    api.Circle(new Vector2(0, 0), 0.24 * this.radius)
  }
  api.popMatrix()
}

// Straight on, turned to either side, then smaller (four sizes): the first disc that fits stays.
Flower.prototype.environmentCollision = function (engine, environment) {
  var radius = this.radius, turns = [0, 0.6, -0.6], tries = 4 * turns.length
  for (var k = 0; k < tries; k++) {
    this.radius = radius * Math.pow(0.8, Math.floor(k / turns.length))
    this.turn = turns[k % turns.length]
    if (fits(this, environment, kDontAddGeometry)) break
  }
  if (k == tries || !fits(this, environment)) engine.removeModule(this)
  return kDontCallAgain
}

// --- tendrils: a stem's end curling up in a tight spiral ---

// Quarter turns of a circle (cubic Béziers), each smaller than the last, leaving `at` along
// `angle` and turning to the side of the stem's bend.
function Tendril(growth, at, angle, bend) {
  this.growth = growth
  this.arcs = []
  var s = bend < 0 ? -1 : 1, r = between(0.35, 0.5) * growth.length, a = angle - s * Math.PI / 2
  var centre = at - heading(a) * r, k = 0.5523 * s
  for (var i = 0; i < 5; i++, r *= 0.68) {
    var b = a + s * Math.PI / 2, p0 = centre + heading(a) * r, p3 = centre + heading(b) * r
    this.arcs.push([p0, p0 + heading(a + Math.PI / 2) * (k * r), p3 - heading(b + Math.PI / 2) * (k * r), p3])
    centre = p3 - heading(b) * (r * 0.68)
    a = b
  }
}

Tendril.prototype.render = function (api, byEnvironment) {
  if (!byEnvironment) {
    var c = this.growth.branchColour
    api.Color(kStrokeColor, c.x, c.y, c.z)
    api.lineWidth(0.9)
  }
  for (var i = 0; i < this.arcs.length; i++) api.Bezier(this.arcs[i][0], this.arcs[i][1], this.arcs[i][2], this.arcs[i][3])
}

Tendril.prototype.environmentCollision = function (engine, environment) {
  if (!fits(this, environment)) engine.removeModule(this)
  return kDontCallAgain
}

// --- the click, and the animation ---

Engine.setInitialObject({
  produce: function (engine) {
    var start = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos
    if (shape !== null) EnvironmentCollision.addObstacle(shape, kDontRenderGeometry)
    var g = new Growth(), first = between(0, 2 * Math.PI)
    for (var i = 0; i < 3; i++) {
      var side = i % 2 ? 1 : -1
      engine.addModule(new Stem(g, null, new Vector2(start.x, start.y), first + i * 2 * Math.PI / 3,
                                side * radians(between(3, 9)), 1.8, side, clearance(g.band, 2 * Math.PI / 3), 0))
    }
  }
})

// Animate pattern: every iFrameStep steps in which the vine grew end a timeline frame.
var animation = { grew: false, steps: 0, timeline: RenderAPI.getParameter(kRenderAPIname) == "Flash" }
function StartEach() {
  if (!animation.grew) return
  animation.grew = false
  if (VineFill.iAnimate && animation.timeline && ++animation.steps % VineFill.iFrameStep == 0) RenderAPI.command(kCommandNextFrame)
}
