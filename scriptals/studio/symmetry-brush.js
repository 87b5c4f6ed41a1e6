// symmetry-brush.js — a symmetry brush with draggable handles (our own design, after the Deco
// tools' symmetry brush): every stroke is repeated by a dihedral symmetry (kCopies rotations
// and as many mirror images) whose centre and mirror axis the user drags.
//
// Handles (docs/scriptal-api.md "RenderAPI additions"): geometry drawn under
// setParameter(kDecoHandleFlag, 1) is a handle; the host picks the handle under a pointer-down and
// the Brush environment reports it as `handle` in query(kBrushGetMouseInfo) — the kGeometryID it
// was drawn under — until the pointer goes up. Here kGeometryID 1 is the centre (a disc) and 2 the
// axis handle (a smaller disc on the mirror axis); the line joining them is drawn under
// kDecoInactiveHandle: shown as part of the handles, never picked.
//
// - The initial object's produce runs at each pointer-down: on a handle it adds a Drag, which
//   moves that handle with the pointer until the button goes up; elsewhere it adds a
//   Symmetry (kSymmetryDihedral, kCopies, placed at the centre, its heading the axis) and a
//   Painter, which lays Segments from the last point to the pointer, members of that symmetry,
//   with a hue that turns along the stroke. A stroke keeps the symmetry it started with.
// - The handles' position is the scriptal's own state, changed by drags: GetUndoData() and
//   SetUndoData(data) hand it to the host, so that undoing a drag puts the handle back.
//
// Interactive: deco studio, pick studio/symmetry-brush.js, drag a handle or paint.
// Headless: deco run scriptals/studio/symmetry-brush.js --events scriptals/studio/events/symmetry-brush.json -o sym.svg

var kCopies = 5, kStep = 0.25
var kCentre = 1, kAxis = 2  // the handles' kGeometryIDs
var kAxisLength = 3

Engine.setSceneBBox(-10, 10, -10, 10)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
// Redrawn each pass, as the shipped symmetry brush does: the handles move (a scriptal with an
// initial object otherwise keeps what was drawn, kIncrementalRender on: README "--frames").
Engine.setParameter(kIncrementalRender, 0)

var centre = new Vector3(0, 0, 0)
// The mirror axis as a heading angle, the way the Deco tools measure it: degrees from +y towards
// +x, atan2(x, y), so that rotateDeg(axisAngle) turns the heading (0, 1) onto the axis. It starts
// vertical.
var axisAngle = 0

function axisPoint() {
  var a = axisAngle * Math.PI / 180
  return new Vector3(centre.x + kAxisLength * Math.sin(a), centre.y + kAxisLength * Math.cos(a), 0)
}

// --- the handles: redrawn every frame (they move) ---

function Handles() {}
Handles.prototype.render = function (api) {
  api.setParameter(kDecoHandleFlag, 1)
  api.setParameter(kDecoInactiveHandle, 1)
  api.Color(kStrokeColor, 0.5, 0.5, 0.55)
  api.lineWidth(1)
  api.Line(centre, axisPoint())
  api.setParameter(kDecoInactiveHandle, 0)
  api.Color(kFillColor, 1, 1, 1)
  api.Color(kStrokeColor, 0.2, 0.3, 0.8)
  api.lineWidth(2)
  api.setParameter(kGeometryID, kCentre)
  api.Circle(centre, 0.35)
  api.setParameter(kGeometryID, kAxis)
  api.Circle(axisPoint(), 0.22)
  api.setParameter(kGeometryID, 0)
  api.setParameter(kDecoHandleFlag, 0)
}
Engine.addModule(new Handles())

function Drag(handle) { this.handle = handle }
Drag.prototype.produce = function () {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  if (this.handle === kCentre) centre = info.mousepos
  else axisAngle = Math.atan2(info.mousepos.x - centre.x, info.mousepos.y - centre.y) * 180 / Math.PI
  return info.buttondown ? kCallAgain : kDontCallAgain
}

// --- painting ---

function Painter(symmetry, start) {
  this.symmetry = symmetry
  this.last = start
  this.count = 0
}
Painter.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var towards = info.mousepos - this.last
  var n = Math.floor(towards.length() / kStep)
  for (var i = 1; i <= n; i++) {
    var next = this.last + towards * (i * kStep / towards.length())
    var segment = new Segment(i === 1 ? this.last : previous, next, this.count++)
    engine.addModule(segment)
    this.symmetry.addModule(segment)
    var previous = next
  }
  if (n > 0) this.last = previous
  return info.buttondown ? kCallAgain : kDontCallAgain
}

function Segment(a, b, index) {
  this.a = a
  this.b = b
  var t = index * 0.04
  this.color = [0.5 + 0.4 * Math.cos(t), 0.45 + 0.35 * Math.cos(t + 2.1), 0.55 + 0.4 * Math.cos(t + 4.2)]
}
Segment.prototype.render = function (api) {
  api.Color(kStrokeColor, this.color[0], this.color[1], this.color[2])
  api.lineWidth(3)
  api.Line(this.a, this.b)
  return kDontCallAgain
}

Engine.setInitialObject({
  produce: function (engine) {
    var info = EnvironmentBrush.query(kBrushGetMouseInfo)
    if (info.handle === kCentre || info.handle === kAxis) {
      engine.addModule(new Drag(info.handle))
      return
    }
    var frame = new Frame2()
    frame.setPosition(centre.x, centre.y, 0)
    frame.rotateDeg(axisAngle)  // the heading (+y) along the axis
    var symmetry = new Symmetry()
    symmetry.set(kSymmetryDihedral, kCopies, frame)
    engine.addModule(symmetry)
    engine.addModule(new Painter(symmetry, info.mousepos))
  }
})

function GetUndoData() { return { centre: centre, axisAngle: axisAngle } }
function SetUndoData(data) {
  centre = data.centre
  axisAngle = data.axisAngle
}
