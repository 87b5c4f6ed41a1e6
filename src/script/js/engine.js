// Engine (also System; paper Appendix A, docs/scriptal-api.md "Engine additions"): the scriptal's
// view of the procedural engine, and the glue the C++ side calls. Modules are kept in a registry
// indexed by slot, so C++ refers to a JS module by a number; each module carries its engine
// id under a symbol (invisible to for-in, so copying a module's fields does not copy it).
(function () {
  "use strict";

  var modules = [], free = [];
  var ID = Symbol("decoModuleId");

  // Shared with ScriptBatcher (script_batcher.h, kCall…): [count, done, break, current, arg0,
  // arg1, output, queue open, queued, next id, room] — a batch of module calls, the arguments
  // of natives that take them here, and the modules a produce batch adds: __decoAddQueue holds
  // [slot, flags, batch item] of each, which the engine adds before C++ looks at it again, with
  // the ids next id, next id + 1, … (room: how many it takes now). __decoBatch holds [slot,
  // flags] per module of a batch, __decoBatchResults the call-again flags.
  var call = __decoCallFrame, batch = __decoBatch, results = __decoBatchResults, addQueue = __decoAddQueue;
  var COUNT = 0, DONE = 1, BREAK = 2, CURRENT = 3, ARG0 = 4, ARG1 = 5, OUTPUT = 6;
  var QUEUE_OPEN = 7, QUEUED = 8, NEXT_ID = 9, ROOM = 10;
  var current = null;  // the module whose method a batch is calling
  var producing = null;  // the module whose produce a batch is calling
  // Set by topology.js once a Topology is used (see there): told of added and removed modules,
  // it connects children (kUpdateTopology) and may hold removals back (kDelayedUpdates).
  var topology = null;

  // The engine's pending work may change: a batch stops after the current module.
  function breakBatch() { call[BREAK] = 1; }

  // Resolves a constant given as a number, a boolean or a name ("apply frame", "kRender").
  globalThis.__decoConstant = function (value, method) {
    if (typeof value === "number") return value;
    if (typeof value === "boolean") return value ? 1 : 0;
    if (typeof value === "string") {
      var v = __native.constant(value);
      if (v === undefined) throw new TypeError(method + ": unknown constant \"" + value + "\"");
      return v;
    }
    throw new TypeError(method + ": expected a constant, got " + describe(value));
  };

  var describe = __decoDescribe;
  function isObjectLike(v) { return (typeof v === "object" || typeof v === "function") && v !== null; }

  function idOf(m, method) {
    var id = isObjectLike(m) ? m[ID] : undefined;
    if (id === undefined) throw new TypeError(method + ": the argument is not a module added with Engine.addModule");
    return id;
  }

  function nameOf(m) {
    var c = isObjectLike(m) ? m.constructor : undefined;
    return c && c.name && c !== Object ? c.name : "module";
  }

  // A method's return value as the engine's call-again flag (undefined means call again).
  function callAgain(r, m, method) {
    if (r === undefined || r === 1 || r === true) return 1;
    if (r === 0 || r === false) return 0;
    throw __decoPlainError((globalThis.__decoMainFile ? __decoMainFile + ": " : "") + nameOf(m) + "." + method +
                           " returned " + describe(r) + "; expected kCallAgain, kDontCallAgain or nothing");
  }

  // A module parameter: "apply frame" (kApplyFrame) means kModuleApplyFrame here.
  function moduleKey(type, method) {
    var key = __decoConstant(type, method);
    return key === kApplyFrame ? kModuleApplyFrame : key;
  }

  function joined(args) {
    var text = "";
    for (var i = 0; i < args.length; i++) text += String(args[i]);
    return text;
  }

  var Engine = {
    addModule: function (m) {
      if (!isObjectLike(m)) throw new TypeError("Engine.addModule: expected a module object, got " + describe(m));
      if (m[ID] !== undefined && __native.containsModule(m[ID]))
        throw new TypeError("Engine.addModule: this " + nameOf(m) + " is in the engine already");
      var slot = free.length > 0 ? free.pop() : modules.length;
      modules[slot] = m;
      var flags = (typeof m.produce === "function" ? 1 : 0) | (typeof m.render === "function" ? 2 : 0);
      var queued = call[QUEUED];
      if (call[QUEUE_OPEN] !== 0 && queued < call[ROOM]) {
        addQueue[3 * queued] = slot;
        addQueue[3 * queued + 1] = flags;
        addQueue[3 * queued + 2] = call[CURRENT];
        call[QUEUED] = queued + 1;
        m[ID] = call[NEXT_ID] + queued;
      } else {
        call[ARG0] = slot;
        call[ARG1] = flags;
        try {
          __native.addModule();
          m[ID] = call[OUTPUT];
        } catch (e) {
          // The native made a ScriptModule for the slot before the engine refused it (the module
          // limit); destroying it already hands the slot back through __decoRelease, so it must
          // not go on the free list here too (two modules would then share it).
          modules[slot] = undefined;
          throw e;
        }
      }
      if (topology !== null) topology.added(m, producing);
      return m;
    },
    removeModule: function (m) {
      var id = idOf(m, "Engine.removeModule");
      if (topology !== null && topology.deferRemoval(id, m === producing)) return;
      if (m !== current) breakBatch();  // removing itself changes nothing for the others
      __native.removeModule(id);
      if (topology !== null) topology.removed(id);
    },
    clearModules: function () {
      breakBatch();
      __native.clearModules();
    },
    moduleProcessed: function (m) { return __native.moduleProcessed(idOf(m, "Engine.moduleProcessed")); },
    stopPass: function () {
      breakBatch();
      __native.stopPass();
    },
    setParameter: function (type, value) {
      var key = __decoConstant(type, "Engine.setParameter");
      if (key === kUpdateTopology) return __decoUpdateTopology(arguments.length, value, arguments[2], arguments[3]);
      breakBatch();
      __native.setParameter(key, __decoConstant(value, "Engine.setParameter"));
    },
    getParameter: function (type) {
      var key = __decoConstant(type, "Engine.getParameter");
      if (key === kUpdateTopology) throw new TypeError("Engine.getParameter: kUpdateTopology is set only, not read");
      return __native.getParameter(key);
    },
    setModuleParameter: function (m, type, a, b) {
      var id = idOf(m, "Engine.setModuleParameter"), key = moduleKey(type, "Engine.setModuleParameter");
      breakBatch();
      if (key === kCall)
        __native.setModuleCall(id, __decoConstant(a, "Engine.setModuleParameter"), __decoConstant(b, "Engine.setModuleParameter"));
      else
        __native.setModuleParameter(id, key, __decoConstant(a, "Engine.setModuleParameter"));
    },
    getModuleParameter: function (m, type, a) {
      var id = idOf(m, "Engine.getModuleParameter"), key = moduleKey(type, "Engine.getModuleParameter");
      if (key === kCall) return __native.getModuleCall(id, __decoConstant(a, "Engine.getModuleParameter")) ? 1 : 0;
      return __native.getModuleParameter(id, key);
    },
    setSceneBBox: function (minx, maxx, miny, maxy, minz, maxz) {
      if (arguments.length >= 6) __native.setSceneBBox(+minx, +maxx, +miny, +maxy, +minz, +maxz);
      else __native.setSceneBBox(+minx, +maxx, +miny, +maxy);
    },
    produce: function () { __native.producePass(); },
    render: function (api) {
      if (api !== undefined && api !== RenderAPI)
        throw new TypeError("Engine.render: this host renders into the engine's RenderAPI only");
      __native.renderPass();
    },
    evalFile: function (name) {
      // <name>Initialize, where a name that is no identifier ("spiral-helpers") may also be
      // spelled in camel case (spiralHelpersInitialize).
      var stem = __native.evalFile(String(name));
      var init = globalThis[stem + "Initialize"];
      if (init === undefined)
        init = globalThis[stem.replace(/[^A-Za-z0-9_$]+(.)?/g, function (_, c) { return c ? c.toUpperCase() : ""; }) + "Initialize"];
      if (typeof init === "function") return init.apply(undefined, Array.prototype.slice.call(arguments, 1));
    },
    message: function () { __native.log(0, joined(arguments)); },
    warning: function () { __native.log(1, joined(arguments)); },
    error: function () { throw __decoPlainError("error: " + joined(arguments)); },
    rand: function (seed) {
      if (seed !== undefined) __decoRandomReseed(__decoRng, seed >>> 0);
      return __decoRandomNext(__decoRng);
    },
    __idOf: idOf,
    __idSymbol: ID,
    __useTopology: function (hooks) { topology = hooks; },
  };
  ["__idOf", "__idSymbol", "__useTopology"].forEach(function (name) {
    Object.defineProperty(Engine, name, { enumerable: false });
  });

  // Math.random() draws from the engine's generator; Math.random(n) reseeds it first.
  Math.random = function (seed) {
    if (seed !== undefined) __decoRandomReseed(__decoRng, seed >>> 0);
    return __decoRandomNext(__decoRng);
  };

  // Called by the C++ runtime: a batch of produce or render calls (one module is a batch of one).
  var api = RenderAPI, isFrame = __decoIsFrame, setCurrentModule = __decoSetCurrentModule;
  // A module's frame where the engine applies it (kApplyFrame): a Frame2 or Frame3, or none.
  function frameOf(m, method) {
    var f = m.frame;
    if (f === undefined || f === null || isFrame(f)) return f;
    throw __decoPlainError((globalThis.__decoMainFile ? __decoMainFile + ": " : "") + nameOf(m) + ".frame is " +
                           describe(f) + ", not a Frame2 or Frame3 (the engine applies it before " + nameOf(m) +
                           "." + method + ")");
  }
  function render(m, applyFrame, byEnvironment) {
    var f = applyFrame ? frameOf(m, "render") : undefined, framed = isFrame(f);
    if (framed) __decoApplyFrame(f);
    var r = byEnvironment ? m.render(api, 1) : m.render(api);
    if (framed) __decoPopFrame();
    return callAgain(r, m, "render");
  }
  globalThis.__decoProduceBatch = function () {
    try {
      for (var k = 0, n = call[COUNT]; k < n; k++) {
        call[CURRENT] = k;
        var m = current = producing = modules[batch[2 * k]];
        setCurrentModule(m[ID]);
        results[k] = callAgain(m.produce(Engine), m, "produce");
        call[DONE] = k + 1;
        if (call[BREAK]) break;
      }
    } finally {
      current = producing = null;
      setCurrentModule(0);
    }
  };
  globalThis.__decoRenderBatch = function () {
    try {
      for (var k = 0, n = call[COUNT]; k < n; k++) {
        var m = current = modules[batch[2 * k]], flags = batch[2 * k + 1];
        setCurrentModule(m[ID]);
        __decoBeginBatchItem(k);
        results[k] = render(m, flags & 1, flags & 2);
        __decoEndBatchItem();
        call[DONE] = k + 1;
        if (call[BREAK]) break;
      }
    } finally {
      current = null;
      setCurrentModule(0);
    }
  };
  // The environment pass for environment `index` (ScriptRuntime::environmentBatch): a module's
  // environment<Name>(engine, environment), else the environment's commonQuery(module, engine),
  // else nothing more for this module (kDontCallAgain).
  globalThis.__decoEnvironmentBatch = function (index) {
    var env = __decoEnvironments[index], method = env.__method, sink = env.__sink;
    try {
      for (var k = 0, n = call[COUNT]; k < n; k++) {
        call[CURRENT] = k;
        var m = current = modules[batch[2 * k]], own = m[method], r = 0;
        if (typeof own === "function" || typeof env.commonQuery === "function") {
          __decoBeginEnvironmentModule(sink, m[ID], batch[2 * k + 1] & 1 ? frameOf(m, method) : undefined);
          try {
            r = typeof own === "function" ? callAgain(own.call(m, Engine, env), m, method)
                                          : callAgain(env.commonQuery(m, Engine), env, "commonQuery");
          } finally {
            setCurrentModule(0);
          }
        }
        results[k] = r;
        call[DONE] = k + 1;
        if (call[BREAK]) break;
      }
    } finally {
      current = null;
    }
  };
  globalThis.__decoModuleAt = function (slot) { return modules[slot]; };
  globalThis.__decoModuleName = function (slot) { return nameOf(modules[slot]); };
  globalThis.__decoRelease = function (slots) {
    for (var i = 0; i < slots.length; i++) {
      modules[slots[i]] = undefined;
      free.push(slots[i]);
    }
  };
  globalThis.__decoStartEach = function () {
    if (typeof globalThis.StartEach === "function") globalThis.StartEach();
  };
  globalThis.__decoStartEachRender = function () {
    if (typeof globalThis.StartEachRender === "function") globalThis.StartEachRender(RenderAPI);
  };
  globalThis.__decoEndEachRender = function () {
    if (typeof globalThis.EndEachRender === "function") globalThis.EndEachRender(RenderAPI);
  };
  // --set NAME=VALUE: a global the scriptal declared, then variableUpdated(NAME) if defined.
  // The prelude's own globals, noted once it is loaded (runtime.cpp): none is the scriptal's.
  var preludeGlobals = new Set();
  globalThis.__decoNotePreludeGlobals = function () { preludeGlobals = new Set(Object.getOwnPropertyNames(globalThis)); };
  function declaredVariable(name) {
    return name in globalThis && !preludeGlobals.has(name) && name.indexOf("__deco") !== 0 &&
        typeof globalThis[name] !== "function" && __native.constant(name) === undefined;
  }
  // The globals --set can give a value (the scriptal's variables), sorted.
  globalThis.__decoSettableVariables = function () {
    return Object.getOwnPropertyNames(globalThis).filter(declaredVariable).sort();
  };
  globalThis.__decoSetVariable = function (name, text) {
    if (!declaredVariable(name))
      throw __decoPlainError("--set " + name + ": the scriptal declares no variable of that name");
    var value = text.trim() !== "" && isFinite(Number(text)) ? Number(text) :
                text === "true" ? true : text === "false" ? false : text;
    globalThis[name] = value;
        if (typeof globalThis.variableUpdated === "function") globalThis.variableUpdated(name);
  };

  globalThis.Engine = Engine;
  globalThis.System = Engine;
})();
