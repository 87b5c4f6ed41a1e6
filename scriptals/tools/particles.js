// particles.js — Particle system: a click sets an emitter going that sprays particles, frame by
// frame, on the timeline (our own design, after Flash's Particle System).
//
// Each click (or pointer-down) places an emitter at the pointer: the first particle symbol's
// callback reads the click from the Brush, and the initial object's produce starts an Emitter
// there. Every step is one timeline frame (lib/frames.js). For its first "Particle
// generation" frames the Emitter sends out "Rate per frame" particles, each a Particle module of
// one of the enabled symbols, by turns: it leaves at "Initial speed" (± 15 %) in a random direction
// between "Min initial direction" and "Max initial direction" (degrees, 0 up, clockwise), falls
// by "Gravity" (units per frame, each frame), turns by "Rotation rate" degrees a frame, and is
// gone after "Life span" frames. The animation lasts "Total length" frames, or until its last
// particle is gone if that comes first (so no frame is empty); then every particle goes.
//
// Menu: the Flash panel's fields (above); sizes and speeds in scene units (the stage is 20 × 15).
// Symbols: "Particle 1" (svg/particles-star.svg) and "Particle 2" (svg/particles-bubble.svg),
// each with its enable checkbox; Symbols → Replace… sprays your own drawings.
//
// Interactive: deco studio, pick tools/particles.js and click on the canvas; the timeline bar
// plays the frames.
// Headless: deco run scriptals/tools/particles.js --events scriptals/tools/events/particles.json -o particles.svg
//           (--frames frames/p%03d.png for every frame, -o particles.gif for the animation;
//           --set fGravity=0.02 --set iMinDirection=-30 --set iMaxDirection=30 … a fountain)

Engine.evalFile("lib/frames.js")
Engine.evalFile("lib/tool-symbol.js")

function ParticleSystem() {}
Engine.makeMenu("ParticleSystem", ["Particle System",
  ["iTotalLength", 60, "Total length:", [1, 600], 0, "frames"],
  ["iGeneration", 30, "Particle generation:", [1, 600], 0, "frames"],
  ["iRate", 6, "Rate per frame:", [1, 100], 0, ""],
  ["iLifeSpan", 30, "Life span:", [1, 600], 0, "frames"],
  ["fSpeed", 0.25, "Initial speed:", [0, 3], 2, "units/frame"],
  ["iSize", 100, "Initial size:", [10, 500], 0, "%"],
  ["iMinDirection", 0, "Min initial direction:", [-360, 360], 0, "°"],
  ["iMaxDirection", 360, "Max initial direction:", [-360, 360], 0, "°"],
  ["fGravity", 0, "Gravity:", [-0.2, 0.2], 3, "units/frame²"],
  ["iRotation", 0, "Rotation rate:", [-180, 180], 0, "°/frame"]])

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

var kParticleSize = 0.36  // scene units at 100 %

var symbols = [new ToolSymbol("Particle 1", "particles-star.svg", { optional: true, clicks: true }),
               new ToolSymbol("Particle 2", "particles-bubble.svg", { optional: true })]

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

function Emitter(at) {
  var p = ParticleSystem
  this.at = at
  this.symbols = symbols.filter(function (s) { return s.enabled })
  this.generation = p.iGeneration
  // The last frame: the total length, or the last particle's last frame if that is sooner.
  this.length = Math.min(p.iTotalLength, Math.min(p.iGeneration, p.iTotalLength) + p.iLifeSpan - 1)
  this.settings = { rate: p.iRate, life: p.iLifeSpan, speed: p.fSpeed, size: kParticleSize * p.iSize / 100,
                    min: Math.min(p.iMinDirection, p.iMaxDirection), max: Math.max(p.iMinDirection, p.iMaxDirection),
                    gravity: p.fGravity, rotation: p.iRotation }
  this.age = 0  // frames drawn
  this.sent = 0
}

Emitter.prototype.produce = function (engine) {
  if (this.age === this.length || this.symbols.length === 0) {
    engine.removeModule(this)  // its particles go with it; the last frame stays the timeline's last
    return kDontCallAgain
  }
  this.age++
  Frames.draws()
  if (this.age <= this.generation)
    for (var i = 0; i < this.settings.rate; i++, this.sent++)
      engine.addModule(new Particle(this, this.symbols[this.sent % this.symbols.length]))
  return kCallAgain
}

function Particle(emitter, symbol) {
  var s = emitter.settings, a = between(s.min, s.max) * Math.PI / 180
  this.emitter = emitter
  this.symbol = symbol
  this.p = emitter.at
  this.v = new Vector3(Math.sin(a), Math.cos(a), 0) * (s.speed * between(0.85, 1.15))
  this.turn = 0
  this.age = 1  // the frame it is drawn in, from 1
}

Particle.prototype.produce = function (engine) {
  var s = this.emitter.settings
  if (this.emitter.age > this.emitter.length || ++this.age > s.life) {
    engine.removeModule(this)
    return kDontCallAgain
  }
  this.v = this.v - new Vector3(0, s.gravity, 0)
  this.p = this.p + this.v
  this.turn += s.rotation
  engine.setModuleParameter(this, kCall, kRender, 1)
  return kCallAgain
}

Particle.prototype.render = function (api) {
  this.symbol.draw(api, this.p, this.turn, this.emitter.settings.size)
}

function StartEach() { Frames.startEach() }

// Each click: an emitter where it went down.
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Emitter(symbols[0].clickedAt)) } })
