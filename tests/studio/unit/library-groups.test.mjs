// The library's groups on the page (apps/studio/web/library-picker.js grouped) and the export
// dialog's sizes (export-dialog.js scaledSize).
import test from 'node:test';
import assert from 'node:assert/strict';
import { grouped } from '../../../apps/studio/web/library-picker.js';
import { scaledSize } from '../../../apps/studio/web/export-dialog.js';

test('groups come in the order Tools, Fills, Patterns, Paper, API, then the others; each once', () => {
  const entries = [
    { path: 'api/a.js', group: 'API' }, { path: 'api/lib/b.js', group: 'API' }, { path: 'api/c.js', group: 'API' },
    { path: 'paper/tree.js', group: 'Paper' }, { path: 'mine.js', group: 'my-tools' }, { path: 'studio/x.js', group: 'Tools' },
  ];
  const groups = grouped(entries);
  assert.deepEqual(groups.map(([g]) => g), ['Tools', 'Paper', 'API', 'my-tools']);
  assert.deepEqual(groups[2][1].map((e) => e.path), ['api/a.js', 'api/lib/b.js', 'api/c.js']);
});

test('1×, 2×, 4× scale the longer side of 800 pixels; the other follows the window', () => {
  const box = { minX: 0, minY: 0, maxX: 20, maxY: 15 };
  assert.deepEqual(scaledSize(box, 1), { width: 800, height: 600 });
  assert.deepEqual(scaledSize(box, 2), { width: 1600, height: 1200 });
  assert.deepEqual(scaledSize({ minX: 0, minY: 0, maxX: 10, maxY: 40 }, 4), { width: 800, height: 3200 });
  assert.deepEqual(scaledSize(null, 2), { width: 1600, height: 1600 });
  assert.equal(scaledSize(box, 100).width, 8192, 'no side over the server limit');
});
