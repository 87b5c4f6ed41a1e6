// Image ops (op 8) on the page: their length in DSF1, the scene store's bounds from the picture's
// size (image-store.js), the picture arriving after the update, and the painter drawing the
// bitmap with the op's map composed with the context's transform.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decodeFrame, encodeFrame, countPrimitives, opLength, OP } from '../../../apps/studio/web/dsf1.js';
import { SceneStore, opsBounds } from '../../../apps/studio/web/scene-store.js';
import { ImageStore } from '../../../apps/studio/web/image-store.js';
import { paintModules } from '../../../apps/studio/web/scene-painter.js';

const style = [OP.style, 0, 0, 0, 1, 0, 0, 0, 0, 1];
// A 4×2 picture turned a quarter (u → +y, v → −x), placed at (10, 20).
const imageOp = (key) => [OP.image, key, 0, 1, -1, 0, 10, 20];

test('an image op is 8 floats and one primitive; a cut one is refused', () => {
  const ops = new Float32Array([...style, ...imageOp(3), OP.point, 1, 1]);
  assert.equal(opLength(ops, style.length), 8);
  assert.equal(countPrimitives(ops), 2);
  assert.throws(() => countPrimitives(new Float32Array(imageOp(3).slice(0, 6))), /needs 8 floats, 6 left/);
  const frame = decodeFrame(encodeFrame({ frame: 1, full: true, changed: [{ id: 1, ops }] }));
  assert.deepEqual([...frame.changed[0].ops], [...ops]);
});

test('bounds are the mapped corners of the picture once its size is known', () => {
  const images = new ImageStore(() => new Promise(() => {}));
  const ops = new Float32Array(imageOp(3));
  assert.deepEqual(opsBounds(ops), { minX: 10, minY: 20, maxX: 10, maxY: 20 });  // size unknown: the origin
  images.add({ key: 3, width: 4, height: 2, png: '' });
  const store = new SceneStore(images);
  store.apply(decodeFrame(encodeFrame({ frame: 1, full: true, changed: [{ id: 5, ops }] })));
  assert.deepEqual(store.modules.get(5).bounds, { minX: 8, minY: 20, maxX: 10, maxY: 24 });
  assert.equal(store.primitiveCount(), 1);
});

test('a malformed image message is refused naming the field', () => {
  const images = new ImageStore(() => Promise.resolve({}));
  assert.throws(() => images.add({ key: -1, width: 1, height: 1, png: '' }), /field "key"/);
  assert.throws(() => images.add({ key: 1, width: 1.5, height: 1, png: '' }), /field "width"/);
  assert.throws(() => images.add({ key: 1, width: 1, height: 1 }), /field "png"/);
});

// A 2D context that records what is drawn and keeps its transform as a matrix.
function recordingContext() {
  const calls = [];
  let m = [1, 0, 0, 1, 0, 0];
  const stack = [];
  return {
    calls,
    get matrix() { return m; },
    setTransform(...a) { m = a; },
    transform(a, b, c, d, e, f) {
      m = [m[0] * a + m[2] * b, m[1] * a + m[3] * b, m[0] * c + m[2] * d, m[1] * c + m[3] * d,
           m[0] * e + m[2] * f + m[4], m[1] * e + m[3] * f + m[5]];
    },
    save() { stack.push(m); },
    restore() { m = stack.pop(); },
    drawImage(bitmap, x, y) { calls.push({ bitmap, x, y, matrix: m }); },
  };
}

test('the painter draws the bitmap when it arrives, through the op map composed with the view', async () => {
  const bitmap = { name: 'the picture' };
  let resolve;
  const images = new ImageStore(() => new Promise((r) => { resolve = r; }));
  let ready = [];
  images.onReady = (key) => ready.push(key);
  images.add({ key: 7, width: 4, height: 2, png: 'AAAA' });
  const store = new SceneStore(images);
  store.apply(decodeFrame(encodeFrame({ frame: 1, full: true, changed: [{ id: 1, ops: new Float32Array([...style, ...imageOp(7)]) }] })));

  const before = recordingContext();
  paintModules(before, store.drawOrder(), 1, store.images);
  assert.deepEqual(before.calls, []);  // not decoded yet: nothing, and no error

  await Promise.resolve();
  resolve(bitmap);
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(ready, [7]);

  const ctx = recordingContext();
  ctx.setTransform(2, 0, 0, -2, 100, 300);  // the view: 2 px per unit, y up
  paintModules(ctx, store.drawOrder(), 0.5, store.images);
  assert.equal(ctx.calls.length, 1);
  assert.equal(ctx.calls[0].bitmap, bitmap);
  // view ∘ op: pixel (u, v) → view(−v + 10, u + 20)
  assert.deepEqual(ctx.calls[0].matrix.map((v) => v + 0), [0, -2, -2, 0, 120, 260]);
  assert.deepEqual(ctx.matrix, [2, 0, 0, -2, 100, 300]);  // restored
});

test('a picture that fails to decode is reported, not thrown', async () => {
  const images = new ImageStore(() => Promise.reject(new Error('bad PNG')));
  const errors = [];
  images.onError = (e) => errors.push(e.message);
  images.add({ key: 2, width: 1, height: 1, png: 'x' });
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(errors, ['image 2: cannot decode its PNG: bad PNG']);
  assert.equal(images.bitmap(2), null);
});

test('keepOnly forgets every other picture; clear forgets all', async () => {
  const images = new ImageStore((png) => Promise.resolve({ png }));
  for (const key of [1, 2, 3]) images.add({ key, width: key, height: 1, png: `p${key}` });
  await new Promise((r) => setTimeout(r, 0));
  images.keepOnly(2);
  assert.deepEqual([...images.sizes.keys()], [2]);
  assert.deepEqual(images.bitmap(2), { png: 'p2' });
  assert.equal(images.bitmap(1), null);
  images.clear();
  assert.equal(images.size(2), null);
});
