// lib/streamers.js — the Streamer model of paper Section 9.4 (Figures 19 and 20), shared by
// ../streamers.js (a rotational symmetry) and ../streamers-tiling.js (a wallpaper group), which
// include it with Engine.evalFile("lib/streamers.js"). Not a scriptal of its own: it adds no
// modules until a stroke starts.
//
// A pointer-down starts a few Chasers at the Brush's mousepos (x, y and z: an events file's
// "z" lifts the pointer off the z = 0 plane). Each step, while the button is down, every chaser
// moves on at a constant speed and turns its heading towards the cursor by at most a fixed
// angle, so a slow cursor is circled (the streamers wind) and a fast one is followed (they
// straighten out). Each move adds a StreamerSegment, one generalized cylinder
// (RenderAPI.genCylinder) from the chaser's last frame to its new one, a member of the stroke's
// Symmetry, which repeats it. When the button goes up every chaser ends in a rounded tip.
//
// Segments render once (a scriptal with an initial object runs with kIncrementalRender on: the
// host keeps what a module drew, and undo takes a stroke's segments away again): each step adds
// only the new pieces of tube, as the paper's 3D prototype drew them into the front buffer.
//
// The including scriptal calls streamersMenu(panel) with its own menu items, sets the scene
// window and calls startStreamers(newSymmetry) where newSymmetry() makes the Symmetry of a stroke
// (already added to the engine).

// The menu's variables (Engine.makeMenu "Streamer"): --set fSpeed=0.2 and so on.
function Streamer() {}
Streamer.iChasers = 3      // points that chase the cursor
Streamer.fSpeed = 0.12     // scene units a step
Streamer.iTurn = 14        // the most a chaser turns in a step, degrees
Streamer.fRadius = 0.07    // the tube's radius
Streamer.iSides = 12       // segments around the tube

// Glossy plastics, one per chaser, in turn.
var streamerColours = [[0.9, 0.25, 0.2], [0.95, 0.7, 0.15], [0.2, 0.55, 0.9], [0.35, 0.75, 0.35], [0.7, 0.3, 0.8]]
var streamerMaterials = streamerColours.map(function (c) {
  var m = new Material()
  m.setAmbient([0.4 * c[0], 0.4 * c[1], 0.4 * c[2]])
  m.setDiffuse(c)
  m.setSpecular([0.9, 0.9, 0.9])
  m.setShininess(70)
  return m
})

// A key light from the upper left front, a cool fill from the right, and a rim from behind.
var streamerLights = (function () {
  var key = new Light(), fill = new Light(), rim = new Light()
  key.setDirection(-0.5, -0.8, -0.6)
  key.setAmbient([0.18, 0.18, 0.2])
  key.setDiffuse([1, 0.97, 0.92])
  key.setSpecular([1, 1, 1])
  fill.setDirection(0.8, -0.2, -0.4)
  fill.setDiffuse([0.3, 0.35, 0.45])
  rim.setDirection(0.2, -0.3, 1)
  rim.setDiffuse([0.35, 0.35, 0.35])
  rim.setSpecular([0.6, 0.6, 0.6])
  return [key, fill, rim]
})()

function StreamerLights() {}
StreamerLights.prototype.render = function (api) {
  for (var i = 0; i < streamerLights.length; i++) api.setLight(i, streamerLights[i])
  return kDontCallAgain
}

// The tube's contour (iSides segments) and the profiles of a straight piece, of the end's rounded
// tip (a quarter circle from the full radius to a point) and of the start (the tip reversed);
// made again when iSides changes.
var streamerRound, streamerStraight, streamerTip, streamerStart
function streamerCurves() {
  streamerRound = new Curve()
  streamerRound.addCircle(1)
  streamerRound.setNumSegments(Streamer.iSides)
  streamerStraight = new Curve()
  streamerStraight.addLine(new Vector2(1, 0), new Vector2(1, 1))
  streamerStraight.setNumSegments(1)
  streamerTip = new Curve()
  streamerTip.addBezier(new Vector2(1, 0), new Vector2(1, 0.55), new Vector2(0.55, 1), new Vector2(0, 1))
  streamerTip.setNumSegments(5)
  streamerStart = new Curve()
  streamerStart.addBezier(new Vector2(0, 0), new Vector2(0.55, 0), new Vector2(1, 0.45), new Vector2(1, 1))
  streamerStart.setNumSegments(5)
}

function streamersMenu(panel) {
  Engine.makeMenu(
    "Streamer", ["Streamers",
      ["iChasers", Streamer.iChasers, "Points chasing the cursor:", [1, 5]],
      ["fSpeed", Streamer.fSpeed, "Speed:", [0.02, 0.5], 2, "units a step"],
      ["iTurn", Streamer.iTurn, "Turning:", [1, 60], "° a step"],
      ["fRadius", Streamer.fRadius, "Radius:", [0.01, 0.3], 2, "units"],
      ["iSides", Streamer.iSides, "Sides:", [3, 32]]],
    panel[0], panel[1])
  streamerCurves()  // with the menu's iSides (--set iSides=6)
  Engine.addModule(new StreamerLights())
}
Streamer.variableUpdated = function (name) { if (name == "iSides") streamerCurves() }

// The heading turned towards `target` (a unit vector) by at most `degrees`.
function turnTowards(heading, target, degrees) {
  var cos = Math.max(-1, Math.min(1, heading.dot(target)))
  var angle = Math.acos(cos), limit = degrees * Math.PI / 180
  if (angle <= limit) return new Vector3(target)
  var across = target - heading * cos  // the part of the target perpendicular to the heading
  if (across.length() < 1e-9) across = heading.cross(new Vector3(0, 0, 1))
  if (across.length() < 1e-9) across = new Vector3(1, 0, 0)
  across.normalize()
  return heading * Math.cos(limit) + across * Math.sin(limit)
}

// One point chasing the cursor; `frame` is where its tube has reached, `index` picks the colour.
function Chaser(symmetry, frame, index) {
  this.symmetry = symmetry
  this.frame = frame
  this.material = streamerMaterials[index % streamerMaterials.length]
  this.started = false
}

// A GenCylPoint at the chaser's frame: the contour scaled to the radius, the heading's size the
// Bézier handle (a third of a step, so consecutive segments join smoothly).
Chaser.prototype.point = function (frame) {
  var f = new Frame3(frame)
  f.setSize(Streamer.fRadius, Streamer.fSpeed / 3, Streamer.fRadius)
  var p = new GenCylPoint(f)
  p.setContour(streamerRound)
  return p
}

Chaser.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var next = new Frame3(this.frame)
  if (!info.buttondown) {  // the end: a rounded tip as long as the radius
    next.advance(Streamer.fRadius)
    this.add(engine, next, streamerTip)
    return kDontCallAgain
  }
  var towards = info.mousepos - this.frame.position()
  if (towards.length() > 1e-9) {
    towards.normalize()
    next.setHeading(turnTowards(this.frame.heading(), towards, Streamer.iTurn))
  }
  next.advance(Streamer.fSpeed)
  this.add(engine, next, this.started ? streamerStraight : streamerStart)
  this.started = true
  return kCallAgain
}

Chaser.prototype.add = function (engine, next, profile) {
  var p1 = this.point(this.frame), p2 = this.point(next)
  p1.addProfile(profile)
  var segment = new StreamerSegment(p1, p2, this.material)
  engine.addModule(segment)
  this.symmetry.addModule(segment)
  this.frame = next
}

function StreamerSegment(p1, p2, material) {
  this.p1 = p1
  this.p2 = p2
  this.material = material
}
StreamerSegment.prototype.render = function (api) {
  api.setMaterial(kFront, this.material)
  api.genCylinder(this.p1, this.p2)
  return kDontCallAgain
}

// Heading `k` of `n`, evenly round a cone about +y tilted towards the viewer (+z), so the
// chasers leave the pointer in different directions, some of them out of the plane.
function chaserHeading(k, n) {
  var a = 2 * Math.PI * k / n
  return new Vector3(0.8 * Math.sin(a), 0.8 * Math.cos(a), 0.6 * Math.cos(2 * a))
}

// The initial object: each pointer-down starts the chasers of a new stroke, members of
// newSymmetry() (a Symmetry already in the engine).
function startStreamers(newSymmetry) {
  Engine.setInitialObject({
    produce: function (engine) {
      var at = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos
      var symmetry = newSymmetry()
      for (var k = 0; k < Streamer.iChasers; k++) {
        var frame = new Frame3()
        frame.setPosition(at)
        frame.setHeading(chaserHeading(k, Streamer.iChasers))
        engine.addModule(new Chaser(symmetry, frame, k))
      }
    }
  })
}
