// Symmetry and SymmetryTopology (paper Section 5.2, docs/scriptal-api.md "Symmetry"): the
// scriptal's side of src/engine/symmetry.h (the groups and their parameters) and of the engine's
// symmetry modules (engine.h, "Symmetry"). Needs engine.js and topology.js evaluated first.
//
// - `new Symmetry` (with or without parentheses) is a module with neither produce nor render;
//   set(type, …) and setSymmetry(type, …) choose its group, checked at once (errors name the
//   type). Parameters: the numbers of docs/scriptal-api.md "Symmetry" in order, then optionally a
//   frame and `local` ("", kTransformToLocal or kFirstMatrixIsIdentity, or their names; without a
//   frame, a name or the last number). The group reaches the engine once the symmetry is in it.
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

  var describe = __decoDescribe;

  function Symmetry() {
    if (!(this instanceof Symmetry)) return new Symmetry();
    Object.defineProperty(this, STATE, {
      value: { args: [kSymmetryNone, 0].concat(IDENTITY), sentTo: 0 },  // args: those of __native.setSymmetry after the id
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
      } else if (i === args.length - 1 && (typeof v === "string" || (afterFrame && typeof v === "number"))) {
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
    var st = s[STATE];
    if (st.sentTo !== 0 && st.sentTo === s[ID]) return st.sentTo;  // ids are never reused
    var id = liveId(s);
    if (id === 0 || st.sentTo === id) return id;
    __native.setSymmetry.apply(__native, [id].concat(st.args));
    st.sentTo = id;
    return id;
  }

  Symmetry.prototype.set = function () { return setGroup(this, "Symmetry.set", arguments); };
  Symmetry.prototype.setSymmetry = function () { return setGroup(this, "Symmetry.setSymmetry", arguments); };
  Symmetry.prototype.addModule = function (m) {
    stateOf(this, "Symmetry.addModule");
    var sid = liveId(this) && send(this);
    if (sid === 0) throw new TypeError("Symmetry.addModule: this Symmetry is not in the engine: Engine.addModule(symmetry) first");
    var mid = Engine.__idOf(m, "Symmetry.addModule");
    if (isSymmetry(m)) send(m);
    watch();
    join(m, mid, sid);  // refuses a symmetry that would contain itself, before any connection
    if (!SymmetryTopology.isConnected(m, kSymmetryLabel, this)) SymmetryTopology.add(m, kSymmetryLabel, this);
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

  // Mirrors that spare a native call or a linear search per connection (a symmetry's array
  // holds every member): the membership this file gave the engine, and how often each module
  // is connected from each symmetry.
  var memberOf = new Map();   // member id → symmetry id
  var linksFrom = new Map();  // symmetry id → Map(module id → connections)
  function countLink(sid, id, delta) {
    var links = linksFrom.get(sid);
    if (links === undefined) linksFrom.set(sid, links = new Map());
    var n = (links.get(id) || 0) + delta;
    if (n > 0) links.set(id, n);
    else links.delete(id);
  }
  function hasLink(sid, id) {
    var links = linksFrom.get(sid);
    return links !== undefined && links.has(id);
  }

  // Member `m` (id mid) joins symmetry sid, leaving the one it was in. Returns false for a module
  // the engine made join already (added in a member's produce): kUpdateTopology connects it.
  function join(m, mid, sid) {
    var before = memberOf.get(mid);
    if (before === sid) return true;
    if (before === undefined && __native.moduleSymmetry(mid) === sid) {
      memberOf.set(mid, sid);
      return false;
    }
    __native.setModuleSymmetry(mid, sid);
    memberOf.set(mid, sid);
    if (before === undefined) return true;
    var list = SymmetryTopology.getAll(m, kSymmetryLabel);
    for (var i = 0; i < list.length; i++) {
      var old = list[i];
      if (old[ID] !== before) continue;
      SymmetryTopology.remove(m, kSymmetryLabel, old);
      if (hasLink(before, mid)) SymmetryTopology.remove(old, kSymmetryLabel, m);
    }
    return true;
  }
  function leave(mid) {
    __native.setModuleSymmetry(mid, 0);
    memberOf.delete(mid);
  }

  // A connection m1 → m2 under kSymmetryLabel was added or removed. Between two symmetries,
  // m1 → m2 is the link back from a symmetry to its member when m2 is m1's member.
  function observe(m1, m2, added) {
    var id1 = m1[ID], id2 = m2[ID], s1 = isSymmetry(m1), s2 = isSymmetry(m2);
    if (s1) countLink(id1, id2, added ? 1 : -1);
    var back = s1 && s2 && memberOf.get(id2) === id1;
    if (added) {
      if (s2 && !back) {
        send(m2);
        if (join(m1, id1, id2) && !hasLink(id2, id1)) SymmetryTopology.add(m2, kSymmetryLabel, m1);
      } else if (s1 && memberOf.get(id2) !== id1) {  // memberOf holds exactly the member → symmetry links
        SymmetryTopology.add(m2, kSymmetryLabel, m1);  // the member's own link makes it join
      }
      return;
    }
    var live1 = __native.containsModule(id1), live2 = __native.containsModule(id2);
    if (!live1 || !live2) {  // a module left the engine, and with it its membership
      if (!live1) memberOf.delete(id1), linksFrom.delete(id1);
      if (!live2) memberOf.delete(id2), linksFrom.delete(id2);
      return;
    }
    if (s2 && !back && memberOf.get(id1) === id2) {
      if (SymmetryTopology.isConnected(m1, kSymmetryLabel, m2)) return;  // another connection stays
      leave(id1);
      if (hasLink(id2, id1)) SymmetryTopology.remove(m2, kSymmetryLabel, m1);
    } else if (s1 && memberOf.get(id2) === id1) {
      if (hasLink(id1, id2)) return;
      leave(id2);
      if (SymmetryTopology.isConnected(m2, kSymmetryLabel, m1)) SymmetryTopology.remove(m2, kSymmetryLabel, m1);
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
