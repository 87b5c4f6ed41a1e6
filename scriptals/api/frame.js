// frame.js — frames: position and orientation as one object (paper Appendix B).
//
// Eight walkers start on a circle around a target and home in on it, each turning at most 9°
// a step while a steady wind pushes them sideways; they leave a trail, and leaves along it.
// What it shows:
//   - Frame2, Frame2d and Frame3 are one type (a 2D frame is a 3D frame used in the plane), and
//     new Frame2(other) copies a frame;
//   - setPosition, setHeading (turns the frame to face a direction), rotateDeg(angle) (about the
//     frame's own origin) and rotateDeg(angle, point) (about a point of the parent, here the
//     target: this is how the walkers are spaced around it);
//   - advance(d) (a step along the heading), rotateTowards(point, maxAngle) (the homing) and
//     addToHeading(x, y) (the wind, added to the heading vector);
//   - applyToPoint (frame coordinates → scene coordinates: the walkers' arrowheads) and
//     toLocalCoords (scene → frame: is the target ahead? the trail turns red when it is);
//   - frame * frame (a leaf placed relative to the walker) and setSize (leaves grow smaller).
// The walkers keep their frame in `pose`, not `frame`, so the engine applies nothing and the
// renders draw in scene coordinates.
//
// Run: deco run scriptals/api/frame.js --steps 60 -o frame.png

// The target: a Frame3, drawn as a square turned by 45°.
var target = new Frame3()
target.setPosition(0.5, -0.5)

function Target() {
  this.frame = new Frame3(target)
  this.frame.rotateDeg(-45)
}
Target.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.6, 0.1, 0.1)
  api.Color(kFillColor, 0.9, 0.3, 0.2)
  api.Polygon([new Vector2(-0.3, -0.3), new Vector2(0.3, -0.3), new Vector2(0.3, 0.3), new Vector2(-0.3, 0.3)])
}

// A leaf's frame relative to the walker's: turned 50° to the left, or to the right (positive
// angles turn clockwise, from the heading towards the right axis).
var leftLeaf = new Frame2d()
leftLeaf.rotateDeg(-50)
var rightLeaf = new Frame2d()
rightLeaf.rotateDeg(50)

// Trail: one segment, red when the walker had the target ahead.
function Trail(from, to, locked) { this.from = from; this.to = to; this.locked = locked }
Trail.prototype.render = function (api) {
  if (this.locked) api.Color(kStrokeColor, 0.85, 0.2, 0.15)
  else api.Color(kStrokeColor, 0.45, 0.45, 0.5)
  api.lineWidth(2)
  api.Line(this.from, this.to)
}

// Leaf: a diamond in its own frame (the engine applies `frame`).
function Leaf(frame) { this.frame = frame }
Leaf.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.15, 0.4, 0.15)
  api.Color(kFillColor, 0.4, 0.75, 0.3)
  api.lineWidth(1)
  api.Polygon([new Vector2(0, 0), new Vector2(0.22, 0.45), new Vector2(0, 1), new Vector2(-0.22, 0.45)])
}

// Walker: the moving tip.
function Walker(pose) { this.pose = pose; this.age = 0 }
Walker.prototype.produce = function (engine) {
  var from = this.pose.position()
  // Where is the target, seen from the walker? (x: to its right, y: ahead)
  var seen = this.pose.toLocalCoords(target.position())
  if (seen.length() < 0.6) return kDontCallAgain      // arrived
  var locked = seen.y > 0 && Math.abs(seen.x) < 0.2 * seen.y

  this.pose.rotateTowards(target.position(), 9)
  this.pose.addToHeading(0.08, 0)                     // the wind blows to the right
  this.pose.advance(0.35)
  engine.addModule(new Trail(from, this.pose.position(), locked))

  if (++this.age % 4 == 0) {
    // frame * frame: the right-hand frame is relative to the left-hand one.
    var leaf = this.pose * (this.age % 8 == 0 ? leftLeaf : rightLeaf)
    leaf.setSize(Math.max(0.3, 0.9 - 0.02 * this.age))   // later leaves are smaller
    engine.addModule(new Leaf(leaf))
  }
  return kCallAgain
}
Walker.prototype.render = function (api) {
  // An arrowhead, its corners mapped from the walker's frame into the scene.
  var p = this.pose
  api.Color(kStrokeColor, 0.1, 0.1, 0.3)
  api.Color(kFillColor, 0.25, 0.3, 0.7)
  api.lineWidth(1)
  api.Polygon([p.applyToPoint(0, 0.35), p.applyToPoint(0.2, -0.15), p.applyToPoint(-0.2, -0.15)])
}

Engine.addModule(new Target())
for (var i = 0; i < 8; i++) {
  var start = new Frame2()
  start.setPosition(target.position() + new Vector2(0, 6))   // 6 above the target ...
  start.setHeading(1, 0)                                     // ... facing right
  start.rotateDeg(-i * 45, target.position())                // then turned about the target, counter-clockwise
  Engine.addModule(new Walker(start))
}
Engine.setSceneBBox(-7, 8, -8, 7)
