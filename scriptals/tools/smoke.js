// smoke.js — Smoke animation: a click sends up smoke, frame by frame, on the timeline (our own
// design, after Flash's Smoke Animation).
//
// Each click (or pointer-down) places a smoke source at the pointer: the Puff symbol's
// callback reads the click from the Brush, as the shipped smoke does, and the initial object's
// produce starts a Smoke there. A Smoke draws one timeline frame a step (lib/frames.js:
// Frames) for "Smoke duration" frames: every step it lets out a puff, and every puff rises,
// drifts sideways with a slow sway of its own, grows, turns and fades — its colour goes from
// the smoke colour to the background colour (the colour behind the smoke, Flash's way of
// fading into the stage) while it grows transparent. With "End animation" the source stops
// early enough for the last puffs to clear at the last frame; without it the smoke rises to
// the end.
//
// Menu: smoke size, smoke speed, smoke duration (frames), end animation, smoke colour,
// background colour. Symbol: "Puff" (svg/smoke-puff.svg; Symbols → Replace… draws your own
// shape, in the smoke's colours).
//
// Interactive: deco studio, pick tools/smoke.js and click on the canvas; the timeline bar plays
// the frames.
// Headless: deco run scriptals/tools/smoke.js --events scriptals/tools/events/smoke.json -o smoke.svg
//           (--frames frames/smoke%03d.png for every frame, -o smoke.gif for the animation;
//           --set iDuration=60 --set fSize=3 … change it)

Engine.evalFile("lib/frames.js")
Engine.evalFile("lib/tool-symbol.js")

function SmokeTool() {}
Engine.makeMenu("SmokeTool", ["Smoke Animation",
  ["fSize", 1.5, "Smoke size:", [0.2, 6], 1, "units"],
  ["iSpeed", 100, "Smoke speed:", [10, 300], 0, "%"],
  ["iDuration", 40, "Smoke duration:", [1, 600], 0, "frames"],
  ["iEndAnimation", 0, "End animation", [0, 1]],
  ["vSmokeColor", new Vector3(0.32, 0.32, 0.35), "Smoke color:", [0, 1]],
  ["vBackgroundColor", new Vector3(1, 1, 1), "Background color:", [0, 1]]])

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

var kLife = 26  // frames a puff lives at 100 % speed

var puff = new ToolSymbol("Puff", "smoke-puff.svg", { clicks: true })

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

function Smoke(at) {
  this.at = at
  this.size = SmokeTool.fSize
  this.speed = SmokeTool.iSpeed / 100
  this.duration = SmokeTool.iDuration
  this.life = Math.max(4, Math.round(kLife / Math.sqrt(this.speed)))
  // With "End animation" the last puff leaves early enough to clear at the last frame.
  this.lastPuff = SmokeTool.iEndAnimation === 1 ? Math.max(1, this.duration - this.life + 1) : this.duration
  this.smoke = SmokeTool.vSmokeColor
  this.background = SmokeTool.vBackgroundColor
  this.age = 0
  this.puffs = []
}

Smoke.prototype.produce = function (engine) {
  if (this.age === this.duration) {
    engine.removeModule(this)  // its last frame stays the timeline's last
    return kDontCallAgain
  }
  this.age++
  Frames.draws()
  var size = this.size, speed = this.speed, life = this.life
  this.puffs = this.puffs.filter(function (p) { return ++p.age < life })
  if (this.age <= this.lastPuff)
    this.puffs.push({ p: this.at + new Vector3(size * between(-0.15, 0.15), 0, 0), age: 0, grow: between(0.85, 1.2),
                      sway: between(0, 6.283), swing: between(0.6, 1.2), turn: between(0, 360), spin: between(-6, 6) })
  this.puffs.forEach(function (p) {
    var a = p.age / life
    p.p = p.p + new Vector3(size * 0.09 * p.swing * Math.sin(p.sway + 0.35 * p.age) + size * 0.03, size * 0.32 * speed * (1 - 0.5 * a), 0)
    p.turn += p.spin
  })
  engine.setModuleParameter(this, kCall, kRender, 1)
  return kCallAgain
}

// Oldest (highest) puffs first: the newer ones billow in front of them.
Smoke.prototype.render = function (api) {
  var smoke = this.smoke, background = this.background, size = this.size, life = this.life
  this.puffs.forEach(function (p) {
    var a = (p.age + 1) / (life + 1)
    puff.draw(api, p.p, p.turn, size * p.grow * (0.6 + 2.4 * a), smoke + (background - smoke) * (0.8 * a), 0.85 * (1 - a))
  })
}

function StartEach() { Frames.startEach() }

// Each click: smoke rising from where it went down.
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Smoke(puff.clickedAt)) } })
