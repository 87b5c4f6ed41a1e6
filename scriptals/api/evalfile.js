// evalfile.js — sharing code between scriptals with Engine.evalFile (paper Appendix A).
//
// Three spirals, drawn with functions from a helper library. What it shows:
//   - Engine.evalFile("lib/spiral-helpers.js", 48) evaluates the file (the name is relative to
//     this scriptal) in the same global scope, so its functions and variables become globals;
//   - after evaluating, it calls the file's initialisation function, named after the file:
//     spiralHelpersInitialize(48) (or spiral-helpersInitialize, the name spelled as the file)
//     — the arguments after the file name are passed on. Here it
//     sets the resolution of the curves, 48 segments a turn.
// Open lib/spiral-helpers.js to see the other side.
//
// Run: deco run scriptals/api/evalfile.js -o evalfile.png

Engine.evalFile("lib/spiral-helpers.js", 48)

// One module per spiral; `points` comes from the library, `colour` is an [r, g, b].
function Spiral(x, y, points, colour) {
  this.frame = new Frame2()
  this.frame.setPosition(x, y)
  this.points = points
  this.colour = colour
}
Spiral.prototype.render = function (api) {
  api.Color(kStrokeColor, this.colour[0], this.colour[1], this.colour[2])
  drawSpiral(api, this.points, 1, 5)   // from the library
}

Engine.addModule(new Spiral(-7, 0, archimedeanSpiral(0.55, 5), [0.2, 0.35, 0.75]))
Engine.addModule(new Spiral(0, 0, logarithmicSpiral(0.07, 2, 5.5), [0.8, 0.3, 0.2]))
Engine.addModule(new Spiral(7, 0, fermatSpiral(0.55, 5), [0.2, 0.6, 0.35]))
Engine.message("spirals drawn with ", spiralSegmentsPerTurn, " segments a turn")
Engine.setSceneBBox(-10.5, 10.5, -3.5, 3.5)
