// Vector2, Vector3, Vector4: the scriptal vector objects (paper Appendix C), twins of the C++
// value types in src/core/vector.h. Fields .x .y [.z [.w]] are plain own numbers; the methods
// __add __sub __mul __rmul __div __neg __eq are the operator protocol that the rewritten
// scriptal code dispatches to. Operators return new vectors; mixing dimensions gives the larger
// dimension, a missing component counting as 0. Evaluated as a plain script in the JS context.
(function () {
  "use strict";

  // A missing argument or component is 0; anything else is converted to a number.
  function num(v) {
    return v === undefined ? 0 : +v;
  }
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
  function Vector2(x, y) {
    if (isObject(x)) {
      y = x.y;
      x = x.x;
    }
    this.x = num(x);
    this.y = num(y);
  }
  function Vector3(x, y, z) {
    if (isObject(x)) {
      z = x.z;
      y = x.y;
      x = x.x;
    }
    this.x = num(x);
    this.y = num(y);
    this.z = num(z);
  }
  function Vector4(x, y, z, w) {
    if (isObject(x)) {
      w = x.w;
      z = x.z;
      y = x.y;
      x = x.x;
    }
    this.x = num(x);
    this.y = num(y);
    this.z = num(z);
    this.w = num(w);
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

  // The right-hand side of * and /: a vector (component-wise) or a scalar.
  function scaled(a, b, op, f) {
    if (isObject(b)) {
      const d = dimOf(b);
      if (!d) throw operandError(a, op, b);
      return make(Math.max(a.__dim, d), f(a.x, b.x), f(a.y, b.y), f(zOf(a), zOf(b)), f(wOf(a), wOf(b)));
    }
    const s = +b;
    return make(a.__dim, f(a.x, s), f(a.y, s), f(zOf(a), s), f(wOf(a), s));
  }
  const times = (p, q) => p * q;
  const over = (p, q) => p / q;

  const methods = {
    lengthSquared() {
      return this.dot(this);
    },
    length() {
      return Math.sqrt(this.dot(this));
    },
    dot(v) {
      return this.x * v.x + this.y * v.y + zOf(this) * zOf(v) + wOf(this) * wOf(v);
    },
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
    // vector + string concatenates, as plain JavaScript would.
    __add(b) {
      if (typeof b === "string") return this.toString() + b;
      const d = dimOf(b);
      if (!d) throw operandError(this, "+", b);
      return make(Math.max(this.__dim, d), this.x + b.x, this.y + b.y, zOf(this) + zOf(b), wOf(this) + wOf(b));
    },
    __sub(b) {
      const d = dimOf(b);
      if (!d) throw operandError(this, "-", b);
      return make(Math.max(this.__dim, d), this.x - b.x, this.y - b.y, zOf(this) - zOf(b), wOf(this) - wOf(b));
    },
    __mul(b) {
      return scaled(this, b, "*", times);
    },
    // scalar * vector (multiplication commutes, so this equals vector * scalar bit for bit).
    __rmul(a) {
      return scaled(this, a, "*", times);
    },
    __div(b) {
      return scaled(this, b, "/", over);
    },
    __neg() {
      return make(this.__dim, -this.x, -this.y, -zOf(this), -wOf(this));
    },
    // Same dimension and every component ===; false for anything that is not a vector.
    __eq(b) {
      return (
        dimOf(b) === this.__dim && this.x === b.x && this.y === b.y && zOf(this) === zOf(b) && wOf(this) === wOf(b)
      );
    },
  };

  // Prototype members are non-enumerable so that for-in over a vector sees only its components.
  function install(Vector, dim, own) {
    const proto = Object.create(null);
    for (const source of [methods, own]) {
      for (const key of Object.keys(source)) proto[key] = { value: source[key], writable: true, configurable: true };
    }
    proto.constructor = { value: Vector, writable: true, configurable: true };
    proto.__dim = { value: dim };
    Vector.prototype = Object.create(Object.prototype, proto);
    globalThis[Vector.name] = Vector;
  }

  install(Vector2, 2, {
    // The z component of the 3D cross product of (x, y, 0) and (v.x, v.y, 0).
    cross(v) {
      return this.x * v.y - this.y * v.x;
    },
  });
  install(Vector3, 3, {
    cross(v) {
      const vz = zOf(v);
      return new Vector3(this.y * vz - this.z * v.y, this.z * v.x - this.x * vz, this.x * v.y - this.y * v.x);
    },
  });
  install(Vector4, 4, {});
})();
