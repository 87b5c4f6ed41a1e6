// cross-weave.js — Cross Weave (paper Figure 17): the pattern stretched into strands that
// alternate between horizontal and vertical from one square cell to the next, like a basket
// weave; the two directions take their own tint. Flash-style menu: Engine.makeMenu(owner,
// items) with the parameters as fields of the object `weave` (deco fill --set iStrands=4).
//
// What it shows: a non-uniform scale(sx, sy) (each strand is the pattern squeezed to the strand's
// width and stretched to the cell's length), rotate(90) for the vertical cells, colour menu items
// ("v…", r, g, b in [0, 1]) used as Multiply tints, and top-level drawing that starts after
// makeMenu, which is where --set values arrive.
//
// Run: deco fill scriptals/patterns/cross-weave.js --pattern scriptals/patterns/leaf.png \
//        --size 512x384 -o weave.png --set iStrands=4 --set fCellScale=1.5

var weave = {}
Engine.makeMenu(weave, ["Cross Weave",
  ["iStrands", 3, "Strands per cell", [1, 12]],
  ["fCellScale", 1, "Cell size (pattern sizes)", [0.2, 8], 2],
  ["fGap", 2, "Gap between strands", [0, 40], 1, "pixels"],
  ["vWarp", new Vector3(1, 0.92, 0.8), "Horizontal strands tint", [0, 1]],
  ["vWeft", new Vector3(0.75, 0.85, 1), "Vertical strands tint", [0, 1]]])

var pattern = RenderAPI.getParameter(kpsPattern)
var patternSize = pattern.getParameter(kpsSize)
var area = RenderAPI.getParameter(kpsSize)
var origin = RenderAPI.getParameter(kpsOrigin)

var cell = Math.max(4, Math.round(Math.max(patternSize.x, patternSize.y) * weave.fCellScale))
var strandWidth = (cell - weave.fGap * weave.iStrands) / weave.iStrands
if (strandWidth < 1) Engine.error("cross-weave: the gaps leave no room for " + weave.iStrands + " strands in a cell of " + cell + " pixels")

pattern.setParameter(kpsColorBlendMode, kpsBlendMultiply)
// Cells counted in the document (kpsOrigin), so neighbouring fills continue the weave.
var i0 = Math.floor(origin.x / cell), j0 = Math.floor(origin.y / cell)
for (var j = j0; j * cell < origin.y + area.y; j++) {
  for (var i = i0; i * cell < origin.x + area.x; i++) {
    var vertical = (i + j) % 2 != 0
    var tint = vertical ? weave.vWeft : weave.vWarp
    RenderAPI.Color(kFillColor, tint.x, tint.y, tint.z)
    RenderAPI.pushMatrix()
    RenderAPI.translate((i + 0.5) * cell - origin.x, (j + 0.5) * cell - origin.y)
    if (vertical) RenderAPI.rotate(-90)
    for (var s = 0; s < weave.iStrands; s++) {
      RenderAPI.pushMatrix()
      RenderAPI.translateRel(0, -cell / 2 + weave.fGap / 2 + (s + 0.5) * (strandWidth + weave.fGap) - weave.fGap / 2)
      RenderAPI.scale(cell / patternSize.x, strandWidth / patternSize.y)
      pattern.render(RenderAPI)
      RenderAPI.popMatrix()
    }
    RenderAPI.popMatrix()
  }
}
