// engine-parameters.js — steering the procedural engine from a scriptal (paper Appendix A).
//
// Seven stems grow side by side, one segment a day (a day is a simulation step), tied together
// by rungs into a trellis. A Gardener module, first in the module list, changes the parameters
// of other modules as the days go by. What the picture shows, and the calls behind it:
//   - stem 1 stops on day 4 and keeps its bud: setModuleParameter(stem, kCall, kProduce, 0)
//     switches its produce off;
//   - stem 5 stops on day 5 and loses its bud: Engine.removeModule(stem) takes the tip out of
//     the engine (the segments it left behind are modules of their own and stay);
//   - the three stems on the right are two segments shorter: on days 6 and 7 a Frost module,
//     which sits in the list between stem 3 and stem 4, calls Engine.stopPass(), which ends the
//     produce pass, so the modules after it in the list do not grow on those days;
//   - the sun stays small: it draws a disc that grows with the days, but on day 3 the gardener
//     switches its render off with setModuleParameter(sun, kCall, kRender, 0); from then on the
//     engine replays the calls the render made last (kModuleSaveRenderCalls is on by default);
//   - one rung per day ties each pair of neighbouring stems of the same height: whichever of
//     the two comes first ties it; Engine.moduleProcessed(neighbour) tells the second that its
//     neighbour has had its turn in this step already;
//   - every module places itself: Engine.setParameter(kApplyFrame, 0) turns the automatic frame
//     off, so each render applies its frame with api.setFrame between pushMatrix/popMatrix.
//
// Run: deco run scriptals/api/engine-parameters.js --steps 8 -o engine-parameters.png
//      (add --frames f%02d.png to watch it day by day)

// The frame is applied by hand (see withFrame); getParameter reads the setting back.
Engine.setParameter(kApplyFrame, 0)
var framesByHand = Engine.getParameter(kApplyFrame) == 0

// Draws with a module's frame applied, whichever way kApplyFrame is set.
function withFrame(api, frame, draw) {
  if (framesByHand) {
    api.pushMatrix()
    api.setFrame(frame)   // setFrame multiplies the frame onto the current transform
  }
  draw()
  if (framesByHand) api.popMatrix()
}

var day = 0     // the Gardener counts the days
var stems = []  // the growing tips, left to right; null once removed
var sun

// Gardener: no render; its produce runs first in every step.
function Gardener() {}
Gardener.prototype.produce = function (engine) {
  day++
  if (day == 3) engine.setModuleParameter(sun, kCall, kRender, 0)       // freeze the sun
  if (day == 4) engine.setModuleParameter(stems[1], kCall, kProduce, 0) // pinch stem 1
  if (day == 5) {                                                       // cut stem 5
    engine.removeModule(stems[5])
    stems[5] = null
  }
  return kCallAgain
}

// Frost: on days 6 and 7 the pass ends here.
function Frost() {}
Frost.prototype.produce = function (engine) {
  if (day == 6 || day == 7) engine.stopPass()
  return kCallAgain
}

// Sun: a render only; its disc follows the day (while its render is called).
function Sun() {
  this.frame = new Frame2()
  this.frame.setPosition(3.3, 8.7)
}
Sun.prototype.render = function (api) {
  withFrame(api, this.frame, function () {
    api.Color(kStrokeColor, 0.95, 0.6, 0.1)
    api.Color(kFillColor, 1, 0.85, 0.2)
    api.lineWidth(1)
    api.Circle(0.15 * day)
  })
}

// Segment: one piece of stem, left behind by a growing tip. No produce: it never changes.
function Segment(frame) { this.frame = frame }
Segment.prototype.render = function (api) {
  withFrame(api, this.frame, function () {
    api.Color(kStrokeColor, 0.2, 0.5, 0.2)
    api.lineWidth(3)
    api.Line()
  })
}

// Rung: a line between two points in scene coordinates; it has no frame.
function Rung(from, to) { this.from = from; this.to = to }
Rung.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.6, 0.45, 0.3)
  api.lineWidth(2)
  api.Line(this.from, this.to)
}

// Stem: the growing tip, drawn as a bud.
function Stem(index) {
  this.index = index
  this.height = 0
  this.frame = new Frame2()
  this.frame.setPosition(index - 3, 0)
}
Stem.prototype.produce = function (engine) {
  // Tie a rung to each neighbour of the same height that has not had its turn yet.
  var neighbours = [stems[this.index - 1], stems[this.index + 1]]
  for (var i = 0; i < neighbours.length; i++) {
    var q = neighbours[i]
    if (!q || q.height != this.height || engine.moduleProcessed(q)) continue
    engine.addModule(new Rung(this.frame.position(), q.frame.position()))
  }
  // Grow: leave a segment behind and move the tip up.
  engine.addModule(new Segment(new Frame2(this.frame)))
  this.frame.advance(1)
  this.height++
  return kCallAgain
}
Stem.prototype.render = function (api) {
  withFrame(api, this.frame, function () {
    api.Color(kStrokeColor, 0.5, 0.1, 0.3)
    api.Color(kFillColor, 0.9, 0.3, 0.5)
    api.lineWidth(1)
    api.Circle(0.22)
  })
}

// The initial modules, in list order: gardener, sun, stems 0–3, frost, stems 4–6.
Engine.addModule(new Gardener())
sun = Engine.addModule(new Sun())
for (var i = 0; i < 7; i++) {
  if (i == 4) Engine.addModule(new Frost())
  stems.push(Engine.addModule(new Stem(i)))
}
Engine.setSceneBBox(-4, 4, -0.5, 9.5)
