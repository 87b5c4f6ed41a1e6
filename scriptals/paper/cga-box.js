// cga-box.js — Listing 4's box-shaped object (paper Section 9.1.4, CGA shape grammars) at work.
//
// The listing itself, BoxShape with Subdiv and Comp, is in ../3d/lib/cga-shape.js, shared with
// the building of scriptals/3d/building.js; it runs there as printed except for three slips,
// fixed with a comment each: Subdiv's `new Shape` (undefined) makes a BoxShape — a shape of the
// box's own kind —, its `return shape` (undefined) returns that new box, and Comp puts this.pos
// back where it was after walking it round the box. Face, which the listing uses but does not
// show, is there too.
//
// What this file adds is what makes the boxes modules of a scriptal: a rule (produce) and a
// drawing (render). One box, 4 × 3 × 2, is the axiom. Every step each box taller than one unit
// splits off its bottom storey with Subdiv(0, 1, 0) — it keeps the storey, the rest above
// becomes a new box module —, then each storey wider than one unit splits off a unit cell with
// Subdiv(1, 0, 0). After five steps twelve 1 × 1 × 2 cells remain; each draws its four side
// faces (Comp) as 3D polygons, slightly inset so the cells show, coloured by which side of its
// box a face is (Comp's order: front z = 0 orange, right blue, back yellow, left green; the
// default view, from +z and +x, sees the back and right faces). Comp gives side faces only: the
// cells are open at the top and bottom, as in the paper.
//
// Run: deco run scriptals/paper/cga-box.js -o cga-box.png     (shaded; --steps 2 to see it split)
//      deco run scriptals/paper/cga-box.js -o cga-box.obj

Engine.evalFile("../3d/lib/cga-shape.js")

Engine.setSceneBBox(-0.5, 4.5, 0, 3, -0.5, 2.5)

var sun = new Light()
sun.setDirection(-0.5, -0.8, -0.6)
sun.setAmbient([0.3, 0.3, 0.32])
var fill = new Light()
fill.setDirection(0.7, -0.2, 0.5)
fill.setDiffuse([0.35, 0.35, 0.4])

// Comp's faces in order: front, right, back, left.
var sideColours = [[0.85, 0.45, 0.25], [0.3, 0.55, 0.8], [0.95, 0.8, 0.35], [0.4, 0.7, 0.4]]

BoxShape.prototype.produce = function () {
  if (this.size.y > 1) {
    this.Subdiv(new Vector3(0, 1, 0))
    return kCallAgain
  }
  if (this.size.x > 1) {
    this.Subdiv(new Vector3(1, 0, 0))
    return kCallAgain
  }
  return kDontCallAgain
}

BoxShape.prototype.render = function (api) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  var faces = this.Comp()
  for (var i = 0; i < 4; i++) {
    var c = sideColours[i]
    api.Color(kFillColor, c[0], c[1], c[2])
    faces[i].inset(0.04).render(api)
  }
}

Engine.addModule(new BoxShape(new Vector3(0, 0, 0), new Vector3(4, 3, 2)))
