// cga-shape.js — CGA shapes in a scriptal (paper Section 9.1.4, Listing 4): BoxShape, a box
// that splits itself (Subdiv) and gives its side faces (Comp), and Face, "similar to boxes with
// one component of size set to 0". Shared with Engine.evalFile by scriptals/paper/cga-box.js
// (the listing's own demonstration) and scriptals/3d/building.js (a building grown by CGA rules);
// those files make the shapes modules and say what their rules are.
//
// BoxShape is Listing 4 as printed, with three slips fixed (each marked "fix" below):
//   - Subdiv adds `new Shape(...)`, a name the listing never defines: the remainder is a shape
//     of this box's own kind, `new this.constructor(...)` (a BoxShape, or a rule derived from it);
//   - it ends with `return shape`, an undefined name: it returns that remainder, so a rule can
//     give it state of its own;
//   - Comp walks this.pos around the box (x, then z, then back in x) and leaves it at the back
//     corner: it walks back in z at the end, so a box is where it was after Comp.
// `this.pos + vec` and `this.size - vec` are Vector3 operators (the operator rewrite). Face copies
// the pos it is given, since Comp moves this.pos on after each face.
//
// Coordinates: y up. A box is the region pos … pos + size (sizes positive). A face spans two
// edge vectors from its corner pos: u along the ground (its width) and v up (its height; for a
// face lying flat, v runs along z). Its front, the side its normal v × u points to, faces out
// of the box it came from: the listing's side faces go round the box front (z = pos.z), right
// (x = pos.x + size.x), back and left, each seen from outside with u running from right to left.

function BoxShape(pos, size) {
  this.pos = pos
  this.size = size
}

BoxShape.prototype.Subdiv = function (vec) {
  var shape = new this.constructor(this.pos + vec, this.size - vec)   // fix: was new Shape(…)
  Engine.addModule(shape)
  if (vec.x > 0) this.size.x = vec.x
  else if (vec.y > 0) this.size.y = vec.y
  else if (vec.z > 0) this.size.z = vec.z
  return shape   // fix: the listing returns `shape` without defining it
}

BoxShape.prototype.Comp = function () {
  var f = new Array(4)
  f[0] = new Face(this.pos, new Vector3(this.size.x, this.size.y, 0))
  this.pos.x += this.size.x
  f[1] = new Face(this.pos, new Vector3(0, this.size.y, this.size.z))
  this.pos.z += this.size.z
  f[2] = new Face(this.pos, new Vector3(-this.size.x, this.size.y, 0))
  this.pos.x -= this.size.x
  f[3] = new Face(this.pos, new Vector3(0, this.size.y, -this.size.z))
  this.pos.z -= this.size.z   // fix: back where it started
  return f // side faces
}

// The top and the bottom, facing up and down.
BoxShape.prototype.top = function () {
  return new Face(this.pos + new Vector3(0, this.size.y, 0), new Vector3(this.size.x, 0, this.size.z))
}
BoxShape.prototype.bottom = function () {
  return Face.span(this.pos, new Vector3(0, 0, this.size.z), new Vector3(this.size.x, 0, 0))
}

// The box as a closed solid: its side faces, top and bottom.
BoxShape.prototype.renderSolid = function (api) {
  var faces = this.Comp()
  faces.push(this.top(), this.bottom())
  for (var i = 0; i < faces.length; i++) faces[i].render(api)
}

// Face(pos, size): size has one zero component; its y component (or, for a face lying flat, its
// z component) is v, the other non-zero one u.
function Face(pos, size) {
  this.pos = new Vector3(pos)
  var v = size.y != 0 ? new Vector3(0, size.y, 0) : new Vector3(0, 0, size.z)
  this.u = new Vector3(size.x, 0, size.y != 0 ? size.z : 0)
  this.v = v
}

// The face with corner pos and edges u and v given as vectors (any directions).
Face.span = function (pos, u, v) {
  var f = Object.create(Face.prototype)
  f.pos = new Vector3(pos)
  f.u = new Vector3(u)
  f.v = new Vector3(v)
  return f
}

Face.prototype.width = function () { return this.u.length() }
Face.prototype.height = function () { return this.v.length() }
Face.prototype.normal = function () { return this.v.cross(this.u).normalize() }

// The point a along u and b along v (distances) from the corner.
Face.prototype.at = function (a, b) {
  return this.pos + this.u * (a / this.width()) + this.v * (b / this.height())
}

// The corners counter-clockwise seen from the front: pos, pos + v, pos + v + u, pos + u.
Face.prototype.corners = function () {
  return [this.pos, this.pos + this.v, this.pos + this.v + this.u, this.pos + this.u]
}

Face.prototype.render = function (api) {
  api.Polygon(this.corners())
}

// CGA's split: the face cut across its axis "u" (the width) or "v" (the height) into pieces of
// the given lengths, in order from the corner; what the lengths leave over is one more piece.
// Lengths beyond the face are cut short.
Face.prototype.split = function (axis, lengths) {
  var along = axis == "u" ? this.u : this.v, other = axis == "u" ? this.v : this.u
  var extent = along.length(), done = 0, pieces = []
  for (var i = 0; i <= lengths.length && done < extent - 1e-9; i++) {
    var l = i < lengths.length ? Math.min(lengths[i], extent - done) : extent - done
    var start = this.pos + along * (done / extent), edge = along * (l / extent)
    pieces.push(axis == "u" ? Face.span(start, edge, other) : Face.span(start, other, edge))
    done += l
  }
  return pieces
}

// CGA's repeat: the face cut along an axis into equal pieces as close to `length` as fit.
Face.prototype.repeat = function (axis, length) {
  var extent = (axis == "u" ? this.u : this.v).length()
  var n = Math.max(1, Math.round(extent / length)), lengths = []
  for (var i = 0; i < n - 1; i++) lengths.push(extent / n)
  return this.split(axis, lengths)
}

// The face shrunk by mu at both ends of u and by mv at both ends of v (mv defaults to mu).
Face.prototype.inset = function (mu, mv) {
  if (mv === undefined) mv = mu
  var w = this.width(), h = this.height()
  return Face.span(this.at(mu, mv), this.u * ((w - 2 * mu) / w), this.v * ((h - 2 * mv) / h))
}

// The face moved by d along its normal.
Face.prototype.offset = function (d) {
  return Face.span(this.pos + this.normal() * d, this.u, this.v)
}

// The prism swept from the face by d along its normal: the cap (the face moved by d) and the
// four sides, bottom, right, top, left. With d > 0 a slab standing out (a ledge, a sill), every
// face looking out; with d < 0 a recess (a window opening), the sides looking into the opening
// and the cap, its back, looking out.
Face.prototype.extrude = function (d) {
  var n = this.normal() * d, u = this.u, v = this.v, p = this.pos
  return {
    cap: this.offset(d),
    sides: [Face.span(p, u, n), Face.span(p + u, v, n), Face.span(p + u + v, u * -1, n), Face.span(p + v, v * -1, n)],
  }
}

// The prism drawn: cap and sides.
Face.prototype.renderExtruded = function (api, d) {
  var prism = this.extrude(d)
  prism.cap.render(api)
  for (var i = 0; i < 4; i++) prism.sides[i].render(api)
}
