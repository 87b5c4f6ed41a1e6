// renderapi-instances.js — drawing repeated geometry once and reusing it (paper Section 7.2,
// docs/scriptal-api.md "Named instances").
//
// A meadow of flowers. Every stem is different, so stems are drawn directly; the flower heads
// (three kinds, by number of petals) and the leaves are the same each time, so each is drawn
// once and then reused. In the SVG output an instance is one <symbol>, and each use of it one
// <use> element. What it shows:
//   - the paper's pattern (Section 7.2): `if (api.instantiate("flower", petals)) return 1`
//     followed by the head's calls and api.endInstantiate(). instantiate returns 1 when the
//     instance exists already (and has drawn it at the current transform); otherwise it returns
//     0 and the calls up to endInstantiate define it (and draw it this once). Its arguments are
//     the instance's identity: ("flower", 5) and ("flower", 8) are two instances;
//   - the named form: api.instanceExists(name), api.defineInstance(name) … api.endInstance(),
//     api.drawInstance(name);
//   - an instance keeps the colours it was defined with, and drawing it leaves the caller's
//     transform and colours as they were.
//
// Run: deco run scriptals/api/renderapi-instances.js -o renderapi-instances.png

var petalColours = { 5: [0.95, 0.45, 0.6], 6: [1, 0.8, 0.15], 8: [0.6, 0.4, 0.9] }

// The outline of a petal pointing up: an oval from (0, 0) to (0, 1.15).
var petal = []
for (var k = 0; k <= 16; k++) {
  var t = k / 16 * Math.PI * 2
  petal.push(new Vector2(0.38 * Math.sin(t), 0.575 * (1 - Math.cos(t))))
}

function Flower(x, height, sway, petals) {
  this.frame = new Frame2()
  this.frame.setPosition(x, 0)
  this.height = height
  this.sway = sway
  this.petals = petals
}

// A leaf, defined once under the name "leaf", then drawn wherever it is needed.
function leaf(api) {
  if (api.instanceExists("leaf")) {
    api.drawInstance("leaf")
    return
  }
  api.defineInstance("leaf")
  api.Color(kStrokeColor, 0.15, 0.4, 0.15)
  api.Color(kFillColor, 0.35, 0.7, 0.3)
  api.lineWidth(1)
  api.Polygon([new Vector2(0, 0), new Vector2(0.4, 0.42), new Vector2(0.9, 0.55), new Vector2(1.4, 0.5),
               new Vector2(0.95, 0.2), new Vector2(0.5, 0.02)])
  api.Line(0, 0, 1.4, 0.5)   // the midrib
  api.endInstance()
}

Flower.prototype.render = function (api) {
  // The stem: its own shape for every flower, so not instanced.
  var top = new Vector2(this.sway, this.height)
  api.Color(kStrokeColor, 0.2, 0.5, 0.2)
  api.lineWidth(3)
  api.Bezier(new Vector2(0, 0), new Vector2(0, this.height * 0.5), top - new Vector2(0, this.height * 0.4), top)

  // Two leaves, the second mirrored by a negative scale.
  api.pushMatrix()
  api.translate(0, this.height * 0.25)
  leaf(api)
  api.translate(0, this.height * 0.15)
  api.scale(-0.8, 0.8)
  leaf(api)
  api.popMatrix()

  // The head, at the top of the stem: one instance per number of petals.
  api.translate(top)
  if (api.instantiate("flower", this.petals)) return 1
  var c = petalColours[this.petals]
  api.Color(kStrokeColor, c[0] * 0.6, c[1] * 0.6, c[2] * 0.6)
  api.Color(kFillColor, c[0], c[1], c[2])
  api.lineWidth(1)
  for (var i = 0; i < this.petals; i++) {
    api.rotate(-360 / this.petals)
    api.Polygon(petal)
  }
  api.Color(kStrokeColor, 0.45, 0.25, 0.05)
  api.Color(kFillColor, 0.75, 0.45, 0.1)
  api.Circle(0.35)
  api.endInstantiate()
}

// Nine flowers; the number of petals cycles 5, 6, 8.
var kinds = [5, 6, 8]
for (var i = 0; i < 9; i++)
  Engine.addModule(new Flower(-8 + 2 * i, 4 + 2.5 * Math.abs(Math.sin(i * 1.7)), 0.6 * Math.sin(i * 2.3), kinds[i % 3]))
Engine.setSceneBBox(-10, 10, -0.5, 9.5)
