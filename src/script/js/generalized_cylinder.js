// Curve, GenCylPoint, Light and Material, and RenderAPI.genCylinder / setLight / setMaterial
// (paper Appendices D and G, docs/scriptal-api.md "3D"). The objects only describe: a Curve keeps
// its primitives as numbers, and genCylinder sends both control points to C++ once per call
// (__native.genCylinder), which tessellates them (src/geometry/generalized_cylinder.h) and records
// one Mesh in order with the calls before it. setLight and setMaterial append their CommandList
// calls (src/render/command_ops.h: Light, Material) as the other render calls do. Needs
// vector.js, frame.js, errors.js and render_api.js evaluated first.
(function () {
  "use strict";

  var opcodes = __decoOp;
  var OP_LIGHT = opcodes.Light, OP_MATERIAL = opcodes.Material;
  var MAX_LIGHTS = 8;  // render/lighting.h kMaxLights
  // The primitive kinds of a curve's description (src/script/mesh_natives.cpp reads them).
  var LINE = 0, LINE_TO = 1, BEZIER = 2, ARC = 3, CIRCLE = 4;
  var OPERANDS = [4, 2, 8, 2, 1];

  function isObject(v) { return typeof v === "object" && v !== null; }
  function isFrame(v) { return isObject(v) && typeof v.rx === "number"; }
  function num(v) { return v === undefined ? 0 : +v; }
  function finite(method, values) {
    for (var i = 0; i < values.length; i++)
      if (!isFinite(values[i])) throw new TypeError(method + ": a coordinate is NaN, infinite or missing");
    return values;
  }
  // A point given as a vector or a frame (its origin).
  function xy(p) { return isFrame(p) ? [p.px, p.py] : [num(p.x), num(p.y)]; }

  // Curve: lines, Béziers and arcs in the plane z = 0 (src/geometry/curve.h has the conventions).
  function Curve() {
    this.__primitives = [];  // per primitive: [kind, operands…]
    this.__segments = [];    // per primitive: its own count, 0 none
    this.__total = 0;        // setNumSegments(n); 0: the default
  }
  Curve.prototype.__add = function (method, kind, values) {
    finite("Curve." + method, values);
    this.__primitives.push([kind].concat(values));
    this.__segments.push(0);
    return this;
  };
  // addLine(point|frame) runs from the end of the curve to the point; addLine(p1, p2) from p1 to p2.
  Curve.prototype.addLine = function (a, b) {
    if (!isObject(a) || (b !== undefined && !isObject(b)))
      throw new TypeError("Curve.addLine takes (point|frame) or (point1, point2)");
    if (b === undefined) return this.__add("addLine", LINE_TO, xy(a));
    return this.__add("addLine", LINE, xy(a).concat(xy(b)));
  };
  // addBezier(frame1, frame2): from frame1's origin through its (0,1) and frame2's (0,-1) to its
  // origin, as RenderAPI.Bezier; addBezier(p1, p2, p3, p4): the control points.
  Curve.prototype.addBezier = function (a, b, c, d) {
    if (isFrame(a) && isFrame(b) && c === undefined)
      return this.__add("addBezier", BEZIER, [a.px, a.py, a.px + a.hx, a.py + a.hy, b.px - b.hx, b.py - b.hy, b.px, b.py]);
    if (isObject(a) && isObject(b) && isObject(c) && isObject(d))
      return this.__add("addBezier", BEZIER, xy(a).concat(xy(b), xy(c), xy(d)));
    throw new TypeError("Curve.addBezier takes (frame1, frame2) or (pt1, pt2, pt3, pt4)");
  };
  // addArc(radius, angle): from the end of the curve along its end tangent, as RenderAPI.Arc.
  Curve.prototype.addArc = function (radius, angle) {
    return this.__add("addArc", ARC, [+radius, +angle]);
  };
  // addCircle(radius): the circle about the origin, from (radius, 0) counter-clockwise.
  Curve.prototype.addCircle = function (radius) {
    return this.__add("addCircle", CIRCLE, [radius === undefined ? 1 : +radius]);
  };
  // setNumSegments(index, n): primitive `index` (in the order added) gets n segments;
  // setNumSegments(n): the curve's total, shared by the other primitives by length.
  Curve.prototype.setNumSegments = function (index, n) {
    var one = n === undefined, count = one ? +index : +n;
    if (!(count >= 1) || count !== Math.floor(count) || count > 1e6)
      throw new RangeError("Curve.setNumSegments: the number of segments must be a whole number from 1 to 1000000, not " + String(one ? index : n));
    if (one) {
      this.__total = count;
      return this;
    }
    var i = +index;
    if (!(i >= 0 && i < this.__primitives.length) || i !== Math.floor(i))
      throw new RangeError("Curve.setNumSegments: the curve has no primitive " + String(index) + " (it has " + this.__primitives.length + ")");
    this.__segments[i] = count;
    return this;
  };
  Curve.prototype.primitiveCount = function () { return this.__primitives.length; };
  // The description genCylinder sends: total, primitive count, per primitive kind, own count,
  // operands.
  Curve.prototype.__describe = function (out) {
    out.push(this.__total, this.__primitives.length);
    for (var i = 0; i < this.__primitives.length; i++) {
      var p = this.__primitives[i];
      out.push(p[0], this.__segments[i]);
      for (var k = 1; k <= OPERANDS[p[0]]; k++) out.push(p[k]);
    }
  };

  function isCurve(v) { return v instanceof Curve; }

  // GenCylPoint: a frame, a contour and profiles (Appendix G).
  function GenCylPoint(frame) {
    if (frame !== undefined && !isFrame(frame)) throw new TypeError("new GenCylPoint(frame): the argument is not a frame");
    this.frame = new Frame3(frame);
    this.contour = null;
    this.profiles = [];
  }
  GenCylPoint.prototype.setFrame = function (frame) {
    if (!isFrame(frame)) throw new TypeError("GenCylPoint.setFrame takes a frame");
    this.frame = new Frame3(frame);
    return this;
  };
  GenCylPoint.prototype.getFrame = function () { return new Frame3(this.frame); };
  GenCylPoint.prototype.setContour = function (curve) {
    if (curve !== null && !isCurve(curve)) throw new TypeError("GenCylPoint.setContour takes a Curve");
    this.contour = curve;
    return this;
  };
  // addProfile(curve[, distance]): a profile at the normalized distance along the contour (0 … 1).
  GenCylPoint.prototype.addProfile = function (curve, distance) {
    if (!isCurve(curve)) throw new TypeError("GenCylPoint.addProfile takes a Curve");
    var d = distance === undefined ? 0 : +distance;
    if (!(d >= 0 && d <= 1)) throw new RangeError("GenCylPoint.addProfile: the distance along the contour must be in [0, 1], not " + String(distance));
    this.profiles.push({ curve: curve, distance: d });
    return this;
  };
  GenCylPoint.prototype.clearProfiles = function () {
    this.profiles = [];
    return this;
  };

  function describePoint(p, out) {
    var f = p.frame;
    out.push(f.rx, f.ry, f.rz, f.hx, f.hy, f.hz, f.ux, f.uy, f.uz, f.px, f.py, f.pz);
    if (p.contour) {
      out.push(1);
      p.contour.__describe(out);
    } else {
      out.push(0);
    }
  }

  var proto = __decoRenderAPIPrototype;

  proto.genCylinder = function (p1, p2) {
    if (!(p1 instanceof GenCylPoint) || !(p2 instanceof GenCylPoint))
      throw new TypeError("RenderAPI.genCylinder takes two GenCylPoint objects");
    var f1 = p1.frame, f2 = p2.frame;
    var sum = f1.rx + f1.ry + f1.rz + f1.hx + f1.hy + f1.hz + f1.ux + f1.uy + f1.uz + f1.px + f1.py + f1.pz +
              f2.rx + f2.ry + f2.rz + f2.hx + f2.hy + f2.hz + f2.ux + f2.uy + f2.uz + f2.px + f2.py + f2.pz;
    if (!isFinite(sum)) return __decoNonFinite("RenderAPI.genCylinder");
    if (__decoRenderAPIDropping(this)) return;
    var out = [];
    describePoint(p1, out);
    describePoint(p2, out);
    out.push(p1.profiles.length);
    for (var i = 0; i < p1.profiles.length; i++) {
      out.push(p1.profiles[i].distance);
      p1.profiles[i].curve.__describe(out);
    }
    __decoRenderAPISelect(this);
    __native.genCylinder(new Float64Array(out));
  };

  function rgb(method, v, fallback) {
    if (v === undefined) return fallback;
    // An array is an object too: it is tested first.
    var c = Array.isArray(v) ? [num(v[0]), num(v[1]), num(v[2]), v[3] === undefined ? 1 : +v[3]]
          : isObject(v) ? [num(v.x), num(v.y), num(v.z), v.w === undefined ? 1 : +v.w] : null;
    if (c === null) throw new TypeError(method + " takes a colour as a vector (x, y, z[, w]) or an array [r, g, b[, a]]");
    return finite(method, c);
  }

  // Light: OpenGL-style, directional (setDirection: the way it shines) or a point (setPosition).
  function Light() {
    this.position = [0, 0, 1, 0];  // GL_POSITION: w = 0 shines from direction xyz
    this.ambient = [0, 0, 0, 1];
    this.diffuse = [1, 1, 1, 1];
    this.specular = [1, 1, 1, 1];
    this.attenuation = [1, 0, 0];
  }
  Light.prototype.setDirection = function (x, y, z) {
    var d = finite("Light.setDirection", isObject(x) ? [num(x.x), num(x.y), num(x.z)] : [+x, +y, num(z)]);
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) throw new RangeError("Light.setDirection: the direction is zero");
    this.position = [-d[0], -d[1], -d[2], 0];
    return this;
  };
  Light.prototype.setPosition = function (x, y, z) {
    var p = finite("Light.setPosition", isObject(x) ? [num(x.x), num(x.y), num(x.z)] : [+x, +y, num(z)]);
    this.position = [p[0], p[1], p[2], 1];
    return this;
  };
  Light.prototype.setAmbient = function (c) { this.ambient = rgb("Light.setAmbient", c); return this; };
  Light.prototype.setDiffuse = function (c) { this.diffuse = rgb("Light.setDiffuse", c); return this; };
  Light.prototype.setSpecular = function (c) { this.specular = rgb("Light.setSpecular", c); return this; };
  // setAttenuation(constant, linear, quadratic): a point light fades by 1 / (c + l d + q d²).
  Light.prototype.setAttenuation = function (c, l, q) {
    var a = finite("Light.setAttenuation", [+c, num(l), num(q)]);
    if (a[0] < 0 || a[1] < 0 || a[2] < 0 || a[0] + a[1] + a[2] === 0)
      throw new RangeError("Light.setAttenuation: the factors must be ≥ 0 and not all 0");
    this.attenuation = a;
    return this;
  };

  // Material: OpenGL's glMaterial (its defaults), for setMaterial(kFront | kBack | kFrontAndBack, m).
  function Material() {
    this.ambient = [0.2, 0.2, 0.2, 1];
    this.diffuse = [0.8, 0.8, 0.8, 1];
    this.specular = [0, 0, 0, 1];
    this.emission = [0, 0, 0, 1];
    this.shininess = 0;
  }
  Material.prototype.setAmbient = function (c) { this.ambient = rgb("Material.setAmbient", c); return this; };
  Material.prototype.setDiffuse = function (c) { this.diffuse = rgb("Material.setDiffuse", c); return this; };
  Material.prototype.setSpecular = function (c) { this.specular = rgb("Material.setSpecular", c); return this; };
  Material.prototype.setEmission = function (c) { this.emission = rgb("Material.setEmission", c); return this; };
  Material.prototype.setShininess = function (s) {
    s = +s;
    if (!(s >= 0 && s <= 128)) throw new RangeError("Material.setShininess: the exponent must be in [0, 128], not " + String(s));
    this.shininess = s;
    return this;
  };

  proto.setLight = function (index, light) {
    var i = +index;
    if (!(i >= 0 && i < MAX_LIGHTS) || i !== Math.floor(i))
      throw new RangeError("RenderAPI.setLight: light index " + String(index) + " is out of range (0 to " + (MAX_LIGHTS - 1) + ")");
    if (!(light instanceof Light)) throw new TypeError("RenderAPI.setLight takes (index, light), a Light object");
    var values = [i].concat(light.position, light.ambient.slice(0, 3), light.diffuse.slice(0, 3),
                            light.specular.slice(0, 3), light.attenuation);
    __decoRenderAPIEmit(this, OP_LIGHT, values);
  };
  // setMaterial(face, material); setMaterial(face, null) goes back to the fill colour.
  proto.setMaterial = function (face, material) {
    var f = face === kFront ? 0 : face === kBack ? 1 : face === kFrontAndBack ? 2 : -1;
    if (f < 0) throw new TypeError("RenderAPI.setMaterial: the face must be kFront, kBack or kFrontAndBack");
    if (material !== null && !(material instanceof Material))
      throw new TypeError("RenderAPI.setMaterial takes (face, material), a Material object or null");
    var m = material || new Material();
    var values = [f, material ? 1 : 0].concat(m.ambient, m.diffuse, m.specular, m.emission, [m.shininess]);
    __decoRenderAPIEmit(this, OP_MATERIAL, values);
  };

  globalThis.Curve = Curve;
  globalThis.GenCylPoint = GenCylPoint;
  globalThis.Light = Light;
  globalThis.Material = Material;
})();
