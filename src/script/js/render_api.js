// RenderAPI (paper Appendix D, docs/scriptal-api.md "RenderAPI additions"): the scriptal-facing
// render calls. Each call is normalised to one form per primitive and appended to the shared
// command buffer __decoCmd (the encoding of src/render/command_list.h; __decoCmdHead = [length,
// string count]); C++ decodes it after each module's render, or when the buffer fills. Coordinates
// are checked here, so a NaN is reported at the scriptal's own line (__decoNonFinite, errors.js: an
// error when strict, else the call is dropped with one warning per run). A dropped transform
// drops the primitives drawn under it too, up to the popMatrix that removes it or a
// loadIdentity, as a renderer multiplying by NaN draws nothing.
//
// Conventions: a primitive without a frame or point sits at the origin of the current
// transform; a frame given for a Line or Bézier contributes its origin and its (0,1,0) point
// (a Bézier's second frame its origin and its (0,-1,0) point); Arc starts at the origin with
// centre (radius, 0). translate moves along the axes of the frame's parent (unrotated),
// translateRel along the current, rotated axes; rotate/scale/setFrame compose locally.
(function () {
  "use strict";

  // The CommandList opcodes, from their one table (src/render/command_ops.h) at boot.
  var opcodes = __decoOp;
  var OP_LINE = opcodes.Line, OP_CIRCLE = opcodes.Circle, OP_POINT = opcodes.Point,
      OP_POLYGON = opcodes.Polygon, OP_ARC = opcodes.Arc, OP_BEZIER = opcodes.Bezier,
      OP_MULT = opcodes.MultMatrix, OP_IDENTITY = opcodes.LoadIdentity,
      OP_PUSH = opcodes.PushMatrix, OP_POP = opcodes.PopMatrix, OP_COLOR = opcodes.Color,
      OP_WIDTH = opcodes.LineWidth, OP_PARAM = opcodes.SetParameter,
      OP_BEGIN_INSTANCE = opcodes.BeginInstance, OP_END_INSTANCE = opcodes.EndInstance,
      OP_DRAW_INSTANCE = opcodes.DrawInstance, OP_BEGIN_MODULE = opcodes.BeginModule,
      OP_END_MODULE = opcodes.EndModule, OP_TRANSLATE = opcodes.Translate, OP_SINK = opcodes.Sink,
      OP_IMAGE = opcodes.Image, OP_LINE_2D = opcodes.Line2D, OP_MULT_2D = opcodes.MultMatrix2D;

  var is = Object.is;
  var cmd = __decoCmd, head = __decoCmdHead, strings = __decoCmdStrings, capacity = cmd.length;
  var degreesToRadians = Math.PI / 180;

  // The sink the calls go to: 0 the engine's RenderAPI target, k environment k - 1 (each
  // environment object is a RenderAPIObject of its own sink). head[2] is the sink the buffer's
  // last calls go to; a change is marked in the stream (OP_SINK) and counted in head[3].
  //
  // An environment learns whose geometry arrives (beginModule(id) … endModule) when a module
  // draws into it during its produce, render or environment<Name> call: the engine.js loops
  // name the module (__decoSetCurrentModule), and its first call into each environment opens
  // it there; the next module (or none) closes what was opened.
  var moduleId = 0, begun = [], anyBegun = false;
  function select(sink) {
    var i = head[0];
    if (i + 2 > capacity) { __native.flush(); i = head[0]; }
    cmd[i] = OP_SINK; cmd[i + 1] = sink;
    head[0] = i + 2;
    head[2] = sink;
    head[3] = head[3] + 1;
    if (sink !== 0 && moduleId !== 0 && begun[sink] !== moduleId) beginModuleIn(sink, moduleId);
  }
  // Opens module `id` in the selected environment `sink`.
  function beginModuleIn(sink, id) {
    var i = reserve(2);
    cmd[i] = OP_BEGIN_MODULE; cmd[i + 1] = id;
    head[0] = i + 2;
    depth[sink] = 0;  // beginModule resets the environment's transform
    clearDropped(sink);
    begun[sink] = id;
    anyBegun = true;
  }
  function setCurrentModule(id) {
    if (anyBegun) {
      moduleId = 0;
      for (var s = 1; s < begun.length; s++) {
        if (!begun[s]) continue;
        if (head[2] !== s) select(s);
        emitSimple(OP_END_MODULE);
        begun[s] = 0;
      }
      anyBegun = false;
      select(0);
    }
    moduleId = id;
  }

  function reserve(n) {
    if (head[0] + n > capacity) __native.flush();
    return head[0];
  }

  function isObject(v) { return typeof v === "object" && v !== null; }
  function isFrame(v) { return typeof v === "object" && v !== null && typeof v.rx === "number"; }
  function isVector(v) { return typeof v === "object" && v !== null && typeof v.x === "number"; }

  function bad(method) { __decoNonFinite("RenderAPI." + method); }

  // Per sink: the pushMatrix depth, and the depth at which a dropped transform took effect
  // (undefined: none); `poisoned` counts the sinks that have one.
  var depth = [], droppedAt = [], poisoned = 0;
  function badTransform(method) {
    bad(method);
    var s = head[2];
    if (droppedAt[s] === undefined) { droppedAt[s] = depth[s] | 0; poisoned++; }
  }
  function underDroppedTransform() { return poisoned !== 0 && droppedAt[head[2]] !== undefined; }
  function clearDropped(s) {
    if (droppedAt[s] !== undefined) { droppedAt[s] = undefined; poisoned--; }
  }
  function push() {
    emitSimple(OP_PUSH);
    depth[head[2]] = (depth[head[2]] | 0) + 1;
  }
  function pop() {
    emitSimple(OP_POP);
    var s = head[2], d = Math.max((depth[s] | 0) - 1, 0);
    depth[s] = d;
    if (d < droppedAt[s]) clearDropped(s);
  }
  function num(v) { return v === undefined ? 0 : +v; }

  // Points given as vectors or as frames (a frame's origin).
  function px(p) { return isFrame(p) ? p.px : num(p.x); }
  function py(p) { return isFrame(p) ? p.py : num(p.y); }
  function pz(p) { return isFrame(p) ? p.pz : num(p.z); }

  // Performance: the hot emitters and the dispatch of the overloaded calls are kept small and
  // shallow (JSC inlines only four calls deep, counting the scriptal's own) so that they inline
  // into the scriptal's call site: the hot emitters do reserve()'s test themselves, and
  // `c = cmd` resolves the closure variable once instead of at every store.
  // A line with both z +0 goes in the planar form (Object.is tells +0 from -0).
  function emitLine(ax, ay, az, bx, by, bz) {
    if (is(az, 0) && is(bz, 0)) return emitLine2D(ax, ay, bx, by);
    if (!isFinite(ax + ay + az + bx + by + bz)) return bad("Line");
    if (underDroppedTransform()) return;
    var i = head[0], c = cmd;
    if (i + 7 > capacity) { __native.flush(); i = head[0]; }
    c[i] = OP_LINE; c[i + 1] = ax; c[i + 2] = ay; c[i + 3] = az;
    c[i + 4] = bx; c[i + 5] = by; c[i + 6] = bz;
    head[0] = i + 7;
  }
  function emitLine2D(ax, ay, bx, by) {
    if (!isFinite(ax + ay + bx + by)) return bad("Line");
    if (underDroppedTransform()) return;
    var i = head[0], c = cmd;
    if (i + 5 > capacity) { __native.flush(); i = head[0]; }
    c[i] = OP_LINE_2D; c[i + 1] = ax; c[i + 2] = ay; c[i + 3] = bx; c[i + 4] = by;
    head[0] = i + 5;
  }

  function emitMatrix(rx, ry, rz, hx, hy, hz, ux, uy, uz, tx, ty, tz, method) {
    if (!isFinite(rx + ry + rz + hx + hy + hz + ux + uy + uz + tx + ty + tz)) return badTransform(method);
    var i = reserve(13);
    cmd[i] = OP_MULT;
    cmd[i + 1] = rx; cmd[i + 2] = ry; cmd[i + 3] = rz;
    cmd[i + 4] = hx; cmd[i + 5] = hy; cmd[i + 6] = hz;
    cmd[i + 7] = ux; cmd[i + 8] = uy; cmd[i + 9] = uz;
    cmd[i + 10] = tx; cmd[i + 11] = ty; cmd[i + 12] = tz;
    head[0] = i + 13;
  }
  // emitMatrix of the frame's 12 numbers, written out (no 13-argument call); a frame whose z
  // parts are the identity's (+0, up (0, 0, 1)) as the six of MultMatrix2D.
  function emitFrame(f, method) {
    if (f.uz === 1 && is(f.rz, 0) && is(f.hz, 0) && is(f.ux, 0) && is(f.uy, 0) && is(f.pz, 0))
      return emitFrame2D(f.rx, f.ry, f.hx, f.hy, f.px, f.py, method);
    var rx = f.rx, ry = f.ry, rz = f.rz, hx = f.hx, hy = f.hy, hz = f.hz;
    var ux = f.ux, uy = f.uy, uz = f.uz, tx = f.px, ty = f.py, tz = f.pz;
    if (!isFinite(rx + ry + rz + hx + hy + hz + ux + uy + uz + tx + ty + tz)) return badTransform(method);
    var i = head[0], c = cmd;
    if (i + 13 > capacity) { __native.flush(); i = head[0]; }
    c[i] = OP_MULT;
    c[i + 1] = rx; c[i + 2] = ry; c[i + 3] = rz;
    c[i + 4] = hx; c[i + 5] = hy; c[i + 6] = hz;
    c[i + 7] = ux; c[i + 8] = uy; c[i + 9] = uz;
    c[i + 10] = tx; c[i + 11] = ty; c[i + 12] = tz;
    head[0] = i + 13;
  }
  function emitFrame2D(rx, ry, hx, hy, tx, ty, method) {
    if (!isFinite(rx + ry + hx + hy + tx + ty)) return badTransform(method);
    var i = head[0], c = cmd;
    if (i + 7 > capacity) { __native.flush(); i = head[0]; }
    c[i] = OP_MULT_2D;
    c[i + 1] = rx; c[i + 2] = ry; c[i + 3] = hx; c[i + 4] = hy; c[i + 5] = tx; c[i + 6] = ty;
    head[0] = i + 7;
  }
  function emitSimple(op) {
    var i = head[0];
    if (i + 1 > capacity) { __native.flush(); i = head[0]; }
    cmd[i] = op;
    head[0] = i + 1;
  }
  function emitString(op, s) {
    var i = reserve(2), n = head[1];
    strings[n] = String(s);
    head[1] = n + 1;
    cmd[i] = op; cmd[i + 1] = n;
    head[0] = i + 2;
  }

  function RenderAPIObject(sink) {
    this.__instances = new Set();
    this.__sink = sink | 0;
  }
  var proto = RenderAPIObject.prototype;

  proto.Line = function (a, b, c, d, e, f) {
    if (this.__sink !== head[2]) select(this.__sink);
    var n = arguments.length;
    if (n === 0) return emitLine2D(0, 0, 0, 1);
    if (n === 1) return lineFromFrame(a);
    if (n === 2) return lineBetween(a, b);
    if (n === 4) return emitLine2D(+a, +b, +c, +d);
    if (n === 6) return emitLine(+a, +b, +c, +d, +e, +f);
    throw new TypeError("RenderAPI.Line takes (), (frame), (frame1, frame2), (point1, point2), (x1, y1, x2, y2) or (x1, y1, z1, x2, y2, z2)");
  };
  // A frame: its origin to its (0,1,0).
  function lineFromFrame(a) {
    if (!isFrame(a)) throw new TypeError("RenderAPI.Line(frame): the argument is not a frame");
    return emitLine(a.px, a.py, a.pz, a.px + a.hx, a.py + a.hy, a.pz + a.hz);
  }
  function lineBetween(a, b) {
    // Points that are not objects take the generic path (which also words their TypeErrors).
    if (typeof a !== "object" || a === null || typeof b !== "object" || b === null)
      return emitLine(px(a), py(a), pz(a), px(b), py(b), pz(b));
    var ax, ay, az, bx, by, bz;
    if (isFrame(a)) { ax = a.px; ay = a.py; az = a.pz; } else { ax = num(a.x); ay = num(a.y); az = num(a.z); }
    if (isFrame(b)) { bx = b.px; by = b.py; bz = b.pz; } else { bx = num(b.x); by = num(b.y); bz = num(b.z); }
    return emitLine(ax, ay, az, bx, by, bz);
  }

  proto.Circle = function (a, b) {
    if (this.__sink !== head[2]) select(this.__sink);
    var n = arguments.length;
    if (n === 2 && isFrame(a)) return circleInFrame(this, a, b);
    if (n === 0) return emitCircle(0, 0, 0, 1);
    if (n === 1) return emitCircle(0, 0, 0, +a);
    if (n === 2) return circleAt(a, b);
    if (n === 4) return emitCircle(+a, +b, +arguments[2], +arguments[3]);
    throw new TypeError("RenderAPI.Circle takes (), (radius) or (frame|point, radius)");
  };
  function circleInFrame(api, frame, r) {
    push();
    emitFrame(frame, "Circle");
    api.Circle(0, 0, 0, +r);
    pop();
  }
  function circleAt(p, r) {
    var x, y, z;
    if (isFrame(p)) { x = p.px; y = p.py; z = p.pz; } else { x = num(p.x); y = num(p.y); z = num(p.z); }
    return emitCircle(x, y, z, +r);
  }
  function emitCircle(x, y, z, r) {
    if (!isFinite(x + y + z + r)) return bad("Circle");
    if (underDroppedTransform()) return;
    var i = head[0], c = cmd;
    if (i + 5 > capacity) { __native.flush(); i = head[0]; }
    c[i] = OP_CIRCLE; c[i + 1] = x; c[i + 2] = y; c[i + 3] = z; c[i + 4] = r;
    head[0] = i + 5;
  }

  proto.Point = function (a, b, c) {
    if (this.__sink !== head[2]) select(this.__sink);
    var x, y, z;
    if (isFrame(a)) { x = a.px; y = a.py; z = a.pz; }
    else if (isObject(a)) { x = num(a.x); y = num(a.y); z = num(a.z); }
    else { x = +a; y = +b; z = num(c); }
    if (!isFinite(x + y + z)) return bad("Point");
    if (underDroppedTransform()) return;
    var i = reserve(4);
    cmd[i] = OP_POINT; cmd[i + 1] = x; cmd[i + 2] = y; cmd[i + 3] = z;
    head[0] = i + 4;
  };

  proto.Polygon = function (points, count) {
    if (this.__sink !== head[2]) select(this.__sink);
    if (!points || typeof points.length !== "number")
      throw new TypeError("RenderAPI.Polygon takes an array of points");
    var n = count === undefined ? points.length : Math.min(count >>> 0, points.length);
    if (2 + 3 * n > capacity) throw new RangeError("RenderAPI.Polygon: too many points (" + n + ")");
    var i = reserve(2 + 3 * n);
    for (var k = 0; k < n; k++) {
      var p = points[k], x = px(p), y = py(p), z = pz(p);
      if (!isFinite(x + y + z)) return bad("Polygon");  // nothing is committed before head[0] is set
      cmd[i + 2 + 3 * k] = x; cmd[i + 3 + 3 * k] = y; cmd[i + 4 + 3 * k] = z;
    }
    if (underDroppedTransform()) return;
    cmd[i] = OP_POLYGON; cmd[i + 1] = n;
    head[0] = i + 2 + 3 * n;
  };

  proto.Arc = function (radius, angle) {
    if (this.__sink !== head[2]) select(this.__sink);
    var r = +radius, a = +angle;
    if (!isFinite(r + a)) return bad("Arc");
    if (underDroppedTransform()) return;
    var i = reserve(3);
    cmd[i] = OP_ARC; cmd[i + 1] = r; cmd[i + 2] = a;
    head[0] = i + 3;
  };

  proto.Bezier = function (a, b, c, d, e, f) {
    if (this.__sink !== head[2]) select(this.__sink);
    var p = [];
    var mint = 0, maxt = 1;
    if (isFrame(a) && isFrame(b)) {
      p = [a.px, a.py, a.pz, a.px + a.hx, a.py + a.hy, a.pz + a.hz,
           b.px - b.hx, b.py - b.hy, b.pz - b.hz, b.px, b.py, b.pz];
      if (c !== undefined) mint = +c;
      if (d !== undefined) maxt = +d;
    } else if (isObject(a) && isObject(b) && isObject(c) && isObject(d)) {
      p = [px(a), py(a), pz(a), px(b), py(b), pz(b), px(c), py(c), pz(c), px(d), py(d), pz(d)];
      if (e !== undefined) mint = +e;
      if (f !== undefined) maxt = +f;
    } else {
      throw new TypeError("RenderAPI.Bezier takes (frame1, frame2[, mint, maxt]) or (pt1, pt2, pt3, pt4[, mint, maxt])");
    }
    var sum = mint + maxt;
    for (var k = 0; k < 12; k++) sum += p[k];
    if (!isFinite(sum)) return bad("Bezier");
    if (underDroppedTransform()) return;
    var i = reserve(15);
    cmd[i] = OP_BEZIER;
    for (k = 0; k < 12; k++) cmd[i + 1 + k] = p[k];
    cmd[i + 13] = mint; cmd[i + 14] = maxt;
    head[0] = i + 15;
  };

  // Transforms.
  function vec3(a, b, c, fill) {
    if (isObject(a)) return [num(a.x), num(a.y), a.z === undefined ? fill : +a.z];
    return [+a, b === undefined ? +a : +b, c === undefined ? fill : +c];
  }

  proto.translate = function (a, b, c) {
    if (this.__sink !== head[2]) select(this.__sink);
    var v = isObject(a) ? [num(a.x), num(a.y), num(a.z)] : [+a, num(b), num(c)];
    if (!isFinite(v[0] + v[1] + v[2])) return badTransform("translate");
    var i = reserve(4);
    cmd[i] = OP_TRANSLATE; cmd[i + 1] = v[0]; cmd[i + 2] = v[1]; cmd[i + 3] = v[2];
    head[0] = i + 4;
  };
  proto.translateRel = function (a, b, c) {
    if (this.__sink !== head[2]) select(this.__sink);
    var v = isObject(a) ? [num(a.x), num(a.y), num(a.z)] : [+a, num(b), num(c)];
    emitMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1, v[0], v[1], v[2], "translateRel");
  };
  proto.scale = function (a, b, c) {
    if (this.__sink !== head[2]) select(this.__sink);
    var s = arguments.length === 1 && !isObject(a) ? [+a, +a, +a] : vec3(a, b, c, 1);
    emitMatrix(s[0], 0, 0, 0, s[1], 0, 0, 0, s[2], 0, 0, 0, "scale");
  };
  // rotate(degrees[, ax, ay, az]): Frame.rotateDeg's sign about any axis (default z): clockwise
  // seen from the axis's tip, the heading (0, 1) turning to (sin a, cos a); the matrix below is
  // the right-hand rule's, hence the negated angle.
  proto.rotate = function (degrees, ax, ay, az) {
    if (this.__sink !== head[2]) select(this.__sink);
    var x = 0, y = 0, z = 1;
    if (arguments.length >= 4) { x = +ax; y = +ay; z = +az; }
    var l = Math.sqrt(x * x + y * y + z * z);
    if (!(l > 0)) throw new TypeError("RenderAPI.rotate: the axis is zero or not a number");
    x /= l; y /= l; z /= l;
    var r = -degrees * degreesToRadians, co = Math.cos(r), si = Math.sin(r), t = 1 - co;
    emitMatrix(t * x * x + co, t * x * y + si * z, t * x * z - si * y,
               t * x * y - si * z, t * y * y + co, t * y * z + si * x,
               t * x * z + si * y, t * y * z - si * x, t * z * z + co, 0, 0, 0, "rotate");
  };
  proto.setFrame = function (frame) {
    if (this.__sink !== head[2]) select(this.__sink);
    if (!isFrame(frame)) throw new TypeError("RenderAPI.setFrame takes a frame");
    emitFrame(frame, "setFrame");
  };
  proto.getFrame = function () {
    var m = __native.currentFrame(this.__sink), f = new Frame2();
    f.rx = m[0]; f.ry = m[1]; f.rz = m[2]; f.hx = m[3]; f.hy = m[4]; f.hz = m[5];
    f.ux = m[6]; f.uy = m[7]; f.uz = m[8]; f.px = m[9]; f.py = m[10]; f.pz = m[11];
    return f;
  };
  proto.loadIdentity = function () {
    if (this.__sink !== head[2]) select(this.__sink);
    emitSimple(OP_IDENTITY);
    clearDropped(head[2]);
  };
  proto.pushMatrix = function () {
    if (this.__sink !== head[2]) select(this.__sink);
    push();
  };
  proto.popMatrix = function () {
    if (this.__sink !== head[2]) select(this.__sink);
    pop();
  };

  // Style: Color(kind, r, g, b[, a]) and Color(kind, vector[, a]) set that colour; without a
  // kind, Color(r, g, b[, a]) and Color(vector[, a]) set the stroke and the fill colour (the
  // shipped vine draws its stems with Color(r, g, b), then Line). Four numbers are (kind, r, g, b)
  // when the first is kStrokeColor or kFillColor (0 or 1), else (r, g, b, a).
  proto.Color = function (a, b, c, d, e) {
    if (this.__sink !== head[2]) select(this.__sink);
    var n = arguments.length, both = false, kind, r, g, bl, al = 1;
    if (isObject(a)) { both = true; r = a.x; g = a.y; bl = a.z; if (b !== undefined) al = +b; }
    else if (isObject(b)) { kind = +a; r = b.x; g = b.y; bl = b.z; if (c !== undefined) al = +c; }
    else if (n === 3 || (n === 4 && +a !== kStrokeColor && +a !== kFillColor)) {
      both = true; r = a; g = b; bl = c; if (n === 4) al = +d;
    } else { kind = +a; r = b; g = c; bl = d; if (e !== undefined) al = +e; }
    r = +r; g = +g; bl = +bl;
    if (!isFinite(r + g + bl + al)) return bad("Color");
    if (!both && kind !== kStrokeColor && kind !== kFillColor)
      throw new TypeError("RenderAPI.Color: the kind must be kStrokeColor or kFillColor");
    if (both || kind === kStrokeColor) emitColor(kStrokeColor, r, g, bl, al);
    if (both || kind === kFillColor) emitColor(kFillColor, r, g, bl, al);
  };
  function emitColor(kind, r, g, b, a) {
    var i = reserve(6);
    cmd[i] = OP_COLOR; cmd[i + 1] = kind; cmd[i + 2] = r; cmd[i + 3] = g; cmd[i + 4] = b; cmd[i + 5] = a;
    head[0] = i + 6;
  }
  proto.lineWidth = function (w) {
    if (this.__sink !== head[2]) select(this.__sink);
    w = +w;
    if (!(w >= 0) || !isFinite(w)) throw new TypeError("RenderAPI.lineWidth takes a width ≥ 0");
    var i = reserve(2);
    cmd[i] = OP_WIDTH; cmd[i + 1] = w;
    head[0] = i + 2;
  };

  proto.setParameter = function (type, value, group) {
    if (this.__sink !== head[2]) select(this.__sink);
    var key = __decoConstant(type, "RenderAPI.setParameter");
    var v = typeof value === "number" ? value : typeof value === "boolean" ? +value :
            typeof value === "string" ? __decoConstant(value, "RenderAPI.setParameter") :
            value === undefined ? 1 : Engine.__idOf(value, "RenderAPI.setParameter");
    // kRenderOrder, kRenderBelow | kRenderAbove, group: recorded as (kRenderBelow | kRenderAbove,
    // group), the one form with room for the group (src/core/constants.h).
    if (key === kRenderOrder && (v === kRenderBelow || v === kRenderAbove) && typeof group === "number") {
      key = v;
      v = group;
    }
    var i = reserve(3);
    cmd[i] = OP_PARAM; cmd[i + 1] = key; cmd[i + 2] = v;
    head[0] = i + 3;
  };
  // What a host mode adds to the engine's RenderAPI (pattern_fill.js): key → function.
  var answers = {};
  proto.getParameter = function (type) {
    var key = __decoConstant(type, "RenderAPI.getParameter");
    // "Flash": the hosts keep timeline frames as Flash does (the shipped tools test for it
    // before kCommandNextFrame); a host mode answers its own (pattern_fill.js).
    if (key === kRenderAPIname) return answers[key] !== undefined ? answers[key]() : "Flash";
    if (this.__sink === 0 && answers[key] !== undefined) return answers[key]();
    // The stage (RuntimeOptions::stage, natives.cpp stageMeasures): BBoxScale is scene units
    // per stage pixel, kUpdatedBoundingBox the stage's corners in scene units.
    if (key === kBBoxScale || key === kUpdatedBoundingBox) {
      var m = __native.stageMeasures();
      if (m === undefined)
        throw new TypeError("RenderAPI.getParameter: " + (key === kBBoxScale ? "BBoxScale" : "kUpdatedBoundingBox") +
                            " needs a scene window (Engine.setSceneBBox)");
      if (key === kBBoxScale) return new Vector3(m[0], m[0], m[0]);
      return [new Vector3(m[1], m[2], m[3]), new Vector3(m[4], m[5], m[6])];
    }
    throw new TypeError("RenderAPI.getParameter: parameter " + String(type) + " is not available from this renderer");
  };
  // Commands mark host-level events (a new undo group, the next animation frame, progress):
  // each goes to the host (RuntimeOptions::command; src/host/session.h takes
  // kCommandNewGroup as an undo point), which may ignore it.
  // Appendix D lists setSceneBBox on the RenderAPI too: it is the engine's window.
  proto.setSceneBBox = function () { Engine.setSceneBBox.apply(Engine, arguments); };
  // The option: kEmptyFrame after kCommandNextFrame, the fraction after kpsStartTask.
  proto.command = function (which, option) {
    var v = option === undefined ? 0 : typeof option === "number" ? option : __decoConstant(option, "RenderAPI.command");
    __native.hostCommand(__decoConstant(which, "RenderAPI.command"), v);
  };

  // Instances (paper Section 7.2): instantiate returns 1 when the instance exists (and draws
  // it), otherwise starts its definition and returns 0; the calls up to endInstantiate define it.
  function instanceId(args) {
    var parts = [];
    for (var k = 0; k < args.length; k++) parts.push(String(args[k]));
    return parts.join("|");
  }
  proto.instantiate = function () {
    if (this.__sink !== head[2]) select(this.__sink);
    var id = instanceId(arguments);
    if (this.__instances.has(id)) {
      if (!underDroppedTransform()) emitString(OP_DRAW_INSTANCE, id);
      return 1;
    }
    this.__instances.add(id);
    emitString(OP_BEGIN_INSTANCE, id);
    return 0;
  };
  proto.Instantiate = proto.instantiate;
  proto.endInstantiate = function () {
    if (this.__sink !== head[2]) select(this.__sink);
    emitSimple(OP_END_INSTANCE);
  };
  proto.instanceExists = function (name) { return this.__instances.has(String(name)); };
  proto.defineInstance = function (name) {
    if (this.__sink !== head[2]) select(this.__sink);
    this.__instances.add(String(name));
    emitString(OP_BEGIN_INSTANCE, name);
  };
  proto.endInstance = proto.endInstantiate;
  proto.drawInstance = function (name) {
    if (this.__sink !== head[2]) select(this.__sink);
    if (!this.__instances.has(String(name)))
      throw new TypeError("RenderAPI.drawInstance: no instance named \"" + String(name) + "\"");
    if (underDroppedTransform()) return;
    emitString(OP_DRAW_INSTANCE, name);
  };
  proto.deleteInstance = function (name) { this.__instances.delete(String(name)); };

  // Image.render (image.js): draws image `id` of the runtime's ImageLibrary.
  globalThis.__decoEmitImage = function (api, id) {
    if (api.__sink !== head[2]) select(api.__sink);
    if (underDroppedTransform()) return;
    var i = reserve(2);
    cmd[i] = OP_IMAGE; cmd[i + 1] = id;
    head[0] = i + 2;
  };
  // For natives that draw whole drawings (ModelAPI.run, model_api.js): appends recorded calls —
  // chunks (Float64Arrays) of whole commands in the CommandList encoding, each at most a quarter
  // of the buffer, without strings, as balanced in pushMatrix/popMatrix as method calls would
  // be — to this API's sink, as its methods would have. Under a dropped transform nothing is
  // appended, as for any primitive.
  proto.__appendCalls = function (chunks) {
    if (this.__sink !== head[2]) select(this.__sink);
    if (underDroppedTransform()) return;
    for (var k = 0; k < chunks.length; k++) {
      var chunk = chunks[k], i = head[0];
      if (4 * chunk.length > capacity) throw new RangeError("internal error: a chunk of recorded calls is too long");
      if (i + chunk.length > capacity) { __native.flush(); i = head[0]; }
      cmd.set(chunk, i);
      head[0] = i + chunk.length;
    }
  };

  // For the 3D calls (generalized_cylinder.js): selects `api`'s sink and tells whether its
  // drawing is being dropped; selects it; appends op and its operands.
  globalThis.__decoRenderAPIDropping = function (api) {
    if (api.__sink !== head[2]) select(api.__sink);
    return underDroppedTransform();
  };
  globalThis.__decoRenderAPISelect = function (api) {
    if (api.__sink !== head[2]) select(api.__sink);
  };
  globalThis.__decoRenderAPIEmit = function (api, op, values) {
    if (api.__sink !== head[2]) select(api.__sink);
    var n = values.length, i = reserve(1 + n);
    cmd[i] = op;
    for (var k = 0; k < n; k++) cmd[i + 1 + k] = values[k];
    head[0] = i + 1 + n;
  };
  globalThis.__decoRenderAPIAnswers = answers;
  globalThis.__decoRenderAPIPrototype = proto;
  globalThis.__decoApplyFrame = function (frame) {
    if (head[2] !== 0) select(0);
    push();
    emitFrame(frame, "frame");
  };
  globalThis.__decoPopFrame = function () {
    if (head[2] !== 0) select(0);
    pop();
  };
  // The markers around module k's calls in a render batch (ScriptRuntime::renderBatch).
  globalThis.__decoBeginBatchItem = function (k) {
    if (head[2] !== 0) select(0);
    var i = reserve(2);
    cmd[i] = OP_BEGIN_MODULE; cmd[i + 1] = k;
    head[0] = i + 2;
  };
  globalThis.__decoEndBatchItem = function () {
    if (head[2] !== 0) select(0);
    emitSimple(OP_END_MODULE);
  };
  // Before a module's environment<Name> call: the environment learns whose geometry arrives
  // (beginModule resets its transform) and gets the module's frame applied, if it has one;
  // __decoSetCurrentModule(0) after the call closes it.
  globalThis.__decoBeginEnvironmentModule = function (sink, id, frame) {
    setCurrentModule(id);
    if (head[2] !== sink) select(sink);
    if (begun[sink] !== id) beginModuleIn(sink, id);
    if (isFrame(frame)) emitFrame(frame, "frame");
  };
  globalThis.__decoSetCurrentModule = setCurrentModule;
  globalThis.__decoRenderAPIObject = RenderAPIObject;
  globalThis.__decoIsFrame = isFrame;
  globalThis.RenderAPI = new RenderAPIObject(0);
})();
