// operators.js — the dispatch object `__op` that code produced by decoRewrite (rewrite.js) calls.
// Numbers take a fast path; then the object protocol (__add, __sub, __mul / __rmul, __div, __neg,
// __eq); everything else falls through to the plain JavaScript operator, so plain code keeps
// exactly JavaScript's results (strings, BigInt, null/undefined, valueOf/toString, Dates, ...).
var __op = (function () {
  "use strict";
  function add(a, b) {
    if (typeof a === "number" && typeof b === "number") return a + b;
    if (typeof a === "object" && a !== null && typeof a.__add === "function") return a.__add(b);
    return a + b;
  }
  function sub(a, b) {
    if (typeof a === "number" && typeof b === "number") return a - b;
    if (typeof a === "object" && a !== null && typeof a.__sub === "function") return a.__sub(b);
    return a - b;
  }
  function mul(a, b) {
    if (typeof a === "number" && typeof b === "number") return a * b;
    if (typeof a === "object" && a !== null && typeof a.__mul === "function") return a.__mul(b);
    if (typeof b === "object" && b !== null && typeof b.__rmul === "function") return b.__rmul(a);
    return a * b;
  }
  function div(a, b) {
    if (typeof a === "number" && typeof b === "number") return a / b;
    if (typeof a === "object" && a !== null && typeof a.__div === "function") return a.__div(b);
    return a / b;
  }
  function neg(a) {
    if (typeof a === "number") return -a;
    if (typeof a === "object" && a !== null && typeof a.__neg === "function") return a.__neg();
    return -a;
  }
  function eq(a, b) {
    if (typeof a === "number" && typeof b === "number") return a == b;
    if (typeof a === "object" && a !== null && typeof a.__eq === "function") return a.__eq(b);
    if (typeof b === "object" && b !== null && typeof b.__eq === "function") return b.__eq(a);
    return a == b;
  }
  // !eq(a, b), written out: JSC inlines only a few calls deep, so the call would cost a level.
  function ne(a, b) {
    if (typeof a === "number" && typeof b === "number") return a != b;
    if (typeof a === "object" && a !== null && typeof a.__eq === "function") return !a.__eq(b);
    if (typeof b === "object" && b !== null && typeof b.__eq === "function") return !b.__eq(a);
    return a != b;
  }
  return Object.freeze({ add: add, sub: sub, mul: mul, div: div, neg: neg, eq: eq, ne: ne });
})();
