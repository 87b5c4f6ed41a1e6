// Vector2, Vector3, Vector4: the scriptal vector objects (paper Appendix C), twins of the C++
// value types in src/core/vector.h. Fields .x .y [.z [.w]] are plain own numbers; the methods
// __add __sub __mul __rmul __div __neg __eq are the operator protocol that the rewritten
// scriptal code dispatches to. Operators return new vectors; mixing dimensions gives the larger
// dimension, a missing component counting as 0. Evaluated as a plain script in the JS context.
// The hot paths are shaped for JSC's inliner (bench/prelude/README.md, bench/prelude/run).
(function () {
  "use strict";

  function zOf(v) {
    return v.z === undefined ? 0 : v.z;
  }
  function wOf(v) {
    return v.w === undefined ? 0 : v.w;
  }
  function isObject(v) {
    return typeof v === "object" && v !== null;
  }

  // new VectorN(x, y, ...) or new VectorN(otherVector) to copy; missing components are 0.
  // +(v ?? 0) is num(v) (null gives 0 either way), written inline so that the constructors stay
  // under JSC's size limit for inlining a `new` (Vector2 and Vector3 are; Vector4 is not).
  function Vector2(x, y) {
    if (typeof x === "object" && x !== null) {
      y = x.y;
      x = x.x;
    }
    x = +(x ?? 0); y = +(y ?? 0);
    this.x = x;
    this.y = y;
  }
  function Vector3(x, y, z) {
    if (typeof x === "object" && x !== null) {
      z = x.z;
      y = x.y;
      x = x.x;
    }
    x = +(x ?? 0); y = +(y ?? 0); z = +(z ?? 0);
    this.x = x;
    this.y = y;
    this.z = z;
  }
  function Vector4(x, y, z, w) {
    if (typeof x === "object" && x !== null) {
      w = x.w;
      z = x.z;
      y = x.y;
      x = x.x;
    }
    x = +(x ?? 0); y = +(y ?? 0); z = +(z ?? 0); w = +(w ?? 0);
    this.x = x;
    this.y = y;
    this.z = z;
    this.w = w;
  }

  function make(dim, x, y, z, w) {
    if (dim === 2) return new Vector2(x, y);
    if (dim === 3) return new Vector3(x, y, z);
    return new Vector4(x, y, z, w);
  }

  // The dimension of one of our vectors, 0 for anything else.
  function dimOf(v) {
    return (isObject(v) && v.__dim) || 0;
  }

  function operandError(a, op, b) {
    const name = (v) => (isObject(v) ? (v.constructor && v.constructor.name) || "object" : typeof v);
    return new TypeError(`${name(a)} ${op} ${name(b)} is not defined`);
  }

  // Performance: every type has its own copy of each hot method (so that `this` has one shape
  // at each of them) with a straight-line path for the common operands — same dimension, or a
  // number for * and / — and falls back to the generic functions below for everything else
  // (mixed dimensions, strings, errors). A fast path computes exactly what the generic path
  // would for those operands. No helper takes a closure, no scratch objects.
  function addSlow(a, b) {
    if (typeof b === "string") return a.toString() + b;
    const d = dimOf(b);
    if (!d) throw operandError(a, "+", b);
    return make(Math.max(a.__dim, d), a.x + b.x, a.y + b.y, zOf(a) + zOf(b), wOf(a) + wOf(b));
  }
  function subSlow(a, b) {
    const d = dimOf(b);
    if (!d) throw operandError(a, "-", b);
    return make(Math.max(a.__dim, d), a.x - b.x, a.y - b.y, zOf(a) - zOf(b), wOf(a) - wOf(b));
  }
  // The right-hand side of * (and of scalar * vector): a vector (component-wise) or a scalar.
  function mulSlow(a, b) {
    if (isObject(b)) {
      const d = dimOf(b);
      if (!d) throw operandError(a, "*", b);
      return make(Math.max(a.__dim, d), a.x * b.x, a.y * b.y, zOf(a) * zOf(b), wOf(a) * wOf(b));
    }
    const s = +b;
    return make(a.__dim, a.x * s, a.y * s, zOf(a) * s, wOf(a) * s);
  }
  function divSlow(a, b) {
    if (isObject(b)) {
      const d = dimOf(b);
      if (!d) throw operandError(a, "/", b);
      return make(Math.max(a.__dim, d), a.x / b.x, a.y / b.y, zOf(a) / zOf(b), wOf(a) / wOf(b));
    }
    const s = +b;
    return make(a.__dim, a.x / s, a.y / s, zOf(a) / s, wOf(a) / s);
  }

  // Members every type shares (not hot).
  const common = {
    // Normalizes in place and returns this; the zero vector stays zero.
    normalize() {
      const l = this.length();
      if (l > 0) {
        this.x /= l;
        this.y /= l;
        if (this.__dim > 2) this.z /= l;
        if (this.__dim > 3) this.w /= l;
      }
      return this;
    },
    toString() {
      const d = this.__dim;
      return `(${this.x}, ${this.y}${d > 2 ? `, ${this.z}` : ""}${d > 3 ? `, ${this.w}` : ""})`;
    },
  };

  // Straight-line arithmetic for Vector4 (Vector2 and Vector3 have it in their methods): the
  // generic formulas (zOf, wOf of either operand) for operands of that dimension, so that every
  // result is the one the generic path gives.
  function add4(a, b) { return new Vector4(a.x + b.x, a.y + b.y, zOf(a) + zOf(b), wOf(a) + wOf(b)); }
  function sub4(a, b) { return new Vector4(a.x - b.x, a.y - b.y, zOf(a) - zOf(b), wOf(a) - wOf(b)); }
  function scale4(a, s) { return new Vector4(a.x * s, a.y * s, zOf(a) * s, wOf(a) * s); }
  function divide4(a, s) { return new Vector4(a.x / s, a.y / s, zOf(a) / s, wOf(a) / s); }
  // The components after the dimension check of __eq.
  function same(a, b) {
    if (a.x !== b.x || a.y !== b.y) return false;
    const az = a.z, bz = b.z, aw = a.w, bw = b.w;
    return (az === undefined ? 0 : az) === (bz === undefined ? 0 : bz) && (aw === undefined ? 0 : aw) === (bw === undefined ? 0 : bw);
  }

  // Per-type members: the same operations written once per dimension. The fast paths of Vector2
  // and Vector3 are written out in the method (zOf inlined as `z === undefined ? 0 : z`): JSC
  // inlines at most four calls deep counting from the function it compiles, the scriptal's own
  // calls included, and __op.add -> __add -> new Vector3 already takes three.
  const methods2 = {
    lengthSquared() {
      return this.dot(this);
    },
    length() {
      return Math.sqrt(this.dot(this));
    },
    dot(v) {
      return this.x * v.x + this.y * v.y + zOf(this) * zOf(v) + wOf(this) * wOf(v);
    },
    // vector + string concatenates, as plain JavaScript would.
    __add(b) {
      if (typeof b === "object" && b !== null && b.__dim === 2) return new Vector2(this.x + b.x, this.y + b.y);
      return addSlow(this, b);
    },
    __sub(b) {
      if (typeof b === "object" && b !== null && b.__dim === 2) return new Vector2(this.x - b.x, this.y - b.y);
      return subSlow(this, b);
    },
    __mul(b) {
      if (typeof b === "number") return new Vector2(this.x * b, this.y * b);
      return mulSlow(this, b);
    },
    // scalar * vector (multiplication commutes, so this equals vector * scalar bit for bit).
    __rmul(a) {
      if (typeof a === "number") return new Vector2(this.x * a, this.y * a);
      return mulSlow(this, a);
    },
    __div(b) {
      if (typeof b === "number") return new Vector2(this.x / b, this.y / b);
      return divSlow(this, b);
    },
    __neg() {
      return new Vector2(-this.x, -this.y);
    },
    // Same dimension and every component ===; false for anything that is not a vector.
    __eq(b) {
      return typeof b === "object" && b !== null && b.__dim === 2 && same(this, b);
    },
    // The z component of the 3D cross product of (x, y, 0) and (v.x, v.y, 0).
    cross(v) {
      return this.x * v.y - this.y * v.x;
    },
  };
  const methods3 = {
    lengthSquared() {
      return this.dot(this);
    },
    length() {
      return Math.sqrt(this.dot(this));
    },
    dot(v) {
      return this.x * v.x + this.y * v.y + zOf(this) * zOf(v) + wOf(this) * wOf(v);
    },
    __add(b) {
      if (typeof b === "object" && b !== null && b.__dim === 3) {
        const az = this.z, bz = b.z;
        return new Vector3(this.x + b.x, this.y + b.y, (az === undefined ? 0 : az) + (bz === undefined ? 0 : bz));
      }
      return addSlow(this, b);
    },
    __sub(b) {
      if (typeof b === "object" && b !== null && b.__dim === 3) {
        const az = this.z, bz = b.z;
        return new Vector3(this.x - b.x, this.y - b.y, (az === undefined ? 0 : az) - (bz === undefined ? 0 : bz));
      }
      return subSlow(this, b);
    },
    __mul(b) {
      if (typeof b === "number") {
        const az = this.z;
        return new Vector3(this.x * b, this.y * b, (az === undefined ? 0 : az) * b);
      }
      return mulSlow(this, b);
    },
    __rmul(a) {
      if (typeof a === "number") {
        const az = this.z;
        return new Vector3(this.x * a, this.y * a, (az === undefined ? 0 : az) * a);
      }
      return mulSlow(this, a);
    },
    __div(b) {
      if (typeof b === "number") {
        const az = this.z;
        return new Vector3(this.x / b, this.y / b, (az === undefined ? 0 : az) / b);
      }
      return divSlow(this, b);
    },
    __neg() {
      const az = this.z;
      return new Vector3(-this.x, -this.y, -(az === undefined ? 0 : az));
    },
    __eq(b) {
      return typeof b === "object" && b !== null && b.__dim === 3 && same(this, b);
    },
    cross(v) {
      const vz = zOf(v);
      return new Vector3(this.y * vz - this.z * v.y, this.z * v.x - this.x * vz, this.x * v.y - this.y * v.x);
    },
  };
  const methods4 = {
    lengthSquared() {
      return this.dot(this);
    },
    length() {
      return Math.sqrt(this.dot(this));
    },
    dot(v) {
      return this.x * v.x + this.y * v.y + zOf(this) * zOf(v) + wOf(this) * wOf(v);
    },
    __add(b) {
      if (typeof b === "object" && b !== null && b.__dim === 4) return add4(this, b);
      return addSlow(this, b);
    },
    __sub(b) {
      if (typeof b === "object" && b !== null && b.__dim === 4) return sub4(this, b);
      return subSlow(this, b);
    },
    __mul(b) {
      if (typeof b === "number") return scale4(this, b);
      return mulSlow(this, b);
    },
    __rmul(a) {
      if (typeof a === "number") return scale4(this, a);
      return mulSlow(this, a);
    },
    __div(b) {
      if (typeof b === "number") return divide4(this, b);
      return divSlow(this, b);
    },
    __neg() {
      return new Vector4(-this.x, -this.y, -zOf(this), -wOf(this));
    },
    __eq(b) {
      return typeof b === "object" && b !== null && b.__dim === 4 && same(this, b);
    },
    // The cross product of the xyz parts, w = 0 (a direction).
    cross(v) {
      const z = zOf(this), vz = zOf(v);
      return new Vector4(this.y * vz - z * v.y, z * v.x - this.x * vz, this.x * v.y - this.y * v.x, 0);
    },
  };

  const memberOrder = ["lengthSquared", "length", "dot", "normalize", "toString", "__add", "__sub", "__mul",
    "__rmul", "__div", "__neg", "__eq", "cross"];

  // Prototype members are non-enumerable so that for-in over a vector sees only its components.
  function install(Vector, dim, own) {
    const proto = Object.create(null);
    for (const key of memberOrder) {
      const value = Object.prototype.hasOwnProperty.call(own, key) ? own[key] : common[key];
      if (value !== undefined) proto[key] = { value, writable: true, configurable: true };
    }
    proto.constructor = { value: Vector, writable: true, configurable: true };
    proto.__dim = { value: dim };
    Vector.prototype = Object.create(Object.prototype, proto);
    globalThis[Vector.name] = Vector;
  }

  install(Vector2, 2, methods2);
  install(Vector3, 3, methods3);
  install(Vector4, 4, methods4);
})();
