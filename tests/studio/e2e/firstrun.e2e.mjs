// End to end (issue 15, first run): a model that needs no input grows when it is opened
// (paper/tree.js); a brush tool shows a hint to drag; click-to-fill opens with the default
// shapes to click into, and a click fills one; flower-fill opens with the default boundary drawn
// as an outline (the page's, not in the scene) and grows into it; the library is grouped as
// Tools / Fills / Patterns / Paper / API with whole titles, each folder once.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, settle, toPage } from './harness.mjs';

test('first run: models grow, tools say what to do, fills open with a shape', () => withStudio('firstrun', async ({ page, screenshot }) => {
  const groups = await page.$$eval('#library-list h4', (hs) => hs.map((h) => h.textContent));
  assert.deepEqual(groups, ['Tools', 'Fills', 'Patterns', 'Paper', 'API']);
  const titles = Object.fromEntries(await page.$$eval('#library-list button[data-path]', (bs) => bs.map((b) => [b.dataset.path, b.querySelector('.title').textContent])));
  assert.equal(titles['api/menus.js'], "A model's parameters in a menu, Flash style");
  assert.equal(titles['paper/tree.js'].endsWith(' '), false);
  await screenshot('firstrun-0-library');

  await openScriptal(page, /^paper\/tree\.js$/);
  await page.waitForFunction(() => window.decoStudio.state.step > 3 && window.decoStudio.state.modules > 3, null, { timeout: 15_000 });
  assert.equal(await page.isHidden('#first-run-hint'), true, 'a model that grows by itself needs no hint');
  await settle(page);
  await screenshot('firstrun-1-tree');

  await openScriptal(page, /^tools\/flower-brush\.js$/);
  assert.match(await page.textContent('#first-run-hint'), /Drag on the canvas to paint with flower-brush\.js/);
  assert.equal(await page.isVisible('#first-run-hint'), true);
  await screenshot('firstrun-2-brush-hint');

  await openScriptal(page, /^studio\/click-to-fill\.js$/);
  await page.waitForFunction(() => window.decoStudio.shapes.paths.length === 3);
  assert.equal(await page.isVisible('#tool-mode'), true);
  assert.match(await page.textContent('#first-run-hint'), /Click into one of the dashed shapes/);
  await screenshot('firstrun-3-click-shapes');
  const [[x, y]] = await toPage(page, [[130, 150]]);   // inside the disc of scriptals/studio/shapes.svg
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.decoStudio.state.modules > 10, null, { timeout: 15_000 });
  assert.equal(await page.isHidden('#first-run-hint'), true, 'the hint goes with the first click');
  await settle(page);
  await screenshot('firstrun-4-clicked');

  await openScriptal(page, /^fill\/flower-fill\.js$/);
  await page.waitForFunction(() => window.decoStudio.boundary.paths.length === 1);
  await page.waitForFunction(() => window.decoStudio.state.modules > 20, null, { timeout: 20_000 });
  await settle(page, 1500, 60_000);
  await screenshot('firstrun-5-flower-fill');
  assert.equal(await page.evaluate(() => window.decoStudio.state.running), true, 'it grows into the default boundary');
}));
