// nan-coordinates.js — a NaN coordinate is not fatal (docs/scriptal-api.md "NaN coordinates").
//
// Flash's Deco tools draw with NaN or undefined numbers now and then (state not set yet,
// rotateDeg(undefined)), and Flash drops those shapes. OpenDeco does the same: a RenderAPI or
// Geometry call with a NaN, infinite or missing number draws nothing — a transform's drops
// what is drawn under it, up to its popMatrix — and the run goes on, with one warning per run
// naming the file:line of the first such call. `deco run --strict` makes it an error instead.
//
// A row of five petals: the third has no angle yet (undefined), so its frame is NaN and it is
// dropped; the run prints one warning at the Circle line below.
//
// Run: deco run scriptals/api/nan-coordinates.js -o nan-coordinates.svg
//      deco run scriptals/api/nan-coordinates.js --strict    (the same call is an error)

var angles = [0, -20, undefined, -60, -80]

function Petals() {}
Petals.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.3, 0.2, 0.1)
  api.Color(kFillColor, 0.95, 0.6, 0.2)
  for (var i = 0; i < angles.length; i++) {
    var f = new Frame2()
    f.setPosition(3 * i, 0)
    f.rotateDeg(angles[i])               // undefined: every number of the frame is NaN
    api.Circle(f, 1)                     // the third circle is dropped, with the warning
    api.Line(f)                          // and so is its stalk (silently: one warning a run)
  }
  api.Color(kFillColor, 0.2, 0.5, 0.2)
  api.Polygon([new Vector2(-1.5, -1.5), new Vector2(13.5, -1.5), new Vector2(13.5, -2), new Vector2(-1.5, -2)])
}
Engine.addModule(new Petals())
