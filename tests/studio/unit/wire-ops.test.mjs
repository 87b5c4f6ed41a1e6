// The page's wire opcodes (apps/studio/web/wire-ops.js, re-exported by dsf1.js) are the rows of
// the server's one table, src/studio/wire_ops.h, read here from the header itself.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { OP, SEG } from '../../../apps/studio/web/dsf1.js';

const header = readFileSync(new URL('../../../src/studio/wire_ops.h', import.meta.url), 'utf8');

// The rows X(Name, value, "operands") of the macro `list`, as {name: value} with the page's
// spelling (first letter in lower case).
function rows(list) {
  const lines = header.slice(header.indexOf(`#define ${list}(X)`)).split('\n');
  const out = {};
  for (const line of lines) {
    const row = line.match(/^\s*X\((\w+), (\d+),/);
    if (row) out[row[1][0].toLowerCase() + row[1].slice(1)] = Number(row[2]);
    if (!line.trimEnd().endsWith('\\')) break;  // the macro's last line
  }
  return out;
}

test('OP is the table DECO_WIRE_OPS of src/studio/wire_ops.h', () => {
  const expected = rows('DECO_WIRE_OPS');
  assert.ok(Object.keys(expected).length >= 8);
  assert.deepEqual({ ...OP }, expected);
});

test('SEG is the table DECO_WIRE_SEGMENTS of src/studio/wire_ops.h', () => {
  assert.deepEqual({ ...SEG }, rows('DECO_WIRE_SEGMENTS'));
});
