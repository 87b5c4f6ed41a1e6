// symbol.js — a replaceable symbol of the tool library (a leaf, a flower, a tile, a particle):
// included with Engine.evalFile("lib/symbol.js") by the tools in scriptals/tools/.
//
// A ToolSymbol holds the tool's default art (an SVG of its own, in svg/) and, once the user
// replaced it (the studio's Symbols → Replace…, an events file's `symbol`), the user's art. It
// is exposed with Engine.exposeGeometry(label, callback, defaultGeometry); the callback is the
// API-NOTES one: (geometry, 1, colour) replaces the art, drawn in its own colours; (null, 0,
// colour) goes back to the default, recoloured with that colour (fill the colour, outlines and
// lines a darker shade of it, 65 %), which also becomes the symbol's `colour` (a tool's menu colour).
//
// The art is drawn in the symbol's own frame: its anchor — the middle of the bottom edge of
// its bounding box (anchor "base": a leaf's stalk end) or its centre ("centre") — at the
// origin, its top along the heading (0, 1), its longer side 1 long; draw(api, size) scales it.
// The scenes of the tools are y down, as the SVG is, so the art is turned half round (not
// mirrored) to point along the heading. Each version of the art is one named instance of the
// render target: a <symbol> once, then a <use> per drawing in SVG.

var toolSymbolVersions = 0

function ToolSymbol(label, file, colour, anchor) {
  this.label = label
  this.file = file
  this.colour = colour
  this.anchor = anchor
  this.replacement = null
  this.refresh()
}

// The art drawn now (the default recoloured, or the replacement) and its placement.
ToolSymbol.prototype.refresh = function () {
  var art
  if (this.replacement !== null) {
    art = this.replacement
  } else {
    art = Engine.loadGeometry(this.file)
    var c = this.colour
    art.setColor(kFillColor, c.x, c.y, c.z)
    art.setColor(kStrokeColor, 0.65 * c.x, 0.65 * c.y, 0.65 * c.z)
  }
  var box = art.getValue(kGetBoundingBox)
  if (box === null) Engine.error(this.label + ": the symbol is empty")
  this.art = art
  this.min = box[0]
  this.max = box[1]
  this.unit = Math.max(box[1].x - box[0].x, box[1].y - box[0].y)
  if (!(this.unit > 0)) Engine.error(this.label + ": the symbol has no extent")
  this.origin = new Vector2((box[0].x + box[1].x) / 2, this.anchor == "base" ? box[1].y : (box[0].y + box[1].y) / 2)
  this.width = (box[1].x - box[0].x) / this.unit    // in the symbol's frame, at size 1
  this.height = (box[1].y - box[0].y) / this.unit
  this.instance = "tool-symbol-" + ++toolSymbolVersions
}

ToolSymbol.prototype.setColour = function (colour) {
  this.colour = colour
  if (this.replacement === null) this.refresh()
}

// The callbacks of Engine.exposeGeometry. At the start of a stroke the host hands the first
// exposed geometry the path being started (no change type): that changes no symbol. With
// `enableName`, the symbol is optional: the global function of that name (which the tool
// defines) hears the checkbox beside it, and the default art is not handed to the host.
ToolSymbol.prototype.expose = function (onChange, enableName) {
  var symbol = this
  Engine.exposeGeometry(this.label, function (geometry, changeType, colour) {
    if (changeType === undefined) return
    symbol.replacement = changeType == 1 ? geometry : null
    if (symbol.replacement === null && colour) symbol.colour = new Vector3(colour.x, colour.y, colour.z)
    symbol.refresh()
    if (onChange) onChange(symbol)
  }, enableName || Engine.loadGeometry(this.file))
}

// Draws the art `size` long (its longer side) in the current frame.
ToolSymbol.prototype.draw = function (api, size) {
  var k = size / this.unit
  api.pushMatrix()
  api.translateRel(k * this.origin.x, k * this.origin.y)  // then p → k (origin − p)
  api.scale(-k, -k)
  if (api.instanceExists(this.instance)) {
    api.drawInstance(this.instance)
  } else {
    api.defineInstance(this.instance)
    this.art.render(api)
    api.endInstance()
  }
  api.popMatrix()
}

// The corners of the art's bounding box drawn `size` long, in the symbol's frame, starting
// `start` along the heading past the anchor (a bounding shape that keeps clear of a stem).
ToolSymbol.prototype.box = function (size, start) {
  var w = this.width * size / 2, y0 = (this.anchor == "base" ? 0 : -this.height * size / 2)
  var y1 = y0 + this.height * size
  y0 = Math.max(y0, start || y0)
  return [new Vector2(-w, y0), new Vector2(w, y0), new Vector2(w, y1), new Vector2(-w, y1)]
}
