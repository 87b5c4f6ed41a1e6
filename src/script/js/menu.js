// Menus (paper Section 8.1, docs/scriptal-api.md "Menus"): a scriptal's parameters as menu items
// bound to its variables, in the two styles shipped scripts use. The plug-in layer reads them
// through ScriptRuntime::menus and changes them through setMenuValue (src/script/script_menus.h);
// values are checked there (src/engine/menu.h), and arrive here in canonical form: a number,
// a boolean, a string, a Vector3/Vector4 (colours) or a drop-down's 1-based number.
//
// Flash style: Engine.makeMenu(owner, items[, owner2, items2 …]).
//   owner — a class name (the variables are static: Initial.iangle) or an object (its own
//   fields); the same owner may come twice (two panels). items = [title, item, …], an item
//   [varName, initial, label, range?, precisionOrUnit?, unit?]; the name's first letter gives
//   the type: i integer (range [0, 1]: a checkbox), f float, v colour vector, s string,
//   b boolean; a range that is an array of labels makes a drop-down (i or f) whose value is
//   1-based; ["sdiv", "divider", " ", [0, 0]] is a separator. Labels, units and titles
//   "$$$/Key=Text" show their Text (localize). Each call replaces the Flash-style menu and
//   assigns each variable its initial value — or the host's preset value for that name — in
//   the form the initial value has (a number stays a number for a checkbox, an array stays an
//   array). After a host change, owner.variableUpdated(name) is called if the owner has one
//   (a static function of the class, or the object's method), with `this` the owner.
//
// Photoshop CC style: a global `decoMenu` {menuTitle, panels: [{panelName, panelMenu: [item…]}]}
//   whose items {itemName, itemUnit, itemType, itemValue, itemMin, itemMax, itemStep, itemList,
//   varName} are bound to fields of the global `modelParameters`; the script then calls
//   Engine.evalFile("_Deco Menu.jsx"), which this file answers itself (Photoshop's own file
//   was its dialog code): it reads decoMenu into panels — slider → float, checkbox → boolean,
//   dropdownlist → a drop-down (modelParameters keeps Photoshop's 0-based index), edittext →
//   float or string, colorpicker → a colour ([r, g, b] in [0, 1]) — and gives modelParameters
//   the preset values. It also sets what the dialog set: `previewParameters`, a copy of
//   modelParameters (OpenDeco draws no separate preview, so `parameters == previewParameters`
//   is false in every run), `restart = false` (no run is ever interrupted), and `skipRun =
//   false` unless the host set it — so the script's own `run(RenderAPI, modelParameters, 1)`
//   follows. Presentation-only fields (menuBackground, widths, disableItems, images) are not
//   modelled. A host shows a change by running the scriptal again with the values preset.
(function () {
  "use strict";

  var describe = __decoDescribe;
  function isObjectLike(v) { return (typeof v === "object" || typeof v === "function") && v !== null; }
  function isNumber(v) { return typeof v === "number" && isFinite(v); }
  function isWhole(v) { return isNumber(v) && Math.floor(v) === v; }

  // localize("$$$/Key=Text", a1, …) → "Text" with %1, %2 … replaced by a1 …; other text as is.
  function localize(text) {
    var s = String(text), eq = s.indexOf("=");
    if (s.indexOf("$$$/") === 0 && eq >= 0) s = s.slice(eq + 1);
    for (var i = 1; i < arguments.length; i++) s = s.split("%" + i).join(String(arguments[i]));
    return s;
  }

  // A colour value: its components if it is a Vector3/Vector4 or an array of 3 or 4 numbers.
  function components(v) {
    var c = v instanceof Vector4 ? [v.x, v.y, v.z, v.w] : v instanceof Vector3 ? [v.x, v.y, v.z] : v;
    if (!Array.isArray(c) || (c.length !== 3 && c.length !== 4) || !c.every(isNumber)) return null;
    return c.slice();
  }
  function vectorOf(c) { return c.length === 4 ? new Vector4(c[0], c[1], c[2], c[3]) : new Vector3(c[0], c[1], c[2]); }

  // An item bound to target[key]. `item` is what the host sees (type, name, label, unit, min,
  // max, step, choices, precision); `form` how the variable holds the canonical value:
  // "same", "number" (a checkbox as 1/0), "index0" (Photoshop's drop-down), "array" or
  // "vector" (a colour of `size` components).
  function record(item, target, form, size) { return { item: item, target: target, key: item.name, form: form, size: size }; }

  function toVariable(r, v) {
    switch (r.form) {
      case "number": return v ? 1 : 0;
      case "index0": return v - 1;
      case "array":
      case "vector": {
        var c = components(v), old = components(r.target[r.key]);
        if (r.size === 4 && c.length === 3) c.push(old && old.length === 4 ? old[3] : 1);
        if (r.size === 3) c.length = 3;
        return r.form === "array" ? c : vectorOf(c);
      }
      default: return v;
    }
  }
  function fromVariable(r) {
    var v = r.target[r.key];
    switch (r.form) {
      case "number": return v !== 0 && v !== false && v !== undefined && v !== null;
      case "index0": return typeof v === "number" ? v + 1 : v;
      case "array":
      case "vector": { var c = components(v); return c ? vectorOf(c) : v; }
      default: return v;
    }
  }

  function newItem(type, name, label) {
    return { type: type, name: name, label: label, unit: "", min: undefined, max: undefined, step: undefined,
             choices: undefined, precision: -1, value: undefined };
  }

  // ---- Flash style --------------------------------------------------------------------------

  var LETTER_TYPES = { i: "integer", f: "float", v: "vector", s: "string", b: "boolean" };
  var FIELDS = ["variable name", "initial value", "label", "range", "precision or unit", "unit"];

  // One [varName, initial, label, range, precisionOrUnit, unit] of a makeMenu menu.
  function flashItem(array, where, target) {
    if (!Array.isArray(array))
      throw new TypeError(where + ": expected an item [varName, initial, label, range, precisionOrUnit?, unit?], got " +
                          describe(array));
    var name = array[0];
    function bad(field, text) {
      throw new TypeError(where + (typeof name === "string" && name ? " (\"" + name + "\")" : "") + ", field " + field +
                          " (" + FIELDS[field] + "): " + text);
    }
    if (typeof name !== "string" || name === "") bad(0, "expected the variable's name, a string, got " + describe(name));
    if (array.length > 6)
      throw new TypeError(where + " (\"" + name + "\"): an item has at most 6 fields (" + FIELDS.join(", ") +
                          "), this one has " + array.length);
    if (array[2] !== undefined && typeof array[2] !== "string") bad(2, "expected a string, got " + describe(array[2]));
    var item = newItem(LETTER_TYPES[name[0]], name, localize(array[2] === undefined ? "" : array[2]));
    if (name === "sdiv") {
      item.type = "divider";
      return record(item, null, "same");
    }
    if (item.type === undefined)
      bad(0, "the first letter gives the type — i (integer), f (float), v (colour vector), s (string), b (boolean) — " +
             "or \"sdiv\" a divider; \"" + name + "\" starts with \"" + name[0] + "\"");

    var range = array[3];
    if (Array.isArray(range) && range.length > 0 && range.every(function (x) { return typeof x === "string"; })) {
      if (item.type !== "integer" && item.type !== "float")
        bad(3, "a list of labels (a drop-down) needs an i or f variable, \"" + name + "\" is " + item.type);
      item.type = "choice";
      item.choices = range.map(function (x) { return localize(x); });
      item.min = 1;
      item.max = range.length;
    } else if (Array.isArray(range) && range.length === 2 && isNumber(range[0]) && isNumber(range[1]) &&
               range[0] <= range[1]) {
      item.min = range[0];
      item.max = range[1];
      if (item.type === "integer" && range[0] === 0 && range[1] === 1) item.type = "boolean";  // a checkbox
    } else if (range !== undefined) {
      bad(3, "expected [min, max] (two numbers, min ≤ max) or an array of labels, got " + describe(range));
    }

    var extra = array[4], unit = array[5];
    if (isWhole(extra) && extra >= 0 && extra <= 20) item.precision = extra;
    else if (typeof extra === "string") item.unit = localize(extra);
    else if (extra !== undefined)
      bad(4, "expected a precision (digits after the point, 0 to 20) or a unit (a string), got " + describe(extra));
    if (unit !== undefined) {
      if (typeof extra === "string") bad(5, "the unit was given already by field 4");
      if (typeof unit !== "string") bad(5, "expected a string, got " + describe(unit));
      item.unit = localize(unit);
    }
    if (item.type === "integer" || item.type === "choice") item.step = 1;
    else if (item.type === "float" && item.precision >= 0) item.step = Math.pow(10, -item.precision);

    var initial = array[1], form = "same", size;
    switch (item.type) {
      case "integer":
        if (!isWhole(initial)) bad(1, "an integer variable starts with a whole number, got " + describe(initial));
        break;
      case "float":
        if (!isNumber(initial)) bad(1, "a float variable starts with a number, got " + describe(initial));
        break;
      case "choice":
        if (!isWhole(initial) || initial < 1 || initial > item.choices.length)
          bad(1, "a drop-down starts with the 1-based number of an entry, 1 to " + item.choices.length + ", got " +
                 describe(initial));
        break;
      case "boolean":
        if (initial === 0 || initial === 1) form = "number";
        else if (typeof initial !== "boolean")
          bad(1, "a checkbox starts with true or false (or 1 or 0), got " + describe(initial));
        initial = initial === true || initial === 1;
        break;
      case "string":
        if (typeof initial !== "string") bad(1, "a string variable starts with a string, got " + describe(initial));
        break;
      case "vector": {
        var c = components(initial);
        if (!c) bad(1, "a vector variable starts with a colour: a Vector3, a Vector4 or an array of 3 or 4 numbers, got " +
                       describe(initial));
        form = Array.isArray(initial) ? "array" : "vector";
        size = c.length;
        initial = vectorOf(c);
        break;
      }
    }
    item.value = initial;
    return record(item, target, form, size);
  }

  // The panel keys of makeMenu's owners: a class name as given; an object by its constructor's
  // name, with "#2", "#3" … when the name is already another owner's in this menu.
  function ownerKeys(owners, targets) {
    var taken = [];
    function keyOf(target) {
      for (var i = 0; i < taken.length; i++) if (taken[i].target === target) return taken[i].key;
    }
    owners.forEach(function (owner, k) {
      if (typeof owner === "string" && keyOf(targets[k]) === undefined) taken.push({ target: targets[k], key: owner });
    });
    return owners.map(function (owner, k) {
      var key = keyOf(targets[k]);
      if (key !== undefined) return key;
      var c = owner.constructor, base = typeof c === "function" && c !== Object && c.name ? c.name : "object";
      key = base;
      for (var n = 2; taken.some(function (t) { return t.key === key; }); n++) key = base + "#" + n;
      taken.push({ target: targets[k], key: key });
      return key;
    });
  }

  var flashPanels = [], decoPanels = [];

  // Gives each bound item its preset value (if the host has one for it) or its initial value.
  function assignInitialValues(panels) {
    panels.forEach(function (panel) {
      panel.records.forEach(function (r) {
        if (r.target === null) return;
        var preset = __native.menuPreset(panel.owner, r.item);
        if (preset !== null) r.item.value = preset;
        r.target[r.key] = toVariable(r, r.item.value);
      });
    });
    __native.menuDeclared();
  }

  Engine.makeMenu = function () {
    var n = arguments.length;
    if (n === 0 || n % 2 !== 0)
      throw new TypeError("Engine.makeMenu: expected (owner, items) pairs — a class name or object, then " +
                          "[title, item, …] — got " + n + " argument" + (n === 1 ? "" : "s"));
    var owners = [], targets = [], menus = [];
    for (var a = 0; a < n; a += 2) {
      var owner = arguments[a], items = arguments[a + 1], target = owner;
      if (typeof owner === "string") {
        target = globalThis[owner];
        if (!isObjectLike(target))
          throw new TypeError("Engine.makeMenu: argument " + (a + 1) + ": \"" + owner + "\" names no global class or " +
                              "object (the menu's static variables live on it)");
      } else if (!isObjectLike(owner)) {
        throw new TypeError("Engine.makeMenu: argument " + (a + 1) + ": expected the owner, a class name or an object, got " +
                            describe(owner));
      }
      if (!Array.isArray(items) || typeof items[0] !== "string")
        throw new TypeError("Engine.makeMenu: argument " + (a + 2) + ": expected the menu [title, item, …], got " +
                            (Array.isArray(items) ? "an array whose first element (the title) is " + describe(items[0])
                                                  : describe(items)));
      owners.push(owner);
      targets.push(target);
      menus.push(items);
    }
    var keys = ownerKeys(owners, targets);
    var panels = menus.map(function (items, k) {
      var panel = { title: localize(items[0]), owner: keys[k], kind: "scriptal", target: targets[k], records: [] };
      var where = "Engine.makeMenu: argument " + (2 * k + 2) + " (the menu of " + keys[k] + "), element ";
      for (var i = 1; i < items.length; i++) panel.records.push(flashItem(items[i], where + i, targets[k]));
      return panel;
    });
    assignInitialValues(panels);
    flashPanels = panels;
  };

  // ---- Photoshop CC style -------------------------------------------------------------------

  var INCLUDE = 'Engine.evalFile("_Deco Menu.jsx")';

  function digitsOf(step) {
    var s = String(step), dot = s.indexOf(".");
    return /e/i.test(s) ? -1 : dot < 0 ? 0 : s.length - dot - 1;
  }

  // One {itemName, itemType, varName, …} of decoMenu, bound to modelParameters[varName].
  function photoshopItem(o, where, parameters) {
    if (!isObjectLike(o)) throw new TypeError(INCLUDE + ": " + where + ": expected an item object, got " + describe(o));
    var name = o.varName;
    function bad(field, text) {
      throw new TypeError(INCLUDE + ": " + where + (typeof name === "string" && name ? " (\"" + name + "\")" : "") + "." +
                          field + ": " + text);
    }
    if (typeof name !== "string" || name === "")
      bad("varName", "expected the name of a modelParameters field, got " + describe(name));
    ["itemName", "itemUnit"].forEach(function (f) {
      if (o[f] !== undefined && typeof o[f] !== "string") bad(f, "expected a string, got " + describe(o[f]));
    });
    var item = newItem(undefined, name, localize(o.itemName === undefined ? "" : o.itemName));
    item.unit = localize(o.itemUnit === undefined ? "" : o.itemUnit);
    var value = parameters[name] !== undefined ? parameters[name] : o.itemValue, form = "same", size;
    var field = parameters[name] !== undefined ? "itemValue (modelParameters." + name + ")" : "itemValue";
    function range(required) {
      ["itemMin", "itemMax", "itemStep"].forEach(function (f) {
        if (o[f] !== undefined && !isNumber(o[f])) bad(f, "expected a number, got " + describe(o[f]));
      });
      if (required && (o.itemMin === undefined || o.itemMax === undefined || o.itemMin > o.itemMax))
        bad("itemMin", "a slider needs itemMin ≤ itemMax, got " + describe(o.itemMin) + " and " + describe(o.itemMax));
      if (o.itemMin !== undefined && o.itemMax !== undefined && o.itemMin < o.itemMax) {
        item.min = o.itemMin;
        item.max = o.itemMax;
      }
    }
    switch (o.itemType) {
      case "slider":
        item.type = "float";
        range(true);
        if (o.itemStep !== undefined && o.itemStep > 0) {
          item.step = o.itemStep;
          item.precision = digitsOf(o.itemStep);
        }
        if (!isNumber(value)) bad(field, "a slider's value is a number, got " + describe(value));
        break;
      case "edittext":
        if (typeof value === "string") {
          item.type = "string";
        } else {
          item.type = "float";
          range(false);
          if (!isNumber(value)) bad(field, "an edittext's value is a number or a string, got " + describe(value));
        }
        break;
      case "checkbox":
        item.type = "boolean";
        if (value === 0 || value === 1) form = "number";
        else if (typeof value !== "boolean") bad(field, "a checkbox's value is true or false, got " + describe(value));
        value = value === true || value === 1;
        break;
      case "dropdownlist": {
        item.type = "choice";
        if (!Array.isArray(o.itemList) || o.itemList.length === 0)
          bad("itemList", "expected a non-empty array of entries, got " + describe(o.itemList));
        item.choices = o.itemList.map(function (entry, k) {
          var text = isObjectLike(entry) ? entry.item : entry;
          if (typeof text !== "string")
            bad("itemList[" + k + "]", "expected a string or {item: string}, got " + describe(entry));
          return localize(text);
        });
        item.min = 1;
        item.max = item.choices.length;
        item.step = 1;
        form = "index0";
        if (!isWhole(value) || value < 0 || value >= item.choices.length)
          bad(field, "a dropdownlist's value is the 0-based index of an entry, 0 to " + (item.choices.length - 1) +
                     ", got " + describe(value));
        value += 1;
        break;
      }
      case "colorpicker": {
        item.type = "vector";
        item.min = 0;
        item.max = 1;
        var c = components(value);
        if (!c) bad(field, "a colorpicker's value is [r, g, b] in [0, 1], got " + describe(value));
        form = Array.isArray(value) ? "array" : "vector";
        size = c.length;
        value = vectorOf(c);
        break;
      }
      default:
        bad("itemType", "expected \"slider\", \"checkbox\", \"dropdownlist\", \"edittext\" or \"colorpicker\", got " +
                        describe(o.itemType));
    }
    item.value = value;
    return record(item, parameters, form, size);
  }

  function copy(v) {
    if (Array.isArray(v)) return v.map(copy);
    if (v === null || typeof v !== "object" || Object.getPrototypeOf(v) !== Object.prototype) return v;
    var out = {};
    for (var k in v) out[k] = copy(v[k]);
    return out;
  }

  function readDecoMenu() {
    var menu = globalThis.decoMenu, parameters = globalThis.modelParameters;
    if (!isObjectLike(menu))
      throw new TypeError(INCLUDE + ": the scriptal defines no decoMenu object (the menu this include shows), got " +
                          describe(menu));
    if (!isObjectLike(parameters))
      throw new TypeError(INCLUDE + ": the scriptal defines no modelParameters object (the values decoMenu's items " +
                          "are bound to), got " + describe(parameters));
    if (!Array.isArray(menu.panels))
      throw new TypeError(INCLUDE + ": decoMenu.panels: expected an array of panels, got " + describe(menu.panels));
    var title = menu.menuTitle === undefined ? "" : localize(menu.menuTitle);
    var panels = menu.panels.map(function (p, k) {
      var where = "decoMenu.panels[" + k + "]";
      if (!isObjectLike(p) || !Array.isArray(p.panelMenu))
        throw new TypeError(INCLUDE + ": " + where + ".panelMenu: expected an array of items, got " +
                            describe(isObjectLike(p) ? p.panelMenu : p));
      var name = p.panelName ? localize(p.panelName) : "";
      return {
        title: name || title, owner: "modelParameters", kind: "modelParameters", target: parameters,
        records: p.panelMenu.map(function (o, i) { return photoshopItem(o, where + ".panelMenu[" + i + "]", parameters); }),
      };
    });
    assignInitialValues(panels);
    decoPanels = panels;
    globalThis.previewParameters = copy(parameters);
    globalThis.restart = false;
    if (globalThis.skipRun === undefined) globalThis.skipRun = false;
  }

  var evalFile = Engine.evalFile;
  Engine.evalFile = function (name) {
    if (/(^|[\/\\])_Deco Menu\.jsx$/.test(String(name))) return readDecoMenu();
    return evalFile.apply(this, arguments);
  };

  // ---- The host's side (ScriptMenus) --------------------------------------------------------

  function allPanels() { return flashPanels.concat(decoPanels); }

  globalThis.__decoMenuPanels = function () {
    return allPanels().map(function (panel) {
      return {
        title: panel.title, owner: panel.owner, kind: panel.kind,
        items: panel.records.map(function (r) {
          var item = Object.assign({}, r.item);
          item.value = r.target === null ? undefined : fromVariable(r);
          return item;
        }),
      };
    });
  };

  // A checked value for owner.name: assigned, then the owner's variableUpdated(name).
  globalThis.__decoMenuAssign = function (owner, name, value) {
    var panels = allPanels();
    for (var p = 0; p < panels.length; p++) {
      if (panels[p].owner !== owner) continue;
      for (var i = 0; i < panels[p].records.length; i++) {
        var r = panels[p].records[i];
        if (r.key !== name || r.target === null) continue;
        r.target[r.key] = toVariable(r, value);
        var updated = panels[p].kind === "scriptal" ? panels[p].target.variableUpdated : undefined;
        if (typeof updated === "function") {
          updated.call(panels[p].target, name);
        }
        return;
      }
    }
    throw new TypeError("internal error: no menu item " + owner + "." + name);
  };

  globalThis.localize = localize;
})();
