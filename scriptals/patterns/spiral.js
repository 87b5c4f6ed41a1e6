// spiral.js — Spiral (paper Figure 17): copies of the pattern along the arms of an Archimedean
// spiral around the centre of the area, each one larger than the one before it and turned to
// follow the arm. Flash-style menu (Engine.makeMenu with the object `spiral` as owner).
//
// What it shows: placing by polar coordinates in the y-down scene of a fill (angles grow
// clockwise on screen there), translate + rotate + scale per copy, a drop-down ("iAlign": a
// range that is an array of labels, value 1-based) and a checkbox (an integer with range [0, 1]).
//
// Run: deco fill scriptals/patterns/spiral.js --pattern scriptals/patterns/leaf.png \
//        --size 512x512 -o spiral.png --set iArms=3 --set fTurns=2.5

var spiral = {}
Engine.makeMenu(spiral, ["Spiral",
  ["iArms", 2, "Arms", [1, 12]],
  ["fTurns", 3, "Turns of each arm", [0.25, 12], 2],
  ["iCopies", 40, "Copies per arm", [2, 1000]],
  ["fStartScale", 0.25, "Scale at the centre", [0.02, 4], 2],
  ["fEndScale", 1, "Scale at the rim", [0.02, 4], 2],
  ["iAlign", 1, "Orientation", ["Along the arm", "Towards the centre", "Upright"]],
  ["iClockwise", 1, "Clockwise on screen", [0, 1]]])

var pattern = RenderAPI.getParameter(kpsPattern)
var area = RenderAPI.getParameter(kpsSize)
var centre = area / 2
var rim = Math.min(area.x, area.y) / 2
var sense = spiral.iClockwise ? 1 : -1

for (var arm = 0; arm < spiral.iArms; arm++) {
  for (var k = 0; k < spiral.iCopies; k++) {
    var t = (k + 0.5) / spiral.iCopies                       // 0 at the centre, 1 at the rim
    var angle = sense * (360 * spiral.fTurns * t + 360 * arm / spiral.iArms)
    var radius = rim * t
    var a = angle * Math.PI / 180
    // The arm's direction: d/dt of radius·(cos a, sin a).
    var tangent = Math.atan2(rim * Math.sin(a) + radius * Math.cos(a) * sense * 2 * Math.PI * spiral.fTurns,
                             rim * Math.cos(a) - radius * Math.sin(a) * sense * 2 * Math.PI * spiral.fTurns) * 180 / Math.PI
    RenderAPI.pushMatrix()
    RenderAPI.translate(centre.x + radius * Math.cos(a), centre.y + radius * Math.sin(a))
    // rotate(-θ) turns the pattern's +x to (cos θ, sin θ): a positive angle turns from +x
    // away from +y.
    if (spiral.iAlign == 1) RenderAPI.rotate(-tangent)
    else if (spiral.iAlign == 2) RenderAPI.rotate(-angle - 90)
    RenderAPI.scale(spiral.fStartScale + (spiral.fEndScale - spiral.fStartScale) * t)
    pattern.render(RenderAPI)
    RenderAPI.popMatrix()
  }
}
