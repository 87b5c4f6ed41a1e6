// The view's scene ↔ screen mapping (apps/studio/web/view-transform.js): y up and y down, zoom
// about a fixed point, fitting a box, and the canvas matrix at a device pixel ratio of 2.
import test from 'node:test';
import assert from 'node:assert/strict';
import { ViewTransform } from '../../../apps/studio/web/view-transform.js';

const close = (a, b) => assert.ok(Math.abs(a - b) < 1e-9, `${a} ≠ ${b}`);

for (const yDown of [false, true]) {
  test(`screenToScene inverts sceneToScreen (yDown ${yDown})`, () => {
    const t = new ViewTransform();
    t.yDown = yDown; t.scale = 3.5; t.tx = 10; t.ty = -4;
    const s = t.sceneToScreen(2, -7);
    const p = t.screenToScene(s.x, s.y);
    close(p.x, 2); close(p.y, -7);
  });

  test(`zoomAbout keeps the scene point under the pointer (yDown ${yDown})`, () => {
    const t = new ViewTransform();
    t.yDown = yDown; t.scale = 2; t.tx = 30; t.ty = 40;
    const before = t.screenToScene(123, 77);
    t.zoomAbout(123, 77, 1.7);
    close(t.scale, 3.4);
    const after = t.screenToScene(123, 77);
    close(after.x, before.x); close(after.y, before.y);
  });
}

test('fit centres the box and leaves the margin on the limiting side', () => {
  const t = new ViewTransform();
  t.fit({ minX: -5, minY: 0, maxX: 5, maxY: 10 }, 420, 220, 10);   // y up: top of the box at the top
  close(t.scale, 20);
  const top = t.sceneToScreen(0, 10), bottom = t.sceneToScreen(0, 0);
  close(top.y, 10); close(bottom.y, 210); close(top.x, 210);
  t.yDown = true;
  t.fit({ minX: 0, minY: 0, maxX: 550, maxY: 400 }, 570, 420, 10);
  close(t.scale, 1);
  close(t.sceneToScreen(0, 0).x, 10); close(t.sceneToScreen(0, 0).y, 10);
});

test('panBy moves the screen image; the canvas matrix includes the device pixel ratio', () => {
  const t = new ViewTransform();
  t.scale = 4; t.panBy(5, 6);
  assert.deepEqual(t.sceneToScreen(1, 1), { x: 9, y: 2 });
  assert.deepEqual(t.canvasMatrix(2), [8, 0, 0, -8, 10, 12]);
  t.zoomAbout(0, 0, 1e-12);
  assert.equal(t.scale, 1e-6);
});
