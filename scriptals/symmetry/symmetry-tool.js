// symmetry-tool.js — after Flash's Deco Symmetry tool (paper Figure 8): one motif grows under a
// rotational symmetry whose order the menu sets. A vine starts near the centre and winds
// outwards, sprouting leaves; a Symmetry of kSymmetryRotation (or, type Reflection,
// kSymmetryDihedral: the rotations and the mirrors between them) repeats it `order` times
// about the origin. The symmetry is set again in variableUpdated, and all copies follow at the
// next render.
//
// What it shows: the paper's own example of adding a symmetry to an existing model — create
// the Symmetry, set it, Engine.addModule(symmetry), then Engine.addModule(first) and
// symmetry.addModule(first): every module the vine produces afterwards joins the symmetry by
// itself.
//
// Menu (Engine.makeMenu "SymmetryTool"): the order (iOrder, 1 … 24) and the type (iType:
// Rotation or Reflection). `order` is also a plain global that --set assigns after the scriptal
// loaded, followed by variableUpdated("order") (the golden uses it).
//
// Run: deco run scriptals/symmetry/symmetry-tool.js --set order=7 -o tool.svg
//      deco run scriptals/symmetry/symmetry-tool.js --set iOrder=6 --set iType=Reflection -o tool.svg

var order = 5
var kTypes = ["Rotation", "Reflection"]

function SymmetryTool() {}
SymmetryTool.iOrder = order
SymmetryTool.iType = 1
Engine.makeMenu("SymmetryTool", ["Symmetry",
  ["iOrder", SymmetryTool.iOrder, "Order:", [1, 24]],
  ["iType", SymmetryTool.iType, "Type:", kTypes]])
SymmetryTool.variableUpdated = function (name) {
  order = SymmetryTool.iOrder
  setSymmetry()
}

// A vine segment: draws itself, then the next segment turns a little; every third one grows a
// leaf to the side. The vine stops after 40 segments.
function Vine(frame, count) {
  this.frame = frame
  this.count = count
}

Vine.prototype.produce = function (engine) {
  if (this.count >= 40) return kDontCallAgain
  var f = new Frame2(this.frame)
  f.advance(1)
  f.rotateDeg(-7 - 4 * Math.sin(this.count * 0.5))   // curling counter-clockwise
  engine.addModule(new Vine(f, this.count + 1))
  if (this.count % 3 == 1) {
    var leaf = new Frame2(f)
    leaf.rotateDeg(this.count % 2 ? 60 : -60)
    engine.addModule(new Leaf(leaf, 0.6 + 0.02 * this.count))
  }
  return kDontCallAgain
}

Vine.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.2, 0.45, 0.15)
  api.lineWidth(2)
  api.Line()
}

function Leaf(frame, size) {
  this.frame = frame
  this.size = size
}

Leaf.prototype.render = function (api) {
  var s = this.size
  api.Color(kStrokeColor, 0.1, 0.35, 0.1)
  api.Color(kFillColor, 0.45, 0.7, 0.3)
  api.lineWidth(1)
  api.Polygon([new Vector3(0, 0, 0), new Vector3(0.35 * s, 0.5 * s, 0), new Vector3(0, 1.3 * s, 0),
               new Vector3(-0.35 * s, 0.5 * s, 0)])
}

Engine.setSceneBBox(-22, 22, -22, 22)
var symmetry = new Symmetry
order = SymmetryTool.iOrder
setSymmetry()
Engine.addModule(symmetry)

var start = new Frame2
start.setPosition(1.5, 0)
start.rotateDeg(30)
var first = new Vine(start, 0)
Engine.addModule(first)
symmetry.addModule(first)

function setSymmetry() {
  if (!(order >= 1 && order <= 24 && order == Math.floor(order))) Engine.error("order must be a whole number from 1 to 24; got " + order)
  symmetry.set(kTypes[SymmetryTool.iType - 1] == "Reflection" ? kSymmetryDihedral : kSymmetryRotation, order)
}

function variableUpdated(name) {
  if (name != "order") return
  setSymmetry()
  SymmetryTool.iOrder = order
}
