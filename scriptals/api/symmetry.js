// symmetry.js — the Symmetry system object (paper Section 5.2, docs/scriptal-api.md "Symmetry"),
// one panel per kind of symmetry, each repeating a small flag (asymmetric, so every copy shows how
// it was moved). Read the panels left to right, top to bottom:
//
//   row 1: kSymmetryLineReflection (mirror = the frame's heading axis), kSymmetryPointReflection
//          (a half turn about the frame's origin), kSymmetryRotation 5, kSymmetryDihedral 3
//          (3 rotations and 3 mirrors);
//   row 2: kSymmetryTranslation (n, distance) along the frame's right axis, kSymmetryGlide
//          Reflection (n, distance: every other copy mirrored), kSymmetryDilatation (n, scale0,
//          ratio) with kFirstMatrixIsIdentity (the first copy is the flag itself although
//          scale0 ≠ 1), kSymmetryDilativeRotation (n, angle0, angleStep, scale0, ratio) turning
//          by kFibonacciAngleInDegrees counter-clockwise (angles have rotateDeg's sign: positive
//          turns clockwise);
//   row 3: nesting — a rotation inside a translation, `outer.addModule(inner)`: 2 × 4 copies;
//          kTransformToLocal — the flag is drawn at the origin and the frame carries every copy
//          to the panel; kSymmetryInfiniteDilativeRotation — copies until they are too small
//          to see;
//   bottom: a frieze group, kSymmetryFriezeGlideReflectionRotation (p2mg) with step 2, runs
//          across the whole window: tilings (friezes, wallpapers) keep just the copies that can
//          touch the window of Engine.setSceneBBox.
//
// Every symmetry is added to the engine before its members (Engine.addModule(symmetry), then
// symmetry.addModule(member)); `frame` places it. The member is connected to its symmetry in
// SymmetryTopology under kSymmetryLabel, both ways. See scriptals/symmetry/ for tilings.
//
// Run: deco run scriptals/api/symmetry.js --size 960x800 -o symmetry.svg

function Flag(x, y, hue) {
  this.frame = new Frame2
  this.frame.setPosition(x, y)
  this.hue = hue
  Engine.addModule(this)
}

Flag.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.15, 0.15, 0.2)
  api.Line(0, 0, 0, 1)
  api.Color(kFillColor, this.hue[0], this.hue[1], this.hue[2])
  api.Polygon([new Vector3(0, 1, 0), new Vector3(0.7, 0.8, 0), new Vector3(0, 0.55, 0)])
  api.Point(new Vector3(0.25, 0, 0))
  return kDontCallAgain
}

var red = [0.85, 0.3, 0.25], blue = [0.25, 0.45, 0.85], green = [0.3, 0.7, 0.35], gold = [0.9, 0.7, 0.2]

// A symmetry placed at (cx, cy), repeating one flag at (cx + dx, cy + dy).
function panel(parameters, cx, cy, dx, dy, hue) {
  var frame = new Frame2
  frame.setPosition(cx, cy)
  var symmetry = new Symmetry
  symmetry.set.apply(symmetry, parameters.concat([frame]).concat(parameters.local ? [parameters.local] : []))
  Engine.addModule(symmetry)
  symmetry.addModule(new Flag(cx + dx, cy + dy, hue))
  return symmetry
}

Engine.setSceneBBox(-12, 12, -11, 9)

// Row 1.
panel([kSymmetryLineReflection], -9, 5, 0.4, -0.5, red)
panel([kSymmetryPointReflection], -3, 5, 0.4, 0.2, blue)
panel([kSymmetryRotation, 5], 3, 5, 0.6, 0.3, green)
panel([kSymmetryDihedral, 3], 9, 5, 0.3, 0.6, gold)

// Row 2.
panel([kSymmetryTranslation, 4, 1.3], -11.3, -0.5, 0, 0, red)
panel([kSymmetryGlideReflection, 4, 1.3], -5, 0, 0, 0.1, blue)
var dilatation = [kSymmetryDilatation, 4, 1.6, 0.7]
dilatation.local = kFirstMatrixIsIdentity
panel(dilatation, 4.2, 1, -2.2, -2, green)
panel([kSymmetryDilativeRotation, 14, 0, -kFibonacciAngleInDegrees, 1, 0.9], 9, 0, 0.5, 0.2, gold)

// Row 3: nesting.
var outerFrame = new Frame2
outerFrame.setPosition(-10.5, -5)
var outer = new Symmetry
outer.set(kSymmetryTranslation, 2, 3.2, outerFrame)
Engine.addModule(outer)
var innerFrame = new Frame2
innerFrame.setPosition(-10.5, -5)
var inner = new Symmetry
inner.set(kSymmetryRotation, 4, innerFrame)
Engine.addModule(inner)
outer.addModule(inner)
inner.addModule(new Flag(-10.2, -4.8, red))

// kTransformToLocal: the flag at the origin, moved with the frame (turned 30° counter-clockwise)
// to (-2, -5).
var local = [kSymmetryRotation, 6]
local.local = kTransformToLocal
var turned = panel(local, 0, 0, 0.3, 0.3, blue)
var turnedFrame = new Frame2
turnedFrame.setPosition(-2, -5)
turnedFrame.rotateDeg(-30)
turned.set(kSymmetryRotation, 6, turnedFrame, kTransformToLocal)

panel([kSymmetryInfiniteDilativeRotation, 0, -25, 1.2, 0.88], 6, -5.5, 0.4, 0.4, green)

// Bottom: a frieze clipped to the window.
panel([kSymmetryFriezeGlideReflectionRotation, 2], 0, -9.5, 0.25, 0.15, gold)
