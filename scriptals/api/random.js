// random.js — random numbers in a scriptal (docs/scriptal-api.md "Engine additions").
//
// A night sky over a tree. The stars are different for every --seed; the tree is the same
// whatever the seed. What it shows:
//   - Math.random() draws from the engine's generator, which `deco run --seed N` seeds (1 by
//     default): the same seed gives the same picture, byte for byte;
//   - Math.random(n) with an argument reseeds the generator with n and returns a value: after
//     it, every draw is fixed by n, not by --seed;
//   - Engine.rand() is the same generator under its engine name (Engine.rand(n) reseeds too):
//     Math.random and Engine.rand draws interleave in one stream.
// Draws happen in a fixed order (top-level code first, then the produce passes in list
// order), which is what makes a seeded run repeatable.
//
// Run: deco run scriptals/api/random.js --seed 7 --steps 8 -o random.png
//      (try other seeds: the sky changes, the tree does not)

// The sky: drawn from the generator as --seed left it.
function Sky() {
  this.stars = []
  for (var i = 0; i < 90; i++)
    this.stars.push({ x: -10 + 20 * Math.random(), y: 1 + 11 * Math.random(), size: 1 + 4 * Math.random() * Math.random() })
}
Sky.prototype.render = function (api) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, 0.08, 0.1, 0.25)
  api.Polygon([new Vector2(-10, 0), new Vector2(10, 0), new Vector2(10, 12), new Vector2(-10, 12)])
  api.Color(kFillColor, 0.95, 0.93, 0.8)     // the moon
  api.Circle(new Vector2(6.5, 9.5), 1)
  api.Color(kStrokeColor, 1, 0.95, 0.7)
  for (var i = 0; i < this.stars.length; i++) {
    api.lineWidth(this.stars[i].size)
    api.Point(this.stars[i].x, this.stars[i].y)
  }
}
Engine.addModule(new Sky())

// From here on the draws are fixed: reseed with 2012.
Math.random(2012)

// Branch: a line that forks at random angles, like Listing 1 with the dice in charge.
function Branch(frame, depth) {
  this.frame = frame
  this.depth = depth
  this.shade = Engine.rand()                 // the same stream as Math.random
}
Branch.prototype.produce = function (engine) {
  var forks = Math.random() < 0.15 ? 3 : 2
  for (var i = 0; i < forks; i++) {
    var f = new Frame2(this.frame)
    f.advance(1)
    f.rotateDeg(40 - 80 * (i + Math.random()) / forks)
    f.setSize(0.8 + 0.1 * Math.random())     // scales the child and everything after it
    engine.addModule(new Branch(f, this.depth + 1))
  }
  return kDontCallAgain
}
Branch.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.02 + 0.06 * this.shade, 0.03 + 0.05 * this.shade, 0.05)
  api.lineWidth(Math.max(1, 12 - 1.5 * this.depth))
  api.Line()
}

var trunk = new Frame2()
trunk.setPosition(0, 0.5)
trunk.setSize(2)
Engine.addModule(new Branch(trunk, 0))
Engine.setSceneBBox(-10, 10, 0, 12)
