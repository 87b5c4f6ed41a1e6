// symmetry-brush.js — Symmetry brush: paints a symbol with rotational symmetry, a mirror line, a
// mirror point or a grid, around handles the user drags (our own design, after Flash's Symmetry
// Brush, the paper's Figure 8).
//
// Dragging on the canvas stamps the symbol along the stroke, every `fSpacing` scene units (turned
// along the stroke when "Follow the stroke" is on); the stroke's stamps are members of a Symmetry
// that repeats them:
//   - Rotate around: kSymmetryRotation, `iCopies` copies about the centre;
//   - Reflect across line: kSymmetryLineReflection, the mirror the line through the centre and
//     the axis handle;
//   - Reflect across point: kSymmetryPointReflection about the centre;
//   - Grid translation: two nested kSymmetryTranslation, `iCopies` × `iCopies` copies, the
//     step the distance from the centre to the axis handle, rows along the axis.
// A stroke keeps the symmetry it started with; the menu and the handles change the next one.
//
// Handles (docs/scriptal-api.md "RenderAPI additions"): geometry drawn under
// setParameter(kDecoHandleFlag, 1) is a handle; the host picks the one under a pointer-down and
// the Brush reports it as `handle` in query(kBrushGetMouseInfo) — the kGeometryID it was drawn
// under — until the pointer goes up. kGeometryID 1 is the centre (the largest disc), 2 the axis
// handle, 3 the copies handle: in Rotate around it sits on the first copy's axis, and dragging
// it round sets iCopies to the nearest 360 / angle; in Grid translation it ends the first row,
// and its distance from the centre in steps sets iCopies. The guide lines (the axes of the
// copies, the mirror, the grid's rows) are drawn under kDecoInactiveHandle: shown with the
// handles, never picked, never exported (deco run --handles draws them). The handles move, so
// the scene is redrawn each pass (kIncrementalRender 0). Their place and iCopies are the
// scriptal's own state, handed to the host by GetUndoData / SetUndoData: undo puts a dragged
// handle back.
//
// Menu: symmetry type, number of copies, symbol size, spacing, colour, "Follow the stroke".
// Symbols: "Symbol" (default svg/symmetry-brush-petal.svg, tinted with the colour).
//
// Interactive: deco studio, pick tools/symmetry-brush.js, drag a handle or paint.
// Headless: deco run scriptals/tools/symmetry-brush.js --events scriptals/tools/events/symmetry-brush.json -o sym.svg
//           (--set iType=Grid\ translation --set iCopies=3 … changes the picture)

Engine.evalFile("lib/brush-symbols.js")

var kCentre = 1, kAxis = 2, kCopiesHandle = 3  // the handles' kGeometryIDs
var kRotate = 1, kLine = 2, kPoint = 3, kGrid = 4
var kMaxCopies = 24

function SymmetryBrush() {}
Engine.makeMenu("SymmetryBrush", ["Symmetry Brush",
  ["iType", kRotate, "Symmetry:", ["Rotate around", "Reflect across line", "Reflect across point", "Grid translation"]],
  ["iCopies", 6, "Copies:", [2, kMaxCopies]],
  ["sdiv", "divider", " ", [0, 0]],
  ["fSize", 0.9, "Symbol size:", [0.1, 4], 2, "units"],
  ["fSpacing", 0.7, "Spacing:", [0.1, 4], 2, "units"],
  ["vColor", new Vector3(0.78, 0.22, 0.42), "Colour:", [0, 1]],
  ["iFollow", 1, "Follow the stroke", [0, 1]]])

var symbol = new BrushSymbol("Symbol", [["svg/symmetry-brush-petal.svg", SymmetryBrush.vColor]])
symbol.expose()
SymmetryBrush.variableUpdated = function (name) {
  if (name === "vColor") symbol.tint(0, SymmetryBrush.vColor)
}

Engine.setSceneBBox(-10, 10, -10, 10)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
Engine.setParameter(kIncrementalRender, 0)

// The handles' state. The axis is a heading angle the way the Deco tools measure it: degrees
// from +y towards +x, atan2(x, y), so that rotateDeg(axisAngle) turns the heading (0, 1) onto it.
var centre = new Vector3(0, 0, 0)
var axisAngle = 0, axisLength = 3

function along(degrees, distance) {
  var a = degrees * Math.PI / 180
  return new Vector3(centre.x + distance * Math.sin(a), centre.y + distance * Math.cos(a), 0)
}
function axisPoint() { return along(axisAngle, axisLength) }
// Rotate around: the first copy's axis; the copies are counter-clockwise (symmetry.h), the
// heading angle turns clockwise.
function copiesPoint() {
  if (SymmetryBrush.iType === kGrid) return along(axisAngle, axisLength * (SymmetryBrush.iCopies - 1))
  return along(axisAngle - 360 / SymmetryBrush.iCopies, 0.7 * axisLength)
}

// --- the handles: redrawn every pass (they move) ---

function Handles() {}
Handles.prototype.render = function (api) {
  var type = SymmetryBrush.iType
  api.setParameter(kDecoHandleFlag, 1)
  api.setParameter(kDecoInactiveHandle, 1)
  api.Color(kStrokeColor, 0.5, 0.5, 0.55)
  api.lineWidth(1)
  if (type === kRotate) {
    api.Line(centre, axisPoint())
    for (var k = 1; k < SymmetryBrush.iCopies; k++) api.Line(centre, along(axisAngle - 360 * k / SymmetryBrush.iCopies, 0.7 * axisLength))
  } else if (type === kLine) {
    api.Line(along(axisAngle + 180, 30), along(axisAngle, 30))
  } else if (type === kGrid) {
    var n = SymmetryBrush.iCopies, step = axisLength
    var a = axisAngle * Math.PI / 180, u = new Vector3(Math.sin(a), Math.cos(a), 0), v = new Vector3(Math.cos(a), -Math.sin(a), 0)
    for (var i = 0; i < n; i++) {
      api.Line(centre + u * (i * step), centre + u * (i * step) + v * ((n - 1) * step))
      api.Line(centre + v * (i * step), centre + v * (i * step) + u * ((n - 1) * step))
    }
  }
  api.setParameter(kDecoInactiveHandle, 0)
  api.Color(kFillColor, 1, 1, 1)
  api.Color(kStrokeColor, 0.2, 0.3, 0.8)
  api.lineWidth(2)
  api.setParameter(kGeometryID, kCentre)
  api.Circle(centre, 0.35)
  if (type !== kPoint) {
    api.setParameter(kGeometryID, kAxis)
    api.Circle(axisPoint(), 0.22)
  }
  if (type === kRotate || type === kGrid) {
    api.Color(kStrokeColor, 0.8, 0.4, 0.1)
    api.setParameter(kGeometryID, kCopiesHandle)
    api.Circle(copiesPoint(), 0.18)
  }
  api.setParameter(kGeometryID, 0)
  api.setParameter(kDecoHandleFlag, 0)
}
Engine.addModule(new Handles())

function Drag(handle) { this.handle = handle }
Drag.prototype.produce = function () {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var d = info.mousepos - centre
  if (this.handle === kCentre) {
    centre = info.mousepos
  } else if (this.handle === kAxis) {
    axisAngle = Math.atan2(d.x, d.y) * 180 / Math.PI
    axisLength = Math.max(0.5, d.length())
  } else if (SymmetryBrush.iType === kGrid) {
    SymmetryBrush.iCopies = Math.max(2, Math.min(kMaxCopies, Math.round(d.length() / axisLength) + 1))
  } else {
    var turn = ((axisAngle - Math.atan2(d.x, d.y) * 180 / Math.PI) % 360 + 360) % 360
    SymmetryBrush.iCopies = Math.max(2, Math.min(kMaxCopies, Math.round(360 / Math.max(turn, 1))))
  }
  return info.buttondown ? kCallAgain : kDontCallAgain
}

// --- painting ---

// The symmetry a new stroke paints with (added to the engine, as its members must be after it):
// the one its stamps join.
function newSymmetry(engine) {
  var frame = new Frame2()
  frame.setPosition(centre.x, centre.y, 0)
  frame.rotateDeg(axisAngle)  // the heading (+y) along the axis
  var symmetry = new Symmetry()
  var type = SymmetryBrush.iType
  if (type === kRotate) symmetry.set(kSymmetryRotation, SymmetryBrush.iCopies, frame)
  else if (type === kLine) symmetry.set(kSymmetryLineReflection, frame, "")
  else if (type === kPoint) symmetry.set(kSymmetryPointReflection, frame, "")
  engine.addModule(symmetry)
  if (type !== kGrid) return symmetry
  // Rows along the axis (a translation runs along its frame's x axis: turned by -90° from the
  // heading), repeated across it.
  var rows = new Frame2(frame)
  rows.rotateDeg(-90)
  symmetry.set(kSymmetryTranslation, SymmetryBrush.iCopies, axisLength, frame, "")
  var row = new Symmetry()
  row.set(kSymmetryTranslation, SymmetryBrush.iCopies, axisLength, rows, "")
  engine.addModule(row)
  symmetry.addModule(row)
  return row
}

function Painter(symmetry, start) {
  this.symmetry = symmetry
  this.last = start
  this.spacing = SymmetryBrush.fSpacing
  this.first = true
}
Painter.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var towards = info.mousepos - this.last
  var n = Math.floor(towards.length() / this.spacing)
  var heading = n > 0 ? Math.atan2(towards.x, towards.y) * 180 / Math.PI : 0
  if (this.first && n > 0) this.stamp(engine, this.last, heading)
  for (var i = 1; i <= n; i++) this.stamp(engine, this.last + towards * (i * this.spacing / towards.length()), heading)
  if (n > 0) {
    this.last = this.last + towards * (n * this.spacing / towards.length())
    this.first = false
  }
  return info.buttondown ? kCallAgain : kDontCallAgain
}
Painter.prototype.stamp = function (engine, p, heading) {
  var stamp = new PlacedSymbol(symbol, p, SymmetryBrush.iFollow ? heading : 0, SymmetryBrush.fSize, false)
  engine.addModule(stamp)
  this.symmetry.addModule(stamp)
}

Engine.setInitialObject({
  produce: function (engine) {
    var info = EnvironmentBrush.query(kBrushGetMouseInfo)
    if (info.handle === kCentre || info.handle === kAxis || info.handle === kCopiesHandle) {
      engine.addModule(new Drag(info.handle))
      return
    }
    engine.addModule(new Painter(newSymmetry(engine), info.mousepos))
  }
})

function GetUndoData() { return { centre: centre, axisAngle: axisAngle, axisLength: axisLength, copies: SymmetryBrush.iCopies } }
function SetUndoData(data) {
  centre = data.centre
  axisAngle = data.axisAngle
  axisLength = data.axisLength
  SymmetryBrush.iCopies = data.copies
}
