// grow-near-brush.js — growth only where the brush passes (the paper's Figure 7, right; our own
// design): a field of buds, and each one grows a curling shoot, then a flower, only while the
// pressed pointer is near it.
//
// The Brush environment reports the pointer (query(kBrushGetMouseInfo)); kRunSimulation makes
// the host step the simulation. Each Bud, created by the top level, looks at the brush every
// step: while the button is down within kReach of the shoot's tip it adds one Sprout (a piece
// of the shoot, turned by the bud's curl), and after kLength pieces a Flower; far from the
// brush nothing happens. Pressure scales the reach.
//
// Undo: the Sprouts and Flowers a stroke created are its undo step; the buds' own state (how
// far each has grown, where its tip is) lives in the Bud modules, which were there before the
// stroke, so the scriptal hands it to the host with GetUndoData() and takes it back in
// SetUndoData(data) — the shipped tools' way (docs/scriptal-api.md "Global functions the engine
// calls by name").
//
// Interactive: deco studio, pick studio/grow-near-brush.js and brush over the field.
// Headless: deco run scriptals/studio/grow-near-brush.js --events scriptals/studio/events/grow-near-brush.json -o grow.svg

var kColumns = 9, kRows = 6, kReach = 2.2, kLength = 9, kSegment = 0.45
var kColors = [[0.93, 0.4, 0.3], [0.98, 0.75, 0.2], [0.6, 0.4, 0.85], [0.95, 0.5, 0.65]]

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

function Bud(x, y) {
  this.root = new Vector3(x, y, 0)
  this.tip = new Frame2()
  this.tip.setPosition(x, y, 0)
  this.tip.rotateDeg(between(-25, 25))
  this.curl = between(-14, 14)
  this.grown = 0
  this.color = kColors[Math.floor(Math.random() * kColors.length)]
}
Bud.prototype.produce = function (engine) {
  if (this.grown > kLength) return kCallAgain  // done; it stays in the list, as undo may reopen it
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var reach = kReach * (0.5 + 0.5 * (info.pressure ? info.pressure / 100 : 1))  // a pen's 0…100; a mouse's 0: full reach
  if (!info.buttondown || (info.mousepos - this.tip.position()).length() > reach) return kCallAgain
  if (this.grown === kLength) {
    engine.addModule(new Flower(this.tip.position(), this.color))
  } else {
    var from = this.tip.position()
    this.tip.rotateDeg(this.curl + between(-6, 6))
    this.tip.advance(kSegment * (1 - this.grown / (2 * kLength)))
    engine.addModule(new Sprout(from, this.tip.position(), this.grown))
  }
  this.grown++
  return kCallAgain
}
Bud.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.35, 0.25, 0.15)
  api.Color(kFillColor, 0.55, 0.4, 0.25)
  api.lineWidth(1)
  api.Circle(this.root, 0.12)
  return kDontCallAgain
}

function Sprout(a, b, index) {
  this.a = a
  this.b = b
  this.width = 5 - 0.4 * index
}
Sprout.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.22, 0.5, 0.2)
  api.lineWidth(this.width)
  api.Line(this.a, this.b)
  return kDontCallAgain
}

function Flower(p, color) {
  this.p = p
  this.color = color
  this.turn = between(0, 72)
}
Flower.prototype.render = function (api) {
  var c = this.color
  api.Color(kStrokeColor, c[0] * 0.7, c[1] * 0.7, c[2] * 0.7)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.lineWidth(1)
  for (var i = 0; i < 5; i++) {
    var a = (this.turn + 72 * i) * Math.PI / 180
    api.Circle(new Vector3(this.p.x + 0.28 * Math.cos(a), this.p.y + 0.28 * Math.sin(a), 0), 0.22)
  }
  api.Color(kFillColor, 0.99, 0.88, 0.35)
  api.Circle(this.p, 0.14)
  return kDontCallAgain
}

var buds = []
for (var row = 0; row < kRows; row++)
  for (var column = 0; column < kColumns; column++) {
    var bud = new Bud(1.5 + column * 2.1 + between(-0.5, 0.5), 1 + row * 2.4 + between(-0.5, 0.5))
    Engine.addModule(bud)
    buds.push(bud)
  }

// The buds' growth, for the host's undo steps.
function GetUndoData() {
  return buds.map(function (b) { return { grown: b.grown, tip: new Frame2(b.tip) } })
}
function SetUndoData(data) {
  for (var i = 0; i < buds.length; i++) {
    buds[i].grown = data[i].grown
    buds[i].tip = new Frame2(data[i].tip)
  }
}
