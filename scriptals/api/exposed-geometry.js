// exposed-geometry.js — a shape handed in by the host (paper Section 8.2; docs/scriptal-api.md
// "Engine additions"). Engine.exposeGeometry(label, "callbackName") tells the host which geometry
// the user may supply; by convention the first one exposed is the obstacle, the shape the user
// clicked into, and the host calls the callback with it as a Geometry before the run starts.
// On the command line that shape comes from `--boundary FILE.svg`; without it this scriptal
// falls back to ../shapes/blob.svg. Shown here: the callback protocol, Engine.loadGeometry,
// the bounding box (getValue(kGetBoundingBox), render(api, kRenderGeometryBBox)), and
// kGetPointAlongGeometry / kGetNormalAlongGeometry used to seed growth all along the outline,
// turned towards the inside of the shape.
//
// The scene is the SVG page itself (1920 × 1080 user units, y down), so run it with --y-down:
//   deco run scriptals/api/exposed-geometry.js --y-down --boundary scriptals/shapes/letter-d.svg -o d.png
//   deco run scriptals/api/exposed-geometry.js --y-down -o blob.png

var shape = null
// Called by the host with the clicked shape; at the start of a stroke it hands the path being
// started instead, a point, which has no outline to grow from: that keeps the shape.
function setShape(geometry) {
  var box = geometry === null ? null : geometry.getValue(kGetBoundingBox)
  if (box !== null && box[1].x > box[0].x && box[1].y > box[0].y) shape = geometry
}
Engine.exposeGeometry("Shape to fill", "setShape")

var kHairs = 72, kSegments = 7

// A hair segment: grows kSegments times from the outline, turning a little at random.
function Hair(frame, left) {
  this.frame = frame
  this.left = left
}
Hair.prototype.produce = function (engine) {
  if (this.left > 0) {
    var f = new Frame2(this.frame)
    f.advance(14)
    f.rotateDeg(20 - Math.random() * 40)
    engine.addModule(new Hair(f, this.left - 1))
  }
  return kDontCallAgain
}
Hair.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.25, 0.45 + 0.05 * this.left, 0.2)
  api.Line(new Vector2(0, 0), new Vector2(0, 14))
}

// The outline and its bounding box.
function Outline() {}
Outline.prototype.produce = function () { return kDontCallAgain }
Outline.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.7, 0.7, 0.7)
  api.Color(kFillColor, 0, 0, 0, 0)
  shape.render(api, kRenderGeometryBBox)
  shape.render(api)
}

// Everything starts once the shape is known: the host hands it over after this file ran,
// before the first step.
var started = false
function StartEach() {
  if (started) return
  started = true
  if (shape === null) shape = Engine.loadGeometry("../shapes/blob.svg")
  Engine.addModule(new Outline())
  var length = shape.getValue(kGetGeometryLength)
  // The left normal points inside when the outline runs counter-clockwise (positive area).
  var area = 0, previous = shape.getValue(kGetPointAlongGeometry, 0)
  for (var i = 1; i <= 200; i++) {
    var p = shape.getValue(kGetPointAlongGeometry, length * i / 200)
    area += previous.x * p.y - p.x * previous.y
    previous = p
  }
  var inward = area > 0 ? 1 : -1
  for (var i = 0; i < kHairs; i++) {
    var d = length * i / kHairs
    var f = new Frame2()
    f.setPosition(shape.getValue(kGetPointAlongGeometry, d))
    f.setHeading(shape.getValue(kGetNormalAlongGeometry, d) * inward)
    Engine.addModule(new Hair(f, kSegments))
  }
}

Engine.setParameter(kNumSimulationSteps, 1 + kSegments + 1)
Engine.setSceneBBox(0, 1920, 0, 1080)
