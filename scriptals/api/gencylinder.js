// gencylinder.js — GenCylPoint and RenderAPI.genCylinder (paper Appendices D and G), one feature
// at a time, left to right:
//
//   1. the axis: a cubic Bézier from P1's origin through P1's (0, 1, 0) and P2's (0, -1, 0) to
//      P2's origin, so the frames' headings are its tangents and their lengths (setSize) pull
//      the axis like handles: P1 heads up, P2 sideways, and the unit circle (the contour when a
//      GenCylPoint has none) is swept round the bend, the frames interpolated along it;
//   2. contours interpolated: a circle of 16 segments at P1, a square of 4 × 4 at P2 (the same
//      count, so nothing is re-tessellated) morph into each other;
//   3. a profile (addProfile(curve)): a curve along y from (start radius, 0) to (end radius, y)
//      stretched to the axis' length; its x scales the contour — a vase. The profile's
//      segments are the N triangle strips along the axis (setNumSegments: 20);
//   4. two profiles at distances 0 and 0.5 along the contour (addProfile(curve, distance)):
//      the radius is interpolated between them around the contour (and across the seam of a
//      closed contour), so one side bulges and the other stays slim;
//   5. a chain: genCylinder(P[i], P[i + 1]) for five control points on a helix whose frames
//      shrink (setSize: the contour is scaled by the frames' right and up sizes, interpolated;
//      the heading's size is the Bézier handle), each segment with P[i]'s profile, here a
//      straight one of 6 strips; the tubes meet without a gap because consecutive segments share
//      their control point's frame and contour.
// Each call records one mesh (Op::Mesh): its N strips of 2 M triangles, with normals.
//
// Run: deco run scriptals/api/gencylinder.js -o gencylinder.obj

Engine.setSceneBBox(-2, 20, -1, 5, -2, 2)

function point(x, y, z, hx, hy, hz, size) {
  var f = new Frame3()
  f.setPosition(x, y, z)
  f.setHeading(hx, hy, hz)
  if (size !== undefined) f.setSize(size, size, size)
  return new GenCylPoint(f)
}

function circle(r, n) {
  var c = new Curve()
  c.addCircle(r)
  c.setNumSegments(n)
  return c
}

function square(h) {
  var c = new Curve()
  c.addLine(new Vector2(h, -h), new Vector2(h, h))
  c.addLine(new Vector2(-h, h))
  c.addLine(new Vector2(-h, -h))
  c.addLine(new Vector2(h, -h))
  for (var i = 0; i < 4; i++) c.setNumSegments(i, 4)
  return c
}

function Features() {}
Features.prototype.produce = function () { return kDontCallAgain }
Features.prototype.render = function (api) {
  // 1. The axis, a bend from heading +y to heading +x; the longer heading pulls harder.
  var a1 = point(-1, 0, 0, 0, 1, 0, 2), a2 = point(1.5, 3, 0, 1, 0, 0, 1)
  a1.setContour(circle(0.4, 16))
  a2.setContour(circle(0.4, 16))
  api.genCylinder(a1, a2)

  // 2. Circle to square.
  var b1 = point(5, 0, 0, 0, 1, 0), b2 = point(5, 3, 0, 0, 1, 0)
  b1.setContour(circle(0.6, 16))
  b2.setContour(square(0.5))
  api.genCylinder(b1, b2)

  // 3. A vase: one profile, a Bézier from radius 0.6 out to 1 and in to 0.35, then a lip.
  var vase = new Curve()
  vase.addBezier(new Vector2(0.6, 0), new Vector2(1.4, 0.8), new Vector2(0.1, 1.6), new Vector2(0.35, 2.6))
  vase.addLine(new Vector2(0.5, 3))
  vase.setNumSegments(20)
  var c1 = point(9, 0, 0, 0, 1, 0), c2 = point(9, 3, 0, 0, 1, 0)
  c1.setContour(circle(1, 24))
  c1.addProfile(vase)
  api.genCylinder(c1, c2)

  // 4. Two profiles around the contour: swelling at distance 0 (the contour's start, +x), slim
  //    at 0.5 (half way round, -x).
  var swell = new Curve(), slim = new Curve()
  swell.addBezier(new Vector2(0.5, 0), new Vector2(1.6, 1), new Vector2(1.6, 2), new Vector2(0.5, 3))
  slim.addLine(new Vector2(0.5, 0), new Vector2(0.5, 3))
  swell.setNumSegments(12)
  slim.setNumSegments(12)
  var d1 = point(13, 0, 0, 0, 1, 0), d2 = point(13, 3, 0, 0, 1, 0)
  d1.setContour(circle(1, 32))
  d1.addProfile(swell, 0)
  d1.addProfile(slim, 0.5)
  api.genCylinder(d1, d2)

  // 5. A chain of five points on a helix, each smaller than the one before: the heading is the
  //    helix' tangent, its length a third of the way to the next point (a smooth Bézier), the
  //    right and up sizes the contour's scale.
  var along = new Curve()
  along.addLine(new Vector2(1, 0), new Vector2(1, 1))
  along.setNumSegments(6)
  var chain = []
  for (var i = 0; i < 5; i++) {
    var t = 0.8 * i, size = Math.pow(0.85, i)
    var tangent = new Vector3(0.56 * Math.cos(t), 0.8, -0.56 * Math.sin(t))
    var f = new Frame3()
    f.setPosition(17 + 0.7 * Math.sin(t), 0.8 * i, 0.7 * Math.cos(t) - 0.7)
    f.setHeading(tangent)
    f.setSize(size, tangent.length() / 3, size)
    var p = new GenCylPoint(f)
    p.setContour(circle(0.45, 12))
    p.addProfile(along)
    chain.push(p)
  }
  for (i = 0; i + 1 < chain.length; i++) api.genCylinder(chain[i], chain[i + 1])
}

Engine.addModule(new Features())
