// wallpaper.js — a growing motif repeated under any of the 17 wallpaper groups (paper Section
// 5.2, Figure 20 uses such a tiling): a small branching structure grows for six steps, and one
// Symmetry repeats it over the whole window. Choose the group in the menu (a drop-down of the
// International names p1 p2 pm pg cm pmm pmg pgg cmm p4 p4m p4g p3 p3m1 p31m p6 p6m), or with
// --set group=NAME.
//
// What it shows: `new Symmetry`, `set(kSymmetryWallpaper…, uStep[, vStep], frame)` — the
// lattice shape follows the group: p1 and p2 take any lattice (here an oblique one, from a
// skewed frame), pm … cmm a rectangle uStep × vStep (cm and cmm centred), p4… a square and
// p3 … p6m a hexagonal lattice (uStep only: vStep ≠ uStep is an error there); `Engine.addModule
// (symmetry)` before its members and `symmetry.addModule(seed)`. The branches the seed
// produces join the symmetry by themselves (kUpdateTopology with SymmetryTopology and
// kSymmetryLabel), and the tiling keeps only the copies that can touch the window
// (Engine.setSceneBBox). In SVG each copy is one <use> of the motif.
//
// Menu (Engine.makeMenu "Wallpaper"): the group (iGroup), the cell size (fCell: uStep; the
// other lattice sides in proportion) and the motif's depth of forks (iDepth: the motif grows
// again). `group` is also a plain global that --set assigns before the first step, followed by
// variableUpdated("group") (the goldens and tests use it).
//
// Run: deco run scriptals/symmetry/wallpaper.js --set group=p4m -o tile.svg
//      deco run scriptals/symmetry/wallpaper.js --set iGroup=p31m --set fCell=2 -o tile.svg

var group = "p4m"

var groups = {
  p1: kSymmetryWallpaperP1, p2: kSymmetryWallpaperP2, pm: kSymmetryWallpaperPM, pg: kSymmetryWallpaperPG,
  cm: kSymmetryWallpaperCM, pmm: kSymmetryWallpaperPMM, pmg: kSymmetryWallpaperPMG,
  pgg: kSymmetryWallpaperPGG, cmm: kSymmetryWallpaperCMM, p4: kSymmetryWallpaperP4,
  p4m: kSymmetryWallpaperP4M, p4g: kSymmetryWallpaperP4G, p3: kSymmetryWallpaperP3,
  p3m1: kSymmetryWallpaperP3M1, p31m: kSymmetryWallpaperP31M, p6: kSymmetryWallpaperP6,
  p6m: kSymmetryWallpaperP6M
}

function Wallpaper() {}
Wallpaper.iGroup = Object.keys(groups).indexOf(group) + 1
Wallpaper.fCell = 3
Wallpaper.iDepth = 5
Engine.makeMenu("Wallpaper", ["Wallpaper",
  ["iGroup", Wallpaper.iGroup, "Group:", Object.keys(groups)],
  ["fCell", Wallpaper.fCell, "Cell size:", [1, 6], 2, "units"],
  ["iDepth", Wallpaper.iDepth, "Forks in the motif:", [1, 7]]])
group = Object.keys(groups)[Wallpaper.iGroup - 1]  // the menu's, a --set iGroup= among them
Wallpaper.variableUpdated = function (name) {
  if (name == "iGroup") group = Object.keys(groups)[Wallpaper.iGroup - 1]
  if (name == "iDepth") {
    Engine.clearModules()
    plant()
  }
  chooseGroup()
}

var shrink = new Frame2
shrink.setSize(0.72, 0.72)

// A branch: a line along its frame's heading; it forks twice, each fork shorter and turned.
function Branch(frame, depth) {
  this.frame = frame
  this.depth = depth
}

Branch.prototype.produce = function (engine) {
  if (this.depth >= Wallpaper.iDepth) return kDontCallAgain
  var turns = [32, -41]
  for (var i = 0; i < turns.length; i++) {
    var f = new Frame2(this.frame)
    f.advance(1)
    f.rotateDeg(turns[i])
    engine.addModule(new Branch(f * shrink, this.depth + 1))
  }
  return kDontCallAgain
}

Branch.prototype.render = function (api) {
  var shade = this.depth / Wallpaper.iDepth
  api.Color(kStrokeColor, 0.1 + 0.5 * shade, 0.35, 0.6 - 0.4 * shade)
  api.Line()
}

Engine.setSceneBBox(-6, 6, -6, 6)
var symmetry

// The symmetry and the seed: low in the lattice cell and turned, so that no mirror or rotation
// centre fixes it.
function plant() {
  symmetry = new Symmetry
  Engine.addModule(symmetry)
  var seedFrame = new Frame2
  seedFrame.setPosition(0.55, 0.3)
  seedFrame.rotateDeg(20)
  seedFrame.setSize(0.45, 0.45)
  symmetry.addModule(Engine.addModule(new Branch(seedFrame, 0)))
}
plant()

function chooseGroup() {
  var type = groups[String(group).toLowerCase()]
  if (type === undefined) Engine.error("group must be one of " + Object.keys(groups).join(" ") + "; got " + group)
  var frame = new Frame2
  var name = String(group).toLowerCase()
  var k = Wallpaper.fCell / 3
  if (name == "p1" || name == "p2") {
    frame.setHeading(0.35, 1)  // an oblique lattice: the v axis leans
    symmetry.set(type, 3 * k, 2.6 * k, frame)
  } else if (name.charAt(1) == "3" || name.charAt(1) == "4" || name.charAt(1) == "6") {
    symmetry.set(type, 3 * k, frame)  // square and hexagonal lattices: uStep only
  } else {
    symmetry.set(type, 3 * k, 2.4 * k, frame)
  }
}
chooseGroup()

function variableUpdated(name) {
  if (name != "group") return
  chooseGroup()
  Wallpaper.iGroup = Object.keys(groups).indexOf(String(group).toLowerCase()) + 1
}
