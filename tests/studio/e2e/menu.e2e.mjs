// End to end (issue 5): the flower brush's menu panel is built from its Engine.makeMenu; moving a
// slider is a menu change the model responds to (the same stroke then grows differently), and
// undo takes back the stroke, then the slider change (the slider shows its old value again).
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, toPage, drag, settle, scenePoints, strokePath } from './harness.mjs';

const FLOWER_BRUSH = /flower[-_ ]?brush/i;
const signature = (points) => points.map(([x, y]) => `${x.toFixed(3)},${y.toFixed(3)}`).join(' ');

test('a slider change makes the model respond; undo restores it', () => withStudio('menu', async ({ page, screenshot }) => {
  await openScriptal(page, FLOWER_BRUSH);
  await settle(page);
  const sliders = await page.$$eval('#menu-panels .kind-slider input[type=range]', (inputs) =>
    inputs.map((i) => ({ id: i.id, name: i.name, min: Number(i.min), max: Number(i.max), value: Number(i.value), label: i.labels[0]?.textContent })));
  assert.ok(sliders.length > 0, 'the flower brush has sliders in its menu');
  for (const s of sliders) assert.ok(s.label, `slider ${s.name} has a label`);
  const base = await page.evaluate(() => window.decoStudio.store.primitiveCount());

  const path = await strokePath(page);
  await drag(page, await toPage(page, path));
  await settle(page);
  const first = signature(await scenePoints(page));
  await page.keyboard.press('Control+z');
  await page.waitForFunction((n) => window.decoStudio.store.primitiveCount() === n, base);
  await settle(page);

  // Every slider to 80 % of its range (away from its default): then the same stroke again.
  for (const s of sliders) {
    const target = s.min + 0.8 * (s.max - s.min);
    const value = Math.abs(target - s.value) > 1e-9 ? target : s.min + 0.3 * (s.max - s.min);
    await page.$eval(`#${s.id}`, (input, v) => {
      input.value = String(v);
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }, value);
    s.set = value;
  }
  await settle(page);
  await screenshot('menu-0-sliders-moved');
  await drag(page, await toPage(page, path));
  await settle(page);
  await screenshot('menu-1-stroke-after-sliders');
  const second = signature(await scenePoints(page));
  assert.notEqual(second, first, 'the same stroke grows differently after the sliders moved');

  // Undo: the stroke, then the slider changes one by one (each menu change is an undo point).
  await page.keyboard.press('Control+z');
  await settle(page);
  for (let i = 0; i < sliders.length; i++) { await page.keyboard.press('Control+z'); await settle(page, 300); }
  const restored = await page.$$eval('#menu-panels .kind-slider input[type=range]', (inputs) => inputs.map((i) => Number(i.value)));
  sliders.forEach((s, i) => assert.ok(Math.abs(restored[i] - s.value) <= (s.max - s.min) * 1e-6, `slider ${s.name}: ${restored[i]} after undo, ${s.value} before`));
}));
