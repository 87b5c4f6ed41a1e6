// decorated-brush.js — Decorated brush: a decoration (chain, dots, hearts, leaves, rope, barbed
// wire, zig-zag, arrows) repeated along the path the user drags, bent to follow it (our own
// design and drawings, after Flash's Decorated Brush).
//
// The drawing is stroke art (the Stroke environment, scriptals/api/stroke.js): the decoration's
// drawing is one repeat, x along the stroke and y across it. As the pointer moves, a Painter
// collects its path; every `fSize` scene units of it become one Repeat, which bends the drawing
// along its own part of the path (EnvironmentStroke.setPath, setArt, setWidth(fWidth), render)
// and is drawn once. The repeats meet end to end, so the decoration follows the curve
// unbroken; a decoration with gaps (the dots, hearts, arrows) is bent along the middle part of
// its repeat only (`cover`), so that it keeps its shape and the gaps stay between. A stroke ends
// with the last whole repeat (at least one: a short stroke draws one repeat, ending at its end).
//
// Menu: decoration (drop-down), pattern colour, pattern size (the length of one repeat),
// pattern width (across the stroke). Symbol: "Decoration" (svg/decorated-brush-NAME.svg, tinted
// with the colour; Symbols → Replace… bends the user's own drawing instead, gap-less).
//
// Interactive: deco studio, pick tools/decorated-brush.js and drag.
// Headless: deco run scriptals/tools/decorated-brush.js --events scriptals/tools/events/decorated-brush.json -o deco.svg
//           (--set iDecoration=Rope --set fWidth=0.8 … changes the picture)

Engine.evalFile("lib/brush-symbols.js")

var kDecorations = [  // name, drawing, the part of a repeat the drawing covers
  ["Chain", "chain", 1], ["Dotted", "dotted", 0.45], ["Hearts", "hearts", 0.75], ["Leaves", "leaves", 1],
  ["Rope", "rope", 1], ["Barbed wire", "barbed-wire", 1], ["Zig-zag", "zig-zag", 1], ["Arrows", "arrows", 0.55]]
var kSample = 0.05  // the path keeps pointer positions this far apart (scene units)

function DecoratedBrush() {}
Engine.makeMenu("DecoratedBrush", ["Decorated Brush",
  ["iDecoration", 1, "Decoration:", kDecorations.map(function (d) { return d[0] })],
  ["vColor", new Vector3(0.35, 0.35, 0.4), "Pattern colour:", [0, 1]],
  ["fSize", 1, "Pattern size:", [0.1, 5], 2, "units"],
  ["fWidth", 0.5, "Pattern width:", [0.05, 5], 2, "units"]])

function drawingOf(index) { return "svg/decorated-brush-" + kDecorations[index - 1][1] + ".svg" }
var decoration = new BrushSymbol("Decoration", [[drawingOf(DecoratedBrush.iDecoration), DecoratedBrush.vColor]])
decoration.expose()
DecoratedBrush.variableUpdated = function (name) {
  if (name === "iDecoration") decoration.setDefault([[drawingOf(DecoratedBrush.iDecoration), DecoratedBrush.vColor]])
  if (name === "vColor") decoration.tint(0, DecoratedBrush.vColor)
}

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.addEnvironment("Stroke")
Engine.setParameter(kRunSimulation, 1)

// The point at arc length `s` along the polyline `points` (lengths[i]: the arc length at
// points[i]), and the part of the polyline between arc lengths s0 and s1.
function pointAt(points, lengths, s) {
  var i = 1
  while (i < points.length - 1 && lengths[i] < s) i++
  var span = lengths[i] - lengths[i - 1]
  var t = span > 0 ? (s - lengths[i - 1]) / span : 0
  return points[i - 1] + (points[i] - points[i - 1]) * Math.max(0, Math.min(1, t))
}
function partOf(points, lengths, s0, s1) {
  var part = [pointAt(points, lengths, s0)]
  for (var i = 0; i < points.length; i++) if (lengths[i] > s0 && lengths[i] < s1) part.push(points[i])
  part.push(pointAt(points, lengths, s1))
  return part
}

// --- the stroke ---

function Painter(start) {
  this.points = [start]
  this.lengths = [0]
  this.done = 0              // the arc length drawn as repeats so far
  this.size = DecoratedBrush.fSize
  this.width = DecoratedBrush.fWidth
  var d = kDecorations[DecoratedBrush.iDecoration - 1]
  this.cover = decoration.replaced ? 1 : d[2]
  // The drawing's up (SVG's y down) onto the left of the stroke's direction, where the Stroke
  // bends the art's +y.
  this.art = new Geometry(decoration.parts[0])
  var flip = new Frame2()
  flip.setSize(1, -1)
  this.art.applyFrame(flip)
}
Painter.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var last = this.points[this.points.length - 1], step = (info.mousepos - last).length()
  if (step >= kSample) {
    this.points.push(info.mousepos)
    this.lengths.push(this.lengths[this.lengths.length - 1] + step)
  }
  var length = this.lengths[this.lengths.length - 1]
  while (this.done + this.size <= length) this.repeat(engine, this.done + this.size)
  if (info.buttondown) return kCallAgain
  if (this.done === 0 && length > 0) this.repeat(engine, length)  // a short stroke: one repeat
  return kDontCallAgain
}
Painter.prototype.repeat = function (engine, end) {
  var margin = (end - this.done) * (1 - this.cover) / 2
  engine.addModule(new Repeat(partOf(this.points, this.lengths, this.done + margin, end - margin), this))
  this.done = end
}

// One repeat of the decoration, bent along its part of the path; drawn once.
function Repeat(path, painter) {
  this.path = path
  this.art = painter.art
  this.width = painter.width
}
Repeat.prototype.render = function (api) {
  var stroke = EnvironmentStroke
  api.lineWidth(3)  // the open lines of a drawing (the barbed wire's wires)
  stroke.setPath(this.path, 0.04)
  stroke.setArt(this.art)
  stroke.setWidth(this.width)
  stroke.render(api)
  return kDontCallAgain
}

Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Painter(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos))
  }
})
