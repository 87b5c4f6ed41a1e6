// Geometry (also DecoGeometry; paper Appendix E, docs/scriptal-api.md "Geometry additions"): a
// container of primitives that a scriptal fills (add*) or loads (load, Engine.loadGeometry) and
// then renders into any RenderAPI — the engine's, or an environment's — through that API's own
// methods. Also Engine.loadGeometry and Engine.exposeGeometry (Section 8.2) with the model of
// exposed geometry that hosts use (deco run --boundary, the studio).
//
// Conventions:
// - The primitives are kept as RenderAPI calls in the CommandList encoding
//   (src/render/command_list.h), relative to the transform in force when the geometry is
//   rendered. setFrame / multFrame / pushFrame / popFrame set the frame of the primitives
//   added afterwards (setFrame replaces it, multFrame multiplies it on the right); applyFrame
//   transforms everything added so far.
// - setColor(kind, …) colours the whole geometry: every primitive in it is drawn with that
//   stroke or fill colour — those added or loaded before the call (an SVG's own colours
//   included) and those added after it; the last setColor of a kind wins, and setColor(vector)
//   sets both. A kind never set keeps the primitives' own colours. The colours stay set in the
//   API after render, like any Color call.
// - render(api, flag): with a truthy flag (kRenderGeometryBBox = 1, or the `1` that a module's
//   render receives from an environment) it renders only the bounding box, as one polygon.
// - Measures use the flattened outline (env/geometry_outline.h, tolerance 1e-7 of the
//   geometry's extent), in the geometry's own coordinates: kGetBoundingBox gives
//   [Vector2 min, Vector2 max] (exact for circles under similarities, else of the outline); kGetGeometryLength the summed length of the pieces in the
//   order added (a polygon's or circle's includes its closing edge); kGetPointAlongGeometry, d
//   the point at distance d along that (d clamped to [0, length]); kGetNormalAlongGeometry, d
//   the unit normal there: the tangent turned 90° counter-clockwise (to the left of the
//   direction of travel in y-up coordinates). An empty geometry answers null.
// - Geometry.load and Engine.loadGeometry resolve a relative name against the scriptal.
(function () {
  "use strict";

  // The CommandList opcodes, from their one table (src/render/command_ops.h) at boot.
  var opcodes = __decoOp;
  var OP_LINE = opcodes.Line, OP_CIRCLE = opcodes.Circle, OP_POINT = opcodes.Point,
      OP_POLYGON = opcodes.Polygon, OP_ARC = opcodes.Arc, OP_BEZIER = opcodes.Bezier,
      OP_MULT = opcodes.MultMatrix, OP_PUSH = opcodes.PushMatrix, OP_POP = opcodes.PopMatrix,
      OP_COLOR = opcodes.Color, OP_WIDTH = opcodes.LineWidth, OP_PARAM = opcodes.SetParameter;

  var isFrame = __decoIsFrame;
  var serial = 0;

  function isVector(v) { return typeof v === "object" && v !== null && typeof v.x === "number"; }
  function num(v) { return v === undefined ? 0 : +v; }
  function px(p) { return isFrame(p) ? p.px : num(p.x); }
  function py(p) { return isFrame(p) ? p.py : num(p.y); }
  function pz(p) { return isFrame(p) ? p.pz : num(p.z); }
  // The values, or null when one is NaN, infinite or missing: the call is dropped (or ends the
  // run when strict; __decoNonFinite, errors.js).
  function finite(values, method) {
    for (var i = 0; i < values.length; i++)
      if (!isFinite(values[i])) { __decoNonFinite("Geometry." + method); return null; }
    return values;
  }
  function framePoint(p, method) {
    if (!isVector(p) && !isFrame(p)) throw new TypeError("Geometry." + method + ": expected a point (a vector or a frame)");
    return [px(p), py(p), pz(p)];
  }
  function frameNumbers(f) {
    return [f.rx, f.ry, f.rz, f.hx, f.hy, f.hz, f.ux, f.uy, f.uz, f.px, f.py, f.pz];
  }
  function isIdentity(f) {
    var n = frameNumbers(f), id = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0];
    for (var i = 0; i < 12; i++) if (n[i] !== id[i]) return false;
    return true;
  }

  function Geometry(other) {
    this.__calls = [];       // the primitives, CommandList encoding
    this.__colors = [null, null];  // setColor's [r, g, b, a] by kind (kStrokeColor 0, kFillColor 1), or null
    this.__frame = new Frame3();  // the frame of primitives added next
    this.__frames = [];      // pushFrame's stack
    this.__open = false;     // __calls ends inside a PushMatrix/MultMatrix(__frame) group
    this.__dirty = false;    // __frame changed since that group was opened
    this.__id = ++serial;
    this.__version = 0;
    this.__cache = null;     // what is derived from the calls: see __derived()
    this.__instancedFor = null;
    if (other !== undefined) {
      if (!(other instanceof Geometry)) throw new TypeError("new Geometry(other): other is not a Geometry");
      this.__calls = other.__calls.slice();
      this.__colors = other.__colors.slice();
      this.__frame = new Frame3(other.__frame);
      this.__frames = other.__frames.map(function (f) { return new Frame3(f); });
      this.__open = other.__open;
      this.__dirty = other.__dirty;
    }
  }
  var proto = Geometry.prototype;

  // Appends one primitive's numbers under the current frame: none when they were dropped
  // (null) or the frame is not finite (a dropped setFrame / multFrame drops what it frames).
  proto.__add = function (numbers) {
    var f = this.__frame;
    if (numbers === null || !isFinite(f.rx + f.ry + f.rz + f.hx + f.hy + f.hz + f.ux + f.uy + f.uz + f.px + f.py + f.pz)) return;
    if (this.__dirty || (!this.__open && !isIdentity(this.__frame))) {
      if (this.__open) this.__calls.push(OP_POP);
      this.__open = !isIdentity(this.__frame);
      if (this.__open) {
        this.__calls.push(OP_PUSH, OP_MULT);
        Array.prototype.push.apply(this.__calls, frameNumbers(this.__frame));
      }
      this.__dirty = false;
    }
    for (var i = 0; i < numbers.length; i++) this.__calls.push(numbers[i]);
    this.__changed();
  };
  proto.__changed = function () {
    this.__version++;
    this.__cache = null;
  };
  // The calls as a closed stream (every group popped), as added.
  proto.__closed = function () {
    return this.__open ? this.__calls.concat([OP_POP]) : this.__calls;
  };
  // What is drawn: the closed stream in setColor's colours — each colour set leads, and the
  // primitives' own Color calls of that kind are left out.
  proto.__stream = function () {
    var calls = this.__closed(), colors = this.__colors;
    if (colors[kStrokeColor] === null && colors[kFillColor] === null) return calls;
    var out = [];
    for (var kind = 0; kind < 2; kind++)
      if (colors[kind] !== null) out.push(OP_COLOR, kind, colors[kind][0], colors[kind][1], colors[kind][2], colors[kind][3]);
    for (var i = 0, n; i < calls.length; i += n) {
      n = callLength(calls, i);
      if (calls[i] === OP_COLOR && colors[calls[i + 1]] !== null) continue;
      for (var k = 0; k < n; k++) out.push(calls[i + k]);
    }
    return out;
  };

  proto.addLineStrip = function (a, b) {
    if (Array.isArray(a)) {
      if (a.length < 2) throw new TypeError("Geometry.addLineStrip: an array of at least two points is needed");
      var pts = a.map(function (p) { return framePoint(p, "addLineStrip"); });
      var out = [];
      for (var i = 1; i < pts.length; i++) out.push(OP_LINE, pts[i - 1][0], pts[i - 1][1], pts[i - 1][2], pts[i][0], pts[i][1], pts[i][2]);
      return this.__add(finite(out, "addLineStrip"));
    }
    if (arguments.length === 1 && isFrame(a))
      return this.__add(finite([OP_LINE, a.px, a.py, a.pz, a.px + a.hx, a.py + a.hy, a.pz + a.hz], "addLineStrip"));
    if (arguments.length === 2) {
      var p = framePoint(a, "addLineStrip"), q = framePoint(b, "addLineStrip");
      return this.__add(finite([OP_LINE, p[0], p[1], p[2], q[0], q[1], q[2]], "addLineStrip"));
    }
    throw new TypeError("Geometry.addLineStrip takes (frame), (point, point) or ([points])");
  };

  proto.addBezier = function (a, b, c, d, e, f) {
    var p, mint = 0, maxt = 1;
    if (isFrame(a) && isFrame(b) && (c === undefined || typeof c === "number")) {
      p = [a.px, a.py, a.pz, a.px + a.hx, a.py + a.hy, a.pz + a.hz,
           b.px - b.hx, b.py - b.hy, b.pz - b.hz, b.px, b.py, b.pz];
      if (c !== undefined) mint = +c;
      if (d !== undefined) maxt = +d;
    } else if (arguments.length >= 4) {
      p = [].concat(framePoint(a, "addBezier"), framePoint(b, "addBezier"), framePoint(c, "addBezier"), framePoint(d, "addBezier"));
      if (e !== undefined) mint = +e;
      if (f !== undefined) maxt = +f;
    } else {
      throw new TypeError("Geometry.addBezier takes (frame1, frame2[, mint, maxt]) or (pt1, pt2, pt3, pt4[, mint, maxt])");
    }
    this.__add(finite([OP_BEZIER].concat(p, [mint, maxt]), "addBezier"));
  };

  proto.addArc = function (radius, angle) {
    if (arguments.length !== 2) throw new TypeError("Geometry.addArc takes (radius, angle)");
    this.__add(finite([OP_ARC, +radius, +angle], "addArc"));
  };

  proto.addCircle = function (a, b) {
    var n = arguments.length;
    if (n === 0) return this.__add([OP_CIRCLE, 0, 0, 0, 1]);
    if (n === 1) return this.__add(finite([OP_CIRCLE, 0, 0, 0, +a], "addCircle"));
    if (n === 2 && isFrame(a))
      return this.__add(finite([OP_PUSH, OP_MULT].concat(frameNumbers(a), [OP_CIRCLE, 0, 0, 0, +b, OP_POP]), "addCircle"));
    if (n === 2) return this.__add(finite([OP_CIRCLE].concat(framePoint(a, "addCircle"), [+b]), "addCircle"));
    throw new TypeError("Geometry.addCircle takes (), (radius) or (frame|point, radius)");
  };

  proto.addPolygon = function (points, count) {
    if (!points || typeof points.length !== "number") throw new TypeError("Geometry.addPolygon takes an array of points");
    var n = count === undefined ? points.length : Math.min(count >>> 0, points.length);
    var out = [OP_POLYGON, n];
    for (var i = 0; i < n; i++) {
      var p = framePoint(points[i], "addPolygon");
      out.push(p[0], p[1], p[2]);
    }
    this.__add(finite(out, "addPolygon"));
  };

  proto.addPoint = function (v) {
    var p = v === undefined ? [0, 0, 0] : framePoint(v, "addPoint");
    this.__add(finite([OP_POINT].concat(p), "addPoint"));
  };

  // setColor(kind, r, g, b[, a]), setColor(kind, vector[, a]); setColor(vector[, a]) sets the
  // stroke and the fill.
  proto.setColor = function (a, b, c, d, e) {
    var kinds = [kStrokeColor, kFillColor], rgb, alpha = 1;
    if (isVector(a)) { rgb = [a.x, a.y, a.z]; if (b !== undefined) alpha = +b; }
    else if (isVector(b)) { kinds = [__decoConstant(a, "Geometry.setColor")]; rgb = [b.x, b.y, b.z]; if (c !== undefined) alpha = +c; }
    else if (arguments.length >= 4) { kinds = [__decoConstant(a, "Geometry.setColor")]; rgb = [b, c, d]; if (e !== undefined) alpha = +e; }
    else throw new TypeError("Geometry.setColor takes (kind, r, g, b[, a]), (kind, vector[, a]) or (vector[, a])");
    if (kinds[0] !== kStrokeColor && kinds[0] !== kFillColor)
      throw new TypeError("Geometry.setColor: the kind must be kStrokeColor or kFillColor");
    var color = finite([+rgb[0], +rgb[1], +rgb[2], alpha], "setColor");
    if (color === null) return;
    for (var i = 0; i < kinds.length; i++) this.__colors[kinds[i]] = color;
    this.__changed();
  };

  function requireFrame(f, method) {
    if (!isFrame(f)) throw new TypeError("Geometry." + method + " takes a frame");
    finite(frameNumbers(f), method);
    return f;
  }
  proto.setFrame = function (frame) {
    this.__frame = new Frame3(requireFrame(frame, "setFrame"));
    this.__dirty = true;
  };
  proto.multFrame = function (frame) {
    this.__frame = new Frame3(this.__frame.multiply(requireFrame(frame, "multFrame")));
    this.__dirty = true;
  };
  proto.pushFrame = function () { this.__frames.push(new Frame3(this.__frame)); };
  proto.popFrame = function () {
    if (this.__frames.length === 0) throw new TypeError("Geometry.popFrame: no frame was pushed");
    this.__frame = this.__frames.pop();
    this.__dirty = true;
  };
  proto.applyFrame = function (frame) {
    var f = requireFrame(frame, "applyFrame");
    // A dropped frame drops what it transforms.
    this.__calls = finite(frameNumbers(f), "applyFrame") === null ? [] :
      [OP_PUSH, OP_MULT].concat(frameNumbers(f), this.__closed(), [OP_POP]);
    this.__open = false;
    this.__dirty = true;
    this.__changed();
  };

  proto.load = function (filename) {
    if (typeof filename !== "string") throw new TypeError("Geometry.load takes a file name (.svg or .obj)");
    var calls = __native.loadGeometry(filename);
    this.__add(calls);
    return this;
  };

  // What is derived from the calls, rebuilt after a change: the replay program (API calls
  // with their vector and frame arguments made once) and the flattened outline.
  proto.__derived = function () {
    if (this.__cache === null) this.__cache = { program: null, outline: null };
    return this.__cache;
  };
  function frameOf(c, i) {
    var f = new Frame3();
    f.rx = c[i]; f.ry = c[i + 1]; f.rz = c[i + 2]; f.hx = c[i + 3]; f.hy = c[i + 4]; f.hz = c[i + 5];
    f.ux = c[i + 6]; f.uy = c[i + 7]; f.uz = c[i + 8]; f.px = c[i + 9]; f.py = c[i + 10]; f.pz = c[i + 11];
    return f;
  }
  function vectorOf(c, i) { return new Vector3(c[i], c[i + 1], c[i + 2]); }
  // The length of the call at c[i], in numbers.
  function callLength(c, i) {
    switch (c[i]) {
      case OP_LINE: return 7;
      case OP_CIRCLE: return 5;
      case OP_POINT: return 4;
      case OP_POLYGON: return 2 + 3 * c[i + 1];
      case OP_ARC: return 3;
      case OP_BEZIER: return 15;
      case OP_MULT: return 13;
      case OP_PUSH: case OP_POP: return 1;
      case OP_COLOR: return 6;
      case OP_WIDTH: return 2;
      case OP_PARAM: return 3;
      default: throw new TypeError("Geometry: internal error: unexpected call " + c[i] + " in the recorded primitives");
    }
  }
  function buildProgram(c) {
    var program = [];
    for (var i = 0; i < c.length; i += callLength(c, i)) {
      switch (c[i]) {
        case OP_LINE: program.push(["Line", c[i + 1], c[i + 2], c[i + 3], c[i + 4], c[i + 5], c[i + 6]]); break;
        case OP_CIRCLE: program.push(["Circle", vectorOf(c, i + 1), c[i + 4]]); break;
        case OP_POINT: program.push(["Point", vectorOf(c, i + 1)]); break;
        case OP_POLYGON: {
          var pts = [];
          for (var k = 0; k < c[i + 1]; k++) pts.push(vectorOf(c, i + 2 + 3 * k));
          program.push(["Polygon", pts]);
          break;
        }
        case OP_ARC: program.push(["Arc", c[i + 1], c[i + 2]]); break;
        case OP_BEZIER:
          program.push(["Bezier", vectorOf(c, i + 1), vectorOf(c, i + 4), vectorOf(c, i + 7), vectorOf(c, i + 10), c[i + 13], c[i + 14]]);
          break;
        case OP_MULT: program.push(["setFrame", frameOf(c, i + 1)]); break;
        case OP_PUSH: program.push(["pushMatrix"]); break;
        case OP_POP: program.push(["popMatrix"]); break;
        case OP_COLOR: program.push(["Color", c[i + 1], c[i + 2], c[i + 3], c[i + 4], c[i + 5]]); break;
        case OP_WIDTH: program.push(["lineWidth", c[i + 1]]); break;
        case OP_PARAM: program.push(["setParameter", c[i + 1], c[i + 2]]); break;
      }
    }
    return program;
  }

  proto.__outline = function () {
    var d = this.__derived();
    if (d.outline === null) d.outline = decodeOutline(__native.geometryOutline(__decoGeometryCalls(this, "Geometry")));
    return d.outline;
  };
  // The encoding of __native.geometryOutline (script/geometry_natives.h) → the segments of
  // positive length in order, with the distance along the geometry at each one's end, and the
  // bounding box (exact for circles).
  function decodeOutline(data) {
    var segments = [], ends = [], total = 0, first = null;
    var minx = Infinity, miny = Infinity, maxx = -Infinity, maxy = -Infinity;
    for (var i = 1, p = 0; p < data[0]; p++) {
      var closed = data[i] === 1, circle = data[i + 2] === 1, n = data[i + 6], pts = data.subarray(i + 7, i + 7 + 2 * n);
      if (circle) {
        var cx = data[i + 3], cy = data[i + 4], r = data[i + 5];
        minx = Math.min(minx, cx - r); maxx = Math.max(maxx, cx + r);
        miny = Math.min(miny, cy - r); maxy = Math.max(maxy, cy + r);
      }
      i += 7 + 2 * n;
      if (first === null && n > 0) first = [pts[0], pts[1]];
      for (var k = 0; k < n && !circle; k++) {
        minx = Math.min(minx, pts[2 * k]); maxx = Math.max(maxx, pts[2 * k]);
        miny = Math.min(miny, pts[2 * k + 1]); maxy = Math.max(maxy, pts[2 * k + 1]);
      }
      var edges = closed && n > 1 ? n : n - 1;  // a ring's last edge returns to its first point
      for (k = 0; k < edges; k++) {
        var a = k, b = (k + 1) % n;
        var x0 = pts[2 * a], y0 = pts[2 * a + 1], x1 = pts[2 * b], y1 = pts[2 * b + 1], l = Math.hypot(x1 - x0, y1 - y0);
        if (!(l > 0)) continue;
        total += l;
        segments.push(x0, y0, x1, y1);
        ends.push(total);
      }
    }
    return { segments: segments, ends: ends, length: total, first: first, empty: first === null,
             min: [minx, miny], max: [maxx, maxy] };
  }

  // The segment of the outline at distance d (clamped): [x0, y0, x1, y1, t]; a geometry without
  // extent answers its first point; an empty one, null.
  function segmentAt(o, d) {
    if (o.empty) return null;
    if (o.ends.length === 0) return [o.first[0], o.first[1], o.first[0], o.first[1], 0];
    d = Math.min(Math.max(d, 0), o.length);
    var lo = 0, hi = o.ends.length - 1;  // the first segment ending at or after d
    while (lo < hi) {
      var mid = (lo + hi) >> 1;
      if (o.ends[mid] >= d) hi = mid; else lo = mid + 1;
    }
    var s = o.segments, j = 4 * lo, start = lo > 0 ? o.ends[lo - 1] : 0;
    return [s[j], s[j + 1], s[j + 2], s[j + 3], (d - start) / (o.ends[lo] - start)];
  }

  proto.getValue = function (what, distance) {
    var key = __decoConstant(what, "Geometry.getValue");
    var o = this.__outline();
    if (key === kGetGeometryLength) return o.length;
    if (key === kGetBoundingBox)
      return o.empty ? null : [new Vector2(o.min[0], o.min[1]), new Vector2(o.max[0], o.max[1])];
    if (key === kGetPointAlongGeometry || key === kGetNormalAlongGeometry) {
      if (typeof distance !== "number" || !isFinite(distance))
        throw new TypeError("Geometry.getValue: " + (key === kGetPointAlongGeometry ? "kGetPointAlongGeometry" : "kGetNormalAlongGeometry") +
                            " needs a distance (a finite number)");
      var s = segmentAt(o, distance);
      if (s === null) return null;
      if (key === kGetPointAlongGeometry) return new Vector2(s[0] + (s[2] - s[0]) * s[4], s[1] + (s[3] - s[1]) * s[4]);
      var tx = s[2] - s[0], ty = s[3] - s[1], l = Math.hypot(tx, ty);
      return l > 0 ? new Vector2(-ty / l, tx / l) : new Vector2(0, 0);
    }
    throw new TypeError("Geometry.getValue: " + String(what) +
                        " is not kGetBoundingBox, kGetGeometryLength, kGetPointAlongGeometry or kGetNormalAlongGeometry");
  };

  function requireAPI(api, method) {
    if (typeof api !== "object" || api === null || typeof api.Line !== "function")
      throw new TypeError("Geometry." + method + ": the first argument is not a RenderAPI");
  }
  proto.__replay = function (api) {
    var d = this.__derived();
    if (d.program === null) d.program = buildProgram(this.__stream());
    var program = d.program;
    for (var i = 0; i < program.length; i++) {
      var c = program[i];
      switch (c.length) {
        case 1: api[c[0]](); break;
        case 2: api[c[0]](c[1]); break;
        case 3: api[c[0]](c[1], c[2]); break;
        case 4: api[c[0]](c[1], c[2], c[3]); break;
        case 6: api[c[0]](c[1], c[2], c[3], c[4], c[5]); break;
        default: api[c[0]](c[1], c[2], c[3], c[4], c[5], c[6]); break;
      }
    }
  };
  proto.render = function (api, flag) {
    requireAPI(api, "render");
    if (flag) {
      var o = this.__outline();
      if (o.empty) return;
      api.Polygon([new Vector2(o.min[0], o.min[1]), new Vector2(o.max[0], o.min[1]),
                   new Vector2(o.max[0], o.max[1]), new Vector2(o.min[0], o.max[1])]);
      return;
    }
    if (this.__instancedFor === api && this.__instanceVersion === this.__version) return this.instantiate(api);
    this.__replay(api);
  };
  proto.__instanceName = function () { return "geometry-" + this.__id + "-" + this.__version; };
  // The primitives become an instance of the API; render then draws that instance.
  proto.instantiate = function (api) {
    requireAPI(api, "instantiate");
    if (typeof api.instantiate !== "function") return this.__replay(api);  // no instances there
    if (!api.instantiate(this.__instanceName())) {
      this.__replay(api);
      api.endInstantiate();
    }
    this.__instancedFor = api;
    this.__instanceVersion = this.__version;
  };
  // Replaces the content by recorded calls (a host handing over a shape).
  proto.__replaceCalls = function (calls) {
    this.__calls = Array.prototype.slice.call(calls);
    this.__colors = [null, null];  // the calls carry the colours they are to be drawn in
    this.__frame = new Frame3();
    this.__frames = [];
    this.__open = this.__dirty = false;
    this.__changed();
  };

  // Engine.loadGeometry and the exposed geometry (Section 8.2, docs/scriptal-api.md "Engine
  // additions").
  var exposed = [];
  Engine.loadGeometry = function (filename) { return new Geometry().load(filename); };
  // exposeGeometry(label, geometry | callback | "callbackName"[, defaultGeometry | "enableCallbackName"])
  Engine.exposeGeometry = function (label, target, extra) {
    if (typeof label !== "string") throw new TypeError("Engine.exposeGeometry: the label must be a string");
    var entry = { label: label, geometry: null, callback: null, defaultGeometry: null, enable: null };
    if (target instanceof Geometry) entry.geometry = target;
    else if (typeof target === "function" || typeof target === "string") entry.callback = target;
    else throw new TypeError("Engine.exposeGeometry(\"" + label + "\", …): expected a Geometry, a function or the name of a global function");
    if (extra instanceof Geometry) entry.defaultGeometry = extra;
    else if (typeof extra === "string") entry.enable = extra;
    else if (extra !== undefined && extra !== null)
      throw new TypeError("Engine.exposeGeometry(\"" + label + "\", …): the third argument is a default Geometry or the name of an enable callback");
    exposed.push(entry);
  };

  function callbackOf(entry) {
    var f = typeof entry.callback === "function" ? entry.callback : globalThis[entry.callback];
    if (typeof f !== "function")
      throw __decoPlainError("Engine.exposeGeometry(\"" + entry.label + "\"): no function named " + entry.callback);
    return f;
  }
  // For hosts: the exposed entries, as the JSON of [{label, kind: "geometry" | "callback",
  // optional, symbol}] (symbol: a callback with a default Geometry, a tool's replaceable art).
  globalThis.__decoExposedGeometry = function () {
    return JSON.stringify(exposed.map(function (e) {
      return { label: e.label, kind: e.geometry ? "geometry" : "callback", optional: e.enable !== null,
               symbol: e.defaultGeometry !== null };
    }));
  };
  function entryAt(index, what) {
    if (exposed.length === 0)
      throw __decoPlainError(what + ": the scriptal exposes no geometry (it would call Engine.exposeGeometry(label, callback))");
    if (index >= exposed.length)
      throw __decoPlainError(what + ": the scriptal exposes " + exposed.length + " geometries, not " + (index + 1));
    return exposed[index];
  }
  function shapeOf(calls) {
    if (calls === null) return null;
    var g = new Geometry();
    g.__replaceCalls(calls);
    return g;
  }
  // A host hands a shape to exposed entry `index` (the first is the obstacle, the shape the
  // user clicked into): a callback is called with it (null: the click hit no shape), an
  // exposed Geometry gets the shape as its content. The shape is the file `file`
  // (__decoHandExposedGeometry) or recorded calls in the CommandList encoding
  // (__decoHandExposedShape). `what` names the host's option in errors.
  function hand(entry, shape) {
    if (entry.geometry) { if (shape) entry.geometry.__replaceCalls(shape.__stream()); }
    else callbackOf(entry).call(globalThis, shape);
  }
  globalThis.__decoHandExposedGeometry = function (index, file, what) {
    var entry = entryAt(index, what);
    hand(entry, Engine.loadGeometry(file));
  };
  globalThis.__decoHandExposedShape = function (index, calls, what) {
    hand(entryAt(index, what), shapeOf(calls));
  };
  // The user replaced exposed symbol `index` by `calls` (null: back to the default,
  // recoloured with `color`, [r, g, b]): a callback entry gets callbackName(newGeometry,
  // changeType, newColor) with changeType 1 (replaced) or 0 (default) and newColor a Vector3;
  // a Geometry entry gets the new content (null: the content it had before the first
  // replacement).
  globalThis.__decoReplaceExposedSymbol = function (index, calls, color, what) {
    var entry = entryAt(index, what), shape = shapeOf(calls);
    if (entry.geometry) {
      if (entry.original === undefined) entry.original = entry.geometry.__stream().slice();
      entry.geometry.__replaceCalls(shape ? shape.__stream() : entry.original);
    } else {
      callbackOf(entry).call(globalThis, shape, shape ? 1 : 0, new Vector3(color[0], color[1], color[2]));
    }
  };
  // The checkbox beside optional symbol `index`: enableCallbackName(enabled).
  globalThis.__decoEnableExposedSymbol = function (index, enabled, what) {
    var entry = entryAt(index, what);
    if (entry.enable === null)
      throw __decoPlainError(what + ": exposed geometry \"" + entry.label + "\" has no enable callback");
    var f = globalThis[entry.enable];
    if (typeof f !== "function")
      throw __decoPlainError("Engine.exposeGeometry(\"" + entry.label + "\"): no function named " + entry.enable);
    f.call(globalThis, !!enabled);
  };

  // For environment bindings (a C++ environment given a Geometry, e.g. Collision.addObstacle):
  // the geometry's primitives as a Float64Array in the CommandList encoding, to be passed to a
  // native, which flattens them with outlineOf (env/geometry_outline.h).
  globalThis.__decoGeometryCalls = function (geometry, method) {
    if (!(geometry instanceof Geometry)) throw new TypeError(method + ": expected a Geometry");
    return new Float64Array(geometry.__stream());
  };

  globalThis.Geometry = Geometry;
  globalThis.DecoGeometry = Geometry;
})();
