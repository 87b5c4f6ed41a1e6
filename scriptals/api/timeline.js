// timeline.js — animation frames (README, `--frames`; src/host/model_runner.h): each
// RenderAPI.command(kCommandNextFrame) ends the current timeline frame and starts the next, a
// copy of it, or an empty one with kEmptyFrame — the way the shipped fire, smoke and particle
// tools make their Flash timeline animations. `deco run --frames` writes one image per timeline
// frame, the studio shows them under its frame slider.
//
// A fire burns at the bottom of the stage, and one more where each click went down (the Brush's
// mousepos). For kBurn steps a fire sends up Flames; a flame rises, flickers sideways, shrinks
// and turns from yellow through red to grey smoke. Every step each flame adds a Puff that draws
// one disc and removes itself in the same render (the document keeps the disc: a scriptal with
// an initial object runs with kIncrementalRender on).
//
// StartEach ends the frame once something was drawn (the guard of the shipped tools: only a
// renderer named "Flash" keeps frames). With Timeline.bEmptyFrames true (the default) each frame starts empty,
// so a frame shows the flames of one step: a moving fire. With bEmptyFrames false each frame starts
// as a copy of the last, and the frames show the flames' paths growing.
//
// Headless: deco run scriptals/api/timeline.js --frames frames/fire%02d.png -o fire.png
//           deco run scriptals/api/timeline.js --events scriptals/api/events/timeline.json --frames frames/f%02d.svg
//           (add --set bEmptyFrames=0 for the trails)

var kBurn = 14, kFlamesPerStep = 6, kLife = 16
var Timeline = { bEmptyFrames: true }  // the menu's variable (--set bEmptyFrames=0)

Engine.setSceneBBox(0, 16, 0, 12)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
Engine.makeMenu("Timeline", ["Timeline", ["bEmptyFrames", Timeline.bEmptyFrames, "Empty frames (kEmptyFrame)"]])

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function mix(a, b, t) { return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t] }
var kYellow = [1, 0.85, 0.3], kRed = [0.9, 0.2, 0.08], kSmoke = [0.55, 0.55, 0.58]

function Fire(at) {
  this.at = at
  this.burnt = 0
}
Fire.prototype.produce = function (engine) {
  if (this.burnt++ === kBurn) {
    engine.removeModule(this)
    return kDontCallAgain
  }
  for (var i = 0; i < kFlamesPerStep; i++) engine.addModule(new Flame(this.at))
  return kCallAgain
}

function Flame(at) {
  this.p = new Vector3(at.x + between(-1, 1), at.y, 0)
  this.rise = between(0.35, 0.5)
  this.sway = between(0, 6.28)
  this.x0 = at.x  // flames lean in towards the middle as they rise
  this.age = 0
}
Flame.prototype.produce = function (engine) {
  if (this.age++ === kLife) {
    engine.removeModule(this)
    return kDontCallAgain
  }
  var t = this.age / kLife
  this.p = new Vector3(this.p.x + 0.15 * Math.sin(this.sway + this.age * 0.9) - 0.08 * (this.p.x - this.x0), this.p.y + this.rise, 0)
  var color = t < 0.5 ? mix(kYellow, kRed, 2 * t) : mix(kRed, kSmoke, 2 * t - 1)
  engine.addModule(new Puff(this.p, 0.7 * (1 - 0.7 * t), color, 0.9 - 0.6 * t))
  return kCallAgain
}

var drawn = false
function Puff(p, r, color, alpha) {
  this.p = p
  this.r = r
  this.color = color
  this.alpha = alpha
}
Puff.prototype.render = function (api) {
  var c = this.color
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, c[0], c[1], c[2], this.alpha)
  api.Circle(this.p, this.r)
  drawn = true
  Engine.removeModule(this)
  return kDontCallAgain
}

var timeline = RenderAPI.getParameter(kRenderAPIname) == "Flash"
function StartEach() {
  if (timeline && drawn) {
    if (Timeline.bEmptyFrames) RenderAPI.command(kCommandNextFrame, kEmptyFrame)
    else RenderAPI.command(kCommandNextFrame)
  }
  drawn = false
}

Engine.addModule(new Fire(new Vector3(8, 1, 0)))
Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Fire(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos))
  }
})
