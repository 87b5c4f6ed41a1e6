// tool-symbol.js — a replaceable symbol of the animation tools and the 3D brush (included with
// Engine.evalFile("lib/tool-symbol.js")).
//
// ToolSymbol(label, file, options): an element the tool draws many copies of (a spark, a
// puff, a particle, a tree), exposed with Engine.exposeGeometry so that the studio's Symbols → Replace…
// swaps it. By default the drawing svg/FILE beside the tool (SVG units, y down); a replacement
// is the user's drawing. options:
//   - clicks: the symbol is the tool's first exposed geometry, whose callback the host calls at
//     each click or pointer-down (with the shape clicked into, or the path started) before the
//     initial object's produce: the callback reads the click from the Brush then, as the shipped
//     fire and smoke tools do, into symbol.clickedAt;
//   - optional: an enable checkbox beside the symbol (symbol.enabled; all start enabled).
// The host's newColor: a replacement keeps its own colours, "back to the default" recolours
// the default drawing with it. draw(api, position, degrees, size[, color, alpha]) draws the
// symbol centred on `position`, its larger side `size` scene units, turned by `degrees` (the
// Deco sign), upright in a y-up scene; with `color` (a Vector3) every copy is filled with it
// at `alpha` whatever the drawing's own colours (fire and smoke colour their symbols from the
// menu, frame by frame). stand(api, base, degrees, size, squash) stands it on `base` instead (the
// middle of its bottom edge there), `size` tall, its width times `squash` (negative: mirrored).

function ToolSymbol(label, file, options) {
  this.label = label
  this.standard = Engine.loadGeometry("svg/" + file)
  this.enabled = true
  this.clickedAt = null
  this.use(this.standard)
  var symbol = this
  var changed = function (geometry, changeType, newColor) {
    if (changeType === undefined) {  // a click or a stroke's start, not a symbol change
      if (options && options.clicks) symbol.clickedAt = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos
      return
    }
    if (changeType === 1 && geometry) return symbol.use(geometry)
    var recoloured = new Geometry(symbol.standard)
    recoloured.setColor(kFillColor, newColor)
    recoloured.setColor(kStrokeColor, newColor * 0.6)
    symbol.use(recoloured)
  }
  if (options && options.optional) {
    var enableName = "enable" + label.replace(/[^A-Za-z0-9]/g, "")
    globalThis[enableName] = function (enabled) { symbol.enabled = enabled }
    Engine.exposeGeometry(label, changed, enableName)
  } else {
    Engine.exposeGeometry(label, changed, this.standard)
  }
}

// The drawing to draw from now on, measured: its box's centre and its larger side.
ToolSymbol.prototype.use = function (geometry) {
  this.geometry = geometry
  var box = geometry.getValue(kGetBoundingBox)
  this.centre = (box[0] + box[1]) * 0.5
  this.extent = Math.max(box[1].x - box[0].x, box[1].y - box[0].y, 1e-9)
  this.height = Math.max(box[1].y - box[0].y, 1e-9)
  this.bottom = box[1].y  // SVG's y down: the largest y is the bottom edge
  this.painted = null  // the copy coloured for draw(…, color, alpha) last
}

ToolSymbol.prototype.draw = function (api, position, degrees, size, color, alpha) {
  var g = this.geometry
  if (color !== undefined) {
    if (!this.painted) this.painted = new Geometry(this.geometry)
    g = this.painted
    g.setColor(kStrokeColor, 0, 0, 0, 0)
    g.setColor(kFillColor, color, alpha)
  }
  var s = size / this.extent
  this.place(api, g, position, degrees, s, s, this.centre.y)
}

// The symbol standing on `base` (the middle of its bottom edge there), its height `size`
// scene units, its width squashed by `squash` (negative: mirrored) — the 3D brush's objects.
ToolSymbol.prototype.stand = function (api, base, degrees, size, squash) {
  var s = size / this.height
  this.place(api, this.geometry, base, degrees, s * squash, s, this.bottom)
}

ToolSymbol.prototype.place = function (api, g, position, degrees, sx, sy, anchorY) {
  api.pushMatrix()
  api.translate(position.x, position.y, 0)
  api.rotate(degrees)
  api.scale(sx, -sy)  // SVG's y down onto the scene's y up
  api.translateRel(-this.centre.x, -anchorY, 0)
  if (g === this.geometry) g.instantiate(api)  // one definition, many copies (SVG <symbol>, <use>)
  else g.render(api)
  api.popMatrix()
}
