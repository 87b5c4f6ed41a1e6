// pressure.js — pen pressure as the shipped tools read it (src/env/brush_environment.h;
// docs/scriptal-api.md "Host semantics the shipped tools rely on": Pressure). A spray brush:
// each step of a stroke sprays numSymbols = 1 + pressure / 4 dots around the pointer.
//
// EnvironmentBrush.query(kBrushGetMouseInfo).pressure is on the tools' scale, 0…100: a pen's
// pressure (0…1) × 100, and 0 — falsy — for a mouse. So the tool writes, as the shipped ones do,
//   var pressure = kDefaultPressure          // 30
//   if (mouseInfo.pressure) pressure = mouseInfo.pressure
// and a mouse stroke sprays its default 8 dots a step, evenly (the upper stroke of the events
// file), while a pen stroke pressed ever harder sprays from 3 to 26 (the lower one). An events
// file says which with "pointerType": "pen" (mouse when absent; README "Events files").
//
// Run: deco run scriptals/api/pressure.js --events scriptals/api/events/pressure.json -o pressure.svg
// (in the studio: draw with the mouse, then with a pen).

Engine.addEnvironment("Brush")
Engine.setSceneBBox(0, 24, 0, 12)
Engine.setParameter(kRunSimulation, 1)

var kDefaultPressure = 30, kSpread = 0.9

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// A sprayed dot: blue from a pen, red from a mouse.
function Dot(at, radius, pen) {
  this.at = at
  this.radius = radius
  this.pen = pen
}
Dot.prototype.render = function (api) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  if (this.pen) api.Color(kFillColor, 0.15, 0.35, 0.75, 0.85)
  else api.Color(kFillColor, 0.8, 0.3, 0.2, 0.85)
  api.Circle(this.at, this.radius)
}

// Sprays while the button is down: one stroke.
function Sprayer() {}
Sprayer.prototype.produce = function (engine) {
  var mouseInfo = EnvironmentBrush.query(kBrushGetMouseInfo)
  if (!mouseInfo.buttondown) return kDontCallAgain
  var pressure = kDefaultPressure
  if (mouseInfo.pressure) pressure = mouseInfo.pressure
  var numSymbols = Math.floor(1 + pressure / 4)
  for (var i = 0; i < numSymbols; i++) {
    var a = between(0, 2 * Math.PI), r = kSpread * Math.sqrt(Math.random())
    var at = mouseInfo.mousepos + new Vector3(r * Math.cos(a), r * Math.sin(a), 0)
    engine.addModule(new Dot(at, between(0.05, 0.11), !!mouseInfo.pressure))
  }
  return kCallAgain
}

Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Sprayer()) } })
