// End to end (issue 6, "The studio has the same fill as a mode"): the Pattern fill toggle shows
// the fill form; choosing Brick Fill and brick.png at 320 × 200 puts the fill on the canvas (its
// pixels: brick colours over the fill's rectangle) with Brick Fill's decoMenu panel; moving the
// row-offset slider fills again and the canvas changes; leaving the mode brings the model back.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio } from './harness.mjs';

// The canvas pixels over the fill's rectangle (inset by 4 px): {painted, hash}. painted: the
// share of pixels that are neither the page's background (#e9ecef) nor white.
function fillPixels(page) {
  return page.evaluate(() => {
    const { view, fill } = window.decoStudio;
    const r = fill.result;
    const t = view.transform, dpr = view.dpr;
    const a = t.sceneToScreen(0, 0), b = t.sceneToScreen(r.width, r.height);
    const x0 = Math.ceil(Math.min(a.x, b.x) * dpr) + 4, y0 = Math.ceil(Math.min(a.y, b.y) * dpr) + 4;
    const x1 = Math.floor(Math.max(a.x, b.x) * dpr) - 4, y1 = Math.floor(Math.max(a.y, b.y) * dpr) - 4;
    const data = view.canvas.getContext('2d').getImageData(x0, y0, x1 - x0, y1 - y0).data;
    let painted = 0, blue = 0, hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r8, g8, b8] = [data[i], data[i + 1], data[i + 2]];
      const background = Math.abs(r8 - 233) + Math.abs(g8 - 236) + Math.abs(b8 - 239) < 6;
      const white = r8 > 250 && g8 > 250 && b8 > 250;
      if (!background && !white) painted++;
      if (b8 > r8 + 40) blue++;
      hash = (hash * 31 + r8 * 7 + g8 * 3 + b8) >>> 0;
    }
    return { painted: painted / (data.length / 4), blue: blue / (data.length / 4), hash };
  });
}

// Waits until the fill shown is a 320 × 200 one whose panels give `offset` the value wanted, newer
// than the fill of key `since`, and it is painted.
async function waitForFill(page, offset, since = 0) {
  await page.waitForFunction(([wanted, since]) => {
    const f = window.decoStudio.fill;
    const item = f.result?.panels.flatMap((p) => p.items).find((i) => i.name === 'offset');
    return item?.value === wanted && f.result.width === 320 && f.result.height === 200 && f.result === f.pending &&
      f.key > since && f.store.images.bitmap(f.key) && !window.decoStudio.view.dirty;
  }, [offset, since], { timeout: 30_000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

test('pattern fill mode: Brick Fill with brick.png on the canvas; a slider fills again', () => withStudio('patternfill', async ({ page, screenshot }) => {
  await page.waitForSelector('#library-list button[data-path]');
  await page.click('button[data-action="patternFill"]');
  assert.equal(await page.getAttribute('button[data-action="patternFill"]', 'aria-pressed'), 'true');
  await page.waitForSelector('#fill-form:not([hidden]) [name=fill-scriptal] option', { state: 'attached' });
  const scriptals = await page.$$eval('[name=fill-scriptal] option', (os) => os.map((o) => o.textContent));
  assert.ok(scriptals.includes('Brick Fill'), `the pattern scriptals: ${scriptals}`);
  await page.fill('[name=fill-width]', '320');
  await page.fill('[name=fill-height]', '200');
  await page.selectOption('[name=fill-pattern]', '0/patterns/brick.png');
  await page.selectOption('[name=fill-scriptal]', '0/patterns/brick-fill.js');
  await waitForFill(page, 50);
  const first = await page.evaluate(() => ({ width: window.decoStudio.fill.result.width, height: window.decoStudio.fill.result.height, key: window.decoStudio.fill.key }));
  assert.deepEqual([first.width, first.height], [320, 200]);
  const before = await fillPixels(page);
  await screenshot('patternfill-0-bricks');
  assert.ok(before.painted > 0.5, `the bricks cover the fill's rectangle (${(100 * before.painted).toFixed(1)}% painted)`);

  await page.waitForSelector('#menu-panels [name=offset]');
  await page.$eval('[name=offset]', (input) => {
    input.value = '0';
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await waitForFill(page, 0);
  const after = await fillPixels(page);
  await screenshot('patternfill-1-offset-0');
  assert.notEqual(after.hash, before.hash, 'the fill changed with the row offset');
  assert.ok(after.painted > 0.5);
  assert.equal(Number(await page.inputValue('[name=offset]')), 0, 'the panel shows the value the fill used');

  // A bad size is refused by the server; the last good fill stays.
  await page.fill('[name=fill-width]', '0');
  await page.dispatchEvent('[name=fill-width]', 'change');
  await page.waitForFunction(() => [...document.querySelectorAll('#log-list li')].some((li) => /"width"/.test(li.textContent)));
  await waitForFill(page, 0);
  assert.equal((await fillPixels(page)).hash, after.hash, 'the last good fill stays');

  // A PNG from the disk (the Open picker, as a drop) becomes the pattern: tiles instead of bricks.
  await page.fill('[name=fill-width]', '320');
  await page.dispatchEvent('[name=fill-width]', 'change');
  await waitForFill(page, 0);
  const bricks = await page.evaluate(() => window.decoStudio.fill.result.png);
  assert.ok(after.blue < 0.05, 'bricks are red');
  await page.setInputFiles('input[type=file]', 'scriptals/patterns/tile.png');
  await page.waitForFunction(() => document.querySelector('[name=fill-pattern]').value === 'dropped');
  await page.waitForFunction((old) => window.decoStudio.fill.result.png !== old, bricks, { timeout: 30_000 });
  await waitForFill(page, 0);
  await screenshot('patternfill-2-dropped-tile');
  const dropped = await fillPixels(page);
  assert.ok(dropped.blue > 0.5, `the dropped tile.png (blue) is filled: ${(100 * dropped.blue).toFixed(1)}% blue`);

  await page.click('button[data-action="patternFill"]');
  assert.equal(await page.evaluate(() => window.decoStudio.view.store === window.decoStudio.store), true, 'the model\'s scene is back');
  assert.equal(await page.isHidden('#fill-form'), true);
}));
