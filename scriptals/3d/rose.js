// rose.js — a rose developing, an animation (paper Section 9.4, Figure 21): each simulation
// step is one frame (deco run --frames), from a closed bud on its stem to an open bloom.
//
// Every part is a generalized cylinder (RenderAPI.genCylinder, paper Appendix G):
//   - the stem: a round contour swept along a gentle Bézier, tapering; two leaves on it, each a
//     lens-shaped contour swept along a short axis with a profile that widens and closes again
//     (as the leaves of tree.js), unfolding from the stem as the rose grows;
//   - five sepals under the flower: thin green leaves that first hug the bud, then fold back;
//   - iPetals petals in whorls of five, each a cupped contour (a shallow arc, its hollow facing
//     the flower's axis) swept from the receptacle along a Bézier whose end frame leans further
//     out than its start, so the petal curls; the profile gives the petal's outline, narrow at
//     the base, widest near the top, closed in a round tip. Petal i sits at i × the golden angle
//     round the axis; its whorl opens later the further in it is (the outer petals open first
//     and curl back furthest), so the bloom unfolds from the outside in.
// The rose is redrawn every step at its stage of development, stage = step / iFrames: kDontCallAgain
// is never returned by its render, and no drawing is kept from step to step (a plain scriptal:
// kIncrementalRender off).
//
// Run: deco run scriptals/3d/rose.js --frames rose%02d.png -o rose.png    (iFrames steps: 24)
//      deco run scriptals/3d/rose.js --steps 12 -o rose.gltf              (one stage)

function Rose() {}
Rose.iFrames = 24   // the menu's variables (--set iFrames=48)
Rose.iPetals = 20
Engine.makeMenu("Rose", ["Rose",
  ["iFrames", Rose.iFrames, "Frames from bud to bloom:", [2, 200]],
  ["iPetals", Rose.iPetals, "Petals:", [5, 40]]])
Engine.setParameter(kNumSimulationSteps, Rose.iFrames)
Rose.variableUpdated = function (name) {
  if (name == "iFrames") Engine.setParameter(kNumSimulationSteps, Rose.iFrames)
}

Engine.setSceneBBox(-1.2, 1.2, 0.2, 3.4, -1.2, 1.2)

function material(diffuse, specular, shininess) {
  var m = new Material()
  m.setAmbient([0.5 * diffuse[0], 0.5 * diffuse[1], 0.5 * diffuse[2]])
  m.setDiffuse(diffuse)
  m.setSpecular(specular)
  m.setShininess(shininess)
  return m
}
// The petals' inner faces (their hollows, the back of the cup contour) deep red, darker in the
// middle; the outer faces a little lighter.
var petalOuter = material([0.8, 0.06, 0.14], [0.35, 0.25, 0.25], 18)
var petalInner = material([0.55, 0.02, 0.1], [0.3, 0.2, 0.2], 18)
var petalFront = material([0.9, 0.22, 0.3], [0.3, 0.2, 0.2], 14)
var green = material([0.2, 0.45, 0.15], [0.25, 0.3, 0.2], 30)
var leafGreen = material([0.15, 0.5, 0.18], [0.4, 0.45, 0.35], 45)

var sun = new Light(), sky = new Light()
sun.setDirection(-0.5, -0.9, -0.7)
sun.setAmbient([0.22, 0.2, 0.22])
sun.setDiffuse([1, 0.95, 0.9])
sun.setSpecular([1, 1, 1])
sky.setDirection(0.6, -0.3, 0.5)
sky.setDiffuse([0.3, 0.32, 0.4])

// --- curves ---

var round = new Curve()
round.addCircle(1)
round.setNumSegments(12)
var taper = new Curve()
taper.addLine(new Vector2(1, 0), new Vector2(0.75, 1))
taper.setNumSegments(4)
// The receptacle: a bulb from the stem's radius out and closed at the top.
var bulb = new Curve()
bulb.addBezier(new Vector2(1, 0), new Vector2(2.6, 0.3), new Vector2(2.4, 1), new Vector2(0, 1))
bulb.setNumSegments(6)
// A lens, counter-clockwise (normals out), for leaves and sepals.
var lens = new Curve()
lens.addBezier(new Vector2(1, 0), new Vector2(0.5, 0.3), new Vector2(-0.5, 0.3), new Vector2(-1, 0))
lens.addBezier(new Vector2(-1, 0), new Vector2(-0.5, -0.3), new Vector2(0.5, -0.3), new Vector2(1, 0))
lens.setNumSegments(0, 4)
lens.setNumSegments(1, 4)
var blade = new Curve()
blade.addBezier(new Vector2(0.05, 0), new Vector2(1.2, 0.3), new Vector2(0.9, 0.8), new Vector2(0, 1))
blade.setNumSegments(8)
var sepalBlade = new Curve()
sepalBlade.addBezier(new Vector2(0.3, 0), new Vector2(0.6, 0.3), new Vector2(0.2, 0.7), new Vector2(0, 1))
sepalBlade.setNumSegments(5)
// A petal's cross-section: a shallow arc whose hollow faces +up (the frame's up points to the
// flower's axis), open, so both faces show.
var cup = new Curve()
cup.addBezier(new Vector2(-1, 0.45), new Vector2(-0.45, -0.2), new Vector2(0.45, -0.2), new Vector2(1, 0.45))
cup.setNumSegments(10)
// Its outline along the axis: narrow at the base, widest at two thirds, a round tip.
var outline = new Curve()
outline.addBezier(new Vector2(0.12, 0), new Vector2(0.7, 0.25), new Vector2(1.15, 0.6), new Vector2(0.9, 0.9))
outline.addBezier(new Vector2(0.9, 0.9), new Vector2(0.75, 1.02), new Vector2(0.3, 1.04), new Vector2(0, 1))
outline.setNumSegments(0, 8)
outline.setNumSegments(1, 4)

// --- helpers ---

function smooth(x) {
  x = Math.max(0, Math.min(1, x))
  return x * x * (3 - 2 * x)
}
function lerp(a, b, t) { return a + (b - a) * t }

// A frame at `at` whose heading leans `tilt` degrees from +y towards `out` (a horizontal unit
// vector) and whose up points back towards the axis; sizes (width, handle, width).
function leaning(at, out, tilt, width, handle) {
  var a = tilt * Math.PI / 180
  var f = new Frame3()
  f.setPosition(at)
  f.setHeading(out * Math.sin(a) + new Vector3(0, Math.cos(a), 0))
  f.setUp(new Vector3(0, Math.sin(a), 0) - out * Math.cos(a))
  f.setSize(width, handle, width)
  return f
}

// A swept piece from `base`, leaning `tilt1` there and `tilt2` at its end, `length` long.
function sweep(api, at, out, tilt1, tilt2, length, width, contour, profile) {
  var mid = (tilt1 + tilt2) / 2 * Math.PI / 180
  var end = at + (out * Math.sin(mid) + new Vector3(0, Math.cos(mid), 0)) * length
  var p1 = new GenCylPoint(leaning(at, out, tilt1, width, length / 3))
  p1.setContour(contour)
  p1.addProfile(profile)
  api.genCylinder(p1, new GenCylPoint(leaning(end, out, tilt2, width, length / 3)))
}

function around(degrees) {
  var a = degrees * Math.PI / 180
  return new Vector3(Math.sin(a), 0, Math.cos(a))
}

// --- the rose ---

function Plant() { this.step = 0 }
Plant.prototype.produce = function () {
  this.step++
  return kCallAgain
}
Plant.prototype.render = function (api) {
  var stage = Math.min(1, this.step / Rose.iFrames)
  api.setLight(0, sun)
  api.setLight(1, sky)
  var height = lerp(2.2, 2.6, smooth(stage * 2))
  var top = new Vector3(0.08, height, 0)

  // The stem, bending a little.
  api.setMaterial(kFrontAndBack, green)
  var foot = new Frame3()
  foot.setHeading(0.12, 1, 0)
  foot.setSize(0.05, height / 3, 0.05)
  var head = new Frame3()
  head.setPosition(top)
  head.setSize(0.05, height / 3, 0.05)
  var s1 = new GenCylPoint(foot)
  s1.setContour(round)
  s1.addProfile(taper)
  api.genCylinder(s1, new GenCylPoint(head))
  // The receptacle.
  var r1 = new Frame3(head), r2 = new Frame3(head)
  r1.setSize(0.04, 0.05, 0.04)
  r2.advance(0.14)
  r2.setSize(0.04, 0.05, 0.04)
  var b1 = new GenCylPoint(r1)
  b1.setContour(round)
  b1.addProfile(bulb)
  api.genCylinder(b1, new GenCylPoint(r2))

  // Two leaves, unfolding from the stem.
  api.setMaterial(kFrontAndBack, leafGreen)
  var unfold = smooth(stage * 1.6)
  for (var k = 0; k < 2; k++) {
    var at = new Vector3(0.03 * (k + 1), height * (0.35 + 0.22 * k), 0)
    var size = lerp(0.25, 1, unfold)
    sweep(api, at, around(70 + 180 * k), lerp(15, 65, unfold), lerp(25, 100, unfold), 1.0 * size, 0.28 * size, lens, blade)
  }

  // Sepals: hugging the bud, then folding back.
  api.setMaterial(kFrontAndBack, green)
  var fold = smooth((stage - 0.1) * 2.5)
  for (k = 0; k < 5; k++) {
    var out = around(36 + 72 * k)
    sweep(api, top + out * 0.06 + new Vector3(0, 0.05, 0), out, lerp(8, 80, fold), lerp(-10, 140, fold), 0.42, 0.07, lens, sepalBlade)
  }

  // Petals, whorl by whorl: the outer ones (higher i) open first.
  var whorls = Math.ceil(Rose.iPetals / 5)
  for (var i = 0; i < Rose.iPetals; i++) {
    var whorl = Math.floor(i / 5), outer = whorls > 1 ? whorl / (whorls - 1) : 1  // 0 inside, 1 outside
    var open = smooth((stage - 0.15 - 0.45 * (1 - outer)) / 0.45)
    var grow = lerp(0.55, 1, smooth(stage * 1.5))
    var length = grow * (0.45 + 0.45 * outer)
    var tilt1 = lerp(3 + 6 * outer, 15 + 45 * outer, open)
    var tilt2 = lerp(-8 + 6 * outer, 30 + 85 * outer, open)
    var dir = around(i * kFibonacciAngleInDegrees)
    api.setMaterial(kFront, petalFront)
    api.setMaterial(kBack, outer > 0.5 ? petalOuter : petalInner)
    sweep(api, top + dir * (0.02 + 0.08 * outer) + new Vector3(0, 0.08, 0), dir, tilt1, tilt2, length, 0.16 + 0.22 * outer * grow, cup, outline)
  }
}

Engine.addModule(new Plant())
