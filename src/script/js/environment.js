// Environment<Name> (paper Section 6, docs/scriptal-api.md "Environments"): the scriptal's view of
// an environment, and Engine.addEnvironment. An environment object IS a RenderAPI — the same
// methods as the global RenderAPI (render_api.js), streaming into the environment instead of
// the render target — plus query / send / delayedQuery (Section 6.1, 6.2), getMenu /
// setParamValue (Section 8.1) and the methods the environment registered (e.g. collides).
//
// Each environment object has its own prototype, reachable as `EnvironmentX.prototype`, so the
// paper's `EnvironmentCollision.prototype.commonQuery = function (module, engine) {…}` works;
// a commonQuery defined there (or on the object) serves the environment pass for modules that
// have no environment<Name> method of their own.
(function () {
  "use strict";

  var environments = [];  // by the engine's environment number

  function forward(native, env, first, args) {
    var a = [env.__index];
    if (first !== undefined) a.push(first);
    for (var i = 0; i < args.length; i++) a.push(args[i]);
    return native.apply(__native, a);
  }

  var base = Object.create(__decoRenderAPIPrototype);
  base.query = function () { return forward(__native.environmentQuery, this, undefined, arguments); };
  base.send = function () { forward(__native.environmentSend, this, undefined, arguments); };
  // delayedQuery(envParams, object, methodName, methodParams…): envParams an array of the
  // environment's parameters, or a single one (Listing 3).
  base.delayedQuery = function (envParams, object, methodName) {
    if ((typeof object !== "object" && typeof object !== "function") || object === null)
      throw new TypeError(this.__objectName + ".delayedQuery: the second argument must be the object to call back");
    if (typeof methodName !== "string")
      throw new TypeError(this.__objectName + ".delayedQuery: the third argument must be the name of a method");
    forward(__native.environmentDelayedQuery, this, undefined, arguments);
  };
  base.getMenu = function () { return __native.environmentMenu(this.__index); };
  base.setParamValue = function (name, value) {
    return __native.environmentSetParamValue(this.__index, String(name), value);
  };

  function hidden(object, name, value) {
    Object.defineProperty(object, name, { value: value, enumerable: false, writable: true });
  }

  // addEnvironment(name[, objectName][, flag]): flag kEnvDontProcessEvents (or the paper's
  // sendMouseEvents, a boolean) may also come second.
  Engine.addEnvironment = function (name, objectName, flag) {
    if (typeof name !== "string" || name === "")
      throw new TypeError("Engine.addEnvironment: expected the environment's name, a string");
    if (objectName !== undefined && typeof objectName !== "string") {
      flag = objectName;
      objectName = undefined;
    }
    if (objectName === undefined) objectName = "Environment" + name;
    if (!/^[A-Za-z_$][A-Za-z0-9_$]*$/.test(objectName))
      throw new TypeError("Engine.addEnvironment: \"" + objectName + "\" is not a valid object name");
    if (objectName in globalThis)
      throw new TypeError("Engine.addEnvironment: the global " + objectName + " exists already");
    var events = flag === undefined ? true : flag === kEnvDontProcessEvents ? false : !!flag;
    var made = __native.addEnvironment(name, objectName, events), index = made[0];

    var constructor = function () {};
    Object.defineProperty(constructor, "name", { value: objectName });
    var prototype = Object.create(base);
    hidden(prototype, "constructor", constructor);
    constructor.prototype = prototype;
    for (var k = 1; k < made.length; k++)
      prototype[made[k]] = (function (methodIndex) {
        return function () { return forward(__native.environmentMethod, this, methodIndex, arguments); };
      })(k - 1);

    var env = Object.create(prototype);
    __decoRenderAPIObject.call(env, index + 1);
    hidden(env, "__index", index);
    hidden(env, "__objectName", objectName);
    hidden(env, "__method", "environment" + (objectName.indexOf("Environment") === 0 ? objectName.slice(11) : objectName));
    hidden(env, "prototype", prototype);
    environments[index] = env;
    globalThis[objectName] = env;
    return env;
  };

  globalThis.__decoEnvironments = environments;
})();
