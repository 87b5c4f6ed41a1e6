// stroke.js — the Stroke environment (src/env/stroke_environment.h): art bent along a path, as
// an art brush draws it.
//
// Engine.addEnvironment("Stroke") defines EnvironmentStroke, with:
//   - setPath(points, tolerance): the path, an array of vectors (or a Geometry), smoothed into
//     cubic Béziers that pass within `tolerance` of every point (0: through every point);
//   - setArt(geometry): the art. Its bounding box is bent along the path: its left edge at the
//     path's start, its right edge at the end (art x ↦ arc length), its middle line on the path
//     and art y along the normal (left of the direction of travel), the box's height scaled to
//     the width;
//   - setWidth([Vector2(fraction of the length, width)…]) or setWidth(width): the width profile,
//     linear in between; without it the art keeps its proportions;
//   - render(api): draws the bent art (polygons, lines) through `api`, with the art's colours;
//   - query() → {length, segments}: the smoothed path.
// What this page shows, top to bottom:
//   - a wobbly row of points (grey dots) smoothed with a tolerance of 6: the fitted path (thin
//     blue) stays within 6 units of every dot; the art — a band of coloured diamonds with a
//     black centre line — follows it, with a width profile that swells in the middle;
//   - a spiral drawn with one long leaf (a closed outline and a midrib) at a constant width,
//     then the same leaf on a straight path with no width given: only scaled.
//
// Run: deco run scriptals/api/stroke.js -o stroke.svg

Engine.setSceneBBox(0, 800, 0, 520)
Engine.addEnvironment("Stroke")

// The art in its own units: ten diamonds in a band x ∈ [0, 10], y ∈ [-1, 1], and a centre line,
// in the geometry's one stroke and one fill colour (setColor colours all of it).
var band = new Geometry()
band.setColor(kStrokeColor, 0.3, 0.1, 0.05)
band.setColor(kFillColor, 0.9, 0.45, 0.1)
for (var i = 0; i < 10; i++)
  band.addPolygon([new Vector2(i, 0), new Vector2(i + 0.5, -1), new Vector2(i + 1, 0), new Vector2(i + 0.5, 1)])
band.addLineStrip([new Vector2(0, 0), new Vector2(10, 0)])

// A leaf pointing along +x: its outline (a polygon) and its midrib.
var leaf = new Geometry()
leaf.setColor(kStrokeColor, 0.1, 0.35, 0.1)
leaf.setColor(kFillColor, 0.45, 0.75, 0.3)
leaf.addPolygon([new Vector2(0, 0), new Vector2(1, 0.5), new Vector2(2.5, 0.8), new Vector2(4, 0.5), new Vector2(5, 0),
                 new Vector2(4, -0.5), new Vector2(2.5, -0.8), new Vector2(1, -0.5)])
leaf.addLineStrip([new Vector2(0, 0), new Vector2(5, 0)])

function Page() {
  this.wobbly = []
  var seed = 11
  function noise() { seed = (seed * 16807) % 2147483647; return seed / 2147483647 - 0.5 }
  for (var k = 0; k <= 60; k++) {
    var x = 60 + k * 11.5
    this.wobbly.push(new Vector2(x, 410 + 55 * Math.sin(k / 7) + 8 * noise()))
  }
  this.spiral = []
  for (var a = 0; a <= 4.2 * Math.PI; a += 0.3)
    this.spiral.push(new Vector2(230 + (20 + 9 * a) * Math.cos(a), 170 + (20 + 9 * a) * Math.sin(a)))
}
Page.prototype.render = function (api) {
  var stroke = EnvironmentStroke

  stroke.setPath(this.wobbly, 6)
  stroke.setArt(band)
  stroke.setWidth([new Vector2(0, 4), new Vector2(0.5, 46), new Vector2(1, 4)])
  stroke.render(api)
  var fitted = stroke.query()
  api.Color(kStrokeColor, 0.1, 0.3, 0.9)
  api.lineWidth(1)
  fitted.segments.forEach(function (c) { api.Bezier(c[0], c[1], c[2], c[3]) })
  api.Color(kStrokeColor, 0.5, 0.5, 0.5)
  api.Color(kFillColor, 0.5, 0.5, 0.5)
  this.wobbly.forEach(function (p) { api.Circle(p, 1.6) })
  Engine.message("wobbly path: " + this.wobbly.length + " points smoothed into " + fitted.segments.length +
                 " cubics, length " + fitted.length.toFixed(1))

  stroke.setPath(this.spiral, 1)
  stroke.setArt(leaf)
  stroke.setWidth(26)          // a constant width (its proportions would be far too wide here)
  stroke.render(api)

  stroke.setPath([new Vector2(520, 170), new Vector2(740, 170)], 0)
  stroke.setWidth([])          // straight: the leaf only scaled (220 long, 220 × 1.6 / 5 wide)
  stroke.render(api)
}

Engine.addModule(new Page())
