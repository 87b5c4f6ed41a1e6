// Topology (paper Section 5.1): labelled connections between modules, each (module, label) a
// cyclic ordered array of neighbours. `Topology` is both the global topology of the paper
// (Topology.add(m1, label, m2)) and a constructor of others (new Topology, new Topology()).
// The semantics are those of the C++ reference model, tests/reference/topology.h (tests/script/
// topology_diff_test.cpp runs random sequences on both and compares every answer); in short:
// - A label is an integer or a string; 1 and "1" are different labels.
// - A neighbour may appear twice in an array; calls naming a neighbour act on its first one.
// - remove(m1[, label[, m2]]) removes outgoing connections; removing a module from the engine
//   (from JS or C++) removes its connections in both directions, in every Topology; a Topology
//   under kDelayedUpdates records that as one more change. Engine.clearModules empties every
//   Topology, recorded changes included.
// - Every Topology made stays known to the engine hooks for the rest of the run (each produce
//   pass starts and ends it): make a few, not one per module.
// - move(to, from): `to` takes `from`'s place in every array, and `from`'s arrays are appended
//   to `to`'s; `from` is left with no connections.
// - The …Old queries see the topology as it was at the start of the produce pass (each step,
//   and Engine.produce()); copy on write per module: a module's first change in a pass saves a
//   shallow copy of its record (sharing its neighbour arrays), and an array is copied only
//   when it is first edited in place (own); one replaced whole (setAll) is not copied at all,
//   nor one that move hands over whole.
// - setParameter(kDelayedUpdates, 1): changes are recorded and applied, in order, at the end of
//   the produce pass (or when it is set back to 0); while any Topology has it on,
//   Engine.removeModule calls made during a produce pass take effect after those changes.
//   A recorded change that no longer applies (addBefore a neighbour that is gone) throws then.
// - Once a Topology is used, a module that removes itself in its produce (Listing 6's
//   engine.removeModule(this)) leaves the engine at the end of the pass, also without delayed
//   updates: until then the modules after it can still name it (…Old queries, moduleProcessed),
//   as Listing 6 needs. It keeps its connections till then unless it moved them away.
//
// Modules are stored by their engine id (Engine.__idSymbol); a module's record is a flat array
// [module, label0, neighbours0, label1, neighbours1, …] whose neighbour arrays hold the
// modules themselves, so queries return them without a lookup. Which modules' arrays hold a
// module (its sources, for move and removals) are ids in one shared Int32Array (Sources).
//
// For other prelude code (SymmetryTopology):
// - topology.__observe(label, function (m1, m2, added) {…}) is called for every connection
//   m1 → m2 under `label` that is added (added = true) or removed (false), after the Topology
//   call (or the applied delayed change, or the module removal) that made it is complete; the
//   observer may change the topology (its own changes are then reported after it returns).
//   Nothing is recorded for a Topology without observers.
//
// The engine side: engine.js asks __decoTopologyHooks (set once a Topology is first used) about
// added and removed modules; the runtime calls __decoTopologyBeginPass / __decoTopologyEndPass
// around produce passes and __decoTopologyRemoved / __decoTopologyCleared when C++ removes
// modules, all only after __native.topologyActivate.
(function () {
  "use strict";

  var ID = Engine.__idSymbol, STATE = Symbol("decoTopology");
  var NONE = Object.freeze([]);  // a saved record: the module had no connections
  var END = -1;                  // an insert position: append

  // ---- Which modules are in the engine -----------------------------------------------------
  // Before the first Topology call nothing is tracked (the runtime then calls nothing here);
  // activation learns the modules removed so far, and every removal after it arrives here.
  var active = false;
  var gone = new Uint8Array(1024);  // gone[id] = 1: removed
  var clearedBelow = 0;             // clearModules removed every id below this
  var topologies = [];              // every Topology's state, for the pass hooks
  var updates = [];                 // kUpdateTopology registrations
  var inPass = false;               // a produce pass is running
  var deferred = [];                // Engine.removeModule calls held back till the pass ends
  var held = new Uint8Array(1024);  // held[id] = 1: its id is in deferred

  // `flags`, or a copy large enough to hold flags[id].
  function reaching(flags, id) {
    if (id < flags.length) return flags;
    var bigger = new Uint8Array(Math.max(2 * flags.length, id + 1));
    bigger.set(flags);
    return bigger;
  }

  function markGone(id) {
    gone = reaching(gone, id);
    gone[id] = 1;
  }

  function activate() {
    active = true;
    var engine = __native.topologyActivate(), dead = engine.dead;
    for (var i = 0; i < dead.length; i++) markGone(dead[i]);
    inPass = engine.inPass;
    Engine.__useTopology(engineHooks);
  }

  // ---- Arguments ---------------------------------------------------------------------------
  var describe = __decoDescribe;
  function describeModule(m) {
    var c = m.constructor, name = c && c.name && c !== Object ? c.name : "module";
    return (/^[AEIOU]/i.test(name) ? "an " : "a ") + name + " (id " + m[ID] + ")";
  }
  function describeLabel(label) { return typeof label === "string" ? JSON.stringify(label) : String(label); }

  function state(t, method) {
    var s = (typeof t === "object" || typeof t === "function") && t !== null ? t[STATE] : undefined;
    if (s === undefined) throw new TypeError("Topology." + method + ": called on " + describe(t) + ", not on a Topology");
    return s;
  }

  function arity(n, min, max, method, signature) {
    if (n < min || n > max)
      throw new TypeError("Topology." + method + ": expected " + signature + ", got " + n + " argument" + (n === 1 ? "" : "s"));
  }

  // The engine id of a module argument; `what` names the argument in the message (a number:
  // setAll's neighbour of that index, named only when the call throws).
  function moduleId(m, method, what) {
    var id = (typeof m === "object" || typeof m === "function") && m !== null ? m[ID] : undefined;
    if (id === undefined)
      throw new TypeError("Topology." + method + ": " + argumentName(what) + " is not a module added with Engine.addModule (got " + describe(m) + ")");
    if (!active) activate();
    if (id < clearedBelow || (id < gone.length && gone[id] !== 0))
      throw new TypeError("Topology." + method + ": " + argumentName(what) + " (" + describeModule(m) + ") is no longer in the engine");
    return id;
  }
  function argumentName(what) { return typeof what === "number" ? "neighbour " + what : what; }

  function checkLabel(label, method) {
    if (typeof label === "number" ? Number.isInteger(label) : typeof label === "string") return;
    throw new TypeError("Topology." + method + ": a label is an integer or a string, not " + describe(label));
  }

  // ---- The state of one Topology -----------------------------------------------------------
  function State() {
    this.cur = [];       // by id: the module's record, or undefined
    this.saved = [];     // by id: its record at the start of the pass, if changed since (NONE: none)
    this.savedIds = [];  // the ids in saved
    this.sources = new Sources();  // the modules whose arrays hold each module
    this.delayed = false;
    this.pending = [];   // delayed changes: [op, a, b, c, d, e] each
    this.applying = false;
    this.observers = null;  // [label, fn, …] once __observe was called
    this.events = null;     // [m1, label, m2, added, …] waiting to be reported
    this.reporting = false;
  }

  function grow(a, id) { while (a.length <= id) a.push(undefined); }

  // The neighbours of module `id` under `label` (not to be changed), or undefined.
  State.prototype.find = function (id, label, old) {
    var c = old ? this.saved[id] : undefined;
    if (c === undefined) c = this.cur[id];
    if (c === undefined) return undefined;
    for (var i = 1; i < c.length; i += 2)
      if (c[i] === label) return c[i + 1];
    return undefined;
  };

  // Module m's record, to be changed: the first change in a pass saves the Old one, a copy of
  // the record that shares its neighbour arrays (see own). A module without one gets
  // [m, label, list] (list: its neighbours under label, a new empty array if not given), made
  // whole at once rather than grown.
  State.prototype.edit = function (m, id, label, list) {
    var cur = this.cur, saved = this.saved;
    if (id >= saved.length) { grow(cur, id); grow(saved, id); }
    var c = cur[id];
    if (saved[id] === undefined) {
      saved[id] = c === undefined ? NONE : c.slice();
      this.savedIds.push(id);
    }
    if (c === undefined) c = cur[id] = [m, label, list === undefined ? [] : list];
    return c;
  };

  // The neighbour array c[k] of the edited record c of module `id`, to be changed in place:
  // copied first if the Old record still shares it.
  State.prototype.own = function (id, c, k) {
    var list = c[k];
    return this.shared(id, list) ? (c[k] = list.slice()) : list;
  };

  // Whether the Old record of module `id`, changed in this pass, holds `list`.
  State.prototype.shared = function (id, list) {
    var old = this.saved[id];
    for (var i = 2; i < old.length; i += 2)
      if (old[i] === list) return true;
    return false;
  };

  // Module id's record, which leaves it (it is not changed after): saved as it is if it is the
  // first change in the pass.
  State.prototype.take = function (id) {
    var c = this.cur[id], saved = this.saved;
    if (saved[id] === undefined) {
      saved[id] = c;
      this.savedIds.push(id);
    }
    this.cur[id] = undefined;
    return c;
  };

  // The index in record c of label's neighbours, or -1.
  function slotOf(c, label) {
    for (var i = 1; i < c.length; i += 2)
      if (c[i] === label) return i + 1;
    return -1;
  }

  // The index in record c of label's neighbours, made empty if missing.
  function labelIndex(c, label) {
    var k = slotOf(c, label);
    if (k > 0) return k;
    c.push(label, []);
    return c.length - 1;
  }

  State.prototype.dropEmpty = function (id) {
    var c = this.cur[id];
    if (c === undefined) return;
    var k = 1;
    for (var i = 1; i < c.length; i += 2) {
      if (c[i + 1].length === 0) continue;
      c[k] = c[i];
      c[k + 1] = c[i + 1];
      k += 2;
    }
    c.length = k;
    if (k === 1) this.cur[id] = undefined;
  };

  // The sources of every module (the modules whose arrays hold it), once per occurrence, in the
  // order linked: while few (a mesh vertex has about six) module id's are the ids
  // pool[at[id] .. at[id] + len[id]) of one Int32Array for all, with room for cap[id]; beyond
  // kFewSources a Map(id → occurrences) in many[id] (a Symmetry's thousands of members), so that
  // unlinking stays cheap either way. Few JS objects live across steps: no array per module.
  var kFewSources = 32, kFirstRoom = 8;

  // All start small and double as needed (so that the tests' small topologies compact the pool).
  function Sources() {
    this.at = new Int32Array(64);
    this.len = new Int32Array(64);
    this.cap = new Int32Array(64);
    this.pool = new Int32Array(64);
    this.end = 0;     // pool[end ..] is free
    this.held = 0;    // the sum of cap: what compacting keeps
    this.many = [];   // by id: a Map once past kFewSources (kept, emptied, for reuse)
  }

  Sources.prototype.add = function (id, fromId) {
    if (id >= this.cap.length) this.reach(id);
    var many = this.many[id];
    if (many !== undefined) { many.set(fromId, (many.get(fromId) || 0) + 1); return; }
    var n = this.len[id];
    if (n === kFewSources) {
      many = new Map();
      for (var i = this.at[id], e = i + n; i < e; i++) many.set(this.pool[i], (many.get(this.pool[i]) || 0) + 1);
      many.set(fromId, (many.get(fromId) || 0) + 1);
      if (id >= this.many.length) grow(this.many, id);
      this.many[id] = many;
      this.release(id);
      return;
    }
    if (n === this.cap[id]) this.room(id, n === 0 ? kFirstRoom : 2 * n);
    this.pool[this.at[id] + n] = fromId;
    this.len[id] = n + 1;
  };

  // One occurrence of fromId, which is among id's sources, removed: the last one takes its place.
  Sources.prototype.remove = function (id, fromId) {
    var many = this.many[id];
    if (many !== undefined) {
      var k = many.get(fromId);
      if (k === 1) many.delete(fromId);
      else many.set(fromId, k - 1);
      return;
    }
    var pool = this.pool, a = this.at[id], n = this.len[id] - 1, i = a;
    while (pool[i] !== fromId) i++;
    pool[i] = pool[a + n];
    this.len[id] = n;
  };

  // The ids of module id's sources, each once, into `into` (emptied first).
  Sources.prototype.distinct = function (id, into) {
    into.length = 0;
    var many = this.many[id];
    if (many !== undefined) {
      many.forEach(function (k, sid) { into.push(sid); });
      return into;
    }
    if (id >= this.len.length) return into;
    var pool = this.pool;
    for (var i = this.at[id], e = i + this.len[id]; i < e; i++)
      if (into.indexOf(pool[i]) < 0) into.push(pool[i]);
    return into;
  };

  // Module id has no sources any more; `keep`: it may have some again (its Map is kept).
  Sources.prototype.empty = function (id, keep) {
    var many = this.many[id];
    if (many !== undefined) {
      if (keep) many.clear();
      else this.many[id] = undefined;
    } else if (id < this.len.length) {
      this.len[id] = 0;
      if (!keep) this.release(id);
    }
  };

  Sources.prototype.release = function (id) {
    this.held -= this.cap[id];
    this.len[id] = this.cap[id] = 0;
  };

  Sources.prototype.reach = function (id) {
    var size = Math.max(2 * this.cap.length, id + 1);
    this.at = widened(this.at, size), this.len = widened(this.len, size), this.cap = widened(this.cap, size);
  };
  function widened(a, size) {
    var b = new Int32Array(size);
    b.set(a);
    return b;
  }

  // Moves id's ids to a free part of the pool with room for `room`; the pool is compacted, into
  // one twice what it then holds, when its end is reached.
  Sources.prototype.room = function (id, room) {
    if (this.end + room > this.pool.length) this.compact(room);
    var pool = this.pool, a = this.at[id], n = this.len[id];
    pool.copyWithin(this.end, a, a + n);
    this.held += room - this.cap[id];
    this.at[id] = this.end;
    this.cap[id] = room;
    this.end += room;
  };

  Sources.prototype.compact = function (room) {
    var old = this.pool, at = this.at, len = this.len, cap = this.cap;
    var pool = new Int32Array(Math.max(old.length, 2 * (this.held + room))), end = 0;
    for (var id = 0; id < cap.length; id++) {
      if (cap[id] === 0) continue;
      for (var i = 0, a = at[id], n = len[id]; i < n; i++) pool[end + i] = old[a + i];
      at[id] = end;
      end += cap[id];
    }
    this.pool = pool;
    this.end = end;
  };

  State.prototype.link = function (from, fromId, label, to) {
    this.sources.add(to[ID], fromId);
    if (this.events !== null) this.events.push(from, label, to, true);
  };

  State.prototype.unlink = function (from, fromId, label, to) {
    this.sources.remove(to[ID], fromId);
    if (this.events !== null) this.events.push(from, label, to, false);
  };

  // Applies a change now, or records it under kDelayedUpdates. The methods write this out,
  // `if (s.delayed) s.record(op, …); else op(s, …), s.changed();`, so that each calls its own op
  // from a call site of its own: through the one call site here, polymorphic over every op,
  // JSC's optimizing tiers inline every op into every method (several times the code to
  // compile, which a run of a few seconds does not earn back).
  State.prototype.change = function (op, a, b, c, d, e) {
    if (this.delayed) this.record(op, a, b, c, d, e);
    else op(this, a, b, c, d, e), this.changed();
  };
  State.prototype.record = function (op, a, b, c, d, e) { this.pending.push([op, a, b, c, d, e]); };
  State.prototype.changed = function () {
    if (this.events !== null && this.events.length > 0) this.report();
  };

  State.prototype.applyDelayed = function () {
    var changes = this.pending;
    if (changes.length === 0) return;
    this.pending = [];  // a change that throws drops the ones after it
    this.applying = true;
    try {
      for (var i = 0; i < changes.length; i++) {
        var r = changes[i];
        r[0](this, r[1], r[2], r[3], r[4], r[5]);
        if (this.events !== null && this.events.length > 0) this.report();
      }
    } finally {
      this.applying = false;
    }
  };

  State.prototype.report = function () {
    if (this.reporting) return;  // an observer's own change: the loop below reaches it
    this.reporting = true;
    var events = this.events, observers = this.observers;
    try {
      for (var i = 0; i < events.length; i += 4) {
        for (var k = 0; k < observers.length; k += 2)
          if (observers[k] === events[i + 1]) observers[k + 1](events[i], events[i + 2], events[i + 3]);
      }
    } finally {
      events.length = 0;
      this.reporting = false;
    }
  };

  State.prototype.notANeighbour = function (method, m1, label, m2) {
    throw new Error("Topology." + method + ": " + describeModule(m2) + " is not a neighbour of " + describeModule(m1) +
                    " under the label " + describeLabel(label) +
                    (this.applying ? " (applying the delayed updates)" : ""));
  };

  State.prototype.beginStep = function () {
    var saved = this.saved, ids = this.savedIds;
    for (var i = 0; i < ids.length; i++) saved[ids[i]] = undefined;
    ids.length = 0;
  };

  State.prototype.clear = function () {
    this.cur = [];
    this.saved = [];
    this.savedIds = [];
    this.sources = new Sources();
    this.pending = [];
    if (this.events !== null) this.events.length = 0;
  };

  // ---- The changes: op(state, …) -----------------------------------------------------------
  function opInsert(s, m1, label, position, m2) {
    var id1 = m1[ID], c = s.edit(m1, id1, label), list = s.own(id1, c, labelIndex(c, label));
    if (position === END || position >= list.length) list.push(m2);
    else list.splice(position, 0, m2);
    s.link(m1, id1, label, m2);
  }

  function opInsertNextTo(s, m1, label, existing, m2, method) {
    var list = s.find(m1[ID], label, false), i = list === undefined ? -1 : list.indexOf(existing);
    if (i < 0) s.notANeighbour(method, m1, label, existing);
    opInsert(s, m1, label, method === "addAfter" ? i + 1 : i, m2);
  }

  function opAssign(s, m1, label, neighbours) {
    var id1 = m1[ID], c = s.edit(m1, id1, label, neighbours), k = slotOf(c, label), i;
    if (k < 0) {
      c.push(label, neighbours);
    } else if (c[k] !== neighbours) {
      var old = c[k];
      for (i = 0; i < old.length; i++) s.unlink(m1, id1, label, old[i]);
      c[k] = neighbours;
    }
    for (i = 0; i < neighbours.length; i++) s.link(m1, id1, label, neighbours[i]);
    if (neighbours.length === 0) s.dropEmpty(id1);
  }

  function opEraseLabel(s, m1, label) {
    if (s.find(m1[ID], label, false) !== undefined) opAssign(s, m1, label, []);
  }

  function opErase(s, m1) {
    var id1 = m1[ID];
    if (s.cur[id1] === undefined) return;
    var c = s.take(id1);
    for (var i = 1; i < c.length; i += 2) {
      var list = c[i + 1];
      for (var j = 0; j < list.length; j++) s.unlink(m1, id1, c[i], list[j]);
    }
  }

  function opRemoveOne(s, m1, label, m2) {
    var id1 = m1[ID], list = s.find(id1, label, false), i = list === undefined ? -1 : list.indexOf(m2);
    if (i < 0) return;
    var c = s.edit(m1, id1);
    s.own(id1, c, labelIndex(c, label)).splice(i, 1);
    s.unlink(m1, id1, label, m2);
    s.dropEmpty(id1);
  }

  function opReplace(s, m1, label, oldModule, newModule) {
    var id1 = m1[ID], list = s.find(id1, label, false), i = list === undefined ? -1 : list.indexOf(oldModule);
    if (i < 0) s.notANeighbour("replace", m1, label, oldModule);
    var c = s.edit(m1, id1);
    s.own(id1, c, labelIndex(c, label))[i] = newModule;
    s.unlink(m1, id1, label, oldModule);
    s.link(m1, id1, label, newModule);
  }

  // The ids of the modules whose arrays hold module `id`, each once: read before the next call
  // (one scratch array, which opMove and opRemoveModule use up at once).
  var once = [];
  function sourcesOf(s, id) { return s.sources.distinct(id, once); }

  // moduleTo takes moduleFrom's place in every array, each occurrence linking its source to
  // moduleTo; moduleFrom's sources, every one of them replaced so, are then emptied at once
  // instead of unlinked one by one (each unlink searches them).
  function opMove(s, moduleTo, moduleFrom) {
    if (moduleTo === moduleFrom) return;
    var fromId = moduleFrom[ID], toId = moduleTo[ID], sources = sourcesOf(s, fromId), events = s.events, i, j;
    for (i = 0; i < sources.length; i++) {
      var sid = sources[i], c = s.edit(s.cur[sid][0], sid), source = c[0];
      for (var k = 1; k < c.length; k += 2) {
        var list = c[k + 1];
        j = list.indexOf(moduleFrom);
        if (j < 0) continue;
        for (list = s.own(sid, c, k + 1); j < list.length; j++) {
          if (list[j] !== moduleFrom) continue;
          list[j] = moduleTo;
          if (events !== null) events.push(source, c[k], moduleFrom, false);
          s.link(source, sid, c[k], moduleTo);
        }
      }
    }
    if (sources.length > 0) s.sources.empty(fromId, true);
    if (s.cur[fromId] === undefined) return;
    // moduleFrom's arrays are appended to moduleTo's; one that the Old record does not share
    // is handed over whole when moduleTo has none under its label.
    var taken = s.take(fromId);
    for (i = 1; i < taken.length; i += 2) {
      var label = taken[i], neighbours = taken[i + 1], target = s.edit(moduleTo, toId, label), k = labelIndex(target, label);
      var list = target[k].length === 0 && !s.shared(fromId, neighbours) ? (target[k] = neighbours) : s.own(toId, target, k);
      for (j = 0; j < neighbours.length; j++) {
        s.unlink(moduleFrom, fromId, label, neighbours[j]);
        if (list !== neighbours) list.push(neighbours[j]);
        s.link(moduleTo, toId, label, neighbours[j]);
      }
    }
  }

  function holds(list, id) {
    for (var j = 0; j < list.length; j++)
      if (list[j][ID] === id) return true;
    return false;
  }

  // Module `id` left the engine: its connections go, and those pointing at it.
  function opRemoveModule(s, id) {
    var c = s.cur[id];
    if (c !== undefined) opErase(s, c[0]);
    var sources = sourcesOf(s, id);
    for (var i = 0; i < sources.length; i++) {
      var sid = sources[i], record = s.edit(s.cur[sid][0], sid), source = record[0];
      for (var k = 1; k < record.length; k += 2) {
        var list = record[k + 1], kept = 0;
        if (!holds(list, id)) continue;
        list = s.own(sid, record, k + 1);
        for (var j = 0; j < list.length; j++) {
          if (list[j][ID] === id) s.unlink(source, sid, record[k], list[j]);
          else list[kept++] = list[j];
        }
        list.length = kept;
      }
      s.dropEmpty(sid);
    }
    s.sources.empty(id, false);
  }

  // ---- The methods -------------------------------------------------------------------------
  // add and addLast append m2 to m1's array, addFirst puts it first.
  function insertMethod(name, position) {
    return function (m1, label, m2) {
      var s = state(this, name);
      arity(arguments.length, 3, 3, name, "(m1, label, m2)");
      moduleId(m1, name, "m1"), checkLabel(label, name), moduleId(m2, name, "m2");
      if (s.delayed) s.record(opInsert, m1, label, position, m2);
      else opInsert(s, m1, label, position, m2), s.changed();
    };
  }
  var methods = {
    add: insertMethod("add", END),
    addLast: insertMethod("addLast", END),
    addFirst: insertMethod("addFirst", 0),
    addBefore: function (m1, label, existing, m2) { nextTo(this, "addBefore", arguments.length, m1, label, existing, m2); },
    addAfter: function (m1, label, existing, m2) { nextTo(this, "addAfter", arguments.length, m1, label, existing, m2); },
    // setAll(m1, label, m2, m3, …) or setAll(m1, label, [m2, m3, …]); no neighbours: removes.
    setAll: function (m1, label) {
      var s = state(this, "setAll"), n = arguments.length;
      arity(n, 2, Infinity, "setAll", "(m1, label, m2, m3, …) or (m1, label, [m2, m3, …])");
      moduleId(m1, "setAll", "m1"), checkLabel(label, "setAll");
      var given = n === 3 && Array.isArray(arguments[2]), neighbours, i;
      if (given) {
        var array = arguments[2];
        neighbours = new Array(array.length);
        for (i = 0; i < array.length; i++) moduleId(array[i], "setAll", i), neighbours[i] = array[i];
      } else {
        neighbours = new Array(n - 2);
        for (i = 2; i < n; i++) moduleId(arguments[i], "setAll", i - 2), neighbours[i - 2] = arguments[i];
      }
      if (s.delayed) s.record(opAssign, m1, label, neighbours);
      else opAssign(s, m1, label, neighbours), s.changed();
    },
    // remove(m1), remove(m1, label) or remove(m1, label, m2): outgoing connections.
    remove: function (m1, label, m2) {
      var s = state(this, "remove"), n = arguments.length;
      arity(n, 1, 3, "remove", "(m1[, label[, m2]])");
      moduleId(m1, "remove", "m1");
      if (n >= 2) checkLabel(label, "remove");
      if (n === 3) moduleId(m2, "remove", "m2");
      if (n === 1) {
        if (s.delayed) s.record(opErase, m1);
        else opErase(s, m1), s.changed();
      } else if (n === 2) {
        if (s.delayed) s.record(opEraseLabel, m1, label);
        else opEraseLabel(s, m1, label), s.changed();
      } else {
        if (s.delayed) s.record(opRemoveOne, m1, label, m2);
        else opRemoveOne(s, m1, label, m2), s.changed();
      }
    },
    replace: function (m1, label, oldModule, newModule) {
      var s = state(this, "replace");
      arity(arguments.length, 4, 4, "replace", "(m1, label, oldModule, newModule)");
      moduleId(m1, "replace", "m1"), checkLabel(label, "replace");
      moduleId(oldModule, "replace", "oldModule"), moduleId(newModule, "replace", "newModule");
      if (s.delayed) s.record(opReplace, m1, label, oldModule, newModule);
      else opReplace(s, m1, label, oldModule, newModule), s.changed();
    },
    move: function (moduleTo, moduleFrom) {
      var s = state(this, "move");
      arity(arguments.length, 2, 2, "move", "(moduleTo, moduleFrom)");
      moduleId(moduleTo, "move", "moduleTo"), moduleId(moduleFrom, "move", "moduleFrom");
      if (s.delayed) s.record(opMove, moduleTo, moduleFrom);
      else opMove(s, moduleTo, moduleFrom), s.changed();
    },
    setParameter: function (type, value) {
      var s = state(this, "setParameter");
      arity(arguments.length, 2, 2, "setParameter", "(kDelayedUpdates, 0 or 1)");
      if (__decoConstant(type, "Topology.setParameter") !== kDelayedUpdates)
        throw new TypeError("Topology.setParameter: unknown parameter " + describe(type) + " (Topology has kDelayedUpdates)");
      if (!active) activate();
      var on = __decoConstant(value, "Topology.setParameter") !== 0;
      if (!on) s.applyDelayed();
      s.delayed = on;
    },
    getParameter: function (type) {
      var s = state(this, "getParameter");
      arity(arguments.length, 1, 1, "getParameter", "(kDelayedUpdates)");
      if (__decoConstant(type, "Topology.getParameter") !== kDelayedUpdates)
        throw new TypeError("Topology.getParameter: unknown parameter " + describe(type) + " (Topology has kDelayedUpdates)");
      return s.delayed ? 1 : 0;
    },
    __observe: function (label, observer) {
      var s = state(this, "__observe");
      checkLabel(label, "__observe");
      if (typeof observer !== "function") throw new TypeError("Topology.__observe: the observer must be a function");
      if (s.observers === null) {
        s.observers = [];
        s.events = [];
      }
      s.observers.push(label, observer);
    },
  };

  function nextTo(t, method, n, m1, label, existing, m2) {
    var s = state(t, method);
    arity(n, 4, 4, method, "(m1, label, existing, m2)");
    moduleId(m1, method, "m1"), checkLabel(label, method);
    moduleId(existing, method, "existing"), moduleId(m2, method, "m2");
    if (s.delayed) s.record(opInsertNextTo, m1, label, existing, m2, method);
    else opInsertNextTo(s, m1, label, existing, m2, method), s.changed();
  }

  // The queries, each also as …Old.
  function query(name, old, answer, argc) {
    var signature = argc === 2 ? "(m1, label)" : "(m1, label, m2)";
    methods[name] = argc === 2 ? function (m1, label) {
      var s = state(this, name);
      arity(arguments.length, 2, 2, name, signature);
      var id1 = moduleId(m1, name, "m1");
      checkLabel(label, name);
      return answer(s, s.find(id1, label, old));
    } : function (m1, label, m2) {
      var s = state(this, name);
      arity(arguments.length, 3, 3, name, signature);
      var id1 = moduleId(m1, name, "m1");
      checkLabel(label, name);
      moduleId(m2, name, "m2");
      return answer(s, s.find(id1, label, old), m1, label, m2, name);
    };
  }
  function first(s, list) { return list === undefined ? undefined : list[0]; }
  function last(s, list) { return list === undefined ? undefined : list[list.length - 1]; }
  function all(s, list) { return list === undefined ? [] : list.slice(); }
  function connected(s, list, m1, label, m2) { return list !== undefined && list.indexOf(m2) >= 0; }
  function previous(s, list, m1, label, m2, name) {
    var i = list === undefined ? -1 : list.indexOf(m2);
    if (i < 0) s.notANeighbour(name, m1, label, m2);
    return list[(i + list.length - 1) % list.length];
  }
  function next(s, list, m1, label, m2, name) {
    var i = list === undefined ? -1 : list.indexOf(m2);
    if (i < 0) s.notANeighbour(name, m1, label, m2);
    return list[(i + 1) % list.length];
  }
  [["get", first, 2], ["getFirst", first, 2], ["getLast", last, 2], ["getPrevious", previous, 3], ["getNext", next, 3],
   ["getAll", all, 2], ["isConnected", connected, 3]].forEach(function (q) {
    query(q[0], false, q[1], q[2]);
    query(q[0] + "Old", true, q[1], q[2]);
  });

  function Topology() {
    if (!(this instanceof Topology)) throw new TypeError("Topology: create one with new Topology");
    install(this);
  }
  function install(t) {
    var s = new State();
    t[STATE] = s;
    topologies.push(s);
  }
  Object.keys(methods).forEach(function (name) {
    Topology.prototype[name] = methods[name];
    Topology[name] = methods[name];  // the global Topology is a topology too
  });
  Object.defineProperty(Topology.prototype, "__observe", { enumerable: false });
  Object.defineProperty(Topology, "__observe", { enumerable: false });
  install(Topology);

  // ---- The engine's side -------------------------------------------------------------------
  // Engine.setParameter(kUpdateTopology, topology, parentLabel, childLabel) (engine.js).
  globalThis.__decoUpdateTopology = function (argc, topology, parentLabel, childLabel) {
    var method = "Engine.setParameter(kUpdateTopology, …)";
    if (argc !== 4) throw new TypeError(method + ": expected (kUpdateTopology, topology, parentLabel, childLabel), got " + argc + " arguments");
    var s = (typeof topology === "object" || typeof topology === "function") && topology !== null ? topology[STATE] : undefined;
    if (s === undefined) throw new TypeError(method + ": " + describe(topology) + " is not a Topology");
    checkLabel(parentLabel, method), checkLabel(childLabel, method);
    if (!active) activate();
    for (var i = 0; i < updates.length; i++)
      if (updates[i].s === s && updates[i].parent === parentLabel && updates[i].child === childLabel) return;
    updates.push({ s: s, parent: parentLabel, child: childLabel });
  };

  var engineHooks = {
    // Module n was added, from the produce of `parent` (or null): kUpdateTopology.
    added: function (n, parent) {
      if (parent === null) return;
      for (var i = 0; i < updates.length; i++) {
        var u = updates[i], list = u.s.find(parent[ID], u.parent, false);
        if (list === undefined) continue;
        list = list.slice();
        for (var k = 0; k < list.length; k++) {
          u.s.change(opInsert, n, u.parent, END, list[k]);
          u.s.change(opInsert, list[k], u.child, END, n);
        }
      }
    },
    // Engine.removeModule(m) during a produce pass: true when it is held back till the pass
    // ends, as a module removing itself always is (`self`) and any module under kDelayedUpdates.
    deferRemoval: function (id, self) {
      if (!inPass) return false;
      var hold = self;
      for (var i = 0; i < topologies.length && !hold; i++) hold = topologies[i].delayed;
      if (!hold) return false;
      held = reaching(held, id);
      if (held[id] === 0) {
        held[id] = 1;
        deferred.push(id);
      }
      return true;
    },
    removed: function (id) { removed(id, false); },
  };

  function removed(id, now) {
    markGone(id);
    for (var i = 0; i < topologies.length; i++) {
      var s = topologies[i];
      if (now) {
        opRemoveModule(s, id);
        if (s.events !== null && s.events.length > 0) s.report();
      } else {
        s.change(opRemoveModule, id);
      }
    }
  }

  globalThis.__decoTopologyBeginPass = function () {
    inPass = true;
    for (var i = 0; i < topologies.length; i++) topologies[i].beginStep();
  };
  globalThis.__decoTopologyEndPass = function () {
    inPass = false;
    for (var i = 0; i < topologies.length; i++) topologies[i].applyDelayed();
    if (deferred.length === 0) return;
    var ids = deferred;
    deferred = [];
    for (var k = 0; k < ids.length; k++) held[ids[k]] = 0;
    for (k = 0; k < ids.length; k++) removed(ids[k], true);
    __native.removeModules(new Int32Array(ids));
  };
  globalThis.__decoTopologyRemoved = function (id) { removed(id, false); };
  globalThis.__decoTopologyCleared = function (end) {
    clearedBelow = end;
    for (var k = 0; k < deferred.length; k++) held[deferred[k]] = 0;
    deferred = [];
    for (var i = 0; i < topologies.length; i++) topologies[i].clear();
  };

  globalThis.Topology = Topology;
})();
