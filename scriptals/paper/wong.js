// wong.js — a floral ornament grown into the largest empty circle, after Wong et al. 1998 as the
// paper expresses it (Mech & Miller 2012, Section 9.1.3, Figure 10, Listing 3). The design of
// the elements is our own.
//
// How it grows: ModuleStart, the first module, registers its create method with the
// BiggestCircle environment (a delayed query) and, in every produce, asks the environment to
// find the largest circle empty of elements and of the scene's border. At the end of the
// environment pass the environment calls ModuleStart.create(module, goalC, goalRadius) with a
// module that touches the circle (nearest first; null when only the border does), and
// ModuleStart forwards to module.create(goalC, goalRadius), which adds a new element inside the
// circle, turned towards the module it grows from. Each element renders its bounding circle into
// the environment (commonQuery below, render(api, 1)), so the next search avoids it. When the
// largest empty circle is smaller than kMinRadius the environment reports `done` and ModuleStart
// stops; the run ends by itself.
//
// Elements by the size of their circle: flowers (two rings of petals bounded by Bézier curves,
// around a filled heart), leaves (a Bézier-bounded blade with a midrib and veins), spiral tendrils (a line spiral that
// starts on the side of the parent) and berries. Colours come from Math.random, which is the
// engine's seeded generator, so a given --seed always gives the same ornament.
//
// With --set logElements=true each placement is logged as `wong element KIND x y radius`
// (Engine.message, on stderr): the test tests/scriptals/wong_test.cpp checks from these lines
// that no two elements overlap and that the radii never grow.
//
// Run: deco run scriptals/paper/wong.js -o wong.svg

var kWidth = 800, kHeight = 600, kMinRadius = 6
var logElements = false
Engine.setSceneBBox(0, kWidth, 0, kHeight)
Engine.addEnvironment("BiggestCircle")
EnvironmentBiggestCircle.setParamValue("tolerance", 0.5)   // bounding circles as polygons within 0.5 units
EnvironmentBiggestCircle.query(kBigCircleSetMinRadius, kMinRadius)

// Section 6.2's commonQuery: every module without an environmentBiggestCircle method sends its
// bounding shape once, when it is new.
EnvironmentBiggestCircle.commonQuery = function (module, engine) {
  module.render(this, 1)
  return kDontCallAgain
}

function ModuleStart() {
  EnvironmentBiggestCircle.delayedQuery(kBigCircleSetCreateMethod, this, "create")
}

ModuleStart.prototype.create = function (module, goalC, goalRadius) {
  if (module == null) return addElement(goalC, goalRadius, null)   // no module touches the circle
  return module.create(goalC, goalRadius)
}

ModuleStart.prototype.produce = function (engine) {
  if (EnvironmentBiggestCircle.query(kBigCircleGetCircle).done) return kDontCallAgain
  EnvironmentBiggestCircle.send(kBigCircleFindCircle)
  return kCallAgain
}

ModuleStart.prototype.render = function (api) {}

// An element fills 92 % of its circle, so neighbours keep a little air between them, but no
// more than kMaxRadius: a big circle gets a flower in it, and the space left around the flower
// is filled next.
var kMaxRadius = 120
function Element(kind, center, radius, parentCenter) {
  this.kind = kind
  this.center = new Vector2(center.x, center.y)
  this.radius = Math.min(0.92 * radius, kMaxRadius)
  // The direction towards the parent (the module this element grew from), or a random one.
  var angle = parentCenter === null ? Math.random() * 2 * Math.PI
                                    : Math.atan2(parentCenter.y - center.y, parentCenter.x - center.x)
  this.toParent = new Vector2(Math.cos(angle), Math.sin(angle))
  this.hue = Math.random()
}

Element.prototype.produce = function (engine) { return kDontCallAgain }

Element.prototype.create = function (goalC, goalRadius) {
  return addElement(goalC, goalRadius, this.center)
}

function addElement(goalC, goalRadius, parentCenter) {
  var kind = goalRadius > 70 ? "flower" : goalRadius > 30 ? "leaf" : goalRadius > 14 ? "tendril" : "berry"
  var e = new Element(kind, goalC, goalRadius, parentCenter)
  Engine.addModule(e)
  if (logElements)
    Engine.message("wong element " + kind + " " + e.center.x.toFixed(6) + " " + e.center.y.toFixed(6) + " " +
                   e.radius.toFixed(6))
  return e
}

Element.prototype.render = function (api, boundingShape) {
  if (boundingShape === 1) {
    api.Circle(this.center, this.radius)
    return
  }
  api.pushMatrix()
  api.translate(this.center.x, this.center.y)
  // +x points to the parent: rotate(-θ) turns +x to (cos θ, sin θ) (positive angles turn clockwise).
  api.rotate(-Math.atan2(this.toParent.y, this.toParent.x) * 180 / Math.PI)
  api.scale(this.radius)
  if (this.kind === "flower") drawFlower(api, this.hue)
  else if (this.kind === "leaf") drawLeaf(api, this.hue)
  else if (this.kind === "tendril") drawTendril(api)
  else drawBerry(api, this.hue)
  api.popMatrix()
}

// The drawings, in the unit circle of the element, +x towards the parent.

// A closed shape bounded by two cubic Béziers (p0 → p3 and back), as a filled polygon.
function lens(api, p0, p1, p2, p3, q1, q2) {
  var points = [], n = 8
  function cubic(a, b, c, d, t) {
    var u = 1 - t
    return a * (u * u * u) + b * (3 * u * u * t) + c * (3 * u * t * t) + d * (t * t * t)
  }
  for (var i = 0; i < n; i++) points.push(cubic(p0, p1, p2, p3, i / n))
  for (i = 0; i < n; i++) points.push(cubic(p3, q2, q1, p0, i / n))
  api.Polygon(points)
}

function petalRing(api, count, inner, outer, width, turn) {
  for (var i = 0; i < count; i++) {
    var a = (i + turn) * 2 * Math.PI / count, c = Math.cos(a), s = Math.sin(a)
    var side = new Vector2(-s, c) * (width * outer)
    var base = new Vector2(c, s) * inner, tip = new Vector2(c, s) * outer
    var mid = new Vector2(c, s) * ((inner + outer) * 0.55)
    lens(api, base, mid + side, tip + side * 0.3, tip, mid - side, tip - side * 0.3)
  }
}

function drawFlower(api, hue) {
  api.lineWidth(1.5)
  api.Color(kStrokeColor, 0.55, 0.1 + 0.2 * hue, 0.25)
  api.Color(kFillColor, 0.95, 0.55 + 0.3 * hue, 0.6, 0.8)
  petalRing(api, 12, 0.3, 1.0, 0.22, 0)
  api.Color(kFillColor, 0.98, 0.8, 0.75, 0.9)
  petalRing(api, 8, 0.2, 0.62, 0.3, 0.5)
  api.Color(kStrokeColor, 0.5, 0.3, 0.05)
  api.Color(kFillColor, 0.95, 0.75, 0.2)
  api.Circle(0.2)
}

function drawLeaf(api, hue) {
  // From the parent's side (+x) to the far side: base, tip.
  var base = new Vector2(0.95, 0), tip = new Vector2(-0.95, 0)
  api.lineWidth(1.2)
  api.Color(kStrokeColor, 0.1, 0.35, 0.15)
  api.Color(kFillColor, 0.35 + 0.2 * hue, 0.65, 0.3, 0.85)
  lens(api, base, new Vector2(0.4, 0.7), new Vector2(-0.5, 0.55), tip, new Vector2(0.4, -0.7),
       new Vector2(-0.5, -0.55))
  api.Line(base, tip)
  for (var i = 1; i <= 4; i++) {
    var x = 0.75 - 0.35 * i, reach = 0.5 - 0.08 * i
    api.Line(new Vector2(x, 0), new Vector2(x - 0.22, reach))
    api.Line(new Vector2(x, 0), new Vector2(x - 0.22, -reach))
  }
}

function drawTendril(api) {
  // An Archimedean spiral from the rim on the parent's side into the centre: 3 turns.
  api.lineWidth(1.4)
  api.Color(kStrokeColor, 0.2, 0.4, 0.2)
  var steps = 48, previous = new Vector2(1, 0)
  for (var i = 1; i <= steps; i++) {
    var t = i / steps, a = t * 3 * 2 * Math.PI, r = 1 - 0.9 * t
    var p = new Vector2(r * Math.cos(a), r * Math.sin(a))
    api.Line(previous, p)
    previous = p
  }
}

function drawBerry(api, hue) {
  api.lineWidth(1)
  api.Color(kStrokeColor, 0.35, 0.05, 0.2)
  api.Color(kFillColor, 0.6 + 0.3 * hue, 0.1, 0.35)
  api.Circle(0.8)
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, 1, 0.9, 0.95, 0.7)
  api.Circle(new Vector2(-0.25, 0.25), 0.2)
}

Engine.addModule(new ModuleStart())
