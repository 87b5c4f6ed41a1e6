// lightning-brush.js — Lightning Brush: a drag strikes a jagged, branching bolt with a glow.
//
// Flash's Lightning Brush (the paper's Figure 15, "with added glow"); our own code.
// - The drag sets the main bolt's course: its Bolt zig-zags after the pointer, each piece
//   (kStep × scale long) aimed at the pointer and turned by up to kZig degrees, so it never
//   strays far from the stroke. Now and then (more often with more complexity) a Fork leaves the
//   bolt to one side; a fork grows one piece a step — also after the drag, until it is spent —
//   zig-zagging about its own heading, thinning towards its end and forking again, up to a
//   depth the complexity sets: a fractal of ever smaller bolts.
// - A bolt is drawn as its glow under its beam: kGlowLayers widening, faint bands of the
//   colour (the glow), then the beam in the colour, then a white-hot core. Bands are filled
//   (lib/ribbon.js), in scene units. Bolt and forks draw themselves again as they grow.
// - Menu (owner "LightningBrush"): colour, scale (the pieces' length and the forks' reach),
//   animation (on: each step that grows the strike ends a timeline frame — Flash's Lightning
//   animation; only when the renderer is "Flash", i.e. deco run --frames/-o anim.gif and the
//   studio's timeline), beam width, complexity (0…100: forks and their depth), glow (0…100:
//   its width and strength; 0: none).
// - No replaceable symbols: a bolt is its line, drawn in the menu's colour; there is no drawn
//   element that a symbol could stand for.
// Random choices come from the engine's generator: the same strokes and seed give the same bolts.
//
// Interactive: deco studio, open tools/lightning-brush.js and drag (downwards, as lightning).
// Headless: deco run scriptals/tools/lightning-brush.js --events scriptals/tools/events/lightning-brush.json --background '#101426' -o bolt.png
//           deco run … --set iAnimation=1 -o strike.gif       (the strike growing, frame by frame)

Engine.evalFile("lib/ribbon.js")

var kStep = 9, kCatchUp = 10, kZig = 38  // the main bolt's pieces (scene units at scale 1), per step, turn
var kGlowLayers = 6

Engine.setSceneBBox(0, 550, 0, 400)  // Flash's default stage
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

var LightningBrush = {}
Engine.makeMenu("LightningBrush", ["Lightning Brush",
  ["vColor", new Vector3(0.55, 0.62, 1), "Lightning colour:", [0, 1]],
  ["fScale", 1, "Lightning scale:", [0.25, 4], 2, "×"],
  ["iAnimation", 0, "Animation", [0, 1]],
  ["fBeamWidth", 3, "Beam width:", [0.5, 20], 1, "px"],
  ["iComplexity", 50, "Complexity:", [0, 100], "%"],
  ["iGlow", 60, "Glow:", [0, 100], "%"]])

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// A strike's settings, fixed when its stroke starts.
function Strike() {
  var c = LightningBrush.vColor
  this.color = [c.x, c.y, c.z]
  this.scale = LightningBrush.fScale
  this.beam = LightningBrush.fBeamWidth / 2
  this.complexity = LightningBrush.iComplexity / 100
  this.glow = LightningBrush.iGlow / 100
}

// The glow, the beam and the core along `points`, with half-widths `widths`.
function drawBolt(api, strike, points, widths) {
  var c = strike.color
  api.Color(kStrokeColor, 0, 0, 0, 0)
  for (var k = kGlowLayers; k >= 1 && strike.glow > 0; k--) {
    api.Color(kFillColor, c[0], c[1], c[2], 0.035 + 0.07 * strike.glow)
    ribbon(api, points, widths.map(function (w) { return w * (1 + 1.6 * k * strike.glow) + k * strike.glow * strike.scale }))
  }
  api.Color(kFillColor, c[0], c[1], c[2])
  ribbon(api, points, widths)
  api.Color(kFillColor, 1, 1, 1, 0.9)
  ribbon(api, points, widths.map(function (w) { return w * 0.45 }))
}

var grew = false  // a piece was added in this step (a new animation frame is due)

// --- the main bolt: the stroke ---

function Bolt(start, strike) {
  this.strike = strike
  this.points = [[start.x, start.y]]
  this.forks = 0
}

Bolt.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo), strike = this.strike
  var step = kStep * strike.scale
  for (var i = 0; i < kCatchUp; i++) {
    var end = this.points[this.points.length - 1]
    var dx = info.mousepos.x - end[0], dy = info.mousepos.y - end[1], d = Math.sqrt(dx * dx + dy * dy)
    if (d < step) break
    var dir = turn([dx / d, dy / d], between(-kZig, kZig))
    var p = [end[0] + dir[0] * step, end[1] + dir[1] * step]
    this.points.push(p)
    grew = true
    engine.setModuleParameter(this, kCall, kRender, 1)
    if (this.points.length > 2 && Math.random() < 0.05 + 0.25 * strike.complexity) {
      var side = this.forks++ % 2 ? 1 : -1
      var reach = strike.scale * between(60, 140) * (0.5 + strike.complexity)
      engine.addModule(new Fork(p, turn([dx / d, dy / d], side * between(18, 50)), reach, strike.beam * 0.6, 1, strike))
    }
  }
  var last = this.points[this.points.length - 1]
  if (info.buttondown || Math.hypot(info.mousepos.x - last[0], info.mousepos.y - last[1]) >= step) return kCallAgain
  return kDontCallAgain
}

Bolt.prototype.render = function (api) {
  if (this.points.length < 2) return kDontCallAgain
  var beam = this.strike.beam
  drawBolt(api, this.strike, this.points, this.points.map(function () { return beam }))
  return kDontCallAgain
}

// --- forks: one piece a step, thinning, forking again ---

function Fork(start, heading, reach, width, depth, strike) {
  this.strike = strike
  this.points = [start]
  this.heading = heading
  this.pieces = Math.max(2, Math.round(reach / (kStep * 0.8 * strike.scale)))
  this.width = width
  this.depth = depth
}

Fork.prototype.produce = function (engine) {
  var strike = this.strike, step = kStep * 0.8 * strike.scale, end = this.points[this.points.length - 1]
  var dir = turn(this.heading, between(-kZig, kZig))
  var p = [end[0] + dir[0] * step, end[1] + dir[1] * step]
  this.points.push(p)
  grew = true
  engine.setModuleParameter(this, kCall, kRender, 1)
  var left = this.pieces - (this.points.length - 1)
  if (left > 2 && this.depth < 1 + Math.round(3 * strike.complexity) && Math.random() < 0.04 + 0.18 * strike.complexity) {
    var side = Math.random() < 0.5 ? 1 : -1
    engine.addModule(new Fork(p, turn(this.heading, side * between(20, 45)), left * step * between(0.5, 0.9),
                              this.widthAt(this.points.length - 1) * 0.7, this.depth + 1, strike))
  }
  return left > 0 ? kCallAgain : kDontCallAgain
}

Fork.prototype.widthAt = function (k) { return this.width * (1 - 0.75 * k / this.pieces) }

Fork.prototype.render = function (api) {
  var widths = []
  for (var k = 0; k < this.points.length; k++) widths.push(this.widthAt(k))
  drawBolt(api, this.strike, this.points, widths)
  return kDontCallAgain
}

// --- the animation: a timeline frame for each step that grew the strike ---

var timeline = RenderAPI.getParameter(kRenderAPIname) == "Flash"
function StartEach() {
  if (timeline && LightningBrush.iAnimation && grew) RenderAPI.command(kCommandNextFrame)
  grew = false
}

// Each stroke: a bolt from the pointer, with the menu's settings of the moment.
Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Bolt(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos, new Strike()))
  }
})
