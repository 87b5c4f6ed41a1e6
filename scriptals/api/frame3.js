// frame3.js — Frame3 (paper Appendix B) in 3D: each frame is drawn as an arrow, a generalized
// cylinder along its heading whose cross-section is a triangle pointing along its up axis (so
// roll shows), tapering to a point. Left to right:
//
//   1. new Frame3(): heading (0, 1, 0), up (0, 0, 1), right (1, 0, 0);
//   2. rotatePitch(40): about the frame's own right axis (x), the heading tips towards up;
//   3. rotateYaw(40): about its up axis (z), as rotateDeg(40) does;
//   4. rotateRoll(60): about its heading (y), only the fin turns;
//   5. setHeading(1, 1, 1): the heading points along the direction, up is kept as close to the
//      old up as a right-handed frame allows;
//   6. setUp(1, 0, 1) after a pitch: up points along the direction, the heading follows;
//   7. rotateTowards(target, 30): the heading turns towards the small ball by at most 30° in the
//      z = 0 plane (the paper's rule), about the parent's z axis;
//   8. products: frame * frame composes (apply the right one, then the left one): a base frame
//      pitched by -30 carries a child offset one unit along its heading and rolled by 90, and
//      frame * point places a point; toLocalCoords is the way back, checked here (the ball sits
//      where base * base.toLocalCoords(p) puts it, which is p);
//   9. rotateTowards in 3D: the ball is above, to the right and in front (z > 0); three frames
//      from the same point turned towards it by at most 20°, 40° and 90° — the heading swings
//      in the plane of the old heading and the ball's direction (about heading × direction),
//      the last one reaching it (the whole turn is 63°).
// The sizes of right, heading and up scale what a frame places (setSize): arrow 8's base is
// drawn again at half size, inside itself.
//
// Run: deco run scriptals/api/frame3.js -o frame3.obj

Engine.setSceneBBox(-1, 19, -1, 3, -1.5, 1.5)

var fin = new Curve()
fin.addLine(new Vector2(-0.2, -0.1), new Vector2(0.2, -0.1))
fin.addLine(new Vector2(0, 0.35))
fin.addLine(new Vector2(-0.2, -0.1))
var taper = new Curve()
taper.addLine(new Vector2(1, 0), new Vector2(0.15, 1))
taper.setNumSegments(1)

var ball = new Curve()
ball.addCircle(1)
ball.setNumSegments(12)

// An arrow from the frame's origin one unit along its heading.
function arrow(api, frame) {
  var tip = new Frame3(frame)
  tip.translate(0, 1, 0)
  var p1 = new GenCylPoint(frame), p2 = new GenCylPoint(tip)
  p1.setContour(fin)
  p1.addProfile(taper)
  api.genCylinder(p1, p2)
}

// A short round marker at a point: radius 0.15, as long as it is wide.
function marker(api, at) {
  var f = new Frame3()
  f.setPosition(at)
  f.setSize(0.15, 0.15, 0.15)
  var top = new Frame3(f)
  top.translate(0, 2, 0)
  var p1 = new GenCylPoint(f)
  p1.setContour(ball)
  api.genCylinder(p1, new GenCylPoint(top))
}

function at(x) {
  var f = new Frame3()
  f.setPosition(x, 0, 0)
  return f
}

function Frames() {}
Frames.prototype.produce = function () { return kDontCallAgain }
Frames.prototype.render = function (api) {
  arrow(api, at(0))
  arrow(api, at(2).rotatePitch(40))
  arrow(api, at(4).rotateYaw(40))
  arrow(api, at(6).rotateRoll(60))
  arrow(api, at(8).setHeading(1, 1, 1))
  arrow(api, at(10).rotatePitch(30).setUp(1, 0, 1))

  var target = new Vector3(13, 1.5, 0)
  marker(api, target)
  arrow(api, at(12).rotateTowards(target, 30))

  var base = at(14).rotatePitch(-30)
  var child = new Frame3()
  child.translate(0, 1, 0)
  child.rotateRoll(90)
  arrow(api, base)
  arrow(api, base * child)
  var p = new Vector3(15, 0.5, 0.8)
  marker(api, base * base.toLocalCoords(p))
  var small = new Frame3(base)
  small.setSize(0.5, 0.5, 0.5)
  arrow(api, small)

  var above = new Vector3(16.9, 0.72, 1.08)
  marker(api, above)
  arrow(api, at(16).rotateTowards(above, 20))
  arrow(api, at(16).rotateTowards(above, 40))
  arrow(api, at(16).rotateTowards(above, 90))
}

Engine.addModule(new Frames())
