// tree-brush.js — Tree Brush: one stroke guides the trunk, branches, leaves and fruit grow from it.
//
// Flash's Tree Brush (the paper's Figures 1 and 12, Section 7: "A single stroke is guiding the
// growth of the main axis. The branches are created automatically based on a selection of a
// tree type in the menu"); our own code and art.
//
// - The stroke is the trunk. Its Trunk module follows the pointer as flower-brush.js's tip does
//   (pieces of kStep × scale towards it, at most kCatchUp a step) and draws itself again each
//   step, tapering from a flared root to a thin top: the longer the stroke, the thicker the trunk.
// - When the stroke is over and the trunk has caught up with the pointer, the crown grows by
//   itself, one piece of every branch a step, until the tree is finished: branches leave the
//   trunk above the tree type's branchFrom, alternately left and right, each as long as the
//   type's crown outline allows there; each branch bends by the type's gravity (weeping willow
//   twigs hang, poplar shoots turn up), forks into thinner side branches to the type's depth and
//   carries leaves, and sometimes a flower or fruit. Branches are filled bands (lib/ribbon.js),
//   so they taper in scene units at any zoom.
// - Tree types (a drop-down; each its own architecture and colours): Maple (round crown, red
//   autumn leaves), Oak (wide, gnarled, acorns), Pine (a cone of level tiers, needles, cones),
//   Palm (a ringed trunk, arching fronds, coconuts), Willow (weeping twigs of narrow leaves),
//   Birch (a white trunk with dark marks, light leaves, catkins), Poplar (a narrow column of
//   upturned shoots, golden leaves), Cherry (a spreading crown in pink blossom).
// - Menu (owner "TreeBrush"): tree type, tree scale, "Colours of the tree type" (on: each type's
//   own colours; off: the three colours below), branch colour, leaf colour, flower/fruit colour.
//   A tree keeps the settings it was started with.
// - Symbols (Engine.exposeGeometry; the studio's Symbols → Replace…): "Leaf" and "Flower / fruit".
//   Their defaults are the tree type's own drawings (svg/tree-brush-*.svg), coloured by the
//   menu; a replacement (any SVG: its stalk is taken to be the bottom centre of its box, its tip
//   the top) is drawn with its own colours for every type until "Default" brings the type's
//   drawing back. The default's colour comes from the menu, not from the symbol panel.
// Random choices come from the engine's generator: the same strokes and seed give the same tree.
//
// Interactive: deco studio, open tools/tree-brush.js, choose a tree type and drag upwards.
// Headless (three trees of three types, README "Events files"):
//   deco run scriptals/tools/tree-brush.js --events scriptals/tools/events/tree-brush.json -o trees.svg
//   deco run … --set iTreeType=Willow --set fTreeScale=1.3 -o willow.svg

Engine.evalFile("lib/ribbon.js")

var kStep = 6, kCatchUp = 8  // the trunk's pieces, in scene units at scale 1, and pieces a step
var kSegment = 7             // a branch's pieces, at scale 1

Engine.setSceneBBox(0, 550, 0, 400)  // Flash's default stage
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

// --- tree types ---
// bark, leaf, fruit: colours; leafSvg, fruitSvg: default symbols (fruitSvg null: none);
// branchFrom: where on the trunk (0 root … 1 top) branches start; every: trunk length between
// branches; angle, spread: their angle to the axis (degrees) and its jitter; ratio: a branch's
// length as a fraction of the trunk's; crown(t): the outline, a factor on that length at height t;
// twig: a side branch's length as a fraction of what is left of its branch; depth: levels of side branches; gravity: bend per piece (negative: upwards), droop: more on
// side branches; kink: random turn per piece; leafSize, leafAngle, leafFrom: the first level
// with leaves; leaves: per piece; fruitChance: per piece; hang: fruit hangs straight down.
var kTypes = [
  { name: "Maple", bark: [0.36, 0.25, 0.18], leaf: [0.82, 0.27, 0.12], fruit: [0.85, 0.6, 0.2],
    leafSvg: "svg/tree-brush-maple-leaf.svg", fruitSvg: null,
    branchFrom: 0.42, every: 15, angle: 42, spread: 12, ratio: 0.55,
    crown: function (t) { return 0.45 + 0.75 * Math.sin(Math.PI * (0.2 + 0.7 * t)) },
    twig: 0.7, depth: 3, gravity: 0.0, droop: 0.03, kink: 12, leafSize: 16, leafAngle: 50, leafFrom: 1, leaves: 1.1, fruitChance: 0, hang: false },
  { name: "Oak", bark: [0.32, 0.26, 0.2], leaf: [0.3, 0.46, 0.17], fruit: [0.62, 0.43, 0.18],
    leafSvg: "svg/tree-brush-oak-leaf.svg", fruitSvg: "svg/tree-brush-acorn.svg",
    branchFrom: 0.32, every: 17, angle: 55, spread: 12, ratio: 0.7,
    crown: function (t) { return 1.05 - 0.55 * t },
    twig: 0.7, depth: 3, gravity: 0.0, droop: 0.015, kink: 22, leafSize: 15, leafAngle: 55, leafFrom: 1, leaves: 1.0, fruitChance: 0.05, hang: true },
  { name: "Pine", bark: [0.42, 0.27, 0.17], leaf: [0.14, 0.34, 0.2], fruit: [0.52, 0.34, 0.17],
    leafSvg: "svg/tree-brush-needles.svg", fruitSvg: "svg/tree-brush-cone.svg",
    branchFrom: 0.22, every: 10, angle: 96, spread: 8, ratio: 0.42,
    crown: function (t) { return 0.08 + 0.95 * (1 - t) },
    twig: 0.7, depth: 2, gravity: 0.02, droop: 0.03, kink: 6, leafSize: 12, leafAngle: 40, leafFrom: 0, leaves: 1.2, fruitChance: 0.06, hang: true },
  { name: "Palm", bark: [0.56, 0.44, 0.3], leaf: [0.32, 0.55, 0.2], fruit: [0.42, 0.28, 0.12],
    leafSvg: "svg/tree-brush-narrow-leaf.svg", fruitSvg: "svg/tree-brush-fruit.svg",
    branchFrom: 1, every: 0, angle: 0, spread: 0, ratio: 0.42,
    crown: function (t) { return 1 },
    twig: 0.7, depth: 0, gravity: 0.1, droop: 0, kink: 3, leafSize: 22, leafAngle: 62, leafFrom: 0, leaves: 2, fruitChance: 0, hang: true },
  { name: "Willow", bark: [0.34, 0.29, 0.22], leaf: [0.56, 0.69, 0.3], fruit: [0.9, 0.85, 0.5],
    leafSvg: "svg/tree-brush-narrow-leaf.svg", fruitSvg: null,
    branchFrom: 0.55, every: 11, angle: 35, spread: 10, ratio: 0.4,
    crown: function (t) { return 0.9 + 0.3 * Math.sin(Math.PI * t) },
    twig: 1.5, depth: 2, gravity: -0.02, droop: 0.16, kink: 6, leafSize: 12, leafAngle: 30, leafFrom: 1, leaves: 1.4, fruitChance: 0, hang: false },
  { name: "Birch", bark: [0.93, 0.91, 0.86], leaf: [0.56, 0.74, 0.26], fruit: [0.55, 0.45, 0.28],
    leafSvg: "svg/tree-brush-oval-leaf.svg", fruitSvg: "svg/tree-brush-cone.svg",
    branchFrom: 0.38, every: 13, angle: 32, spread: 10, ratio: 0.42,
    crown: function (t) { return 0.35 + 0.8 * Math.sin(Math.PI * (0.15 + 0.85 * t)) },
    twig: 0.7, depth: 3, gravity: 0.0, droop: 0.06, kink: 9, leafSize: 11, leafAngle: 50, leafFrom: 1, leaves: 1.1, fruitChance: 0.04, hang: true },
  { name: "Poplar", bark: [0.46, 0.42, 0.35], leaf: [0.86, 0.7, 0.18], fruit: [0.9, 0.85, 0.6],
    leafSvg: "svg/tree-brush-oval-leaf.svg", fruitSvg: null,
    branchFrom: 0.08, every: 9, angle: 16, spread: 6, ratio: 0.3,
    crown: function (t) { return 0.3 + 0.8 * Math.sin(Math.PI * (0.1 + 0.9 * t)) },
    twig: 0.7, depth: 2, gravity: -0.05, droop: -0.02, kink: 6, leafSize: 11, leafAngle: 35, leafFrom: 0, leaves: 1.1, fruitChance: 0, hang: false },
  { name: "Cherry", bark: [0.36, 0.21, 0.19], leaf: [0.46, 0.63, 0.28], fruit: [0.97, 0.7, 0.8],
    leafSvg: "svg/tree-brush-oval-leaf.svg", fruitSvg: "svg/tree-brush-blossom.svg",
    branchFrom: 0.36, every: 15, angle: 50, spread: 14, ratio: 0.62,
    crown: function (t) { return 0.55 + 0.6 * Math.sin(Math.PI * (0.3 + 0.7 * t)) },
    twig: 0.7, depth: 3, gravity: 0.0, droop: 0.04, kink: 16, leafSize: 10, leafAngle: 50, leafFrom: 2, leaves: 0.6, fruitChance: 0.4, hang: false }
]

// --- the menu ---

var TreeBrush = {}
Engine.makeMenu("TreeBrush", ["Tree Brush",
  ["iTreeType", 1, "Tree type:", kTypes.map(function (t) { return t.name })],
  ["fTreeScale", 1, "Tree scale:", [0.3, 3], 2, "×"],
  ["sdiv", "divider", " ", [0, 0]],
  ["iTypeColours", 1, "Colours of the tree type", [0, 1]],
  ["vBranchColor", new Vector3(0.36, 0.25, 0.18), "Branch colour:", [0, 1]],
  ["vLeafColor", new Vector3(0.3, 0.55, 0.2), "Leaf colour:", [0, 1]],
  ["vFlowerColor", new Vector3(0.95, 0.6, 0.75), "Flower / fruit colour:", [0, 1]]])

function currentType() { return kTypes[TreeBrush.iTreeType - 1] }
function rgb(v) { return [v.x, v.y, v.z] }

// --- the symbols: the type's drawings, or the user's replacements ---

var defaults = {}  // file → Geometry
function defaultSymbol(file) {
  if (!defaults[file]) defaults[file] = Engine.loadGeometry(file)
  return defaults[file]
}
var userLeaf = null, userFruit = null

// The host calls the first exposed callback also at the start of each stroke, with the path
// being started (one argument): that is no replacement.
function replaceLeaf(geometry, changeType) {
  if (changeType === undefined) return
  userLeaf = changeType ? geometry : null
}
function replaceFruit(geometry, changeType) {
  if (changeType === undefined) return
  userFruit = changeType ? geometry : null
}
Engine.exposeGeometry("Leaf", "replaceLeaf", defaultSymbol(kTypes[0].leafSvg))
Engine.exposeGeometry("Flower / fruit", "replaceFruit", defaultSymbol(kTypes[1].fruitSvg))

// A symbol drawn with its stalk (the bottom centre of its box; SVG y points down) at p, its tip
// towards heading `deg` (rotateDeg's sign), `size` tall. `tint` recolours a default drawing.
function drawSymbol(api, symbol, p, deg, size, tint) {
  if (!symbol.box) symbol.box = symbol.getValue(kGetBoundingBox)
  var box = symbol.box
  if (!box) return
  var h = Math.max(box[1].y - box[0].y, box[1].x - box[0].x)
  if (tint) {
    symbol.setColor(kFillColor, tint[0], tint[1], tint[2])
    symbol.setColor(kStrokeColor, tint[0] * 0.6, tint[1] * 0.6, tint[2] * 0.6)
  }
  api.pushMatrix()
  api.translate(p[0], p[1])
  api.rotate(deg)
  api.scale(size / h, -size / h)
  api.translateRel(-(box[0].x + box[1].x) / 2, -box[1].y)
  symbol.render(api)
  api.popMatrix()
}

// --- small helpers ---

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function unit(d) { var l = Math.sqrt(d[0] * d[0] + d[1] * d[1]) || 1; return [d[0] / l, d[1] / l] }
function headingDeg(d) { return Math.atan2(d[0], d[1]) * 180 / Math.PI }
function jitter(c, amount) {
  var k = 1 + between(-amount, amount)
  return [Math.min(1, c[0] * k), Math.min(1, c[1] * k), Math.min(1, c[2] * k)]
}
function hash(i) { var x = Math.sin(i * 12.9898 + 78.233) * 43758.5453; return x - Math.floor(x) }  // render-safe noise

// --- the tree's settings, fixed when its stroke starts ---

function Tree() {
  var type = currentType()
  this.type = type
  this.scale = TreeBrush.fTreeScale
  var own = TreeBrush.iTypeColours
  this.bark = own ? type.bark : rgb(TreeBrush.vBranchColor)
  this.leafColor = own ? type.leaf : rgb(TreeBrush.vLeafColor)
  this.fruitColor = own ? type.fruit : rgb(TreeBrush.vFlowerColor)
  this.leaf = userLeaf || defaultSymbol(type.leafSvg)
  this.leafTinted = !userLeaf
  this.fruitSymbol = userFruit || (type.fruitSvg ? defaultSymbol(type.fruitSvg) : null)
  this.fruitTinted = !userFruit
  if (userFruit && type.fruitChance === 0) this.fruitChance = 0.08  // a replaced flower shows on every type
  else this.fruitChance = this.fruitSymbol ? type.fruitChance : 0
}

// --- the trunk: the stroke ---

function Trunk(start, tree) {
  this.tree = tree
  tree.ground = start.y
  this.points = [[start.x, start.y]]
  this.length = 0
  this.grown = false
}

Trunk.prototype.radiusAt = function (s) {
  var scale = this.tree.scale, r0 = Math.min(4 * scale + 0.04 * this.length, 16 * scale)
  var t = this.length > 0 ? s / this.length : 0
  return r0 * (1 - 0.72 * t) * (1 + 0.5 * Math.exp(-s / (6 * scale)))  // a flared root
}

Trunk.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var step = kStep * this.tree.scale
  for (var i = 0; i < kCatchUp; i++) {
    var end = this.points[this.points.length - 1]
    var dx = info.mousepos.x - end[0], dy = info.mousepos.y - end[1], d = Math.sqrt(dx * dx + dy * dy)
    if (d < step) break
    this.points.push([end[0] + dx / d * step, end[1] + dy / d * step])
    this.length += step
    engine.setModuleParameter(this, kCall, kRender, 1)
  }
  var last = this.points[this.points.length - 1]
  if (info.buttondown || Math.hypot(info.mousepos.x - last[0], info.mousepos.y - last[1]) >= step) return kCallAgain
  if (this.points.length > 1) this.growCrown(engine)
  return kDontCallAgain
}

// The direction of the trunk at distance s from the root, and the point there.
Trunk.prototype.at = function (s) {
  var i = Math.min(this.points.length - 2, Math.floor(s / (kStep * this.tree.scale)))
  var a = this.points[i], b = this.points[i + 1]
  return { p: b, d: unit([b[0] - a[0], b[1] - a[1]]) }
}

Trunk.prototype.growCrown = function (engine) {
  var type = this.tree.type, L = this.length, top = this.at(L)
  if (type.name === "Palm") {
    var fronds = 9
    for (var f = 0; f < fronds; f++) {
      var d = turn(top.d, -110 + 220 * (f + between(0.2, 0.8)) / fronds)
      engine.addModule(new Branch(top.p, d, L * type.ratio * between(0.75, 1.1), 2.5 * this.tree.scale, 0, this.tree))
    }
    var nuts = 3 + Math.floor(between(0, 3))
    for (var n = 0; n < nuts && this.tree.fruitSymbol; n++)
      engine.addModule(new Ornament(this.tree, false, [top.p[0] + between(-6, 6) * this.tree.scale, top.p[1] - between(0, 5) * this.tree.scale], 180 + between(-25, 25), 13 * this.tree.scale))
    return
  }
  var side = Math.random() < 0.5 ? 1 : -1
  for (var s = type.branchFrom * L; s < L - 0.5 * type.every * this.tree.scale; s += type.every * this.tree.scale * between(0.7, 1.3)) {
    var here = this.at(s), t = s / L
    var dir = turn(here.d, side * (type.angle + between(-type.spread, type.spread)))
    engine.addModule(new Branch(here.p, dir, L * type.ratio * type.crown(t) * between(0.8, 1.15), this.radiusAt(s) * 0.62, 1, this.tree))
    side = -side
  }
  // The leader: the trunk goes on into the crown.
  engine.addModule(new Branch(top.p, top.d, L * type.ratio * type.crown(1) * 0.9, this.radiusAt(L), 1, this.tree))
}

Trunk.prototype.render = function (api) {
  if (this.points.length < 2) return kDontCallAgain
  var widths = [], scale = this.tree.scale, step = kStep * scale
  for (var i = 0; i < this.points.length; i++) widths.push(this.radiusAt(i * step))
  var c = this.tree.bark
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, c[0], c[1], c[2])
  ribbon(api, this.points, widths)
  api.Color(kFillColor, c[0] * 0.75, c[1] * 0.75, c[2] * 0.75)  // shade on the right side
  ribbon(api, this.points.map(function (p, k) { return [p[0] + widths[k] * 0.45, p[1]] }), widths.map(function (w) { return w * 0.35 }))
  var name = this.tree.type.name
  if (name === "Palm" || name === "Birch") {  // palm rings, birch marks: at fixed places along the trunk
    api.Color(kFillColor, name === "Palm" ? c[0] * 0.6 : 0.15, name === "Palm" ? c[1] * 0.6 : 0.14, name === "Palm" ? c[2] * 0.6 : 0.13)
    for (var k = 1; k < this.points.length - 1; k++) {
      if (name === "Birch" && hash(k) > 0.7) continue
      var a = this.points[k - 1], b = this.points[k + 1], w = widths[k]
      var d = unit([b[0] - a[0], b[1] - a[1]]), n = [-d[1], d[0]], p = this.points[k]
      var from = name === "Palm" ? -w : -w + 1.2 * w * hash(k + 0.5), to = name === "Palm" ? w : Math.min(w, from + w * (0.5 + 0.9 * hash(k + 0.25)))
      var thick = (name === "Palm" ? 0.7 : 0.8 + 1.4 * hash(k + 0.75)) * scale
      api.Polygon([new Vector2(p[0] + n[0] * from, p[1] + n[1] * from), new Vector2(p[0] + n[0] * to, p[1] + n[1] * to),
                   new Vector2(p[0] + n[0] * to + d[0] * thick, p[1] + n[1] * to + d[1] * thick),
                   new Vector2(p[0] + n[0] * from + d[0] * thick, p[1] + n[1] * from + d[1] * thick)])
    }
  }
  return kDontCallAgain
}

// --- branches: one piece a step ---

function Branch(start, dir, length, radius, level, tree) {
  this.tree = tree
  this.points = [start]
  this.heading = dir
  this.level = level
  this.radius = radius
  this.length = length
  this.pieces = Math.max(2, Math.round(length / (kSegment * tree.scale)))
  this.forkEvery = Math.max(2, Math.round(this.pieces / 3.5))
  this.side = Math.random() < 0.5 ? 1 : -1
}

Branch.prototype.widthAt = function (k) { return this.radius * (1 - 0.8 * k / this.pieces) + 0.25 * this.tree.scale }

Branch.prototype.produce = function (engine) {
  var tree = this.tree, type = tree.type, k = this.points.length
  var gravity = type.gravity + type.droop * this.level
  var h = turn(this.heading, between(-type.kink, type.kink))
  this.heading = unit([h[0], h[1] - gravity])
  var step = this.length / this.pieces, end = this.points[k - 1]
  if (end[1] + this.heading[1] * step < tree.ground) this.heading = unit([this.heading[0], 0.1])  // not into the ground
  var p = [end[0] + this.heading[0] * step, end[1] + this.heading[1] * step]
  this.points.push(p)
  engine.setModuleParameter(this, kCall, kRender, 1)
  var last = k === this.pieces
  if (this.level < type.depth && !last && k % this.forkEvery === 0) {
    var dir = turn(this.heading, this.side * (type.angle * 0.85 + between(-type.spread, type.spread)))
    var rest = this.length * (1 - k / this.pieces)
    engine.addModule(new Branch(p, dir, Math.max(rest, this.length * 0.4) * type.twig * between(0.85, 1.15), this.widthAt(k) * 0.7, this.level + 1, tree))
    this.side = -this.side
  }
  if (this.level >= type.leafFrom) {
    for (var n = between(0, 1); n < type.leaves; n++) {
      var side = Math.random() < 0.5 ? 1 : -1
      engine.addModule(new Ornament(tree, true, p, headingDeg(this.heading) + side * between(type.leafAngle * 0.7, type.leafAngle * 1.2), type.leafSize * tree.scale * between(0.75, 1.15)))
    }
    if (last) for (var e = -1; e <= 1; e++)  // a tuft at the tip
      engine.addModule(new Ornament(tree, true, p, headingDeg(this.heading) + e * 30, type.leafSize * tree.scale * between(0.8, 1.1)))
  }
  if (tree.fruitSymbol && Math.random() < tree.fruitChance) {
    var hang = type.hang ? 180 + between(-15, 15) : headingDeg(this.heading) + between(-70, 70)
    engine.addModule(new Ornament(tree, false, p, hang, (type.hang ? 9 : 11) * tree.scale * between(0.85, 1.15)))
  }
  return last ? kDontCallAgain : kCallAgain
}

Branch.prototype.render = function (api) {
  var widths = [], c = this.tree.bark
  for (var k = 0; k < this.points.length; k++) widths.push(this.widthAt(k))
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.Circle(new Vector2(this.points[0][0], this.points[0][1]), widths[0])  // a rounded joint
  ribbon(api, this.points, widths)
  return kDontCallAgain
}

// --- leaves and fruit: drawn once ---

function Ornament(tree, isLeaf, p, deg, size) {
  this.symbol = isLeaf ? tree.leaf : tree.fruitSymbol
  this.tint = (isLeaf ? tree.leafTinted : tree.fruitTinted) ? jitter(isLeaf ? tree.leafColor : tree.fruitColor, 0.16) : null
  this.p = p
  this.deg = deg
  this.size = size
}
Ornament.prototype.render = function (api) {
  drawSymbol(api, this.symbol, this.p, this.deg, this.size, this.tint)
  return kDontCallAgain
}

// Each stroke: a trunk at the pointer, with the menu's settings of the moment.
Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Trunk(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos, new Tree()))
  }
})
