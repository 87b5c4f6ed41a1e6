// curve.js — Curve (paper Appendix G.1 and G.3): a contour made of lines, Béziers and arcs added
// one after the other, and how it is split into segments. Five contours, left to right, each
// swept straight up the y axis by genCylinder so that its tessellation shows as the tube's faces:
//
//   1. Listing 5: one Bézier from (-0.5, 0) to (0.5, 0) given by two frames (through each
//      frame's (0, 1) and (0, -1) points), an open arch split into the default 16 segments of
//      even length;
//   2. a D: a Bézier arch from (0.5, 0) leaving up to (-0.5, 0) arriving down (frames heading
//      (0, 1) and (0, -1)), closed by addLine(point) — a line from the end of the curve back to
//      the start — with its own counts, setNumSegments(0, 12) for the Bézier and
//      setNumSegments(1, 1) for the line, so the line is one face and the corners stay sharp;
//   3. a rounded square: lines and quarter arcs, each arc starting at the end of the curve along
//      its end tangent (radius -0.2 and angle -90 turn left; RenderAPI.Arc's convention);
//      setNumSegments(24) is the curve's total, shared by length: the straight parts get fewer;
//   4. a star of ten lines (addLine(point) from the end each time), one segment each;
//   5. addCircle(0.5), the circle about the origin from (0.5, 0) counter-clockwise, at 24
//      segments.
// A contour whose end meets its start is closed: its tube has no seam. Contours drawn
// counter-clockwise (2 to 5) get normals pointing outwards. Contours lie in the
// plane z = 0 of the cross-section: x along the frame's right, y along its up.
//
// Run: deco run scriptals/api/curve.js -o curve.obj

Engine.setSceneBBox(-1, 11, -1, 3, -1, 1)

var contours = []

var f1 = new Frame2d(), f2 = new Frame2d()
f1.setPosition(-0.5, 0)
f2.setPosition(0.5, 0)
var arch = new Curve()
arch.addBezier(f1, f2)
contours.push(arch)

var g1 = new Frame2d(), g2 = new Frame2d()
g1.setPosition(0.5, 0)
g2.setPosition(-0.5, 0)
g2.setHeading(0, -1)
var closed = new Curve()
closed.addBezier(g1, g2)
closed.addLine(new Vector2(0.5, 0))
closed.setNumSegments(0, 12)
closed.setNumSegments(1, 1)
contours.push(closed)

var rounded = new Curve()
rounded.addLine(new Vector2(0.5, -0.3), new Vector2(0.5, 0.3))
rounded.addArc(-0.2, -90)
rounded.addLine(new Vector2(-0.3, 0.5))
rounded.addArc(-0.2, -90)
rounded.addLine(new Vector2(-0.5, -0.3))
rounded.addArc(-0.2, -90)
rounded.addLine(new Vector2(0.3, -0.5))
rounded.addArc(-0.2, -90)
rounded.setNumSegments(24)
contours.push(rounded)

var star = new Curve()
for (var i = 0; i <= 10; i++) {
  var a = Math.PI / 2 + i * Math.PI / 5, r = i % 2 === 0 ? 0.55 : 0.25
  var p = new Vector2(r * Math.cos(a), r * Math.sin(a))
  if (i === 0) var first = p
  else if (i === 1) star.addLine(first, p)
  else star.addLine(p)
}
star.setNumSegments(10)
contours.push(star)

var circle = new Curve()
circle.addCircle(0.5)
circle.setNumSegments(24)
contours.push(circle)

// Straight up, as one strip: the profile (1, 0) to (1, 1) in one segment.
var straight = new Curve()
straight.addLine(new Vector2(1, 0), new Vector2(1, 1))
straight.setNumSegments(1)

function Contours() {}
Contours.prototype.produce = function () { return kDontCallAgain }
Contours.prototype.render = function (api) {
  contours.forEach(function (contour, k) {
    var bottom = new Frame3(), top = new Frame3()
    bottom.setPosition(2.2 * k, 0, 0)
    top.setPosition(2.2 * k, 2, 0)
    var p1 = new GenCylPoint(bottom), p2 = new GenCylPoint(top)
    p1.setContour(contour)
    p1.addProfile(straight)
    api.genCylinder(p1, p2)
  })
}

Engine.addModule(new Contours())
