// wallpaper.js — a growing motif repeated under any of the 17 wallpaper groups (paper Section
// 5.2, Figure 20 uses such a tiling): a small branching structure grows for six steps, and one
// Symmetry repeats it over the whole window. Choose the group with --set group=NAME, NAME one
// of p1 p2 pm pg cm pmm pmg pgg cmm p4 p4m p4g p3 p3m1 p31m p6 p6m (the International names).
//
// What it shows: `new Symmetry`, `set(kSymmetryWallpaper…, uStep[, vStep], frame)` — the
// lattice shape follows the group: p1 and p2 take any lattice (here an oblique one, from a
// skewed frame), pm … cmm a rectangle uStep × vStep (cm and cmm centred), p4… a square and
// p3 … p6m a hexagonal lattice (uStep only: vStep ≠ uStep is an error there); `Engine.addModule
// (symmetry)` before its members and `symmetry.addModule(seed)`. The branches the seed
// produces join the symmetry by themselves (kUpdateTopology with SymmetryTopology and
// kSymmetryLabel), and the tiling keeps only the copies that can touch the window
// (Engine.setSceneBBox). In SVG each copy is one <use> of the motif. `group` is a plain global
// that --set assigns before the first step, followed by variableUpdated("group").
//
// Run: deco run scriptals/symmetry/wallpaper.js --set group=p4m -o tile.svg

var group = "p4m"

var groups = {
  p1: kSymmetryWallpaperP1, p2: kSymmetryWallpaperP2, pm: kSymmetryWallpaperPM, pg: kSymmetryWallpaperPG,
  cm: kSymmetryWallpaperCM, pmm: kSymmetryWallpaperPMM, pmg: kSymmetryWallpaperPMG,
  pgg: kSymmetryWallpaperPGG, cmm: kSymmetryWallpaperCMM, p4: kSymmetryWallpaperP4,
  p4m: kSymmetryWallpaperP4M, p4g: kSymmetryWallpaperP4G, p3: kSymmetryWallpaperP3,
  p3m1: kSymmetryWallpaperP3M1, p31m: kSymmetryWallpaperP31M, p6: kSymmetryWallpaperP6,
  p6m: kSymmetryWallpaperP6M
}

var shrink = new Frame2
shrink.setSize(0.72, 0.72)

// A branch: a line along its frame's heading; it forks twice, each fork shorter and turned.
function Branch(frame, depth) {
  this.frame = frame
  this.depth = depth
}

Branch.prototype.produce = function (engine) {
  if (this.depth >= 5) return kDontCallAgain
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
  var shade = this.depth / 5
  api.Color(kStrokeColor, 0.1 + 0.5 * shade, 0.35, 0.6 - 0.4 * shade)
  api.Line()
}

Engine.setSceneBBox(-6, 6, -6, 6)
var symmetry = new Symmetry
Engine.addModule(symmetry)

// The seed: low in the lattice cell and turned, so that no mirror or rotation centre fixes it.
var seedFrame = new Frame2
seedFrame.setPosition(0.55, 0.3)
seedFrame.rotateDeg(20)
seedFrame.setSize(0.45, 0.45)
symmetry.addModule(Engine.addModule(new Branch(seedFrame, 0)))

function chooseGroup() {
  var type = groups[String(group).toLowerCase()]
  if (type === undefined) Engine.error("group must be one of " + Object.keys(groups).join(" ") + "; got " + group)
  var frame = new Frame2
  var name = String(group).toLowerCase()
  if (name == "p1" || name == "p2") {
    frame.setHeading(0.35, 1)  // an oblique lattice: the v axis leans
    symmetry.set(type, 3, 2.6, frame)
  } else if (name.charAt(1) == "3" || name.charAt(1) == "4" || name.charAt(1) == "6") {
    symmetry.set(type, 3, frame)  // square and hexagonal lattices: uStep only
  } else {
    symmetry.set(type, 3, 2.4, frame)
  }
}
chooseGroup()

function variableUpdated(name) {
  if (name == "group") chooseGroup()
}
