// The menu panel's model (apps/studio/web/menu-model.js): every item type of both menu styles as
// the `menus` message carries it, localisation labels, values back from inputs, and bad items.
import test from 'node:test';
import assert from 'node:assert/strict';
import { controlFor, valueFromInput, displayLabel, decimalsOf, rgbToHex, hexToRgb, formatNumber } from '../../../apps/studio/web/menu-model.js';

test('float with a range is a slider; its step sets the decimals; input is clamped', () => {
  const c = controlFor({ type: 'float', name: 'fLength', label: 'Length', value: 0.5, min: 0, max: 2, step: 0.05, unit: 'cm' });
  assert.equal(c.kind, 'slider');
  assert.equal(c.integer, false);
  assert.deepEqual([c.min, c.max, c.step, c.decimals, c.unit], [0, 2, 0.05, 2, 'cm']);
  assert.equal(formatNumber(c, 0.333), '0.33');
  assert.equal(valueFromInput(c, '1.25'), 1.25);
  assert.equal(valueFromInput(c, '7'), 2);
  assert.throws(() => valueFromInput(c, 'abc'), /menu item "fLength": "abc" is not a number/);
  assert.throws(() => valueFromInput(c, ''), /is not a number/);
});

test('integer rounds; no range gives a number field; a float without step gets a hundredth of its range', () => {
  const i = controlFor({ type: 'integer', name: 'iCount', value: 3, min: 1, max: 10 });
  assert.deepEqual([i.kind, i.step, i.decimals], ['slider', 1, 0]);
  assert.equal(valueFromInput(i, '4.6'), 5);
  const n = controlFor({ type: 'float', name: 'fFree', value: 2 });
  assert.equal(n.kind, 'number');
  assert.equal(valueFromInput(n, '-1e3'), -1000);
  const f = controlFor({ type: 'float', name: 'fWide', value: 10, min: 0, max: 50 });
  assert.equal(f.step, 0.5);
  assert.equal(f.decimals, 1);
});

test('checkbox keeps the wire type: integers [0, 1] come back as 0/1, booleans as booleans', () => {
  const i = controlFor({ type: 'boolean', name: 'iGrow', value: 1 });
  assert.equal(i.kind, 'checkbox');
  assert.equal(i.value, true);
  assert.equal(valueFromInput(i, false), 0);
  assert.equal(valueFromInput(i, true), 1);
  const b = controlFor({ type: 'checkbox', name: 'leaves', value: false });
  assert.equal(b.value, false);
  assert.equal(valueFromInput(b, true), true);
});

test('drop-downs are 1-based; choices make any typed item a drop-down', () => {
  const d = controlFor({ type: 'integer', name: 'iShape', value: 2, choices: ['Round', '$$$/Shape/Star=Star', 'Square'] });
  assert.equal(d.kind, 'dropdown');
  assert.deepEqual(d.choices, ['Round', 'Star', 'Square']);
  assert.equal(d.value, 2);
  assert.equal(valueFromInput(d, '3'), 3);
  assert.throws(() => valueFromInput(d, '0'), /choice 0 is not in 1…3/);
  assert.equal(controlFor({ type: 'dropdownlist', name: 'x', value: 9, choices: ['a'] }).value, 1);
  assert.throws(() => controlFor({ type: 'dropdown', name: 'x', value: 1, choices: [] }), /needs choices/);
});

test('colour vectors ↔ #rrggbb', () => {
  const c = controlFor({ type: 'vector', name: 'vColor', value: [1, 0.5, 0], label: 'Colour' });
  assert.equal(c.kind, 'color');
  assert.equal(rgbToHex(c.value), '#ff8000');
  assert.deepEqual(valueFromInput(c, '#ff0000'), [1, 0, 0]);
  assert.deepEqual(hexToRgb('#000000'), [0, 0, 0]);
  assert.equal(rgbToHex([2, -1, 0.2]), '#ff0033');
  assert.throws(() => valueFromInput(c, 'red'), /is not #rrggbb/);
  assert.throws(() => controlFor({ type: 'colorpicker', name: 'c', value: 3 }), /colour value 3 is not \[r, g, b\]/);
});

test('text fields, dividers, labels', () => {
  const t = controlFor({ type: 'string', name: 'sName', value: 'tree', label: '$$$/Menu/Name=Name' });
  assert.deepEqual([t.kind, t.label, valueFromInput(t, 'bush')], ['text', 'Name', 'bush']);
  const d = controlFor({ type: 'divider', name: 'sdiv', label: ' ' });
  assert.equal(d.kind, 'divider');
  assert.throws(() => valueFromInput(d, 'x'), /a divider has no value/);
  assert.equal(displayLabel('$$$/Only/Key'), 'Key');
  assert.equal(displayLabel('Plain'), 'Plain');
  assert.equal(controlFor({ type: 'float', name: 'fNoLabel', value: 1 }).label, 'fNoLabel');
  assert.equal(decimalsOf(0.001), 3);
  assert.equal(decimalsOf(5), 0);
});

test('items that cannot be shown are refused by name', () => {
  assert.throws(() => controlFor({ type: 'knob', name: 'k', value: 1 }), /menu item "k": unknown type "knob"/);
  assert.throws(() => controlFor({ type: 'float', name: 'f', value: 'x' }), /menu item "f": value "x" is not a number/);
  assert.throws(() => controlFor({ type: 'float', value: 1 }), /without a name/);
  assert.throws(() => controlFor(null), /not an object/);
});
