// renderapi-primitives.js — every primitive of the RenderAPI, and its style calls (paper
// Appendix D). A specimen sheet: 20 cells in 4 rows, each cell showing one call form, drawn
// around the cell's own origin. Read the cells left to right, top to bottom, with the list in
// `cells` below. Conventions to notice:
//   - a primitive without a point or frame sits at the origin of the current transform;
//   - a frame given to Line or Bezier contributes its origin and the point (0, 1) of the frame
//     (a Bezier's second frame: its origin, approached along its heading);
//   - Arc(radius, angle) starts at the origin with its centre at (radius, 0), so it leaves
//     along +y: arcs chain like turtle moves;
//   - Color(kStrokeColor | kFillColor, r, g, b[, alpha]) sets the stroke or the fill; the fill
//     starts transparent; lineWidth is in output pixels and is not scaled by transforms;
//   - Point is a dot as wide as the line width.
//
// Run: deco run scriptals/api/renderapi-primitives.js -o renderapi-primitives.png

// Small helpers for the cells.
function v(x, y) { return new Vector2(x, y) }
function frameAt(x, y, degrees) {
  var f = new Frame2()
  f.setPosition(x, y)
  f.rotateDeg(degrees || 0)
  return f
}
function ink(api, r, g, b) { api.Color(kStrokeColor, r, g, b); api.lineWidth(2) }

var cells = [
  // Row 1: circles.
  function (api) { ink(api, 0.2, 0.3, 0.7); api.Circle() },                   // Circle(): radius 1
  function (api) { ink(api, 0.2, 0.3, 0.7); api.Circle(0.5) },                // Circle(radius)
  function (api) {                                                           // Circle(point, radius)
    ink(api, 0.2, 0.3, 0.7)
    for (var i = 0; i < 6; i++) api.Circle(v(Math.cos(i * Math.PI / 3), Math.sin(i * Math.PI / 3)) * 0.6, 0.4)
  },
  function (api) {                                                           // Circle(frame, radius)
    ink(api, 0.2, 0.3, 0.7)
    var f = frameAt(0, 0, -30)
    f.setSize(1, 0.45)                                                       // a squashed frame: an ellipse
    api.Circle(f, 1.1)
  },
  function (api) {                                                           // fill with alpha
    api.Color(kStrokeColor, 0, 0, 0, 0)                                      // alpha 0: no stroke
    var rgb = [[1, 0.2, 0.2], [0.2, 0.8, 0.2], [0.2, 0.4, 1]]
    for (var i = 0; i < 3; i++) {
      api.Color(kFillColor, rgb[i][0], rgb[i][1], rgb[i][2], 0.5)
      api.Circle(v(Math.sin(i * 2.094), Math.cos(i * 2.094)) * 0.45, 0.7)
    }
  },
  // Row 2: points and polygons.
  function (api) {                                                           // Point(x, y)
    api.Color(kStrokeColor, 0.8, 0.3, 0.1)
    for (var i = 0; i < 5; i++) { api.lineWidth(3 + 3 * i); api.Point(-1 + 0.5 * i, 0) }
  },
  function (api) {                                                           // Point(point)
    api.Color(kStrokeColor, 0.8, 0.3, 0.1)
    api.lineWidth(6)
    for (var i = 0; i < 12; i++) api.Point(v(Math.cos(i * 0.5236), Math.sin(i * 0.5236)))
  },
  function (api) {                                                           // Point(frame)
    api.Color(kStrokeColor, 0.8, 0.3, 0.1)
    api.lineWidth(8)
    for (var i = 0; i < 8; i++) {
      var f = frameAt(0, 0, -i * 45)
      f.advance(0.3 + 0.1 * i)                                               // the frame's origin is the point
      api.Point(f)
    }
  },
  function (api) {                                                           // Polygon(array of points)
    var star = []
    for (var i = 0; i < 10; i++) {
      var r = i % 2 == 0 ? 1.1 : 0.45, a = Math.PI / 2 + i * Math.PI / 5
      star.push(v(r * Math.cos(a), r * Math.sin(a)))
    }
    api.Color(kStrokeColor, 0.6, 0.4, 0)
    api.Color(kFillColor, 1, 0.8, 0.2)
    api.lineWidth(2)
    api.Polygon(star)
  },
  function (api) {                                                           // lineWidth(width)
    api.Color(kStrokeColor, 0.3, 0.3, 0.3)
    for (var i = 0; i < 6; i++) { api.lineWidth(1 + 2 * i); api.Line(-1, 1 - 0.4 * i, 1, 1 - 0.4 * i) }
  },
  // Row 3: lines.
  function (api) {                                                           // Line(): (0,0) to (0,1)
    ink(api, 0.1, 0.5, 0.3)
    api.translate(0, -0.5)
    for (var i = -4; i <= 4; i++) { api.pushMatrix(); api.rotate(-i * 20); api.Line(); api.popMatrix() }
  },
  function (api) {                                                           // Line(frame)
    ink(api, 0.1, 0.5, 0.3)
    for (var i = 0; i < 12; i++) {
      var f = frameAt(0, 0, -i * 30)
      f.advance(0.3)
      f.rotateDeg(70)
      f.setSize(0.8)                                                         // the line is as long as the heading
      api.Line(f)
    }
  },
  function (api) {                                                           // Line(frame1, frame2)
    ink(api, 0.1, 0.5, 0.3)
    for (var i = 0; i < 9; i++) api.Line(frameAt(-1, -1 + 0.25 * i), frameAt(1, 1 - 0.25 * i))
  },
  function (api) {                                                           // Line(point1, point2)
    ink(api, 0.1, 0.5, 0.3)
    for (var i = 0; i <= 8; i++) api.Line(v(-1, 1 - 0.25 * i), v(-1 + 0.25 * i, -1))   // a string-art curve
  },
  function (api) {                                                           // Line(x1, y1, x2, y2) and (x1, y1, z1, x2, y2, z2)
    ink(api, 0.1, 0.5, 0.3)
    for (var i = 0; i < 5; i++) api.Line(-1, -1 + 0.5 * i, 1, -1 + 0.5 * i)
    api.Color(kStrokeColor, 0.6, 0.1, 0.4)
    for (i = 0; i < 5; i++) api.Line(-1 + 0.5 * i, -1, 0, -1 + 0.5 * i, 1, 5)  // z is projected away
  },
  // Row 4: arcs and Béziers.
  function (api) {                                                           // Arc(radius, angle)
    ink(api, 0.5, 0.2, 0.6)
    api.translate(-1.1, -0.6)
    for (var r = 0.2; r <= 1.1; r += 0.225) api.Arc(r, 180)                  // half circles, all from one point
  },
  function (api) {                                                           // Arcs chained: a Fibonacci spiral
    ink(api, 0.5, 0.2, 0.6)
    api.translate(-0.63, -0.36)
    var fibonacci = [1, 1, 2, 3, 5, 8]
    for (var i = 0; i < fibonacci.length; i++) {
      var r = 0.18 * fibonacci[i]
      api.Arc(r, 90)
      // Move the turtle to the arc's end: to the centre, turn with the arc (Arc(r, a) bends
      // right, as rotate(a) turns), back out by r. (A left bend is Arc(-r, -angle): centre on
      // the left, turning the other way.)
      api.translateRel(r, 0)
      api.rotate(90)
      api.translateRel(-r, 0)
    }
  },
  function (api) {                                                           // Bezier(frame1, frame2)
    ink(api, 0.5, 0.2, 0.6)
    for (var i = 0; i < 7; i++) {
      var f1 = frameAt(-1, -1, 60 - 20 * i), f2 = frameAt(1, 0.8, 90)
      f1.setSize(1.5)                                                        // the heading's length pulls the curve
      api.Bezier(f1, f2)
    }
  },
  function (api) {                                                           // Bezier(pt1, pt2, pt3, pt4)
    var p = [v(-1, -1), v(-1, 1.4), v(1, -1.4), v(1, 1)]
    api.Color(kStrokeColor, 0.7, 0.7, 0.7)
    api.lineWidth(1)
    api.Line(p[0], p[1]); api.Line(p[2], p[3])                                 // the control polygon
    ink(api, 0.5, 0.2, 0.6)
    api.Bezier(p[0], p[1], p[2], p[3])
  },
  function (api) {                                                           // Bezier(..., mint, maxt)
    var p = [v(-1, -1), v(-1, 1.4), v(1, -1.4), v(1, 1)]
    api.Color(kStrokeColor, 0.5, 0.2, 0.6, 0.3)
    api.lineWidth(2)
    api.Bezier(p[0], p[1], p[2], p[3])
    api.Color(kStrokeColor, 0.5, 0.2, 0.6)
    api.lineWidth(6)
    api.Bezier(p[0], p[1], p[2], p[3], 0.25, 0.6)                            // only t in [0.25, 0.6]
  },
]

// Sheet: draws the cells on a 5 × 4 grid, each around its own origin.
function Sheet() {}
Sheet.prototype.render = function (api) {
  for (var i = 0; i < cells.length; i++) {
    api.pushMatrix()
    api.translate(3 * (i % 5), -3 * Math.floor(i / 5))
    api.Color(kStrokeColor, 0.85, 0.85, 0.85)                                  // the cell's frame
    api.Color(kFillColor, 0, 0, 0, 0)
    api.lineWidth(1)
    api.Polygon([v(-1.4, -1.4), v(1.4, -1.4), v(1.4, 1.4), v(-1.4, 1.4)])
    cells[i](api)
    api.Color(kFillColor, 0, 0, 0, 0)                                          // each cell starts unfilled
    api.popMatrix()
  }
}

Engine.addModule(new Sheet())
Engine.setSceneBBox(-1.6, 13.6, -10.6, 1.6)
