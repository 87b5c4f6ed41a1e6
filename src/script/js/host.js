// The scriptal's side of the plug-in layer (paper Sections 4.3 and 8; docs/scriptal-api.md "Engine
// additions", "Global functions the engine calls by name"): Engine.setInitialObject, and what a
// host (src/host/session.h) calls — the initial object's produce at the start of each click or
// stroke, and the scriptal's global hooks (Deactivate, GetUndoData, SetUndoData) by name.
(function () {
  "use strict";

  var initial = null;
  // obj is not a module: the host runs obj.produce(Engine) at the start of every interaction.
  Engine.setInitialObject = function (obj) {
    if (obj !== null && typeof obj !== "object" && typeof obj !== "function")
      throw new TypeError("Engine.setInitialObject: expected an object with a produce method, got " + __decoDescribe(obj));
    if (obj !== null && typeof obj.produce !== "function")
      throw new TypeError("Engine.setInitialObject: the object has no produce method");
    initial = obj;
  };

  // Whether the scriptal set one: it is a Flash-style tool (src/host/model_runner.h).
  globalThis.__decoHostHasInitialObject = function () { return initial !== null; };

  // The start of a click or stroke: the initial object's produce, under a fresh time budget.
  globalThis.__decoHostInteraction = function () {
    if (initial !== null) initial.produce(Engine);
  };

  // Returned by __decoHostHook when the scriptal does not define the function.
  var absent = Object.freeze({});
  globalThis.__decoHostAbsent = absent;
  // Calls the scriptal's global function `name` with the arguments after it, under a fresh
  // time budget; __decoHostAbsent when there is no such function.
  globalThis.__decoHostHook = function (name) {
    var f = globalThis[name];
    if (typeof f !== "function") return absent;
    return f.apply(globalThis, Array.prototype.slice.call(arguments, 1));
  };
})();
