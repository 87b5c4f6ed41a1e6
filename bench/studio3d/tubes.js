// tubes.js — the 3D view benchmark's scene (bench/studio3d/run prepends `var kTubes = N`): N
// tubes of generalized cylinders on a grid, one module each, 10,000 triangles a tube (a contour
// of 100 segments swept in 50 strips: 2 × 100 × 50), lit by the CLI's default lights.

var kSegments = 100, kStrips = 50

function Tube(x, z) {
  this.x = x
  this.z = z
}
Tube.prototype.produce = function () { return kDontCallAgain }
Tube.prototype.render = function (api) {
  var contour = new Curve()
  contour.addCircle(0.4)
  contour.setNumSegments(kSegments)
  var along = new Curve()
  along.addLine(new Vector2(1, 0), new Vector2(1, 1))
  along.setNumSegments(kStrips)
  var base = new Frame3(), tip = new Frame3()
  base.setPosition(this.x, 0, this.z)
  base.setHeading(0, 1, 0)
  tip.setPosition(this.x + 0.5, 4, this.z)
  tip.setHeading(0.3, 1, 0)
  var p1 = new GenCylPoint(base), p2 = new GenCylPoint(tip)
  p1.setContour(contour)
  p2.setContour(contour)
  p1.addProfile(along)
  api.Color(kFillColor, 0.3 + 0.5 * ((this.x * 7 + this.z * 3) % 5) / 5, 0.55, 0.7, 1)
  api.genCylinder(p1, p2)
}

var side = Math.ceil(Math.sqrt(kTubes))
for (var i = 0; i < kTubes; i++) Engine.addModule(new Tube(1.2 * (i % side), 1.2 * Math.floor(i / side)))
