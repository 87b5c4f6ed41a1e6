// Keyboard shortcuts, pointer messages and log entries (shortcuts.js, pointer-input.js,
// log-entry.js of apps/studio/web).
import test from 'node:test';
import assert from 'node:assert/strict';
import { matchShortcut, SHORTCUTS, describeKeys } from '../../../apps/studio/web/shortcuts.js';
import { pointerMessage } from '../../../apps/studio/web/pointer-input.js';
import { logEntry, formatLocation, formatFrame } from '../../../apps/studio/web/log-entry.js';
import { ViewTransform } from '../../../apps/studio/web/view-transform.js';

const key = (k, mods = {}) => ({ key: k, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, ...mods });

test('undo/redo with Ctrl (or ⌘ on a Mac), help, step, reset, fit', () => {
  assert.equal(matchShortcut(key('z', { ctrlKey: true })), 'undo');
  assert.equal(matchShortcut(key('Z', { ctrlKey: true, shiftKey: true })), 'redo');
  assert.equal(matchShortcut(key('y', { ctrlKey: true })), 'redo');
  assert.equal(matchShortcut(key('z', { metaKey: true }), true), 'undo');
  assert.equal(matchShortcut(key('z', { metaKey: true })), null);    // ⌘ is not Mod off a Mac
  assert.equal(matchShortcut(key('?', { shiftKey: true })), 'help');
  assert.equal(matchShortcut(key('.')), 'step');
  assert.equal(matchShortcut(key('R', { shiftKey: true })), 'reset');
  assert.equal(matchShortcut(key('r')), null);
  assert.equal(matchShortcut(key('f')), 'fit');
  assert.equal(matchShortcut(key(' ')), null);
  assert.equal(matchShortcut(key('z', { ctrlKey: true, altKey: true })), null);
  assert.equal(describeKeys('Mod+Shift+Z', true), '⌘+Shift+Z');
});

test('every action in the shortcut table is reachable by its listed keys', () => {
  for (const s of SHORTCUTS) {
    if (s.keys === 'Space') continue;
    const parts = s.keys.split('+');
    const k = parts.at(-1);
    const event = key(k.length === 1 ? k.toLowerCase() : k, { ctrlKey: parts.includes('Mod'), shiftKey: parts.includes('Shift') || k === '?' });
    assert.equal(matchShortcut(event), s.action, s.keys);
  }
});

test('pointer messages are in scene units; a pen sends its pressure, a mouse or a finger none', () => {
  const t = new ViewTransform();
  t.scale = 10; t.tx = 100; t.ty = 100;    // y up
  const mouse = pointerMessage('down', { pointerType: 'mouse', pressure: 0.5, buttons: 1, shiftKey: true, timeStamp: 1050 }, 120, 80, t, 1000);
  assert.deepEqual(mouse, { type: 'pointer', phase: 'down', x: 2, y: 2, pointerType: 'mouse', tiltX: 0, tiltY: 0, buttons: 1,
                            shift: true, ctrl: false, alt: false, meta: false, t: 50 });
  const pen = pointerMessage('move', { pointerType: 'pen', pressure: 0.3, tiltX: 20, tiltY: -10, buttons: 1, timeStamp: 5 }, 100, 100, t, 0);
  assert.deepEqual([pen.x, pen.y, pen.pointerType, pen.pressure, pen.tiltX, pen.tiltY], [0, 0, 'pen', 0.3, 20, -10]);
  assert.equal(pointerMessage('up', { pointerType: 'pen', pressure: 0, buttons: 0 }, 0, 0, t, 0).pressure, 0);
  const finger = pointerMessage('down', { pointerType: 'touch', pressure: 0.5, buttons: 1 }, 0, 0, t, 0);
  assert.deepEqual([finger.pointerType, 'pressure' in finger], ['mouse', false]);
});

test('log entries: location and stack from the fields, never from the text', () => {
  const a = logEntry({ level: 'error', text: 'ReferenceError: x is not defined', file: 'brush.js', line: 12, col: 5 });
  assert.deepEqual(a, { level: 'error', text: 'ReferenceError: x is not defined', location: { file: 'brush.js', line: 12, col: 5 }, stack: [] });
  assert.equal(formatLocation(a.location), 'brush.js:12:5');
  // A scriptal's own message that looks like a position is text (the server sends no fields for it).
  const b = logEntry({ level: 'warn', text: 'scriptals/paper/tree.js:3:14: SyntaxError: Unexpected token' });
  assert.equal(b.level, 'warning');
  assert.equal(b.location, null);
  assert.equal(formatLocation({ file: 'a.js', line: 2, col: 0 }), 'a.js:2');
  const c = logEntry({ level: 'shout', text: 'loaded' });
  assert.deepEqual([c.level, c.location, c.stack], ['info', null, []]);
  // A runaway: a line, no column; its frames likewise.
  const d = logEntry({ level: 'error', text: 'spin.js:4: runaway script: a step ran longer than 2 s\n    at spin (spin.js:4)', file: 'spin.js', line: 4,
                       stack: [{ function: 'spin', file: 'spin.js', line: 4 }, { function: '', file: 'spin.js', line: 9 }, { file: 'x.js' }] });
  assert.deepEqual(d.location, { file: 'spin.js', line: 4, col: 0 });
  assert.deepEqual(d.stack, [{ file: 'spin.js', line: 4, col: 0, function: 'spin' }, { file: 'spin.js', line: 9, col: 0, function: '' }]);
  assert.deepEqual(d.stack.map(formatFrame), ['spin (spin.js:4)', 'spin.js:9']);
});

test('a pointer on the 3D view\'s brushing plane sends its z; off the plane, no message', () => {
  const plane = { screenToScene: (x, y) => (x < 0 ? null : { x: x / 10, y: -y / 10, z: -0 }) };
  const m = pointerMessage('down', { pointerType: 'mouse', buttons: 1, timeStamp: 0 }, 20, 30, plane, 0);
  assert.deepEqual([m.x, m.y, m.z, Object.is(m.z, -0)], [2, -3, 0, false]);
  assert.equal(pointerMessage('move', { pointerType: 'mouse' }, -1, 0, plane, 0), null);
  assert.equal('z' in pointerMessage('move', { pointerType: 'mouse' }, 10, 0, new ViewTransform(), 0), false, '2D: no z');
});
