// flower-brush.js — Flower brush: dragging grows a flowering branch that follows the pointer, with
// leaves, side branches, flowers and fruit (our own design and drawings, after Flash's Flower
// Brush, the paper's Figures 1, 13 and 14; direct brushing, Figure 7, middle).
//
// The interaction model of the shipped tools (docs/scriptal-api.md "Host semantics the shipped
// tools rely on"): the Brush environment reports the pointer (query(kBrushGetMouseInfo):
// mousepos in scene units, buttondown, pressure); Engine.setInitialObject's produce runs at the
// start of each stroke and adds the stroke's Tip; kRunSimulation makes the host step on its own.
// Each stroke is an undo step.
//
// - The Tip follows the pointer: each step, while the button is down, it lays Stem pieces of
//   kStep scene units from the branch's end towards the pointer (at most kCatchUp a step, so a
//   fast drag gives a smooth branch that catches up). At each piece, by chance: a Leaf
//   (iLeafDensity %), on alternate sides, and a side Shoot (iBranchDensity %, at least kShootGap
//   pieces apart) that curls away and ends in a flower or (iFruitPercent % of them) a fruit. The
//   pen pressure (0…100; a mouse reports 0 and draws the full width) sets the branch's width.
//   Once the button is up and the branch has caught up with the pointer, it ends in a flower.
// - With "Branch" off the branch and the shoots are not drawn: the leaves, flowers and fruit
//   are laid along the stroke alone.
// - Leaves, flowers and fruit are drawn once (kDontCallAgain: saved render calls).
// Random choices come from the engine's generator: the same strokes give the same picture.
//
// Menu: flower type (garden flower, rose, poinsettia, berry: each its own drawings), the flower,
// leaf, fruit and branch colours, the flower, leaf and fruit sizes, branch and leaf density, the
// share of fruit, "Branch". Symbols: "Flower", "Leaf" and "Fruit" (svg/flower-brush-TYPE-*.svg,
// tinted with the menu's colours; Symbols → Replace… draws the user's own instead).
//
// Interactive: deco studio, then pick tools/flower-brush.js and drag.
// Headless (a recorded stroke, see the README's "Events files"):
//   deco run scriptals/tools/flower-brush.js --events scriptals/tools/events/flower-brush.json -o flowers.svg
//   … --set iType=Rose --set fFlowerSize=2 changes the picture.

Engine.evalFile("lib/brush-symbols.js")

var kStep = 0.3, kCatchUp = 6, kShootGap = 4

function FlowerBrush() {}
Engine.makeMenu("FlowerBrush", ["Flower Brush",
  ["iType", 1, "Flower type:", ["Garden flower", "Rose", "Poinsettia", "Berry"]],
  ["vFlowerColor", new Vector3(0.93, 0.42, 0.55), "Flower colour:", [0, 1]],
  ["fFlowerSize", 1.4, "Flower size:", [0.2, 5], 2, "units"],
  ["vLeafColor", new Vector3(0.36, 0.62, 0.26), "Leaf colour:", [0, 1]],
  ["fLeafSize", 1.1, "Leaf size:", [0.2, 5], 2, "units"],
  ["vFruitColor", new Vector3(0.82, 0.16, 0.22), "Fruit colour:", [0, 1]],
  ["fFruitSize", 0.8, "Fruit size:", [0.2, 5], 2, "units"],
  ["sdiv", "divider", " ", [0, 0]],
  ["iBranchDensity", 45, "Branch density:", [0, 100], "%"],
  ["iLeafDensity", 55, "Leaf density:", [0, 100], "%"],
  ["iFruitPercent", 30, "Fruit:", [0, 100], "%"],
  ["iBranch", 1, "Branch", [0, 1]],
  ["vBranchColor", new Vector3(0.3, 0.4, 0.17), "Branch colour:", [0, 1]]])

// Each type's drawings: the flower's layers (the first tinted with the flower colour, a heart
// in its own), the leaf and the fruit.
var kHeart = new Vector3(0.98, 0.83, 0.3), kCyathia = new Vector3(0.75, 0.8, 0.25)
function typeDrawings(type) {
  var F = FlowerBrush
  return [
    { flower: [["svg/flower-brush-garden-petals.svg", F.vFlowerColor], ["svg/flower-brush-garden-heart.svg", kHeart]],
      leaf: "svg/flower-brush-garden-leaf.svg", fruit: "svg/flower-brush-garden-bud.svg" },
    { flower: [["svg/flower-brush-rose-flower.svg", F.vFlowerColor]],
      leaf: "svg/flower-brush-rose-leaf.svg", fruit: "svg/flower-brush-rose-bud.svg" },
    { flower: [["svg/flower-brush-poinsettia-bracts.svg", F.vFlowerColor], ["svg/flower-brush-poinsettia-heart.svg", kCyathia]],
      leaf: "svg/flower-brush-poinsettia-leaf.svg", fruit: "svg/flower-brush-garden-bud.svg" },
    { flower: [["svg/flower-brush-berry-blossom.svg", F.vFlowerColor], ["svg/flower-brush-garden-heart.svg", kHeart]],
      leaf: "svg/flower-brush-berry-leaf.svg", fruit: "svg/flower-brush-berry-fruit.svg" }][type - 1]
}

var drawings = typeDrawings(FlowerBrush.iType)
var flowerSymbol = new BrushSymbol("Flower", drawings.flower)
var leafSymbol = new BrushSymbol("Leaf", [[drawings.leaf, FlowerBrush.vLeafColor]])
var fruitSymbol = new BrushSymbol("Fruit", [[drawings.fruit, FlowerBrush.vFruitColor]])
flowerSymbol.expose()
leafSymbol.expose()
fruitSymbol.expose()

// The next strokes draw with the new values; what was drawn stays.
FlowerBrush.variableUpdated = function (name) {
  var F = FlowerBrush
  if (name === "iType") {
    var d = typeDrawings(F.iType)
    flowerSymbol.setDefault(d.flower)
    leafSymbol.setDefault([[d.leaf, F.vLeafColor]])
    fruitSymbol.setDefault([[d.fruit, F.vFruitColor]])
  }
  if (name === "vFlowerColor") flowerSymbol.tint(0, F.vFlowerColor)
  if (name === "vLeafColor") leafSymbol.tint(0, F.vLeafColor)
  if (name === "vFruitColor") fruitSymbol.tint(0, F.vFruitColor)
}

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function chance(percent) { return Math.random() * 100 < percent }
function headingDeg(v) { return Math.atan2(v.x, v.y) * 180 / Math.PI }
function turned(v, degrees) {  // v turned the Deco way: positive from +y towards +x
  var a = degrees * Math.PI / 180
  return new Vector3(v.x * Math.cos(a) + v.y * Math.sin(a), -v.x * Math.sin(a) + v.y * Math.cos(a), 0)
}

// --- the stroke's tip ---

function Tip(start) {
  this.end = start          // where the branch ends so far
  this.heading = null       // the direction of its last piece
  this.pieces = 0
  this.lastShoot = 0
  this.side = -1            // the first leaf to the left: negative angles turn left
}

Tip.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var width = 0.05 + 0.09 * (info.pressure ? info.pressure / 100 : 1)  // a mouse (0): full width
  for (var i = 0; i < kCatchUp; i++) {
    var towards = info.mousepos - this.end
    if (towards.length() < kStep) break
    var heading = towards / towards.length()
    var next = this.end + heading * kStep
    if (FlowerBrush.iBranch) engine.addModule(new Stem(this.end, next, width))
    this.pieces++
    if (chance(FlowerBrush.iLeafDensity)) {
      engine.addModule(new PlacedSymbol(leafSymbol, next, headingDeg(heading) + this.side * between(40, 70), FlowerBrush.fLeafSize * between(0.7, 1.1), true))
      this.side = -this.side
    }
    if (this.pieces - this.lastShoot >= kShootGap && chance(FlowerBrush.iBranchDensity)) {
      engine.addModule(new Shoot(next, turned(heading, -this.side * between(30, 55)), -this.side, width * 0.6))
      this.lastShoot = this.pieces
    }
    this.end = next
    this.heading = heading
  }
  // After the release the branch still catches up with where the pointer left it.
  if (info.buttondown || (info.mousepos - this.end).length() >= kStep) return kCallAgain
  if (this.heading !== null) engine.addModule(flower(this.end, FlowerBrush.fFlowerSize * 1.15))
  return kDontCallAgain
}

// --- branch pieces and side shoots; leaves, flowers and fruit are PlacedSymbols ---

// A flower, turned at random (lib/brush-symbols.js: drawn once).
function flower(p, size) {
  var turn = between(0, 360)
  return new PlacedSymbol(flowerSymbol, p, turn, size, false)
}

function Stem(a, b, width) {
  this.a = a
  this.b = b
  this.width = width
  this.color = FlowerBrush.vBranchColor
}
Stem.prototype.render = function (api) {
  api.Color(kStrokeColor, this.color.x, this.color.y, this.color.z)
  api.lineWidth(this.width * 40)
  api.Line(this.a, this.b)
  return kDontCallAgain
}

// A side shoot: a few pieces curling to one side, a leaf on it, a flower or a fruit at its end.
function Shoot(p, direction, curl, width) {
  this.p = p
  this.direction = direction
  this.curl = curl
  this.width = width
}
Shoot.prototype.produce = function (engine) {
  var p = this.p, d = this.direction, pieces = 2 + Math.floor(Math.random() * 3)
  for (var i = 0; i < pieces; i++) {
    var next = p + d * kStep
    if (FlowerBrush.iBranch) engine.addModule(new Stem(p, next, this.width))
    if (i === 1 && chance(FlowerBrush.iLeafDensity))
      engine.addModule(new PlacedSymbol(leafSymbol, next, headingDeg(d) - this.curl * between(40, 60), FlowerBrush.fLeafSize * between(0.55, 0.8), true))
    p = next
    d = turned(d, this.curl * between(5, 15))
  }
  if (chance(FlowerBrush.iFruitPercent)) engine.addModule(new PlacedSymbol(fruitSymbol, p, headingDeg(d), FlowerBrush.fFruitSize * between(0.8, 1.1), true))
  else engine.addModule(flower(p, FlowerBrush.fFlowerSize * between(0.7, 1)))
  return kDontCallAgain
}

// Each stroke: a Tip at the pointer.
Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Tip(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos))
  }
})
