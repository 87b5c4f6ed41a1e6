// geometry-color.js — colours as the shipped Deco tools set them (docs/scriptal-api.md,
// "RenderAPI additions" and "Geometry additions").
//
// What it shows, left to right:
//   1. Built first, coloured afterwards: addPolygon(points, 4), then setColor(kStrokeColor,
//      0, 0, 0, 0) and setColor(kFillColor, …) — Geometry.setColor colours the whole geometry,
//      so the squares (the symmetry brush's) are filled, with no outline.
//   2. A loaded symbol (shapes/flower-symbol.svg: red petals, a yellow centre) as it is, then a
//      copy recoloured by setColor(vector) — no kind: the stroke and the fill of all of it — and
//      a copy given only a new fill (setColor(kFillColor, vector)), which keeps the outlines of
//      the file. Recolouring a copy leaves the original as it was.
//   3. Primitives added after setColor take the geometry's colour too: the blue beads were set
//      blue before they were added; the last setColor of a kind wins (the lower row: the same
//      geometry copied and set green afterwards).
//   4. RenderAPI.Color(r, g, b) without a kind sets the stroke and the fill colour, as the
//      shipped vine draws its stems (Color(r, g, b), then Line) and leaves.
//
// Run: deco run scriptals/api/geometry-color.js --size 960x300 -o geometry-color.svg

Engine.setSceneBBox(0, 32, 0, 10)

// 1. Squares: the points first, the colours after.
var square = new Geometry()
square.addPolygon([new Vector2(-0.6, -0.6), new Vector2(0.6, -0.6), new Vector2(0.6, 0.6), new Vector2(-0.6, 0.6)], 4)
square.setColor(kStrokeColor, 0, 0, 0, 0)
square.setColor(kFillColor, new Vector3(0.1, 0.1, 0.1))

// 2. The symbol, 100 units across in its file; recoloured copies.
var symbol = Engine.loadGeometry("../shapes/flower-symbol.svg")
var recoloured = new Geometry(symbol)
recoloured.setColor(new Vector3(0.25, 0.35, 0.8))
var refilled = new Geometry(symbol)
refilled.setColor(kFillColor, new Vector3(0.95, 0.9, 0.75))

// 3. Beads: the colour first, the primitives after; a copy set green at the end.
var beads = new Geometry()
beads.setColor(kStrokeColor, 0.1, 0.15, 0.4)
beads.setColor(kFillColor, 0.3, 0.5, 0.95)
for (var i = 0; i < 5; i++) beads.addCircle(new Vector2(i * 1.1, 0), 0.45)
var greenBeads = new Geometry(beads)
greenBeads.addCircle(new Vector2(5.5, 0), 0.45)
greenBeads.setColor(kFillColor, 0.3, 0.75, 0.35)

function Page() {}
Page.prototype.produce = function () { return kDontCallAgain }
Page.prototype.render = function (api) {
  api.lineWidth(2)
  for (var k = 0; k < 9; k++) {
    var f = new Frame2()
    f.setPosition(1.5 + 2 * (k % 3), 2 + 3 * Math.floor(k / 3))
    f.rotateDeg(10 * k)
    api.pushMatrix()
    api.setFrame(f)
    square.render(api)
    api.popMatrix()
  }

  var symbols = [symbol, recoloured, refilled]
  for (k = 0; k < 3; k++) {
    api.pushMatrix()
    api.translate(9.5 + 3.2 * k, 5)
    api.scale(0.028)
    symbols[k].render(api)
    api.popMatrix()
  }

  api.pushMatrix()
  api.translate(19.5, 6.5)
  beads.render(api)
  api.translate(0, -3)
  greenBeads.render(api)
  api.popMatrix()

  // 4. A stem and its leaves in one Color(r, g, b) each.
  api.lineWidth(3)
  api.Color(0.25, 0.45, 0.15)
  var stem = new Frame2()
  stem.setPosition(28.5, 1)
  for (k = 0; k < 8; k++) {
    var from = stem.position()
    stem.advance(1)
    api.Line(from, stem.position())
    var leaf = new Frame2(stem)
    leaf.rotateDeg(k % 2 ? 55 : -55)
    api.pushMatrix()
    api.setFrame(leaf)
    api.Polygon([new Vector2(0, 0), new Vector2(0.3, 0.6), new Vector2(0, 1.3), new Vector2(-0.3, 0.6)])
    api.popMatrix()
    stem.rotateDeg(k % 2 ? 8 : -8)
  }
  api.Color(0.9, 0.75, 0.2)
  api.Circle(stem.position(), 0.5)
}

Engine.addModule(new Page())
