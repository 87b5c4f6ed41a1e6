// geometry.js — the Geometry object (paper Appendix E; also spelled DecoGeometry): a container
// of primitives that is filled once and then rendered into any RenderAPI, measured, copied and
// loaded from SVG. A specimen sheet of 12 cells in 3 rows, read left to right, top to bottom;
// each cell is one of the `cells` below, drawn around its own origin. Conventions to notice:
//   - the add* methods take the same arguments as the RenderAPI primitives (Line → addLineStrip,
//     Bezier → addBezier, Arc → addArc, Circle → addCircle, Polygon → addPolygon, Point →
//     addPoint); setColor(kind, r, g, b[, a]) colours the whole geometry, what it holds and what
//     is added later (a geometry has one stroke and one fill colour; see geometry-color.js);
//   - setFrame / multFrame / pushFrame / popFrame set the frame of the primitives added *after*
//     them; applyFrame(frame) moves everything added so far;
//   - new Geometry(other) is a deep copy: changing the copy leaves the original alone;
//   - render(api, kRenderGeometryBBox) draws only the bounding box (one polygon): what a module
//     sends to an environment when its render gets the second argument;
//   - getValue measures the flattened outline: kGetGeometryLength, kGetPointAlongGeometry and
//     kGetNormalAlongGeometry (the normal is the tangent turned 90° counter-clockwise),
//     kGetBoundingBox ([min, max]);
//   - Engine.loadGeometry("file.svg") resolves against this scriptal; SVG coordinates are the
//     file's user units with y down, so a y-up scriptal flips them with a frame.
//
// Run: deco run scriptals/api/geometry.js --size 800x600 -o geometry.png

function v(x, y) { return new Vector2(x, y) }
function frameAt(x, y, degrees) {
  var f = new Frame2()
  f.setPosition(x, y)
  f.rotateDeg(degrees || 0)
  return f
}
function ink(api, r, g, b) { api.Color(kStrokeColor, r, g, b); api.Color(kFillColor, 0, 0, 0, 0); api.lineWidth(2) }

// Row 1: the primitives.
var strips = new Geometry()                                   // addLineStrip, three forms
strips.addLineStrip([v(-1, -0.8), v(-0.5, 0.2), v(0, -0.8), v(0.5, 0.2), v(1, -0.8)])
strips.addLineStrip(frameAt(-1, 0.5, 90))                      // a frame: origin to its (0, 1)
strips.addLineStrip(v(-1, 0.8), v(1, 0.8))                     // two points

var curves = new Geometry()                                   // addBezier, both forms
curves.addBezier(frameAt(-1, -0.2, 45), frameAt(1, -0.2, 135))
curves.addBezier(v(-1, 0.2), v(-0.5, 1.2), v(0.5, -0.6), v(1, 0.6))

var arcs = new Geometry()                                     // addArc: starts at the origin, centre (r, 0)
for (var i = 1; i <= 4; i++) arcs.addArc(0.25 * i, 180)
arcs.applyFrame(frameAt(-0.5, -0.2))

var circles = new Geometry()                                  // addCircle, four forms
circles.addCircle()
circles.addCircle(0.5)
circles.addCircle(v(0.6, 0.6), 0.25)
var squashed = frameAt(0, 0, -30)
squashed.setSize(1, 0.3)
circles.addCircle(squashed, 1)

// Row 2: colour, polygons, points and frames.
var tiles = new Geometry()                                    // addPolygon and setColor
tiles.setColor(kFillColor, 0.95, 0.6, 0.2)
tiles.addPolygon([v(-1, -1), v(0, -1), v(-0.5, 0)])
var hexTile = new Geometry()                                  // a second colour: a second geometry
var hexagon = []
for (var i = 0; i < 6; i++) hexagon.push(v(0.3 + 0.6 * Math.cos(i * Math.PI / 3), 0.3 + 0.6 * Math.sin(i * Math.PI / 3)))
hexTile.addPolygon(hexagon.concat([v(5, 5)]), 6)              // only the first 6 points
hexTile.setColor(kFillColor, new Vector3(0.3, 0.6, 0.9), 0.7)   // colours set after the polygon apply too
hexTile.setColor(kStrokeColor, 0.1, 0.2, 0.5)

var dots = new Geometry()                                     // addPoint(), addPoint(v)
dots.addPoint()
for (var i = 0; i < 12; i++) dots.addPoint(v(Math.cos(i * Math.PI / 6), Math.sin(i * Math.PI / 6)) * 0.9)

var petals = new Geometry()                                   // frames for what comes next
petals.setColor(kFillColor, 0.9, 0.4, 0.6, 0.5)
for (var i = 0; i < 8; i++) {
  petals.pushFrame()
  petals.multFrame(frameAt(0, 0, -45 * i))
  petals.multFrame(frameAt(0, 0.55))
  var petal = new Frame2()
  petal.setSize(0.18, 0.4)
  petals.addCircle(petal, 1)
  petals.popFrame()
}
petals.setFrame(new Frame2())
petals.addCircle(0.2)

var copy = new Geometry(strips)                               // a deep copy, moved and recoloured
copy.applyFrame(frameAt(0.2, 0.1, -20))
copy.setColor(kStrokeColor, 0.8, 0.2, 0.2)                    // all of the copy; the original keeps its ink
copy.addCircle(v(0.2, 0.1), 0.15)

// Row 3: rendering modes, measures, files.
var leaf = new Geometry()
leaf.addBezier(v(0, -1), v(1, -0.3), v(0.6, 0.6), v(0, 1))
leaf.addBezier(v(0, 1), v(-0.6, 0.6), v(-1, -0.3), v(0, -1))
var leafAgain = new Geometry(leaf)

var path = new Geometry()
path.addBezier(v(-1, -0.6), v(-0.4, 1.4), v(0.4, -1.4), v(1, 0.6))
var length = path.getValue(kGetGeometryLength)

var letter = Engine.loadGeometry("../shapes/letter-d.svg")    // 1920 × 1080 user units, y down
var box = letter.getValue(kGetBoundingBox)
var fit = new Frame2()
fit.setSize(1.8 / (box[1].x - box[0].x), -1.8 / (box[1].x - box[0].x))   // y flipped: y up
fit.translate(-(box[0].x + box[1].x) / 2, -(box[0].y + box[1].y) / 2)
letter.applyFrame(fit)

var cells = [
  function (api) { ink(api, 0.2, 0.3, 0.7); strips.render(api) },
  function (api) { ink(api, 0.2, 0.3, 0.7); curves.render(api) },
  function (api) { ink(api, 0.2, 0.3, 0.7); arcs.render(api) },
  function (api) { ink(api, 0.2, 0.3, 0.7); circles.render(api) },
  function (api) { ink(api, 0.2, 0.3, 0.7); tiles.render(api); hexTile.render(api) },
  function (api) { api.Color(kStrokeColor, 0.8, 0.3, 0.1); api.lineWidth(6); dots.render(api) },
  function (api) { ink(api, 0.5, 0.1, 0.3); petals.render(api) },
  function (api) { ink(api, 0.2, 0.3, 0.7); strips.render(api); copy.render(api) },
  function (api) {                                            // render(api, kRenderGeometryBBox)
    ink(api, 0.6, 0.6, 0.6)
    api.Color(kFillColor, 0, 0, 0, 0)
    leaf.render(api, kRenderGeometryBBox)
    ink(api, 0.2, 0.5, 0.2)
    leaf.render(api)
  },
  function (api) {                                            // instantiate, then render draws the instance
    ink(api, 0.2, 0.5, 0.2)
    api.pushMatrix(); api.translate(-0.5, 0); api.scale(0.45)
    leafAgain.instantiate(api)
    api.popMatrix()
    api.pushMatrix(); api.translate(0.5, 0); api.rotate(-30); api.scale(0.45)
    leafAgain.render(api)
    api.popMatrix()
  },
  function (api) {                                            // points and normals along the length
    ink(api, 0.2, 0.3, 0.7)
    path.render(api)
    ink(api, 0.8, 0.3, 0.1)
    for (var d = 0; d <= length; d += length / 12) {
      var p = path.getValue(kGetPointAlongGeometry, d), n = path.getValue(kGetNormalAlongGeometry, d)
      api.Line(p, p + n * 0.25)
    }
  },
  function (api) { ink(api, 0.5, 0.3, 0.1); letter.render(api) },   // fill and stroke come from the file
]

function Sheet() {}
Sheet.prototype.produce = function () { return kDontCallAgain }
Sheet.prototype.render = function (api) {
  for (var i = 0; i < cells.length; i++) {
    api.pushMatrix()
    api.translate(-4.5 + 3 * (i % 4), 3 - 3 * Math.floor(i / 4))
    cells[i](api)
    api.popMatrix()
  }
}
Engine.addModule(new Sheet())
Engine.setSceneBBox(-6, 6, -4.5, 4.5)
