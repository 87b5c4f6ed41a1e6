// 3d-brush.js — 3D brush: dragging sprays up to four symbols onto the stage in perspective —
// far away, small and close together near the top, near and large at the bottom (our own
// design and drawings, after Flash's 3D Brush).
//
// The stage is a ground seen from above the horizon: its bottom edge is nearest, its top edge
// furthest. While the button is down a Spray (one a stroke) places "objects per step" objects
// each step inside the spray area round the pointer, up to "Max objects" a stroke; the enabled
// symbols take turns. With "Perspective" an object at depth d (0 at the bottom edge, 1 at the
// top) is drawn 1 / (1 + 3 × "Distance scale" × d) times its size, and the spray area shrinks
// with it (its depth even more: the ground is foreshortened); without it every object has its
// size. Each object also gets a random scale (± half the "Random scale range", percent), a
// random turn (± half the "Random rotation range", degrees) and, with "Random orientation", a
// random turn about its upright axis (its width squashed, half of them mirrored).
//
// Far objects must lie behind near ones, across strokes too: the tool sets kIncrementalRender 0
// and draws every pass again — each live Spray only lists itself when it renders, and
// EndEachRender draws the objects of all of them sorted back to front (top of the stage
// first). An undone stroke's Spray is gone from the engine, and its objects with it.
//
// Menu: max objects, objects per step, spray area, perspective, distance scale, random scale
// range, random rotation range, random orientation. Symbols: "Object 1" … "Object 4" (a pine,
// a broad-leaved tree, a bush, a rock: svg/3d-brush-*.svg), each with its enable checkbox;
// Symbols → Replace… sprays your own drawings.
//
// Interactive: deco studio, pick tools/3d-brush.js and drag across the stage.
// Headless: deco run scriptals/tools/3d-brush.js --events scriptals/tools/events/3d-brush.json -o 3d-brush.svg
//           (--set iPerspective=0, --set fDistanceScale=2 … change it)

Engine.evalFile("lib/tool-symbol.js")

function Brush3D() {}
Engine.makeMenu("Brush3D", ["3D Brush",
  ["iMaxObjects", 60, "Max objects:", [1, 2000], 0, ""],
  ["iPerStep", 2, "Objects per step:", [1, 20], 0, ""],
  ["fSprayArea", 2.5, "Spray area:", [0, 10], 1, "units"],
  ["iPerspective", 1, "Perspective", [0, 1]],
  ["fDistanceScale", 1, "Distance scale:", [0, 5], 2, ""],
  ["iRandomScale", 40, "Random scale range:", [0, 100], 0, "%"],
  ["iRandomRotation", 0, "Random rotation range:", [0, 360], 0, "°"],
  ["iRandomOrientation", 0, "Random orientation", [0, 1]]])

var kTop = 15, kWidth = 20
Engine.setSceneBBox(0, kWidth, 0, kTop)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
Engine.setParameter(kIncrementalRender, 0)  // every pass draws the objects again, sorted

// The objects' heights at the bottom edge, in scene units, and their drawings.
var kHeights = [3.4, 3, 1.3, 0.7]
var symbols = [new ToolSymbol("Object 1", "3d-brush-pine.svg", { optional: true }),
               new ToolSymbol("Object 2", "3d-brush-oak.svg", { optional: true }),
               new ToolSymbol("Object 3", "3d-brush-bush.svg", { optional: true }),
               new ToolSymbol("Object 4", "3d-brush-rock.svg", { optional: true })]

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// How much smaller an object at height y of the stage is drawn.
function perspective(y) {
  if (Brush3D.iPerspective !== 1) return 1
  var d = Math.max(0, Math.min(1, y / kTop))
  return 1 / (1 + 3 * Brush3D.fDistanceScale * d)
}

function Spray() {
  this.objects = []
  this.turn = 0  // the next symbol's turn
}

Spray.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var enabled = []
  symbols.forEach(function (s, i) { if (s.enabled) enabled.push(i) })
  for (var i = 0; i < Brush3D.iPerStep && this.objects.length < Brush3D.iMaxObjects && enabled.length > 0; i++) {
    var f = perspective(info.mousepos.y), r = Brush3D.fSprayArea * Math.sqrt(Math.random()), a = between(0, 2 * Math.PI)
    var at = info.mousepos + new Vector3(r * Math.cos(a) * f, r * Math.sin(a) * f * f * 0.6, 0)
    if (at.y < 0 || at.y > kTop) continue
    var index = enabled[this.turn++ % enabled.length]
    var squash = 1
    if (Brush3D.iRandomOrientation === 1) squash = (Math.random() < 0.5 ? -1 : 1) * Math.cos(between(0, 65) * Math.PI / 180)
    this.objects.push({ at: at, symbol: index, scale: 1 + (Math.random() - 0.5) * Brush3D.iRandomScale / 100,
                        turn: (Math.random() - 0.5) * Brush3D.iRandomRotation, squash: squash })
  }
  return info.buttondown ? kCallAgain : kDontCallAgain
}

// Drawn in EndEachRender with every other live Spray's objects.
var sprays = []
Spray.prototype.render = function () { sprays.push(this) }

function EndEachRender(api) {
  var objects = []
  sprays.forEach(function (s) { objects = objects.concat(s.objects) })
  sprays = []
  // Back to front: the top of the stage is furthest; at one depth, the earlier object first.
  objects.forEach(function (o, i) { o.order = i })
  objects.sort(function (a, b) { return b.at.y - a.at.y || a.order - b.order })
  api.lineWidth(1)
  objects.forEach(function (o) {
    var size = kHeights[o.symbol] * o.scale * perspective(o.at.y)
    symbols[o.symbol].stand(api, o.at, o.turn, size, o.squash)
  })
}

// Each stroke: a Spray that follows the pointer.
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Spray()) } })
