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

  // Per-type members. The three tables are the same operations written once per dimension; the
  // generic formulas (zOf, wOf of either operand) are kept so that every result is the same.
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
      if (isObject(b) && b.__dim === 2) return new Vector2(this.x + b.x, this.y + b.y);
      return addSlow(this, b);
    },
    __sub(b) {
      if (isObject(b) && b.__dim === 2) return new Vector2(this.x - b.x, this.y - b.y);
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
      return (
        isObject(b) && b.__dim === 2 &&
        this.x === b.x && this.y === b.y && zOf(this) === zOf(b) && wOf(this) === wOf(b)
      );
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
      if (isObject(b) && b.__dim === 3) return new Vector3(this.x + b.x, this.y + b.y, zOf(this) + zOf(b));
      return addSlow(this, b);
    },
    __sub(b) {
      if (isObject(b) && b.__dim === 3) return new Vector3(this.x - b.x, this.y - b.y, zOf(this) - zOf(b));
      return subSlow(this, b);
    },
    __mul(b) {
      if (typeof b === "number") return new Vector3(this.x * b, this.y * b, zOf(this) * b);
      return mulSlow(this, b);
    },
    __rmul(a) {
      if (typeof a === "number") return new Vector3(this.x * a, this.y * a, zOf(this) * a);
      return mulSlow(this, a);
    },
    __div(b) {
      if (typeof b === "number") return new Vector3(this.x / b, this.y / b, zOf(this) / b);
      return divSlow(this, b);
    },
    __neg() {
      return new Vector3(-this.x, -this.y, -zOf(this));
    },
    __eq(b) {
      return (
        isObject(b) && b.__dim === 3 &&
        this.x === b.x && this.y === b.y && zOf(this) === zOf(b) && wOf(this) === wOf(b)
      );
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
      if (isObject(b) && b.__dim === 4)
        return new Vector4(this.x + b.x, this.y + b.y, zOf(this) + zOf(b), wOf(this) + wOf(b));
      return addSlow(this, b);
    },
    __sub(b) {
      if (isObject(b) && b.__dim === 4)
        return new Vector4(this.x - b.x, this.y - b.y, zOf(this) - zOf(b), wOf(this) - wOf(b));
      return subSlow(this, b);
    },
    __mul(b) {
      if (typeof b === "number") return new Vector4(this.x * b, this.y * b, zOf(this) * b, wOf(this) * b);
      return mulSlow(this, b);
    },
    __rmul(a) {
      if (typeof a === "number") return new Vector4(this.x * a, this.y * a, zOf(this) * a, wOf(this) * a);
      return mulSlow(this, a);
    },
    __div(b) {
      if (typeof b === "number") return new Vector4(this.x / b, this.y / b, zOf(this) / b, wOf(this) / b);
      return divSlow(this, b);
    },
    __neg() {
      return new Vector4(-this.x, -this.y, -zOf(this), -wOf(this));
    },
    __eq(b) {
      return (
        isObject(b) && b.__dim === 4 &&
        this.x === b.x && this.y === b.y && zOf(this) === zOf(b) && wOf(this) === wOf(b)
      );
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
