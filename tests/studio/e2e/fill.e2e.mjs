// End to end (issue 5, Figure 7 left): with scriptals/studio/click-to-fill.js open, a dropped
// shapes.svg becomes the shapes to click into (the page asks, since the scriptal exposes
// geometry); a click inside the disc fills that disc and nothing else; undo empties it again.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { withStudio, openScriptal, toPage, settle, scenePoints } from './harness.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
const SHAPES = fs.readFileSync(path.join(repo, 'scriptals/studio/shapes.svg'), 'utf8');
const DISC = { x: 130, y: 150, r: 95 };   // the circle of shapes.svg

test('a click inside a dropped shape fills it; undo', () => withStudio('fill', async ({ page, screenshot }) => {
  await openScriptal(page, /^studio\/click-to-fill\.js$/);
  await settle(page);
  const empty = (await scenePoints(page)).length;

  await page.evaluate((text) => {
    const data = new DataTransfer();
    data.items.add(new File([text], 'shapes.svg', { type: 'image/svg+xml' }));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, SHAPES);
  await page.waitForSelector('#svg-dialog[open]');
  await page.selectOption('#svg-use', 'shapes');
  await page.click('#svg-dialog button[value=ok]');
  await page.waitForFunction(() => window.decoStudio.shapes.paths.length === 3);
  assert.equal(await page.isChecked('#tool-click'), true, 'loading shapes selects the click tool');

  const [[x, y]] = await toPage(page, [[DISC.x, DISC.y]]);
  await page.mouse.click(x, y);
  await page.waitForFunction((n) => window.decoStudio.store.primitiveCount() > n + 10, empty, { timeout: 20_000 });
  await settle(page);
  await screenshot('fill-0-disc');
  const points = await scenePoints(page);
  const discs = points.length - empty;
  assert.ok(discs > 20, `the click drew ${discs} points`);
  const inside = points.filter(([px, py]) => Math.hypot(px - DISC.x, py - DISC.y) <= DISC.r + 2).length;
  assert.ok(inside / points.length > 0.95, `${inside} of ${points.length} points lie inside the disc`);

  const filled = await page.evaluate(() => window.decoStudio.store.primitiveCount());
  await page.keyboard.press('Control+z');
  await page.waitForFunction((n) => window.decoStudio.store.primitiveCount() <= n, filled - 10);
  await settle(page);
  assert.ok((await scenePoints(page)).length <= empty + 2, 'undo takes the fill away');
}));
