// The page's scene store (apps/studio/web/scene-store.js): full and incremental updates, removal,
// draw order (sent, kept, and completed), bounds and handle hit-testing.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decodeFrame, encodeFrame, OP } from '../../../apps/studio/web/dsf1.js';
import { SceneStore, opsBounds } from '../../../apps/studio/web/scene-store.js';

const line = (x0, y0, x1, y1) => new Float32Array([OP.polyline, 2, x0, y0, x1, y1]);
const apply = (store, frame) => store.apply(decodeFrame(encodeFrame(frame)));

test('a full frame replaces everything; incremental frames change, add and remove modules', () => {
  const store = new SceneStore();
  apply(store, { frame: 1, full: true, changed: [{ id: 1, ops: line(0, 0, 1, 1) }, { id: 2, ops: line(1, 1, 2, 0) }] });
  assert.deepEqual([...store.drawOrder()].map((m) => m.id), [1, 2]);
  const v = store.version;
  const touched = apply(store, { frame: 2, removed: [1], changed: [{ id: 3, ops: line(5, 5, 6, 6) }] });
  assert.deepEqual(touched.sort(), [1, 3]);
  assert.ok(store.version > v);
  assert.deepEqual([...store.drawOrder()].map((m) => m.id), [2, 3]);
  apply(store, { frame: 3, changed: [{ id: 2, ops: line(9, 9, 10, 10) }] });
  assert.deepEqual(store.modules.get(2).bounds, { minX: 9, minY: 9, maxX: 10, maxY: 10 });
  assert.equal(store.frame, 3);
  assert.equal(store.primitiveCount(), 2);
  apply(store, { frame: 4, changed: [{ id: 2, ops: new Float32Array([...line(0, 0, 1, 1), ...line(1, 1, 2, 2), OP.point, 0, 0]) }] });
  assert.equal(store.primitiveCount(), 4);                    // 3 for module 2, 1 for module 3
  apply(store, { frame: 5, removed: [3, 42] });
  assert.equal(store.primitiveCount(), 3);
  apply(store, { frame: 6, full: true, changed: [{ id: 7, ops: line(0, 0, 0, 1) }] });
  assert.deepEqual([...store.modules.keys()], [7]);
  assert.equal(store.primitiveCount(), 1);
});

test('appended lists the new ids of an update that only appends, else null', () => {
  const store = new SceneStore();
  apply(store, { full: true, changed: [{ id: 1, ops: line(0, 0, 1, 1) }] });
  assert.equal(store.appended, null);                         // a full frame
  apply(store, { changed: [{ id: 2, ops: line(0, 0, 1, 1) }, { id: 3, ops: line(0, 0, 1, 1) }] });
  assert.deepEqual(store.appended, [2, 3]);
  apply(store, { changed: [{ id: 4, ops: line(0, 0, 1, 1) }, { id: 2, ops: line(0, 0, 2, 2) }] });
  assert.equal(store.appended, null);                         // 2 changed
  apply(store, { removed: [4] });
  assert.equal(store.appended, null);
  apply(store, { order: [3, 2, 1], changed: [{ id: 9, ops: line(0, 0, 1, 1) }] });
  assert.equal(store.appended, null);                         // a new order
  apply(store, {});
  assert.deepEqual(store.appended, []);
  apply(store, { yDown: true, changed: [{ id: 10, ops: line(0, 0, 1, 1) }] });
  assert.equal(store.appended, null);                         // the y direction changed
  apply(store, { yDown: true, sceneBBox: { minX: 0, minY: 0, maxX: 1, maxY: 1 } });
  assert.equal(store.appended, null);                         // the window changed
  apply(store, { yDown: true, sceneBBox: { minX: 0, minY: 0, maxX: 1, maxY: 1 }, changed: [{ id: 11, ops: line(0, 0, 1, 1) }] });
  assert.deepEqual(store.appended, [11]);
});

test('a sent order is the draw order; modules it does not name follow by id', () => {
  const store = new SceneStore();
  apply(store, { full: true, order: [3, 1], changed: [1, 2, 3, 4].map((id) => ({ id, ops: line(id, 0, id, 1) })) });
  assert.deepEqual([...store.drawOrder()].map((m) => m.id), [3, 1, 2, 4]);
  apply(store, { order: [4, 3, 2, 1] });
  assert.deepEqual([...store.drawOrder()].map((m) => m.id), [4, 3, 2, 1]);
  apply(store, { changed: [{ id: 2, ops: line(0, 0, 1, 1) }] });   // order unchanged
  assert.deepEqual([...store.drawOrder()].map((m) => m.id), [4, 3, 2, 1]);
});

test('scene window and y direction follow the latest frame', () => {
  const store = new SceneStore();
  apply(store, { sceneBBox: { minX: 0, minY: 0, maxX: 550, maxY: 400 }, yDown: true });
  assert.deepEqual(store.sceneBBox, { minX: 0, minY: 0, maxX: 550, maxY: 400 });
  assert.equal(store.yDown, true);
  apply(store, {});
  assert.equal(store.sceneBBox, null);
});

test('bounds of every op kind, and of the whole content', () => {
  assert.deepEqual(opsBounds(new Float32Array([OP.circle, 1, 2, 3])), { minX: -2, minY: -1, maxX: 4, maxY: 5 });
  assert.deepEqual(opsBounds(new Float32Array([OP.bezier, 0, 0, 4, -1, 5, 5, 1, 2])), { minX: 0, minY: -1, maxX: 5, maxY: 5 });
  assert.deepEqual(opsBounds(new Float32Array([OP.point, 3, 4, OP.polygon, 3, 0, 0, 1, 0, 0, 1])), { minX: 0, minY: 0, maxX: 3, maxY: 4 });
  assert.deepEqual(opsBounds(new Float32Array([OP.path, 0, 11, 0, 1, 1, 2, 0, -3, 4, 5, 2, 2, 3])), { minX: 0, minY: -3, maxX: 4, maxY: 5 });
  assert.equal(opsBounds(new Float32Array([OP.style, 0, 0, 0, 1, 0, 0, 0, 0, 1])), null);
  const store = new SceneStore();
  assert.equal(store.contentBounds(), null);
  apply(store, { changed: [{ id: 1, ops: line(-1, 0, 1, 1) }, { id: 2, ops: new Float32Array([]) }, { id: 3, ops: line(0, 5, 2, 6) }] });
  assert.deepEqual(store.contentBounds(), { minX: -1, minY: 0, maxX: 2, maxY: 6 });
});

test('handleAt applies the server\'s pick rule: shapes under a pick op, inside or within the radius, the last drawn wins', () => {
  const store = new SceneStore();
  apply(store, { changed: [
    { id: 1, handle: true, ops: new Float32Array([OP.pick, 1, OP.circle, 0, 0, 1]) },
    // Both bits: the (inactive) line under pick 0, then a pickable knob on it, in one module.
    { id: 2, handle: true, inactiveHandle: true,
      ops: new Float32Array([OP.polyline, 2, -5, 0, 5, 0, OP.pick, 1, OP.circle, 3, 0, 0.5]) },
    { id: 3, inactiveHandle: true, ops: new Float32Array([OP.circle, 0, 0, 5]) },   // inactive only
    { id: 4, ops: new Float32Array([OP.circle, 0, 0, 9]) },
    // A cubic from (10, 0) to (20, 0), and a closed square path.
    { id: 5, handle: true, ops: new Float32Array([OP.pick, 1, OP.bezier, 10, 0, 13, 3, 17, 3, 20, 0,
      OP.path, 1, 13, 0, 30, 30, 1, 34, 30, 1, 34, 34, 1, 30, 34, 3]) },
  ] });
  const at = (x, y, r = 0.1) => { const h = store.handleAt(x, y, r); return h && [h.module.id, h.part]; };
  assert.deepEqual(at(0, 0), [1, 0]);          // inside disc 1
  assert.equal(at(-4, 0), null);               // on the inactive line only: never picked
  assert.deepEqual(at(3, 0.2), [2, 1]);        // the knob (part 1: the line is part 0)
  assert.deepEqual(at(0.5, 0), [1, 0]);        // inside disc 1 only
  assert.deepEqual(at(1.05, 0), [1, 0]);       // just outside its outline, within the radius
  assert.equal(at(1.3, 0), null);
  assert.equal(at(4, 4), null);                // only the inactive-only module and a plain one there
  assert.deepEqual(at(15, 2.25), [5, 0]);      // on the cubic (its top: 3/4 of the control height)
  assert.equal(at(15, 1), null);               // under it: an open shape has no inside
  assert.deepEqual(at(32, 32), [5, 1]);        // inside the closed path
  assert.equal(at(36, 32), null);
  // The radius is the server's: 1 % of the scene box's longer side, else 0.05.
  assert.equal(store.pickRadius(), 0.05);
  store.sceneBBox = { minX: -10, minY: -10, maxX: 10, maxY: 30 };
  assert.equal(store.pickRadius(), 0.4);
  assert.deepEqual(store.modules.get(2).parts, [{ minX: -5, minY: 0, maxX: 5, maxY: 0 }, { minX: 2.5, minY: -0.5, maxX: 3.5, maxY: 0.5 }]);
  assert.equal(store.modules.get(4).parts, null);
});

test('handleAt: overlapping handles, the one drawn last (on top) wins', () => {
  const store = new SceneStore();
  apply(store, { changed: [
    { id: 1, handle: true, ops: new Float32Array([OP.pick, 1, OP.circle, 0, 0, 1]) },
    { id: 2, handle: true, ops: new Float32Array([OP.pick, 1, OP.circle, 0.5, 0, 3]) },
  ] });
  assert.equal(store.handleAt(0, 0, 0.1).module.id, 2);  // the bigger disc drawn after the smaller
});
