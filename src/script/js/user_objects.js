// Engine.loadUserObject (paper Appendix A): makes one of the host's user objects a global of
// the scriptal. The paper loads them from dynamic libraries; here they are part of the prelude
// and register themselves in __decoUserObjects (name → function making a fresh object), e.g.
// mesh_loader.js. loadUserObject(name[, objectName]) defines the global objectName (default:
// name) as a new object of that kind and returns it; loading the same one twice under two
// names gives two independent objects.
(function () {
  "use strict";

  var kinds = {};
  globalThis.__decoUserObjects = kinds;

  Engine.loadUserObject = function (name, objectName) {
    if (typeof name !== "string")
      throw new TypeError("Engine.loadUserObject: expected the user object's name as a string, got " + typeof name);
    if (!Object.prototype.hasOwnProperty.call(kinds, name))
      throw new TypeError("Engine.loadUserObject: unknown user object \"" + name + "\" (this host has: " +
                          Object.keys(kinds).join(", ") + ")");
    var global = objectName === undefined ? name : objectName;
    if (typeof global !== "string" || !/^[A-Za-z_$][A-Za-z0-9_$]*$/.test(global))
      throw new TypeError("Engine.loadUserObject: the object name must be an identifier, got " + String(global));
    var object = kinds[name]();
    globalThis[global] = object;
    return object;
  };
})();
