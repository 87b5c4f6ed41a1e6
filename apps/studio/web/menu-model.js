// The menu panel's model: turns one item of a `menus` message ({type, name, label, value, min, max,
// step, unit, choices}) into the control that shows it, and a control's input back into the value
// sent in a `menu` message. Pure (no DOM); menu-panel.js builds the DOM from it. Kinds: slider
// (integer/float with a range), number (no range), checkbox, dropdown (1-based value, as the
// paper's menus), color (vector [r, g, b] in 0…1), text, divider. Labels may be localisation keys
// "$$$/Key=Text": the text after '=' is shown.

const KIND_OF_TYPE = {
  integer: 'integer', int: 'integer', float: 'float', number: 'float', slider: 'float',
  boolean: 'checkbox', bool: 'checkbox', checkbox: 'checkbox',
  dropdown: 'dropdown', dropdownlist: 'dropdown', choice: 'dropdown',
  vector: 'color', color: 'color', colour: 'color', colorpicker: 'color',
  string: 'text', text: 'text', edittext: 'text',
  divider: 'divider', separator: 'divider',
};

export function displayLabel(label) {
  const text = String(label ?? '');
  if (!text.startsWith('$$$/')) return text;
  const eq = text.indexOf('=');
  return eq < 0 ? text.slice(text.lastIndexOf('/') + 1) : text.slice(eq + 1);
}

// Decimals a float slider shows: from its step, else 2 (capped at 6).
export function decimalsOf(step) {
  if (!(step > 0) || step >= 1) return step >= 1 ? 0 : 2;
  return Math.min(6, Math.ceil(-Math.log10(step) - 1e-9));
}

// item → {kind, name, label, unit, value, min, max, step, decimals, choices}; throws on an item
// that cannot be shown (names the item and field).
export function controlFor(item) {
  const where = `menu item ${JSON.stringify(item?.name ?? '?')}`;
  if (!item || typeof item !== 'object') throw new Error(`menu item is not an object`);
  let kind = KIND_OF_TYPE[String(item.type).toLowerCase()];
  if (!kind) throw new Error(`${where}: unknown type ${JSON.stringify(item.type)}`);
  if (Array.isArray(item.choices) && item.choices.length > 0 && kind !== 'divider') kind = 'dropdown';
  const control = { kind, name: String(item.name ?? ''), label: displayLabel(item.label ?? item.name), unit: displayLabel(item.unit ?? '') };
  if (kind === 'divider') return control;
  if (control.name === '') throw new Error(`menu item without a name (type ${item.type})`);
  switch (kind) {
    case 'integer': case 'float': {
      const value = Number(item.value);
      if (!Number.isFinite(value)) throw new Error(`${where}: value ${JSON.stringify(item.value)} is not a number`);
      const ranged = Number.isFinite(item.min) && Number.isFinite(item.max) && item.max > item.min;
      const step = Number.isFinite(item.step) && item.step > 0 ? item.step : kind === 'integer' ? 1 : ranged ? (item.max - item.min) / 100 : 0.01;
      return { ...control, kind: ranged ? 'slider' : 'number', integer: kind === 'integer', value,
               min: ranged ? item.min : undefined, max: ranged ? item.max : undefined, step,
               decimals: kind === 'integer' ? 0 : decimalsOf(Number.isFinite(item.step) && item.step > 0 ? item.step : step) };
    }
    case 'checkbox':
      // Flash-style checkboxes are integers in [0, 1]: a number comes back as 0/1, a boolean as such.
      return { ...control, value: item.value === true || Number(item.value) !== 0, numeric: typeof item.value === 'number' };
    case 'dropdown': {
      const choices = (item.choices ?? []).map(displayLabel);
      if (choices.length === 0) throw new Error(`${where}: a drop-down needs choices`);
      const value = Math.round(Number(item.value));
      return { ...control, choices, value: value >= 1 && value <= choices.length ? value : 1 };
    }
    case 'color': {
      const v = Array.isArray(item.value) ? item.value.map(Number) : [];
      if (v.length < 3 || v.slice(0, 3).some((c) => !Number.isFinite(c))) throw new Error(`${where}: colour value ${JSON.stringify(item.value)} is not [r, g, b]`);
      return { ...control, value: v.slice(0, 3) };
    }
    case 'text':
      return { ...control, value: String(item.value ?? '') };
    default:
      throw new Error(`${where}: unhandled kind ${kind}`);
  }
}

export function formatNumber(control, value) {
  return Number(value).toFixed(control.decimals ?? 2);
}

// Colour vector [r, g, b] in 0…1 ↔ "#rrggbb".
export function rgbToHex(rgb) {
  return '#' + rgb.slice(0, 3).map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0')).join('');
}
export function hexToRgb(hex) {
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex);
  if (!m) throw new Error(`colour ${JSON.stringify(hex)} is not #rrggbb`);
  return [1, 2, 3].map((i) => parseInt(m[i], 16) / 255);
}

// The value a `menu` message carries for a control's raw input (a string from an <input>, a
// boolean from a checkbox); throws naming the item when the input is not a value of its kind.
export function valueFromInput(control, raw) {
  const where = `menu item ${JSON.stringify(control.name)}`;
  switch (control.kind) {
    case 'slider': case 'number': {
      let v = Number(raw);
      if (String(raw).trim() === '' || !Number.isFinite(v)) throw new Error(`${where}: ${JSON.stringify(raw)} is not a number`);
      if (control.integer) v = Math.round(v);
      if (control.min !== undefined) v = Math.min(control.max, Math.max(control.min, v));
      return v;
    }
    case 'checkbox': {
      const on = raw === true || raw === 'true' || raw === 1 || raw === '1';
      return control.numeric ? (on ? 1 : 0) : on;
    }
    case 'dropdown': {
      const v = Math.round(Number(raw));
      if (!(v >= 1 && v <= control.choices.length)) throw new Error(`${where}: choice ${raw} is not in 1…${control.choices.length}`);
      return v;
    }
    case 'color': return hexToRgb(String(raw));
    case 'text': return String(raw);
    default: throw new Error(`${where}: a ${control.kind} has no value`);
  }
}
