// End to end (issue 5): open the page, choose the flower brush from the library, drag along a
// path, and the stem, leaves and flowers appear along it (read from the page's scene store and
// seen in the pixels); undo takes the stroke away, redo brings it back.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, toPage, drag, settle, scenePoints, distanceToPath, strokePath } from './harness.mjs';

const FLOWER_BRUSH = /flower[-_ ]?brush/i;

test('the flower brush grows geometry along a dragged path; undo and redo', () => withStudio('brush', async ({ page, screenshot }) => {
  const entry = await openScriptal(page, FLOWER_BRUSH);
  await settle(page);
  const before = (await scenePoints(page)).length;
  await screenshot('brush-0-opened');

  const path = await strokePath(page);
  await drag(page, await toPage(page, path));
  await settle(page);
  await screenshot('brush-1-stroke');

  const box = await page.evaluate(() => window.decoStudio.store.sceneBBox);
  const size = Math.hypot(box.maxX - box.minX, box.maxY - box.minY);
  const points = await scenePoints(page);
  assert.ok(points.length > before + 20, `${entry.path}: the stroke drew ${points.length - before} new points`);
  // Along it: nearly every drawn point lies near the path, and the path is covered end to end.
  const near = points.filter((p) => distanceToPath(p, path) < 0.12 * size).length;
  assert.ok(near / points.length > 0.9, `only ${near} of ${points.length} points lie within 12 % of the scene's size of the stroke`);
  const covered = path.filter((q) => points.some((p) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 0.08 * size)).length;
  assert.ok(covered / path.length > 0.8, `geometry near only ${covered} of ${path.length} samples of the stroke`);

  // The pixels agree: along the stroke the canvas is not the blank scene window.
  const inked = await page.evaluate((pts) => {
    const { view } = window.decoStudio;
    const ctx = view.canvas.getContext('2d');
    return pts.filter(([x, y]) => {
      const s = view.transform.sceneToScreen(x, y);
      const d = ctx.getImageData(Math.round(s.x * view.dpr) - 6, Math.round(s.y * view.dpr) - 6, 13, 13).data;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) return true;
      return false;
    }).length;
  }, path);
  assert.ok(inked / path.length > 0.6, `ink near only ${inked} of ${path.length} stroke samples`);

  const stateAfter = await page.evaluate(() => window.decoStudio.state);
  assert.equal(stateAfter.canUndo, true, 'a stroke is an undo point');
  const drawn = await page.evaluate(() => window.decoStudio.store.primitiveCount());
  await page.keyboard.press('Control+z');
  await page.waitForFunction((n) => window.decoStudio.state.canRedo && window.decoStudio.store.primitiveCount() < n, drawn);
  await settle(page);
  assert.equal((await scenePoints(page)).length, before, 'undo takes the stroke back');
  await screenshot('brush-2-undone');

  await page.click('button[data-action="redo"]');
  await settle(page);
  assert.equal((await scenePoints(page)).length, points.length, 'redo brings the same stroke back');
}));
