// spray-brush.js — Spray Brush: dragging sprays copies of a symbol round the pointer, at most
// one in each cell of a density grid however often the stroke passes (after Flash's Spray
// Brush; our own code and art).
//
// - Each stroke (Engine.setInitialObject) starts a Spray that, every step while the button is
//   down, sprays kPerStep × the density symbols at random points of the brush — an ellipse of
//   the menu's width and height round the pointer, turned by the brush angle (with a pen, the
//   pressure sprays more). A Particle asks the PointGrid environment in environmentPointGrid:
//   collides(point, kPointGridAddWhenNoCollision) — true when a symbol holds its cell already,
//   and then it removes itself; otherwise the point is stored (API-NOTES "PointGrid"). The
//   grid's cells are the symbol's size divided by the square root of the density, so a stroke
//   painted over again fills the gaps and never piles up.
// - The symbol is replaceable (Engine.exposeGeometry "Symbol"; svg/spray-brush-dot.svg by
//   default, recoloured by the menu's colour), drawn scaled by the menu's width and height
//   (times a random factor with random scaling), turned along the stroke (rotate symbol) and/or
//   by a random angle (random rotation).
// Random choices come from the engine's generator: the same strokes give the same picture.
//
// Menu (Engine.makeMenu "SprayBrush"): colour, scale width and height, random scaling, rotate
// symbol, random rotation, brush width, height and angle, density. The scene is Flash's stage,
// 550 × 400 px, y down.
//
// Interactive: deco studio, open tools/spray-brush.js and drag.
// Headless:
//   deco run scriptals/tools/spray-brush.js --events scriptals/tools/events/spray-brush.json -o spray.svg

Engine.evalFile("lib/symbol.js")

Engine.addEnvironment("Brush")
Engine.addEnvironment("PointGrid")
Engine.setSceneBBox(0, 550, 0, 400)
Engine.setParameter(kSceneYDown, 1)
Engine.setParameter(kRunSimulation, 1)

var kStage = [550, 400], kSymbolSize = 10, kPerStep = 6

function SprayBrush() {}

Engine.makeMenu("SprayBrush", ["Spray Brush",
  ["vColor", new Vector3(0.23, 0.48, 0.84), "Colour:", [0, 1]],
  ["fScaleWidth", 100, "Scale width:", [10, 400], 0, "%"],
  ["fScaleHeight", 100, "Scale height:", [10, 400], 0, "%"],
  ["iRandomScaling", 1, "Random scaling", [0, 1]],
  ["iRotateSymbol", 0, "Rotate symbol", [0, 1]],
  ["iRandomRotation", 1, "Random rotation", [0, 1]],
  ["sdiv", "divider", " ", [0, 0]],
  ["fBrushWidth", 60, "Brush width:", [4, 400], 0, "px"],
  ["fBrushHeight", 60, "Brush height:", [4, 400], 0, "px"],
  ["fBrushAngle", 0, "Brush angle:", [-180, 180], 0, "°"],
  ["iDensity", 100, "Density:", [10, 400], "%"]])

var particle = new ToolSymbol("Symbol", "svg/spray-brush-dot.svg", SprayBrush.vColor, "centre")
particle.expose(function (s) { SprayBrush.vColor = s.colour })
SprayBrush.variableUpdated = function (name) {
  if (name == "vColor") particle.setColour(SprayBrush.vColor)
}

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// --- a stroke's spray ---

function Spray() {
  var density = SprayBrush.iDensity / 100
  this.perStep = Math.max(1, Math.round(kPerStep * density))
  this.width = SprayBrush.fBrushWidth
  this.height = SprayBrush.fBrushHeight
  this.angle = SprayBrush.fBrushAngle * Math.PI / 180
  // The density grid: cells a symbol's size over √density, over the stage.
  var cell = kSymbolSize * Math.max(SprayBrush.fScaleWidth, SprayBrush.fScaleHeight) / 100 / Math.sqrt(density)
  EnvironmentPointGrid.initialize(1, Math.ceil(kStage[0] / cell), Math.ceil(kStage[1] / cell))
}

Spray.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  if (!info.buttondown) return kDontCallAgain
  var count = this.perStep * (info.pressure ? 0.5 + 1.5 * info.pressure / 100 : 1)
  var along = info.mousedir ? Math.atan2(info.mousedir.x, info.mousedir.y) * 180 / Math.PI : 0
  for (var i = 0; i < count; i++) {
    // A point of the brush's ellipse (uniform over its area), turned by the brush angle.
    var a = between(0, 2 * Math.PI), r = Math.sqrt(Math.random())
    var x = r * Math.cos(a) * this.width / 2, y = r * Math.sin(a) * this.height / 2
    var c = Math.cos(this.angle), s = Math.sin(this.angle)
    var at = new Vector2(info.mousepos.x + c * x - s * y, info.mousepos.y + s * x + c * y)
    var turn = (SprayBrush.iRotateSymbol ? along : 0) + (SprayBrush.iRandomRotation ? between(0, 360) : 0)
    var scale = SprayBrush.iRandomScaling ? between(0.5, 1.3) : 1
    engine.addModule(new Particle(at, turn, SprayBrush.fScaleWidth / 100 * scale, SprayBrush.fScaleHeight / 100 * scale))
  }
  return kCallAgain
}

// --- a sprayed symbol ---

function Particle(at, turn, width, height) {
  this.frame = new Frame2()
  this.frame.setPosition(at.x, at.y, 0)
  this.frame.setHeading(new Vector2(0, -1))  // the art's top up the page
  this.frame.rotateDeg(turn)
  this.width = width
  this.height = height
}

Particle.prototype.environmentPointGrid = function (engine, environment) {
  if (environment.collides(this.frame.position(), kPointGridAddWhenNoCollision)) engine.removeModule(this)
  return kDontCallAgain
}

Particle.prototype.render = function (api) {
  api.scale(this.width, this.height)
  particle.draw(api, kSymbolSize)
  return kDontCallAgain
}

Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Spray()) } })
