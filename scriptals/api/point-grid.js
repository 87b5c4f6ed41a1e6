// point-grid.js — the PointGrid environment: a density grid that keeps a spray from piling
// symbols onto one place however often it is painted over.
//
// A Sprayer module paints six strokes along the same wavy path, each stroke a different colour,
// twice: on the left every symbol is kept, on the right each symbol asks the grid first
// (environmentPointGrid) and removes itself when its cell is taken, as the shipped spray brush
// does. The left path grows darker and denser with every stroke; the right one keeps at most one
// symbol per cell, mostly from the first stroke, with later colours only where earlier strokes
// left cells empty.
//
// What it shows:
//   - Engine.addEnvironment("PointGrid"), then initialize(flag, width, height) — width × height
//     cells over the scene window (here 40 × 20 cells of 0.5 × 0.5 units over 0…20 × 0…10).
//     The Sprayer calls initialize(1, 40, 20) before each stroke, as the spray does at each
//     interaction: flag 1 keeps what earlier strokes stored (flag 0 would empty the grid);
//   - collides(point, kPointGridAddWhenNoCollision): true when a stored point lies in the cell
//     of `point` (the symbol's centre); otherwise false, and the point is stored;
//   - query(): {points, width, height} (logged at the end).
//
// Run: deco run scriptals/api/point-grid.js -o point-grid.svg

Engine.setSceneBBox(0, 20, 0, 10)
Engine.addEnvironment("PointGrid")

var strokes = 6, symbolsPerStroke = 90
var colours = [[0.85, 0.2, 0.15], [0.95, 0.6, 0.1], [0.3, 0.65, 0.2], [0.15, 0.5, 0.8], [0.45, 0.3, 0.75], [0.1, 0.1, 0.1]]

function Symbol(x, y, stroke) {
  this.frame = new Frame2()
  this.frame.setPosition(new Vector2(x, y))
  this.stroke = stroke
}
Symbol.prototype.produce = function () { return kDontCallAgain }
Symbol.prototype.render = function (api) {
  var c = colours[this.stroke]
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.Circle(0.16)
}

// A symbol of the right half: it stays only where the grid has room.
function GridSymbol(x, y, stroke) { Symbol.call(this, x, y, stroke) }
GridSymbol.prototype = Object.create(Symbol.prototype)
GridSymbol.prototype.environmentPointGrid = function (engine, environment) {
  if (environment.collides(this.frame.position(), kPointGridAddWhenNoCollision)) engine.removeModule(this)
  return kDontCallAgain
}

function Sprayer() { this.stroke = 0 }
Sprayer.prototype.produce = function (engine) {
  if (this.stroke === strokes) {
    var q = EnvironmentPointGrid.query()
    Engine.message("PointGrid: " + q.points + " points in a " + q.width + " × " + q.height + " grid")
    return kDontCallAgain
  }
  EnvironmentPointGrid.initialize(1, 40, 20)
  for (var i = 0; i < symbolsPerStroke; i++) {
    var t = (i + Engine.rand()) / symbolsPerStroke
    var x = 1 + 8 * t, y = 5 + 2 * Math.sin(t * 2 * Math.PI)
    var a = Engine.rand() * 2 * Math.PI, r = 0.9 * Math.sqrt(Engine.rand())   // a disc of radius 0.9
    x += r * Math.cos(a)
    y += r * Math.sin(a)
    engine.addModule(new Symbol(x, y, this.stroke))
    engine.addModule(new GridSymbol(x + 10, y, this.stroke))
  }
  this.stroke++
  return kCallAgain
}

Engine.addModule(new Sprayer())
