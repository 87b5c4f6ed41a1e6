// shipped-style.js — the API as the Deco tools shipped with Flash Pro use it (docs/scriptal-api.md
// "Names and spellings").
//
// Three vines climb the default Flash stage (550 × 400 pixels, y pointing down, so "up" is
// -y), put out leaves, and end in a flower. Shipped scriptals spell the API their own way, and
// all of these spellings work:
//   - `new Frame2d` without parentheses (Frame2d is Frame2);
//   - `System` for Engine, and the engine arriving as produce's argument, named `system`;
//   - a produce that falls off the end, returning nothing, which means "call again";
//   - parameters named by strings: System.setParameter("incremental render", 1) is
//     setParameter(kIncrementalRender, 1) (nothing here changes once drawn);
//   - frameA * frameB, the matrix product (the leaf's frame relative to the vine's);
//   - RenderAPI rotate(degrees, 0, 0, 1), scale(sx, sy), translateRel(x, y), and
//     Color(r, g, b) without a kind, which sets the stroke and the fill colour (the leaves and
//     petals set it first, then a darker stroke; the flowers' centres keep it for both).
// Pass --y-down when running it, so that the stage is drawn the way Flash shows it.
//
// Run: deco run scriptals/api/shipped-style.js --y-down --steps 34 -o shipped-style.png

System.setSceneBBox(0, 550, 0, 400)   // the stage, in pixels
System.setParameter("incremental render", 1)

var leafSide = new Frame2d            // a leaf's frame, relative to the vine: turned, smaller
leafSide.rotateDeg(-60)
leafSide.setSize(0.8)
var mirror = new Frame2d              // x -> -x: the other side of the stem
mirror.setSize(-1, 1)
var otherSide = mirror * leafSide     // frame * frame: leafSide first, then the mirror

// VineSegment: one piece of stem, drawn from its frame's origin along its heading.
function VineSegment(frame, length) {
  this.frame = frame
  this.length = length
}
VineSegment.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.25, 0.4, 0.1)
  api.lineWidth(3)
  api.Line(0, 0, 0, this.length)
}

// Leaf: an oval drawn with a scaled circle, pushed out from the stem with translateRel.
function Leaf(frame, hue) {
  this.frame = frame
  this.hue = hue
}
Leaf.prototype.render = function (api) {
  api.Color(0.3 + 0.2 * this.hue, 0.6, 0.15)   // Color(r, g, b): the stroke and the fill
  api.Color(kStrokeColor, 0.15, 0.3, 0.05)       // then a darker outline
  api.lineWidth(1)
  api.translateRel(0, 14)
  api.scale(6, 14)
  api.Circle()
}

// Flower: petals turned with rotate(angle, 0, 0, 1).
function Flower(frame) { this.frame = frame }
Flower.prototype.render = function (api) {
  api.Color(0.95, 0.5, 0.6)
  api.Color(kStrokeColor, 0.5, 0.1, 0.2)
  api.lineWidth(1)
  for (var i = 0; i < 7; i++) {
    api.rotate(-360 / 7, 0, 0, 1)
    api.pushMatrix()
    api.translateRel(0, 11)
    api.scale(6, 11)
    api.Circle()
    api.popMatrix()
  }
  api.Color(1, 0.85, 0.3)                      // the centre: one colour, no darker outline
  api.Circle(6)
}

// Vine: the growing tip (it draws nothing itself). Its produce returns nothing: the engine
// keeps calling it until it takes itself out.
function Vine(x, phase) {
  this.frame = new Frame2d
  this.frame.setPosition(x, 400)
  this.frame.setHeading(0, -1)          // up the stage: y points down
  this.phase = phase
  this.age = 0
}
Vine.prototype.produce = function (system) {
  this.age++
  var length = 11
  system.addModule(new VineSegment(new Frame2d(this.frame), length))
  if (this.age % 3 == 0) {
    var side = this.age % 6 == 0 ? otherSide : leafSide   // leaves alternate sides
    system.addModule(new Leaf(this.frame * side, (this.age % 4) / 3))
  }
  this.frame.advance(length)
  this.frame.rotateDeg(-7 * Math.cos(this.age * 0.3 + this.phase))
  if (this.age == 28 + Math.round(4 * Math.sin(this.phase))) {   // done: a flower at the tip
    system.addModule(new Flower(new Frame2d(this.frame)))
    system.removeModule(this)
  }
}

System.addModule(new Vine(140, 1))
System.addModule(new Vine(275, 3.1))
System.addModule(new Vine(410, 5.3))
