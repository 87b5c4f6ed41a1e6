// Frame2 (also Frame2d) and Frame3: the scriptal frame objects (paper Appendix B), the twin of
// C++ deco::Frame (src/core/frame.h, whose comments state the conventions). A frame is 12 own
// numbers, the columns right (rx ry rz), heading (hx hy hz), up (ux uy uz) and position
// (px py pz) of an affine 4x4 matrix. Both constructors share one prototype of methods and differ
// only in the vector type they return (Vector2 or Vector3). Mutators return this; the hot
// operations allocate nothing but their result. Needs vector.js evaluated first. The hot paths
// are shaped for JSC's inliner (bench/prelude/README.md, bench/prelude/run).
(function () {
  "use strict";

  const Vector2 = globalThis.Vector2;
  const Vector3 = globalThis.Vector3;
  const radiansPerDegree = Math.PI / 180;

  function num(v) {
    return v === undefined ? 0 : +v;
  }
  function isObject(v) {
    return typeof v === "object" && v !== null;
  }

  // Argument reading without allocation: (x, y[, z]) or a vector-like {x, y[, z]} is decoded into
  // arg (missing components are 0). Scratch numbers live in typed arrays, not closure variables,
  // so that no engine boxes them.
  const arg = new Float64Array(3);
  function read(x, y, z) {
    if (isObject(x)) {
      arg[0] = num(x.x);
      arg[1] = num(x.y);
      arg[2] = num(x.z);
    } else {
      arg[0] = num(x);
      arg[1] = num(y);
      arg[2] = num(z);
    }
  }

  // The same decoding, one call per component, for the hot methods: no stores into a typed
  // array, and no calls inside (JSC inlines only four calls deep, the caller's own included).
  function argX(x) {
    const v = typeof x === "object" && x !== null ? x.x : x;
    return v === undefined ? 0 : +v;
  }
  function argY(x, y) {
    const v = typeof x === "object" && x !== null ? x.y : y;
    return v === undefined ? 0 : +v;
  }
  function argZ(x, z) {
    const v = typeof x === "object" && x !== null ? x.z : z;
    return v === undefined ? 0 : +v;
  }

  function identity(f) {
    f.rx = 1; f.ry = 0; f.rz = 0;
    f.hx = 0; f.hy = 1; f.hz = 0;
    f.ux = 0; f.uy = 0; f.uz = 1;
    f.px = 0; f.py = 0; f.pz = 0;
    return f;
  }

  // Anything with the frame's numbers counts as a frame, as in render_api.js (a field test is far
  // cheaper than instanceof).
  function isFrame(v) {
    return isObject(v) && typeof v.rx === "number";
  }

  // out = a * b (apply b, then a), as Frame::operator*; out may be a or b.
  function multiplyInto(out, a, b) {
    const rx = a.rx * b.rx + a.hx * b.ry + a.ux * b.rz;
    const ry = a.ry * b.rx + a.hy * b.ry + a.uy * b.rz;
    const rz = a.rz * b.rx + a.hz * b.ry + a.uz * b.rz;
    const hx = a.rx * b.hx + a.hx * b.hy + a.ux * b.hz;
    const hy = a.ry * b.hx + a.hy * b.hy + a.uy * b.hz;
    const hz = a.rz * b.hx + a.hz * b.hy + a.uz * b.hz;
    const ux = a.rx * b.ux + a.hx * b.uy + a.ux * b.uz;
    const uy = a.ry * b.ux + a.hy * b.uy + a.uy * b.uz;
    const uz = a.rz * b.ux + a.hz * b.uy + a.uz * b.uz;
    const px = a.rx * b.px + a.hx * b.py + a.ux * b.pz + a.px;
    const py = a.ry * b.px + a.hy * b.py + a.uy * b.pz + a.py;
    const pz = a.rz * b.px + a.hz * b.py + a.uz * b.pz + a.pz;
    out.rx = rx; out.ry = ry; out.rz = rz;
    out.hx = hx; out.hy = hy; out.hz = hz;
    out.ux = ux; out.uy = uy; out.uz = uz;
    out.px = px; out.py = py; out.pz = pz;
    return out;
  }

  // f = Frame::translation(x, y, z).
  function translationInto(f, x, y, z) {
    identity(f);
    f.px = x; f.py = y; f.pz = z;
    return f;
  }

  // f = Frame::rotation(degrees, axis): Rodrigues' formula about the normalized axis.
  function rotationInto(f, degrees, x, y, z) {
    const l = Math.sqrt(x * x + y * y + z * z);
    if (l > 0) {
      x /= l;
      y /= l;
      z /= l;
    }
    const r = degrees * radiansPerDegree;
    const c = Math.cos(r);
    const s = Math.sin(r);
    const t = 1 - c;
    f.rx = t * x * x + c; f.ry = t * x * y + s * z; f.rz = t * x * z - s * y;
    f.hx = t * x * y - s * z; f.hy = t * y * y + c; f.hz = t * y * z + s * x;
    f.ux = t * x * z + s * y; f.uy = t * y * z - s * x; f.uz = t * z * z + c;
    f.px = 0; f.py = 0; f.pz = 0;
    return f;
  }

  // f = inverse of o, as Frame::inverse; a singular frame gives the all-zero frame.
  function inverseInto(f, o) {
    const c0x = o.hy * o.uz - o.hz * o.uy, c0y = o.hz * o.ux - o.hx * o.uz, c0z = o.hx * o.uy - o.hy * o.ux;
    const det = o.rx * c0x + o.ry * c0y + o.rz * c0z;
    if (det === 0 || !Number.isFinite(det)) {
      f.rx = 0; f.ry = 0; f.rz = 0;
      f.hx = 0; f.hy = 0; f.hz = 0;
      f.ux = 0; f.uy = 0; f.uz = 0;
      f.px = 0; f.py = 0; f.pz = 0;
      return f;
    }
    const c1x = o.uy * o.rz - o.uz * o.ry, c1y = o.uz * o.rx - o.ux * o.rz, c1z = o.ux * o.ry - o.uy * o.rx;
    const c2x = o.ry * o.hz - o.rz * o.hy, c2y = o.rz * o.hx - o.rx * o.hz, c2z = o.rx * o.hy - o.ry * o.hx;
    const px = o.px, py = o.py, pz = o.pz;
    f.rx = c0x / det; f.ry = c1x / det; f.rz = c2x / det;
    f.hx = c0y / det; f.hy = c1y / det; f.hz = c2y / det;
    f.ux = c0z / det; f.uy = c1z / det; f.uz = c2z / det;
    f.px = -(f.rx * px + f.hx * py + f.ux * pz);
    f.py = -(f.ry * px + f.hy * py + f.uy * pz);
    f.pz = -(f.rz * px + f.hz * py + f.uz * pz);
    return f;
  }

  // Orthonormal-basis completion shared by setHeading/setUp/setRight (Frame::setHeading etc.).
  // Given the new unit axis a, the reference axis kept from the frame and the old third axis,
  // computes the third axis b (from the cross product, or the old third axis made orthogonal to
  // a when a is parallel to the reference) into basis[0..2] and the completing axis c into
  // basis[3..5]. aFirst: b = a x ref and c = b x a; otherwise b = ref x a and c = a x b.
  const basis = new Float64Array(6);
  function completeBasis(aFirst, x, y, z, refX, refY, refZ, oldX, oldY, oldZ) {
    let bx = aFirst ? y * refZ - z * refY : refY * z - refZ * y;
    let by = aFirst ? z * refX - x * refZ : refZ * x - refX * z;
    let bz = aFirst ? x * refY - y * refX : refX * y - refY * x;
    let l = Math.sqrt(bx * bx + by * by + bz * bz);
    if (l > 0) {
      bx /= l; by /= l; bz /= l;
    }
    if (bx * bx + by * by + bz * bz === 0) {
      const d = oldX * x + oldY * y + oldZ * z;
      bx = oldX - x * d; by = oldY - y * d; bz = oldZ - z * d;
      l = Math.sqrt(bx * bx + by * by + bz * bz);
      if (l > 0) {
        bx /= l; by /= l; bz /= l;
      }
    }
    basis[0] = bx; basis[1] = by; basis[2] = bz;
    basis[3] = aFirst ? by * z - bz * y : y * bz - z * by;
    basis[4] = aFirst ? bz * x - bx * z : z * bx - x * bz;
    basis[5] = aFirst ? bx * y - by * x : x * by - y * bx;
  }

  // Reads a direction argument into arg, normalized; false when it is the zero vector.
  function readDirection(x, y, z) {
    read(x, y, z);
    const l = Math.sqrt(arg[0] * arg[0] + arg[1] * arg[1] + arg[2] * arg[2]);
    if (l > 0) {
      arg[0] /= l; arg[1] /= l; arg[2] /= l;
    }
    return arg[0] * arg[0] + arg[1] * arg[1] + arg[2] * arg[2] !== 0;
  }

  // (x, y, z) * (length / |(x, y, z)|) into arg, or the fallback when (x, y, z) is zero.
  function withLength(x, y, z, length, fx, fy, fz) {
    const l = Math.sqrt(x * x + y * y + z * z);
    if (l > 0) {
      const k = length / l;
      arg[0] = x * k; arg[1] = y * k; arg[2] = z * k;
    } else {
      arg[0] = fx; arg[1] = fy; arg[2] = fz;
    }
  }

  // The three withLength calls of setSize, written out: each column scaled to its size, or the
  // size along its own axis when the column is zero.
  function resize(f, sx, sy, sz) {
    const rx = f.rx, ry = f.ry, rz = f.rz, rl = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (rl > 0) {
      const k = sx / rl;
      f.rx = rx * k; f.ry = ry * k; f.rz = rz * k;
    } else {
      f.rx = sx; f.ry = 0; f.rz = 0;
    }
    const hx = f.hx, hy = f.hy, hz = f.hz, hl = Math.sqrt(hx * hx + hy * hy + hz * hz);
    if (hl > 0) {
      const k = sy / hl;
      f.hx = hx * k; f.hy = hy * k; f.hz = hz * k;
    } else {
      f.hx = 0; f.hy = sy; f.hz = 0;
    }
    const ux = f.ux, uy = f.uy, uz = f.uz, ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
    if (ul > 0) {
      const k = sz / ul;
      f.ux = ux * k; f.uy = uy * k; f.uz = uz * k;
    } else {
      f.ux = 0; f.uy = 0; f.uz = sz;
    }
    return f;
  }

  function columnLength(x, y, z) {
    return Math.sqrt(x * x + y * y + z * z);
  }

  // Turns about the local z, x and y axes: f = f * rotationInto(degrees, axis), that is
  // multiplyInto(f, f, rotation) with Rodrigues' entries for a unit axis evaluated by hand and
  // no scratch frame, giving the same numbers bit for bit. With t = 1 - c (>= 0), an entry such
  // as t*x*y + s*z whose axis components are 0 or 1 reduces exactly: t*0*q is +0, so 0 + s is
  // s + 0 (turning -0 into +0), 0 - s stays 0 - s, t*1*1 + c is t + c (not always 1), and an
  // entry with no s or c term is +0 for a finite angle. Its product with a frame entry q is then
  // q*0, the same product the zero translation of the rotation contributes to the position; for
  // an angle that is not finite every entry is NaN and so is every sum containing c, s or t, so
  // using q*0 there changes nothing. The products by 0 stay: they decide signed zeros and NaNs.
  // turnZ/X/Y are tiny so that JSC inlines them (and folds sin and cos of a constant angle).
  function turnZ(f, degrees) {
    const r = degrees * radiansPerDegree;
    return composeZ(f, Math.cos(r), Math.sin(r));
  }
  function turnX(f, degrees) {
    const r = degrees * radiansPerDegree;
    return composeX(f, Math.cos(r), Math.sin(r));
  }
  function turnY(f, degrees) {
    const r = degrees * radiansPerDegree;
    return composeY(f, Math.cos(r), Math.sin(r));
  }
  // Rotation columns (c, s+0, 0), (0-s, c, 0), (0, 0, t+c).
  function composeZ(f, c, s) {
    const sp = s + 0, sn = 0 - s, tc = 1 - c + c;
    const rx = f.rx, hx = f.hx, ux = f.ux, rx0 = rx * 0, hx0 = hx * 0, ux0 = ux * 0, x0 = rx0 + hx0;
    const ry = f.ry, hy = f.hy, uy = f.uy, ry0 = ry * 0, hy0 = hy * 0, uy0 = uy * 0, y0 = ry0 + hy0;
    const rz = f.rz, hz = f.hz, uz = f.uz, rz0 = rz * 0, hz0 = hz * 0, uz0 = uz * 0, z0 = rz0 + hz0;
    f.rx = rx * c + hx * sp + ux0; f.ry = ry * c + hy * sp + uy0; f.rz = rz * c + hz * sp + uz0;
    f.hx = rx * sn + hx * c + ux0; f.hy = ry * sn + hy * c + uy0; f.hz = rz * sn + hz * c + uz0;
    f.ux = x0 + ux * tc; f.uy = y0 + uy * tc; f.uz = z0 + uz * tc;
    f.px = x0 + ux0 + f.px; f.py = y0 + uy0 + f.py; f.pz = z0 + uz0 + f.pz;
    return f;
  }
  // Rotation columns (t+c, 0, 0), (0, c, s+0), (0, 0-s, c).
  function composeX(f, c, s) {
    const sp = s + 0, sn = 0 - s, tc = 1 - c + c;
    const rx = f.rx, hx = f.hx, ux = f.ux, rx0 = rx * 0, hx0 = hx * 0, ux0 = ux * 0;
    const ry = f.ry, hy = f.hy, uy = f.uy, ry0 = ry * 0, hy0 = hy * 0, uy0 = uy * 0;
    const rz = f.rz, hz = f.hz, uz = f.uz, rz0 = rz * 0, hz0 = hz * 0, uz0 = uz * 0;
    f.rx = rx * tc + hx0 + ux0; f.ry = ry * tc + hy0 + uy0; f.rz = rz * tc + hz0 + uz0;
    f.hx = rx0 + hx * c + ux * sp; f.hy = ry0 + hy * c + uy * sp; f.hz = rz0 + hz * c + uz * sp;
    f.ux = rx0 + hx * sn + ux * c; f.uy = ry0 + hy * sn + uy * c; f.uz = rz0 + hz * sn + uz * c;
    f.px = rx0 + hx0 + ux0 + f.px; f.py = ry0 + hy0 + uy0 + f.py; f.pz = rz0 + hz0 + uz0 + f.pz;
    return f;
  }
  // Rotation columns (c, 0, 0-s), (0, t+c, 0), (s+0, 0, c).
  function composeY(f, c, s) {
    const sp = s + 0, sn = 0 - s, tc = 1 - c + c;
    const rx = f.rx, hx = f.hx, ux = f.ux, rx0 = rx * 0, hx0 = hx * 0, ux0 = ux * 0;
    const ry = f.ry, hy = f.hy, uy = f.uy, ry0 = ry * 0, hy0 = hy * 0, uy0 = uy * 0;
    const rz = f.rz, hz = f.hz, uz = f.uz, rz0 = rz * 0, hz0 = hz * 0, uz0 = uz * 0;
    f.rx = rx * c + hx0 + ux * sn; f.ry = ry * c + hy0 + uy * sn; f.rz = rz * c + hz0 + uz * sn;
    f.hx = rx0 + hx * tc + ux0; f.hy = ry0 + hy * tc + uy0; f.hz = rz0 + hz * tc + uz0;
    f.ux = rx * sp + hx0 + ux * c; f.uy = ry * sp + hy0 + uy * c; f.uz = rz * sp + hz0 + uz * c;
    f.px = rx0 + hx0 + ux0 + f.px; f.py = ry0 + hy0 + uy0 + f.py; f.pz = rz0 + hz0 + uz0 + f.pz;
    return f;
  }

  // f.translate of decoded numbers.
  function translateBy(f, x, y, z) {
    const px = f.rx * x + f.hx * y + f.ux * z + f.px;
    const py = f.ry * x + f.hy * y + f.uy * z + f.py;
    const pz = f.rz * x + f.hz * y + f.uz * z + f.pz;
    f.px = px; f.py = py; f.pz = pz;
    return f;
  }

  // A new vector of the frame's type (Vector2 drops z).
  function vec(f, x, y, z) {
    return new f.__Vector(x, y, z);
  }
  // The direction normalized in 3D (then Frame2 drops z); the zero vector stays zero.
  function unit(f, x, y, z) {
    const l = Math.sqrt(x * x + y * y + z * z);
    return l > 0 ? new f.__Vector(x / l, y / l, z / l) : new f.__Vector(x, y, z);
  }

  // f = T(point) * R(degrees, axis) * T(-point) * f, R by the right-hand rule.
  function rotateAbout(f, degrees, point, axis) {
    read(point);
    const x = arg[0], y = arg[1], z = arg[2];
    if (axis === undefined) {
      arg[0] = 0; arg[1] = 0; arg[2] = 1;
    } else {
      read(axis);
    }
    translationInto(scratchA, x, y, z);
    multiplyInto(scratchA, scratchA, rotationInto(scratchB, degrees, arg[0], arg[1], arg[2]));
    multiplyInto(scratchA, scratchA, translationInto(scratchB, -x, -y, -z));
    return multiplyInto(f, scratchA, f);
  }

  const frameMethods = {
    reset() {
      return identity(this);
    },
    copy() {
      return new this.constructor(this);
    },

    translate(x, y, z) {
      return translateBy(this, argX(x), argY(x, y), argZ(x, z));
    },
    advance(distance) {
      this.px = this.px + this.hx * distance;
      this.py = this.py + this.hy * distance;
      this.pz = this.pz + this.hz * distance;
      return this;
    },
    setPosition(x, y, z) {
      const px = argX(x), py = argY(x, y), pz = argZ(x, z);
      this.px = px; this.py = py; this.pz = pz;
      return this;
    },
    setHeading(x, y, z) {
      if (!readDirection(x, y, z)) return this;
      const sx = columnLength(this.rx, this.ry, this.rz);
      const sy = columnLength(this.hx, this.hy, this.hz);
      const sz = columnLength(this.ux, this.uy, this.uz);
      completeBasis(true, arg[0], arg[1], arg[2], this.ux, this.uy, this.uz, this.rx, this.ry, this.rz);
      this.rx = basis[0] * sx; this.ry = basis[1] * sx; this.rz = basis[2] * sx;
      this.hx = arg[0] * sy; this.hy = arg[1] * sy; this.hz = arg[2] * sy;
      this.ux = basis[3] * sz; this.uy = basis[4] * sz; this.uz = basis[5] * sz;
      return this;
    },
    setUp(x, y, z) {
      if (!readDirection(x, y, z)) return this;
      const sx = columnLength(this.rx, this.ry, this.rz);
      const sy = columnLength(this.hx, this.hy, this.hz);
      const sz = columnLength(this.ux, this.uy, this.uz);
      completeBasis(false, arg[0], arg[1], arg[2], this.hx, this.hy, this.hz, this.rx, this.ry, this.rz);
      this.rx = basis[0] * sx; this.ry = basis[1] * sx; this.rz = basis[2] * sx;
      this.hx = basis[3] * sy; this.hy = basis[4] * sy; this.hz = basis[5] * sy;
      this.ux = arg[0] * sz; this.uy = arg[1] * sz; this.uz = arg[2] * sz;
      return this;
    },
    setRight(x, y, z) {
      if (!readDirection(x, y, z)) return this;
      const sx = columnLength(this.rx, this.ry, this.rz);
      const sy = columnLength(this.hx, this.hy, this.hz);
      const sz = columnLength(this.ux, this.uy, this.uz);
      completeBasis(false, arg[0], arg[1], arg[2], this.ux, this.uy, this.uz, this.hx, this.hy, this.hz);
      this.rx = arg[0] * sx; this.ry = arg[1] * sx; this.rz = arg[2] * sx;
      this.hx = basis[0] * sy; this.hy = basis[1] * sy; this.hz = basis[2] * sy;
      this.ux = basis[3] * sz; this.uy = basis[4] * sz; this.uz = basis[5] * sz;
      return this;
    },
    // setSize(s) sets all three sizes; setSize(sx, sy[, sz]) and setSize(vector) keep the current
    // z size when z is not given (a 2D call must not flatten the frame).
    setSize(x, y, z) {
      let sx, sy, sz;
      const keepZ = columnLength(this.ux, this.uy, this.uz);
      if (isObject(x)) {
        sx = num(x.x);
        sy = num(x.y);
        sz = x.z === undefined ? keepZ : +x.z;
      } else if (y === undefined) {
        sx = sy = sz = num(x);
      } else {
        sx = num(x);
        sy = +y;
        sz = z === undefined ? keepZ : +z;
      }
      return resize(this, sx, sy, sz);
    },
    // scale(sx, sy[, sz]) multiplies the axes' lengths — the right axis by sx, the heading by sy,
    // up by sz (default 1) — so what the frame places is scaled in its own coordinates, after
    // the translations and before the rotations that follow; scale(s) scales all three,
    // scale(vector) takes its x, y and z (default 1).
    scale(x, y, z) {
      let sx, sy, sz;
      if (isObject(x)) {
        sx = num(x.x);
        sy = num(x.y);
        sz = x.z === undefined ? 1 : +x.z;
      } else if (y === undefined) {
        sx = sy = sz = num(x);
      } else {
        sx = num(x);
        sy = +y;
        sz = z === undefined ? 1 : +z;
      }
      this.rx *= sx; this.ry *= sx; this.rz *= sx;
      this.hx *= sy; this.hy *= sy; this.hz *= sy;
      this.ux *= sz; this.uy *= sz; this.uz *= sz;
      return this;
    },

    position() {
      return new this.__Vector(this.px, this.py, this.pz);
    },
    // Unit directions of the axes; size() gives their lengths.
    heading() {
      return unit(this, this.hx, this.hy, this.hz);
    },
    up() {
      return unit(this, this.ux, this.uy, this.uz);
    },
    right() {
      return unit(this, this.rx, this.ry, this.rz);
    },
    size() {
      return vec(
        this,
        columnLength(this.rx, this.ry, this.rz),
        columnLength(this.hx, this.hy, this.hz),
        columnLength(this.ux, this.uy, this.uz),
      );
    },

    // rotateDeg(angle) turns about the local z axis; rotateDeg(angle, point[, axis]) rotates in
    // parent coordinates about the line through point along axis (default (0, 0, 1)). Deco's
    // sign (Frame::turn): clockwise seen from the axis's tip, so the heading (0, 1) turns to
    // (sin a, cos a); the rotations below are the right-hand rule's, hence the negated angle.
    rotateDeg(degrees, point, axis) {
      if (point === undefined) return turnZ(this, -degrees);
      return rotateAbout(this, -degrees, point, axis);
    },
    rotatePitch(degrees) {
      return turnX(this, degrees);
    },
    rotateYaw(degrees) {
      return turnZ(this, -degrees);
    },
    rotateRoll(degrees) {
      return turnY(this, degrees);
    },
    // Turns the heading towards point by at most maxDegrees, rotating the frame in parent
    // coordinates about its position around heading x (point - position), as
    // Frame::rotateTowards; a heading and direction both with z = 0 turn about the parent's z.
    rotateTowards(point, maxDegrees) {
      read(point);
      const hx = this.hx, hy = this.hy, hz = this.hz;
      const dx = arg[0] - this.px, dy = arg[1] - this.py, dz = arg[2] - this.pz;
      const limit = Math.abs(maxDegrees);
      const px = this.px, py = this.py, pz = this.pz;
      if (hz === 0 && dz === 0) {
        if (hx * hx + hy * hy === 0 || dx * dx + dy * dy === 0) return this;
        const angle = Math.atan2(hx * dy - hy * dx, hx * dx + hy * dy) / radiansPerDegree;
        // std::clamp, including its behaviour for a NaN limit.
        const clamped = angle < -limit ? -limit : limit < angle ? limit : angle;
        rotationInto(scratchA, clamped, 0, 0, 1);
      } else {
        if (hx * hx + hy * hy + hz * hz === 0 || dx * dx + dy * dy + dz * dz === 0) return this;
        let ax = hy * dz - hz * dy, ay = hz * dx - hx * dz, az = hx * dy - hy * dx;
        const angle = Math.atan2(Math.sqrt(ax * ax + ay * ay + az * az), hx * dx + hy * dy + hz * dz) / radiansPerDegree;
        if (ax * ax + ay * ay + az * az === 0) {
          if (angle === 0) return this;
          // Straight behind: about up (to the left), or right when up is along the heading.
          const cx = hy * this.uz - hz * this.uy, cy = hz * this.ux - hx * this.uz, cz = hx * this.uy - hy * this.ux;
          const useUp = cx * cx + cy * cy + cz * cz > 0;
          ax = useUp ? this.ux : this.rx;
          ay = useUp ? this.uy : this.ry;
          az = useUp ? this.uz : this.rz;
        }
        // std::min(angle, limit).
        rotationInto(scratchA, limit < angle ? limit : angle, ax, ay, az);
      }
      multiplyInto(this, scratchA, this);
      this.px = px; this.py = py; this.pz = pz;
      return this;
    },
    // heading += (x, y) in the xy plane keeping the heading's length; right follows, up stays.
    addToHeading(x, y) {
      read(x, y);
      const nx = this.hx + arg[0], ny = this.hy + arg[1], nz = this.hz;
      if (nx * nx + ny * ny + nz * nz === 0) return this;
      const hl = columnLength(this.hx, this.hy, this.hz);
      const rl = columnLength(this.rx, this.ry, this.rz);
      withLength(nx, ny, nz, hl, this.hx, this.hy, this.hz);
      this.hx = arg[0]; this.hy = arg[1]; this.hz = arg[2];
      withLength(
        this.hy * this.uz - this.hz * this.uy,
        this.hz * this.ux - this.hx * this.uz,
        this.hx * this.uy - this.hy * this.ux,
        rl,
        this.rx,
        this.ry,
        this.rz,
      );
      this.rx = arg[0]; this.ry = arg[1]; this.rz = arg[2];
      return this;
    },

    applyToPoint(x, y, z) {
      const ax = argX(x), ay = argY(x, y), az = argZ(x, z);
      return new this.__Vector(
        this.rx * ax + this.hx * ay + this.ux * az + this.px,
        this.ry * ax + this.hy * ay + this.uy * az + this.py,
        this.rz * ax + this.hz * ay + this.uz * az + this.pz,
      );
    },
    applyToVector(x, y, z) {
      const ax = argX(x), ay = argY(x, y), az = argZ(x, z);
      return new this.__Vector(
        this.rx * ax + this.hx * ay + this.ux * az,
        this.ry * ax + this.hy * ay + this.uy * az,
        this.rz * ax + this.hz * ay + this.uz * az,
      );
    },
    // Parent coordinates to frame coordinates; a singular frame maps everything to the origin.
    toLocalCoords(x, y, z) {
      read(x, y, z);
      const i = inverseInto(scratchA, this);
      return vec(
        this,
        i.rx * arg[0] + i.hx * arg[1] + i.ux * arg[2] + i.px,
        i.ry * arg[0] + i.hy * arg[1] + i.uy * arg[2] + i.py,
        i.rz * arg[0] + i.hz * arg[1] + i.uz * arg[2] + i.pz,
      );
    },
    inverse() {
      return inverseInto(new this.constructor(), this);
    },
    // this * frame (apply frame, then this) as a new frame of this frame's type.
    multiply(frame) {
      if (!isFrame(frame)) throw new TypeError(`${this.constructor.name}.multiply: the argument is not a frame`);
      return multiplyInto(new this.constructor(), this, frame);
    },

    // Operator protocol: frame * frame is the matrix product, frame * vector applies it to a point.
    __mul(b) {
      if (typeof b === "object" && b !== null) {
        if (typeof b.rx === "number") return multiplyInto(new this.constructor(), this, b);
        if (b.x !== undefined) return this.applyToPoint(b);
      }
      throw new TypeError(`${this.constructor.name} * ${isObject(b) ? "object" : typeof b} is not defined`);
    },
    // All 12 numbers === (Frame2 and Frame3 are one type, as in C++).
    __eq(b) {
      return (
        isFrame(b) &&
        this.rx === b.rx && this.ry === b.ry && this.rz === b.rz &&
        this.hx === b.hx && this.hy === b.hy && this.hz === b.hz &&
        this.ux === b.ux && this.uy === b.uy && this.uz === b.uz &&
        this.px === b.px && this.py === b.py && this.pz === b.pz
      );
    },
    toString() {
      const v = (x, y, z) => `(${x}, ${y}, ${z})`;
      return (
        `${this.constructor.name}(right ${v(this.rx, this.ry, this.rz)}, heading ${v(this.hx, this.hy, this.hz)}, ` +
        `up ${v(this.ux, this.uy, this.uz)}, position ${v(this.px, this.py, this.pz)})`
      );
    },
  };

  // Prototype members are non-enumerable so that for-in over a frame sees only its 12 numbers.
  function hidden(value) {
    return { value, writable: true, configurable: true };
  }
  const shared = Object.create(Object.prototype);
  for (const key of Object.keys(frameMethods)) Object.defineProperty(shared, key, hidden(frameMethods[key]));

  // new F() is the identity, new F(frame) a copy. Frame2 and Frame3 are two constructors with
  // the same body written out twice, not two closures of one function: JSC keeps the allocation
  // profile per function body, and a body that constructs two types allocates through its slow
  // path. The 12 fields are assigned in the body itself, so the engine sizes the objects for them.
  function notAFrame(name) {
    return new TypeError(`new ${name}(frame): the argument is not a frame`);
  }
  function Frame2(frame) {
    let rx = 1, ry = 0, rz = 0, hx = 0, hy = 1, hz = 0, ux = 0, uy = 0, uz = 1, px = 0, py = 0, pz = 0;
    if (frame !== undefined && frame !== null) {
      if (typeof frame.rx !== "number") throw notAFrame("Frame2");
      rx = frame.rx; ry = frame.ry; rz = frame.rz;
      hx = frame.hx; hy = frame.hy; hz = frame.hz;
      ux = frame.ux; uy = frame.uy; uz = frame.uz;
      px = frame.px; py = frame.py; pz = frame.pz;
    }
    this.rx = rx; this.ry = ry; this.rz = rz;
    this.hx = hx; this.hy = hy; this.hz = hz;
    this.ux = ux; this.uy = uy; this.uz = uz;
    this.px = px; this.py = py; this.pz = pz;
  }
  function Frame3(frame) {
    let rx = 1, ry = 0, rz = 0, hx = 0, hy = 1, hz = 0, ux = 0, uy = 0, uz = 1, px = 0, py = 0, pz = 0;
    if (frame !== undefined && frame !== null) {
      if (typeof frame.rx !== "number") throw notAFrame("Frame3");
      rx = frame.rx; ry = frame.ry; rz = frame.rz;
      hx = frame.hx; hy = frame.hy; hz = frame.hz;
      ux = frame.ux; uy = frame.uy; uz = frame.uz;
      px = frame.px; py = frame.py; pz = frame.pz;
    }
    this.rx = rx; this.ry = ry; this.rz = rz;
    this.hx = hx; this.hy = hy; this.hz = hz;
    this.ux = ux; this.uy = uy; this.uz = uz;
    this.px = px; this.py = py; this.pz = pz;
  }
  Frame2.prototype = Object.create(shared, { constructor: hidden(Frame2), __Vector: { value: Vector2 } });
  Frame3.prototype = Object.create(shared, { constructor: hidden(Frame3), __Vector: { value: Vector3 } });

  // Scratch frames for composite operations (Frame3 instances, so the hot code sees few shapes).
  const scratchA = new Frame3();
  const scratchB = new Frame3();

  globalThis.Frame2 = Frame2;
  globalThis.Frame2d = Frame2;
  globalThis.Frame3 = Frame3;
})();
