// engine-hooks.js — the global functions the engine calls by name, and a run length chosen by
// the scriptal (docs/scriptal-api.md "Global functions the engine calls by name").
//
// A sunflower head fills with seeds, one per step, each turned by the golden angle from the
// one before. What the picture shows, and the calls behind it:
//   - StartEach() runs before every simulation step: it advances the clock `time`, which the
//     seeds read to ripen from yellow-green to dark brown;
//   - StartEachRender(api) runs before the modules render: it draws the background (the green
//     disc of the receptacle); the modules are drawn on top of it;
//   - EndEachRender(api) runs after them: it draws the overlay on top of everything, a progress
//     bar showing time / kNumSimulationSteps;
//   - Engine.setParameter(kNumSimulationSteps, 160) says how many steps a non-interactive run
//     performs: `deco run` without --steps runs 160;
//   - Engine.message(...) joins its arguments into one line of the log (stderr).
//
// Run: deco run scriptals/api/engine-hooks.js -o engine-hooks.png

Engine.setParameter(kNumSimulationSteps, 160)
var steps = Engine.getParameter(kNumSimulationSteps)
var time = 0  // the clock, advanced by StartEach

// The hooks.
function StartEach() {
  time++
  if (time % 40 == 0) Engine.message("starting step ", time, " of ", steps, ": ", head.seeds, " seeds so far")
}

function StartEachRender(api) {
  api.Color(kStrokeColor, 0.25, 0.4, 0.15)
  api.Color(kFillColor, 0.45, 0.6, 0.25)
  api.lineWidth(2)
  api.Circle(Math.sqrt(steps) * 0.5 + 0.6)
}

function EndEachRender(api) {
  var y = -8.2, x0 = -7, x1 = 7
  api.Color(kStrokeColor, 0.3, 0.3, 0.3)
  api.lineWidth(1)
  api.Color(kFillColor, 0.95, 0.95, 0.95)
  api.Polygon([new Vector2(x0, y), new Vector2(x1, y), new Vector2(x1, y - 0.5), new Vector2(x0, y - 0.5)])
  api.Color(kFillColor, 0.9, 0.6, 0.1)
  var x = x0 + (x1 - x0) * time / steps
  api.Polygon([new Vector2(x0, y), new Vector2(x, y), new Vector2(x, y - 0.5), new Vector2(x0, y - 0.5)])
}

// Seed: placed at creation; its colour depends on its age, so its render runs every step.
function Seed(n, born) {
  this.born = born
  this.frame = new Frame2()
  this.frame.rotateDeg(-n * 137.508)       // the golden angle, counter-clockwise
  this.frame.advance(0.5 * Math.sqrt(n))   // Vogel's model: equal area per seed
}
Seed.prototype.render = function (api) {
  var ripe = Math.min(1, (time - this.born) / 80)
  api.Color(kStrokeColor, 0.2, 0.12, 0.05)
  api.Color(kFillColor, 0.85 - 0.55 * ripe, 0.8 - 0.62 * ripe, 0.2 - 0.12 * ripe)
  api.lineWidth(0.5)
  api.Circle(0.33)
}

// Head: adds one seed a step.
function Head() { this.seeds = 0 }
Head.prototype.produce = function (engine) {
  engine.addModule(new Seed(++this.seeds, time))
  return kCallAgain
}

var head = Engine.addModule(new Head())
Engine.setSceneBBox(-9, 9, -9, 9)
