// flame-brush.js — Flame Brush: dragging paints flames that rise from the stroke.
//
// Flash's Flame Brush; our own code. Each flame is a cluster of tongues, layered from the outside
// in: tall, faint tongues of a deeper red, wide ones in the flame colour, narrower ones half-way to the core colour, and a
// short bright core at the base — each layer transparent, so overlapping flames blend into one
// fire that is hottest along the stroke. Tongues rise upwards (y up) whatever the stroke's
// direction, lean and curl at random, and taper from a rounded base to a pointed tip; they are
// filled bands (lib/ribbon.js), in scene units at any zoom.
//
// - A Torch follows each stroke: every flameSize × kSpacing of pointer travel it sets down a
//   Flame, its base scattered across the stroke by the stroke width. Flames draw once
//   (kDontCallAgain), so the drag leaves the fire behind it.
// - Menu (owner "FlameBrush"; Flash's defaults: an orange flame with a yellow core): flame size,
//   flame colour, core colour, randomness (0: even, upright flames; 100: ragged ones of varied
//   heights), stroke width. The pen's pressure (0…100; a mouse reports 0: full size) scales the
//   flames.
// - No replaceable symbols: a flame is its tongues, drawn from the two colours; a symbol would
//   only replace what the colours already choose.
// Random choices come from the engine's generator: the same strokes and seed give the same fire.
//
// Interactive: deco studio, open tools/flame-brush.js and drag.
// Headless: deco run scriptals/tools/flame-brush.js --events scriptals/tools/events/flame-brush.json -o fire.svg
//           deco run … --set fFlameSize=60 --set vFlameColor=0.3,0.5,1 --set vCoreColor=0.9,0.95,1 -o blue.svg

Engine.evalFile("lib/ribbon.js")

var kSpacing = 0.3  // flames along the stroke, in flame sizes
var kCatchUp = 12   // flames set down at most per step (a fast drag catches up over steps)

Engine.setSceneBBox(0, 550, 0, 400)  // Flash's default stage
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

var FlameBrush = {}
Engine.makeMenu("FlameBrush", ["Flame Brush",
  ["fFlameSize", 40, "Flame size:", [5, 200], 0, "px"],
  ["vFlameColor", new Vector3(1, 0.45, 0.05), "Flame colour:", [0, 1]],
  ["vCoreColor", new Vector3(1, 0.9, 0.25), "Core colour:", [0, 1]],
  ["iRandomness", 50, "Randomness:", [0, 100], "%"],
  ["fStrokeWidth", 10, "Stroke width:", [0, 100], 0, "px"]])

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function mix(a, b, t) { return [a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t] }

// --- the stroke ---

function Torch(start) {
  this.last = [start.x, start.y]  // where the last flame was set down
  this.first = true
}

Torch.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var size = FlameBrush.fFlameSize * (info.pressure ? 0.3 + 0.7 * info.pressure / 100 : 1)
  var spacing = Math.max(1, size * kSpacing)
  if (this.first) {
    engine.addModule(new Flame(this.last, [1, 0], size))
    this.first = false
  }
  for (var i = 0; i < kCatchUp; i++) {
    var dx = info.mousepos.x - this.last[0], dy = info.mousepos.y - this.last[1], d = Math.sqrt(dx * dx + dy * dy)
    if (d < spacing) break
    this.last = [this.last[0] + dx / d * spacing, this.last[1] + dy / d * spacing]
    engine.addModule(new Flame(this.last, [dx / d, dy / d], size))
  }
  var left = Math.hypot(info.mousepos.x - this.last[0], info.mousepos.y - this.last[1])
  return info.buttondown || left >= spacing ? kCallAgain : kDontCallAgain
}

// --- a flame: tongues in three layers ---

// A flame at `at` on a stroke going `along`, scattered across it by the stroke width.
function Flame(at, along, size) {
  var r = FlameBrush.iRandomness / 100, across = between(-0.5, 0.5) * FlameBrush.fStrokeWidth
  this.base = [at[0] - along[1] * across, at[1] + along[0] * across]
  this.tongues = []
  var flame = FlameBrush.vFlameColor, core = FlameBrush.vCoreColor
  var layers = [  // [tongues, height, width, colour (-1 a deeper red, 0 flame … 1 core), alpha]
    [2, 1.5, 0.24, -1, 0.2],
    [3, 1.15, 0.19, 0, 0.36],
    [2, 0.75, 0.14, 0.55, 0.5],
    [1, 0.45, 0.1, 1, 0.85]]
  for (var l = 0; l < layers.length; l++) {
    var layer = layers[l]
    for (var k = 0; k < layer[0]; k++) {
      this.tongues.push({
        height: size * layer[1] * (1 + r * between(-0.45, 0.45)),
        width: size * layer[2] * (1 + 0.5 * r * between(-0.5, 0.5)),
        offset: size * 0.18 * (layer[0] > 1 ? (k / (layer[0] - 1) - 0.5) : 0) + size * 0.1 * r * between(-1, 1),
        lean: 0.25 * r * between(-1, 1),
        curl: between(0.6, 1.4) * (0.05 + 0.25 * r) * (Math.random() < 0.5 ? -1 : 1),
        phase: between(0, 6.28),
        color: layer[3] < 0 ? [flame.x * 0.9, flame.y * 0.45, flame.z * 0.35] : mix(flame, core, layer[3]),
        alpha: layer[4]
      })
    }
  }
}

// One tongue: a centre line that rises, leans and curls (more towards the tip), half-widths
// swelling round from the base over its first quarter, then narrowing to a point.
function tongue(api, base, t) {
  var n = 10, points = [], widths = []
  for (var i = 0; i <= n; i++) {
    var s = i / n
    var sway = t.height * (t.lean * s + t.curl * Math.sin(t.phase + 4.2 * s) * s * s)
    points.push([base[0] + t.offset + sway, base[1] - t.width * 0.5 + t.height * s])
    var swell = s < 0.25 ? Math.sqrt(1 - Math.pow((0.25 - s) / 0.25, 2)) : Math.pow((1 - s) / 0.75, 0.8)
    widths.push(t.width * swell)
  }
  api.Color(kFillColor, t.color[0], t.color[1], t.color[2], t.alpha)
  ribbon(api, points, widths)
}

Flame.prototype.render = function (api) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  for (var i = 0; i < this.tongues.length; i++) tongue(api, this.base, this.tongues[i])
  return kDontCallAgain
}

// Each stroke: a torch at the pointer.
Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Torch(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos))
  }
})
