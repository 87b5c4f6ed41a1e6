// lib/spiral-helpers.js — a library of spiral curves, included by ../evalfile.js with
// Engine.evalFile("lib/spiral-helpers.js", segmentsPerTurn). Not a scriptal of its own: it adds
// no modules; it defines functions for the including scriptal to call.
//
// Engine.evalFile evaluates this file in the same global scope as the scriptal, then calls its
// initialisation function, if it defines one, with the remaining arguments of evalFile. The
// function's name is the file's name without directory and extension, followed by
// "Initialize" (paper Appendix A). This file is spiral-helpers.js; a hyphen cannot appear in
// a function's name, so OpenDeco also accepts the camel-case spelling spiralHelpersInitialize.

var spiralSegmentsPerTurn = 36  // the resolution, set by the initialisation

function spiralHelpersInitialize(segmentsPerTurn) {
  if (segmentsPerTurn !== undefined) spiralSegmentsPerTurn = segmentsPerTurn
}

// The points of a spiral r(θ) for θ from 0 to `turns` turns, as Vector2s around (0, 0).
function spiralPoints(radiusAt, turns) {
  var points = [], n = Math.round(turns * spiralSegmentsPerTurn)
  for (var i = 0; i <= n; i++) {
    var theta = i / spiralSegmentsPerTurn * 2 * Math.PI
    var r = radiusAt(theta)
    points.push(new Vector2(r * Math.cos(theta), r * Math.sin(theta)))
  }
  return points
}

// Archimedean spiral: the turns are evenly spaced, `spacing` apart.
function archimedeanSpiral(spacing, turns) {
  return spiralPoints(function (theta) { return spacing * theta / (2 * Math.PI) }, turns)
}

// Logarithmic spiral: every turn is `growth` times as wide as the one before.
function logarithmicSpiral(start, growth, turns) {
  return spiralPoints(function (theta) { return start * Math.pow(growth, theta / (2 * Math.PI)) }, turns)
}

// Fermat's spiral (r = √θ): the area between turns stays the same.
function fermatSpiral(scale, turns) {
  return spiralPoints(function (theta) { return scale * Math.sqrt(theta) }, turns)
}

// Draws a polyline through `points`, its width tapering from `from` to `to` pixels.
function drawSpiral(api, points, from, to) {
  for (var i = 1; i < points.length; i++) {
    api.lineWidth(from + (to - from) * i / points.length)
    api.Line(points[i - 1], points[i])
  }
}
