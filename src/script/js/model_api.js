// ModelAPI (docs/scriptal-api.md "ModelAPI", include/deco/model.h): Photoshop CC's native models.
// ModelAPI.chooseModel(name) picks a model (built in: "Tree", "Flame"; or a model library from a
// trusted folder, models/model_loader.h) and answers whether there is one of that name (after false, no
// model is chosen);
// ModelAPI.run(api, parameters, scale, isPreview) grows it from `parameters` (the panel's values,
// modelParameters) and draws it into `api`, any RenderAPI (the global one, an environment, …).
// Conventions:
// - The model runs in the pattern-fill area (kpsOrigin, kpsSize; pattern_fill.js) and grows from
//   the selected paths (kpsSelectedPaths) — from the bottom centre when none is selected.
//   Outside a pattern fill ModelAPI.run is an error (no area to grow in).
// - Parameters: numbers, booleans and strings pass as they are; a colour may be a Vector3/
//   Vector4, an array of 3 or 4 numbers or an object {r, g, b[, a]}; undefined is "missing" (the
//   model's default). Anything else is a TypeError naming the parameter; the model checks kinds
//   and ranges ("ModelAPI.run (Tree): leavesSize: expected a number from 0 to 200, got 250").
// - scale (default 1) must be a positive number; isPreview (default false) any value.
// - The drawing lands after what the scriptal drew before the call: appended to the command
//   stream of a RenderAPI of the prelude (the global one, an environment; render_api.js
//   __appendCalls), or made through the methods of any other object that has them, as
//   Geometry.render does.
(function () {
  "use strict";

  var describe = __decoDescribe;
  var chosen = null, chosenName = "";

  function colour(v) {
    if (v instanceof Vector4 || v instanceof Vector3) return v;
    if (Array.isArray(v) && (v.length === 3 || v.length === 4) && v.every(function (c) { return typeof c === "number"; }))
      return v.length === 4 ? new Vector4(v[0], v[1], v[2], v[3]) : new Vector3(v[0], v[1], v[2]);
    if (typeof v === "object" && v !== null && typeof v.r === "number" && typeof v.g === "number" && typeof v.b === "number")
      return typeof v.a === "number" ? new Vector4(v.r, v.g, v.b, v.a) : new Vector3(v.r, v.g, v.b);
    return null;
  }
  function parameterValue(name, v) {
    if (typeof v === "number" || typeof v === "boolean" || typeof v === "string") return v;
    var c = colour(v);
    if (c === null)
      throw new TypeError("ModelAPI.run (" + chosenName + "): " + name + ": expected a number, a boolean, a string or a colour, got " + describe(v));
    return c;
  }

  var ModelAPI = {
    chooseModel: function (name) {
      if (typeof name !== "string") throw new TypeError("ModelAPI.chooseModel: expected a model name (a string), got " + describe(name));
      var handle = __native.chooseModel(name);
      chosen = handle;  // a failed choice leaves none chosen, so run never runs another model
      chosenName = handle === null ? "" : name;
      return handle !== null;
    },
    run: function (api, parameters, scale, isPreview) {
      if (chosen === null) throw new TypeError("ModelAPI.run: no model chosen: call ModelAPI.chooseModel(name) first (and check that it returned true)");
      if (typeof api !== "object" || api === null || typeof api.Line !== "function")
        throw new TypeError("ModelAPI.run (" + chosenName + "): the first argument is not a RenderAPI");
      if (typeof parameters !== "object" || parameters === null)
        throw new TypeError("ModelAPI.run (" + chosenName + "): the parameters are an object of the panel's values, got " + describe(parameters));
      if (scale === undefined) scale = 1;
      if (typeof scale !== "number" || !(scale > 0) || !isFinite(scale))
        throw new TypeError("ModelAPI.run (" + chosenName + "): the scale is a positive number, got " + describe(scale));
      var answers = __decoRenderAPIAnswers;
      if (answers[kpsSize] === undefined)
        throw new TypeError("ModelAPI.run (" + chosenName + "): a model grows in a pattern fill's area (deco fill, the studio's fill mode), and this run is not a pattern fill");
      var origin = answers[kpsOrigin](), size = answers[kpsSize]();
      var paths = answers[kpsSelectedPaths]().map(function (g) { return __decoGeometryCalls(g, "ModelAPI.run"); });
      var names = [], values = [];
      for (var key in parameters) {
        var v = parameters[key];
        if (v === undefined || typeof v === "function") continue;
        names.push(key);
        values.push(parameterValue(key, v));
      }
      var chunks = __native.runModel(chosen, paths, [origin.x, origin.y, size.x, size.y], scale, !!isPreview, names, values);
      if (typeof api.__appendCalls === "function") return api.__appendCalls(chunks);
      // Another kind of RenderAPI: the calls through its methods, as Geometry.render makes them.
      var calls = [];
      for (var k = 0; k < chunks.length; k++) Array.prototype.push.apply(calls, Array.prototype.slice.call(chunks[k]));
      var geometry = new Geometry();
      geometry.__replaceCalls(calls);
      geometry.render(api);
    }
  };
  globalThis.ModelAPI = ModelAPI;
})();
