// tree.js — a 3D branching tree of generalized cylinders with leaves (paper Appendix G): every
// branch is one genCylinder from its base frame to its tip frame, the tip bent a little towards
// the light, so consecutive segments join smoothly (the tip's frame is the children's base).
// Each tip splits into two or three children, turned about the parent's heading (rotateRoll, the
// golden angle apart) and tipped away from it (rotatePitch); the thinnest twigs carry leaves —
// generalized cylinders too, a flat lens-shaped contour swept along a short axis with a profile
// that widens and closes again. The bark and the leaves have materials of their own, and a sun
// (a directional light) lights the scene.
//
// The turtle frames stay orthonormal (rotations only); each GenCylPoint takes a copy whose sizes
// carry the branch's radius (right and up) and the Bézier handle (heading: a third of the length).
//
// Run: deco run scriptals/3d/tree.js -o tree.obj      (or tree.gltf; --seed S for another tree)

var DEPTH = 4

var bark = new Material()
bark.setAmbient([0.35, 0.25, 0.15])
bark.setDiffuse([0.45, 0.32, 0.2])
var foliage = new Material()
foliage.setAmbient([0.15, 0.35, 0.1])
foliage.setDiffuse([0.25, 0.6, 0.2])
foliage.setSpecular([0.2, 0.3, 0.2])
foliage.setShininess(20)
var sun = new Light()
sun.setDirection(-0.4, -1, -0.3)
sun.setAmbient([0.2, 0.2, 0.22])

var round = new Curve()
round.addCircle(1)
round.setNumSegments(8)
var trunk = new Curve()
trunk.addLine(new Vector2(1, 0), new Vector2(1, 1))
trunk.setNumSegments(3)

// A leaf: a lens (two Béziers, counter-clockwise so that its normals point out) in the leaf's
// right/up plane, swept along 1 unit with a profile
// from a point out to full width and back to the tip.
var lens = new Curve()
lens.addBezier(new Vector2(1, 0), new Vector2(0.5, 0.35), new Vector2(-0.5, 0.35), new Vector2(-1, 0))
lens.addBezier(new Vector2(-1, 0), new Vector2(-0.5, -0.35), new Vector2(0.5, -0.35), new Vector2(1, 0))
lens.setNumSegments(0, 3)
lens.setNumSegments(1, 3)
var blade = new Curve()
blade.addBezier(new Vector2(0.05, 0), new Vector2(1.2, 0.3), new Vector2(0.9, 0.8), new Vector2(0, 1))
blade.setNumSegments(5)

function cylinderPoint(frame, radius, handle) {
  var f = new Frame3(frame)
  f.setSize(radius, handle, radius)
  return new GenCylPoint(f)
}

function leaf(api, base) {
  var tip = new Frame3(base)
  tip.advance(0.6)
  var p1 = cylinderPoint(base, 0.18, 0.2)
  p1.setContour(lens)
  p1.addProfile(blade)
  api.genCylinder(p1, cylinderPoint(tip, 0.18, 0.2))
}

function branch(api, base, length, radius, depth) {
  var tip = new Frame3(base)
  tip.advance(length)
  tip.rotatePitch(8 * (Math.random() - 0.3))  // a bend
  var p1 = cylinderPoint(base, radius, length / 3)
  p1.setContour(round)
  p1.addProfile(trunk)
  api.setMaterial(kFront, bark)
  api.genCylinder(p1, cylinderPoint(tip, radius * 0.7, length / 3))
  if (depth === 0) {
    api.setMaterial(kFrontAndBack, foliage)
    for (var k = 0; k < 3; k++) {
      var l = new Frame3(tip)
      l.rotateRoll(120 * k + 40 * Math.random())
      l.rotatePitch(55)
      leaf(api, l)
    }
    return
  }
  var children = Math.random() < 0.5 ? 2 : 3
  for (var i = 0; i < children; i++) {
    var child = new Frame3(tip)
    child.rotateRoll(137.5 * i + 30 * Math.random())
    child.rotatePitch(25 + 15 * Math.random())
    branch(api, child, length * (0.65 + 0.1 * Math.random()), radius * 0.7, depth - 1)
  }
}

// The tree draws itself anew at each render pass (a host may render any number of times: the
// studio after every step), so it restarts the generator from its own seed, drawn once from the
// run's (--seed): every pass draws the same tree.
function Tree() { this.seed = Math.floor(Math.random() * 4294967296) }
Tree.prototype.produce = function () { return kDontCallAgain }
Tree.prototype.render = function (api) {
  Math.random(this.seed)
  api.setLight(0, sun)
  var base = new Frame3()  // heading +y: up the screen, and up for a y-up 3D view
  branch(api, base, 1.6, 0.12, DEPTH)
}

Engine.setSceneBBox(-3, 3, 0, 5, -3, 3)
Engine.addModule(new Tree())
