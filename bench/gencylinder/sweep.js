// bench/gencylinder: the scriptal side — CYLINDERS generalized cylinders of a 128-segment circle
// along bent axes, 64 strips each (16,384 triangles a call), drawn by one module's render.
// gencylinder_bench.cpp sweeps the same contours along the same axes in plain C++.
var CYLINDERS = 120
var contour = new Curve()
contour.addCircle(0.2)
contour.setNumSegments(128)
var profile = new Curve()
profile.addLine(new Vector2(1, 0), new Vector2(1, 1))
profile.setNumSegments(64)

function Sweep() {}
Sweep.prototype.produce = function () { return kDontCallAgain }
Sweep.prototype.render = function (api) {
  for (var i = 0; i < CYLINDERS; i++) {
    var a = new Frame3()
    a.setPosition(i % 12, Math.floor(i / 12), 0)
    var b = new Frame3()
    b.setPosition(i % 12 + 0.5, Math.floor(i / 12) + 1, 0.5)
    b.setHeading(1, 1, 1)
    var p1 = new GenCylPoint(a)
    p1.setContour(contour)
    p1.addProfile(profile)
    api.genCylinder(p1, new GenCylPoint(b))
  }
}
Engine.addModule(new Sweep())
