// animation.js — what the animation tools share (fire.js, smoke.js, particles.js; included with
// Engine.evalFile("lib/animation.js")): the Flash timeline their frames go to, and their
// replaceable symbols.
//
// Frames: every animation module calls Frames.draws() in the produce of each step whose render
// pass draws one of its frames. The first such call of a step ends the frame before it
// (RenderAPI.command(kCommandNextFrame, kEmptyFrame): the next timeline frame starts empty), so
// a timeline frame holds one step of every animation running, a step that draws nothing makes
// no frame, and the last frame is never an empty one. Only a renderer named "Flash" keeps
// frames (the guard of the shipped tools; deco run and the studio are Flash-style hosts). The
// tool's StartEach calls Frames.startEach().
//
// AnimationSymbol(label, file, options): an element the tool draws many copies of (a spark, a
// puff, a particle), exposed with Engine.exposeGeometry so that the studio's Symbols → Replace…
// swaps it. By default the drawing svg/FILE beside the tool (SVG units, y down); a replacement
// is the user's drawing. options:
//   - onClick(mousepos): the symbol is the tool's first exposed geometry, whose callback the host
//     calls at each click or pointer-down with the shape clicked into (or the path started):
//     the callback reads the click from the Brush then, as the shipped fire and smoke tools do;
//   - optional: an enable checkbox beside the symbol (symbol.enabled; all start enabled).
// The host's newColor: a replacement keeps its own colours, "back to the default" recolours
// the default drawing with it. draw(api, position, degrees, size[, color, alpha]) draws the
// symbol centred on `position`, its larger side `size` scene units, turned by `degrees` (the
// Deco sign), upright in a y-up scene; with `color` (a Vector3) every copy is filled with it
// at `alpha` whatever the drawing's own colours (fire and smoke colour their symbols from the
// menu, frame by frame).

var Frames = {
  timeline: RenderAPI.getParameter(kRenderAPIname) == "Flash",
  step: 0,      // simulation steps begun
  drawing: -1,  // the step whose frame is the current one (-1: none drawn yet)
  startEach: function () { this.step++ },
  draws: function () {
    if (this.drawing === this.step) return
    if (this.drawing >= 0 && this.timeline) RenderAPI.command(kCommandNextFrame, kEmptyFrame)
    this.drawing = this.step
  }
}

function AnimationSymbol(label, file, options) {
  this.label = label
  this.standard = Engine.loadGeometry("svg/" + file)
  this.enabled = true
  this.use(this.standard)
  var symbol = this
  var changed = function (geometry, changeType, newColor) {
    if (changeType === undefined) {  // a click or a stroke's start, not a symbol change
      if (options && options.onClick) options.onClick(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos)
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
AnimationSymbol.prototype.use = function (geometry) {
  this.geometry = geometry
  var box = geometry.getValue(kGetBoundingBox)
  this.centre = (box[0] + box[1]) * 0.5
  this.extent = Math.max(box[1].x - box[0].x, box[1].y - box[0].y, 1e-9)
  this.painted = null  // the copy coloured for draw(…, color, alpha) last
}

AnimationSymbol.prototype.draw = function (api, position, degrees, size, color, alpha) {
  var g = this.geometry
  if (color !== undefined) {
    if (!this.painted) this.painted = new Geometry(this.geometry)
    g = this.painted
    g.setColor(kStrokeColor, 0, 0, 0, 0)
    g.setColor(kFillColor, color, alpha)
  }
  var s = size / this.extent
  api.pushMatrix()
  api.translate(position.x, position.y, 0)
  api.rotate(degrees)
  api.scale(s, -s)  // SVG's y down onto the scene's y up
  api.translateRel(-this.centre.x, -this.centre.y, 0)
  if (color === undefined) g.instantiate(api)  // one definition, many copies (SVG <symbol>, <use>)
  else g.render(api)
  api.popMatrix()
}
