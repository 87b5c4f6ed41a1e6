// vector.js — Vector2, Vector3 and Vector4 and their operators (paper Appendix C).
//
// A Koch snowflake and, inside it, its inward twin (the Cesàro "anti-snowflake"), built
// entirely with vector arithmetic, their edges shaded by how much they face a light.
// What it shows:
//   - the operators + - * / on vectors, vector * scalar and scalar * vector, unary -, and ==
//     (which compares the components: two separate vectors with equal components are ==);
//   - the methods length(), lengthSquared(), normalize() (in place; it returns the vector),
//     dot(v), and cross(v): a Vector3 for Vector3, the z component (a number) for Vector2;
//   - a Vector4 used as an RGBA colour, blended with the same operators.
//
// Run: deco run scriptals/api/vector.js -o vector.png

var up = new Vector3(0, 0, 1)                  // the axis out of the page
var light = new Vector3(-1, 2, 0).normalize()  // a unit vector towards the light (upper left)
var lit = new Vector4(1.0, 0.6, 0.1, 1.0)      // RGBA of an edge facing the light
var shaded = new Vector4(0.1, 0.2, 0.6, 0.7)   // ... and of one facing away

// The corners of an equilateral triangle, as Vector2.
var corners = []
for (var i = 0; i < 3; i++) {
  var angle = Math.PI / 2 + i * 2 * Math.PI / 3
  corners.push(new Vector2(Math.cos(angle), Math.sin(angle)) * 4)
}
// Vector2.cross gives a number: positive when the corners run counter-clockwise.
if ((corners[1] - corners[0]).cross(corners[2] - corners[0]) < 0) corners.reverse()

// One Koch step: the edge a→b becomes four edges, the middle third raised into a peak on the
// outer side (side = 1) or the inner side (side = -1).
function kochEdge(a, b, side) {
  var third = (b - a) / 3                      // vector / scalar
  var outward = third.cross(up)                // Vector3 × Vector3: perpendicular, to the right
  if (side < 0) outward = -outward             // unary minus
  var height = third.length() * Math.sqrt(3) / 2
  var p1 = a + third
  var peak = p1 + third * 0.5 + outward.normalize() * height
  var p3 = a + 2 * third                       // scalar * vector
  return [a, p1, peak, p3]
}

// `levels` Koch steps applied to the closed polygon `points`.
function koch(points, levels, side) {
  for (var level = 0; level < levels; level++) {
    var next = []
    for (var i = 0; i < points.length; i++)
      next = next.concat(kochEdge(points[i], points[(i + 1) % points.length], side))
    points = next
  }
  return points
}

function Snowflake(side, levels) {
  // new Vector3(v) copies a vector; from a Vector2 the z component is 0.
  this.points = koch(corners.map(function (c) { return new Vector3(c) }), levels, side)
}
Snowflake.prototype.render = function (api) {
  var points = this.points
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, 0.85, 0.92, 1.0, 0.5)
  api.Polygon(points)
  api.lineWidth(2)
  for (var i = 0; i < points.length; i++) {
    var a = points[i], b = points[(i + 1) % points.length]
    var edge = b - a
    if (edge.lengthSquared() == 0) continue
    // How much the edge's outer normal faces the light: dot of two unit vectors, in [-1, 1].
    var facing = edge.cross(up).normalize().dot(light)
    var t = (facing + 1) / 2
    var c = lit * t + shaded * (1 - t)         // Vector4 arithmetic blends the colours
    api.Color(kStrokeColor, c.x, c.y, c.z, c.w)
    api.Line(a, b)
  }
  // Mark the three original corners: == compares components, so a fresh copy matches.
  api.Color(kStrokeColor, 0.8, 0.1, 0.1)
  api.lineWidth(9)
  for (i = 0; i < points.length; i++)
    for (var k = 0; k < 3; k++)
      if (points[i] == new Vector3(corners[k].x, corners[k].y, 0)) api.Point(points[i])
}

Engine.addModule(new Snowflake(1, 4))    // the snowflake
Engine.addModule(new Snowflake(-1, 3))   // its inward twin
Engine.setSceneBBox(-6, 6, -6, 6)
