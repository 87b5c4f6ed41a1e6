// fire.js — Fire animation: a click sets a fire burning, frame by frame, on the timeline (our
// own design, after Flash's Fire Animation).
//
// Each click (or pointer-down) places a fire at the pointer: the first exposed symbol's callback
// reads the click from the Brush (EnvironmentBrush.query(kBrushGetMouseInfo)), as the shipped
// fire does, and the initial object's produce lights a Fire there. A Fire draws one timeline
// frame a step (lib/frames.js; the frame before ends with kCommandNextFrame,
// kEmptyFrame) for "Fire duration" frames, then goes out:
// - tongues of flame side by side, tallest in the middle, each a teardrop bent along a curve
//   whose tip sways and whose height flickers (sums of sines of its own random phases, so the
//   fire never repeats and every tongue moves on its own), drawn in layers — a faint glow, the
//   flame colour, a blend of flame and core colour, the core colour — so the fire is hotter
//   inside;
// - licks: pieces that break off the tongue tips, rise and shrink;
// - sparks ("Fire sparks" of them in the air at once): the Spark symbol, flying up from the
//   fire, drifting, turning from the core colour to the flame colour and fading.
// "End animation" burns the fire down over its last third: tongues shrink, sparks stop, the
// last frame shows the embers. Without it the fire burns at full height to its last frame.
// Several clicks light several fires: a fire lit while another burns shares its frames.
//
// Menu: fire size, fire speed, fire duration (frames), end animation, flame colour, flame core
// colour, fire sparks. Symbol: "Spark" (svg/fire-spark.svg; Symbols → Replace… draws your own
// shape, in the fire's colours).
//
// Interactive: deco studio, pick tools/fire.js and click on the canvas; the timeline bar plays
// the frames.
// Headless: deco run scriptals/tools/fire.js --events scriptals/tools/events/fire.json -o fire.svg
//           (--frames frames/fire%03d.png for every frame, -o fire.gif for the animation;
//           --set iDuration=48 --set iEndAnimation=1 … change it)

Engine.evalFile("lib/frames.js")
Engine.evalFile("lib/tool-symbol.js")

function FireTool() {}
Engine.makeMenu("FireTool", ["Fire Animation",
  ["fSize", 4, "Fire size:", [0.5, 12], 1, "units"],
  ["iSpeed", 100, "Fire speed:", [10, 300], 0, "%"],
  ["iDuration", 30, "Fire duration:", [1, 600], 0, "frames"],
  ["iEndAnimation", 0, "End animation", [0, 1]],
  ["vFlameColor", new Vector3(1, 0.38, 0.06), "Flame color:", [0, 1]],
  ["vCoreColor", new Vector3(1, 0.88, 0.3), "Flame core color:", [0, 1]],
  ["iSparks", 14, "Fire sparks:", [0, 60], 0, ""]])

Engine.setSceneBBox(0, 20, 0, 15)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

var spark = new ToolSymbol("Spark", "fire-spark.svg", { clicks: true })

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function mix(a, b, t) { return a + (b - a) * t }
// A flicker: the sum of two sines of random phase and frequency, in about [-1, 1].
function Flicker() {
  this.f1 = between(0.5, 0.9); this.p1 = between(0, 6.283)
  this.f2 = between(1.3, 2.1); this.p2 = between(0, 6.283)
}
Flicker.prototype.at = function (t) { return 0.6 * Math.sin(this.f1 * t + this.p1) + 0.4 * Math.sin(this.f2 * t + this.p2) }

// --- the fire ---

function Fire(at) {
  this.at = at
  this.size = FireTool.fSize
  this.speed = FireTool.iSpeed / 100
  this.duration = FireTool.iDuration
  this.ending = FireTool.iEndAnimation === 1
  this.flame = FireTool.vFlameColor
  this.core = FireTool.vCoreColor
  this.sparkCount = FireTool.iSparks
  this.age = 0  // frames drawn
  this.tongues = []
  var n = 6
  for (var i = 0; i < n; i++) {
    var u = (i + between(-0.25, 0.25)) / (n - 1) - 0.5  // across the base, -0.5 … 0.5
    this.tongues.push({ u: u, height: between(0.75, 1) * (1 - 1.3 * u * u), height2: new Flicker(), sway: new Flicker() })
  }
  this.licks = []
  this.sparks = []
}

// How strongly the fire burns in frame `age` (1 … duration): it flares up over its first
// frames and, with "End animation", dies down over its last third to embers.
Fire.prototype.strength = function () {
  var s = Math.min(1, 0.55 + 0.15 * this.age)
  if (this.ending) {
    var fall = Math.max(3, Math.round(this.duration / 3))
    var left = this.duration - this.age  // frames after this one
    if (left < fall) s *= Math.max(0.08, left / fall)
  }
  return s
}

Fire.prototype.produce = function (engine) {
  if (this.age === this.duration) {
    engine.removeModule(this)  // its last frame stays the timeline's last
    return kDontCallAgain
  }
  this.age++
  Frames.draws()
  var t = this.age * this.speed * 0.9, s = this.strength()
  // Licks break off the tallest tongues, now and then.
  this.licks = this.licks.filter(function (l) { return ++l.age < l.life })
  if (Math.random() < 0.5 * s) {
    var tongue = this.tongues[Math.floor(between(1.5, this.tongues.length - 1.5))]
    var tip = this.tip(tongue, t, s)
    this.licks.push({ p: tip, rise: this.size * between(0.07, 0.12) * this.speed, size: this.size * between(0.05, 0.08),
                      lean: between(-0.25, 0.25), age: 0, life: Math.floor(between(3, 6)) })
  }
  this.licks.forEach(function (l) { l.p = l.p + new Vector3(0, l.rise, 0) })
  // Sparks fly up and drift; new ones keep the count while the fire burns strongly.
  var size = this.size
  this.sparks = this.sparks.filter(function (k) { return ++k.age < k.life })
  var wanted = s > 0.5 ? this.sparkCount : 0
  for (var i = this.sparks.length; i < wanted && i < this.sparks.length + 4; i++) this.sparks.push(this.newSpark())
  this.sparks.forEach(function (k) {
    k.v = new Vector3(k.v.x + 0.25 * size * 0.03 * k.drift.at(k.age), k.v.y * 0.96, 0)
    k.p = k.p + k.v * 0.9
    k.turn += k.spin
  })
  engine.setModuleParameter(this, kCall, kRender, 1)
  return kCallAgain
}

Fire.prototype.newSpark = function () {
  var speed = this.speed
  return { p: new Vector3(this.at.x + this.size * between(-0.3, 0.3), this.at.y + this.size * between(0.15, 0.6), 0),
           v: new Vector3(this.size * between(-0.04, 0.04) * speed, this.size * between(0.09, 0.17) * speed, 0),
           drift: new Flicker(), size: this.size * between(0.06, 0.12), turn: between(0, 90), spin: between(-25, 25),
           age: 0, life: Math.floor(between(6, 16)) }
}

// A tongue's tip in this frame.
Fire.prototype.tip = function (tongue, t, s) {
  var h = this.size * s * tongue.height * (0.82 + 0.18 * tongue.height2.at(t))
  var x = this.at.x + this.size * 0.4 * tongue.u * 0.55 + h * 0.16 * tongue.sway.at(t * 1.1)
  return new Vector3(x, this.at.y + h, 0)
}

// A teardrop bent along the curve from `base` through `bend` to `tip`, `halfWidth` at its widest:
// round at the bottom, drawn out to a point at the top, its edges rippling with `phase`.
function teardrop(base, bend, tip, halfWidth, phase) {
  var left = [], right = [], n = 12
  for (var i = 0; i <= n; i++) {
    var q = i / n
    var c = base * ((1 - q) * (1 - q)) + bend * (2 * q * (1 - q)) + tip * (q * q)
    var d = (bend - base) * (2 * (1 - q)) + (tip - bend) * (2 * q)
    var len = d.length()
    var normal = len > 0 ? new Vector3(-d.y / len, d.x / len, 0) : new Vector3(1, 0, 0)
    var w = q < 0.3 ? Math.sqrt(1 - Math.pow((0.3 - q) / 0.3, 2)) : Math.pow((1 - q) / 0.7, 1.1)
    w *= halfWidth * (1 + 0.1 * Math.sin(q * 9 + phase))
    left.push(c + normal * w)
    right.unshift(c - normal * w)
  }
  return left.concat(right.slice(1))
}

// A tongue in this frame, scaled by (across, along) from its base.
Fire.prototype.outline = function (tongue, t, s, across, along) {
  var base = new Vector3(this.at.x + this.size * 0.4 * tongue.u, this.at.y - this.size * 0.03, 0)
  var tip = base + (this.tip(tongue, t, s) - base) * along
  var bend = new Vector3(base.x + (tip.x - base.x) * 0.15 + this.size * 0.05 * tongue.sway.at(t * 1.7 + 1), (base.y + tip.y) / 2, 0)
  return teardrop(base, bend, tip, this.size * 0.17 * across * Math.sqrt(s), t * 3 + tongue.u * 7)
}

Fire.prototype.render = function (api) {
  var t = this.age * this.speed * 0.9, s = this.strength(), fire = this
  var flame = this.flame, core = this.core
  api.Color(kStrokeColor, 0, 0, 0, 0)
  // The embers: a glowing bed under the tongues.
  api.Color(kFillColor, flame.x * 0.7, flame.y * 0.45, flame.z * 0.45, 0.9)
  var bed = [], n = 16, rx = this.size * 0.36, ry = this.size * 0.06
  for (var i = 0; i < n; i++) {
    var a = Math.PI * 2 * i / n
    bed.push(new Vector3(this.at.x + rx * Math.cos(a), this.at.y + ry * Math.sin(a), 0))
  }
  api.Polygon(bed)
  // The tongues in layers, [across, along, colour, alpha]: a faint glow, the flame, a blend of
  // flame and core, the core.
  var layers = [[1.6, 1.1, flame, 0.12], [1, 1, flame, 0.85], [0.7, 0.8, mix(flame, core, 0.5), 0.9], [0.42, 0.55, core, 0.95]]
  layers.forEach(function (layer) {
    var c = layer[2]
    api.Color(kFillColor, c.x, c.y, c.z, layer[3])
    fire.tongues.forEach(function (tongue) { api.Polygon(fire.outline(tongue, t, s, layer[0], layer[1])) })
  })
  this.licks.forEach(function (l) {
    var shrink = 1 - l.age / l.life, h = l.size * 2.6 * shrink
    var tip = l.p + new Vector3(l.lean * h, h, 0), bend = l.p + new Vector3(-0.3 * l.lean * h, 0.5 * h, 0)
    api.Color(kFillColor, flame.x, flame.y, flame.z, 0.85 * shrink)
    api.Polygon(teardrop(l.p, bend, tip, l.size * shrink, l.age))
    api.Color(kFillColor, core.x, core.y, core.z, 0.9 * shrink)
    api.Polygon(teardrop(l.p + new Vector3(0, 0.15 * h, 0), bend, l.p + (tip - l.p) * 0.6, 0.5 * l.size * shrink, l.age))
  })
  this.sparks.forEach(function (k) {
    var a = k.age / k.life
    spark.draw(api, k.p, k.turn, k.size * (1 - 0.4 * a), mix(core, flame, a), 1 - 0.7 * a)
  })
}

function StartEach() { Frames.startEach() }

// Each click: a fire where it went down.
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Fire(spark.clickedAt)) } })
