// Symmetry and SymmetryTopology (paper Section 5.2, API-NOTES "Symmetry"): the scriptal's side of
// src/engine/symmetry.h (the groups and their parameters) and of the engine's symmetry modules
// (engine.h, "Symmetry"). Needs engine.js and topology.js evaluated first.
//
// - `new Symmetry` (with or without parentheses) is a module with neither produce nor render;
//   set(type, …) and setSymmetry(type, …) choose its group, checked at once (errors name the
//   type). Parameters: the numbers of API-NOTES in order, then optionally a frame and `local`
//   ("", kTransformToLocal or kFirstMatrixIsIdentity; also accepted as the last number when no
//   frame is given). The group reaches the engine once the symmetry is in it.
// - Membership is the connection member → symmetry under kSymmetryLabel in the global
//   SymmetryTopology (a Topology), and it is kept bidirectional: connecting either way adds the
//   other direction, removing either removes both, and the engine learns each change
//   (__native.setModuleSymmetry). Between two symmetries the first connection made goes from
//   the member to its symmetry, as symmetry.addModule(innerSymmetry) makes it. A module belongs
//   to one symmetry at a time: joining another leaves the first.
// - symmetry.addModule(moduleOrSymmetry) makes the connection; it also registers
//   kUpdateTopology (SymmetryTopology, kSymmetryLabel, kSymmetryLabel) once, so that modules
//   added in a member's produce join its symmetry.
(function () {
  "use strict";

  var ID = Engine.__idSymbol, STATE = Symbol("decoSymmetry");
  var isFrame = __decoIsFrame;
  var IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0];

  globalThis.kFibonacciAngleInDegrees = 180 * (3 - Math.sqrt(5));  // 137.507764…°, the golden angle

  function describe(v) {
    if (typeof v === "string") return JSON.stringify(v.length > 40 ? v.slice(0, 40) + "…" : v);
    if (typeof v === "function") return "a function";
    if (Array.isArray(v)) return "an array";
    if (typeof v === "object" && v !== null) return "an object";
    return String(v);
  }

  function Symmetry() {
    if (!(this instanceof Symmetry)) return new Symmetry();
    Object.defineProperty(this, STATE, {
      value: { args: [kSymmetryNone, 0].concat(IDENTITY), numbers: [], sentTo: 0 },
    });
  }

  function isSymmetry(m) { return typeof m === "object" && m !== null && m[STATE] !== undefined; }
  function stateOf(s, method) {
    if (!isSymmetry(s)) throw new TypeError(method + ": called on " + describe(s) + ", not on a Symmetry");
    return s[STATE];
  }
  // The engine id of a module that is in the engine, else 0.
  function liveId(m) {
    var id = typeof m === "object" && m !== null ? m[ID] : undefined;
    return id !== undefined && __native.containsModule(id) ? id : 0;
  }

  // set / setSymmetry: (type, numbers…, [frame, [local]]).
  function setGroup(s, method, args) {
    var st = stateOf(s, method);
    if (args.length === 0) throw new TypeError(method + ": expected (type, parameters…)");
    var type = __decoConstant(args[0], method);
    if (!Number.isInteger(type)) throw new TypeError(method + ": unknown symmetry type " + describe(args[0]));
    var numbers = [], frame = IDENTITY, local = 0, afterFrame = false;
    for (var i = 1; i < args.length; i++) {
      var v = args[i];
      if (isFrame(v) && !afterFrame) {
        frame = [v.rx, v.ry, v.rz, v.hx, v.hy, v.hz, v.ux, v.uy, v.uz, v.px, v.py, v.pz];
        afterFrame = true;
      } else if (afterFrame && i === args.length - 1 && (typeof v === "string" || typeof v === "number")) {
        local = v === "" || v === 0 ? 0 : __decoConstant(v, method);
        if (local !== 0 && local !== kTransformToLocal && local !== kFirstMatrixIsIdentity)
          throw new TypeError(method + ": local must be \"\", kTransformToLocal or kFirstMatrixIsIdentity, got " + describe(v));
      } else if (typeof v === "number" && !afterFrame) {
        numbers.push(v);
      } else if (v === undefined && i === args.length - 1) {
        // a trailing undefined (an optional parameter passed on): nothing
      } else {
        throw new TypeError(method + ": parameter " + (i + 1) + " is " + describe(v) + "; expected " +
                            (afterFrame ? "local" : "a number or a frame"));
      }
    }
    var call = [0, type, local].concat(frame, numbers);
    try {
      __native.setSymmetry.apply(__native, call);  // checks the parameters
    } catch (e) {
      throw new TypeError(method + ": " + (e && e.message));  // the message names the type
    }
    st.args = call.slice(1);
    st.sentTo = 0;
    send(s);
    return s;
  }

  // Hands the group to the engine once the symmetry is in it (again after each set).
  function send(s) {
    var st = s[STATE], id = liveId(s);
    if (id === 0 || st.sentTo === id) return id;
    __native.setSymmetry.apply(__native, [id].concat(st.args));
    st.sentTo = id;
    return id;
  }

  Symmetry.prototype.set = function () { return setGroup(this, "Symmetry.set", arguments); };
  Symmetry.prototype.setSymmetry = function () { return setGroup(this, "Symmetry.setSymmetry", arguments); };
  Symmetry.prototype.addModule = function (m) {
    stateOf(this, "Symmetry.addModule");
    var sid = send(this);
    if (sid === 0) throw new TypeError("Symmetry.addModule: this Symmetry is not in the engine: Engine.addModule(symmetry) first");
    var mid = Engine.__idOf(m, "Symmetry.addModule");
    if (isSymmetry(m)) send(m);
    __native.setModuleSymmetry(mid, sid);  // refuses a symmetry that would contain itself
    watch();
    link(m, this);
    return m;
  };

  var SymmetryTopology = new Topology();
  var watching = false;
  function watch() {
    if (watching) return;
    watching = true;
    SymmetryTopology.__observe(kSymmetryLabel, observe);
    Engine.setParameter(kUpdateTopology, SymmetryTopology, kSymmetryLabel, kSymmetryLabel);
  }

  function link(a, b) {
    if (liveId(a) && liveId(b) && !SymmetryTopology.isConnected(a, kSymmetryLabel, b)) SymmetryTopology.add(a, kSymmetryLabel, b);
  }
  function unlink(a, b) {
    if (liveId(a) && liveId(b) && SymmetryTopology.isConnected(a, kSymmetryLabel, b)) SymmetryTopology.remove(a, kSymmetryLabel, b);
  }
  function symmetryOf(m) {
    var id = liveId(m);
    return id === 0 ? 0 : __native.moduleSymmetry(id);
  }
  function join(m, s) {
    var mid = liveId(m), sid = send(s);
    if (mid === 0 || sid === 0) return;
    var before = __native.moduleSymmetry(mid);
    if (before === sid) return;
    __native.setModuleSymmetry(mid, sid);
    if (before !== 0) {  // it leaves its old symmetry
      var list = SymmetryTopology.getAll(m, kSymmetryLabel);
      for (var i = 0; i < list.length; i++)
        if (list[i] !== s && liveId(list[i]) === before) {
          unlink(m, list[i]);
          unlink(list[i], m);
        }
    }
  }

  // A connection m1 → m2 under kSymmetryLabel was added or removed.
  function observe(m1, m2, added) {
    var back = isSymmetry(m1) && isSymmetry(m2) && symmetryOf(m2) === liveId(m1);  // m2 is m1's member
    if (added) {
      if (isSymmetry(m2) && !back) join(m1, m2);
      if (isSymmetry(m2) || isSymmetry(m1)) link(m2, m1);
      return;
    }
    var id1 = liveId(m1), id2 = liveId(m2);
    if (id1 === 0 || id2 === 0) return;  // a module left the engine: so did its membership
    if (isSymmetry(m2) && !back && __native.moduleSymmetry(id1) === id2) {
      __native.setModuleSymmetry(id1, 0);
      unlink(m2, m1);
    } else if (isSymmetry(m1) && __native.moduleSymmetry(id2) === id1) {
      __native.setModuleSymmetry(id2, 0);
      unlink(m2, m1);
    }
  }

  // Connections made by the scriptal itself start the watching too.
  ["add", "addFirst", "addLast", "addBefore", "addAfter", "setAll"].forEach(function (name) {
    var original = SymmetryTopology[name];
    Object.defineProperty(SymmetryTopology, name, {
      value: function () {
        watch();
        return original.apply(this, arguments);
      },
    });
  });

  globalThis.Symmetry = Symmetry;
  globalThis.SymmetryTopology = SymmetryTopology;
})();
