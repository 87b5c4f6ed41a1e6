// End to end (issue 13, ModelAPI): the studio's pattern-fill mode runs scriptals/patterns/tree.js —
// the native Tree model — and shows a tree standing at the bottom centre of the fill and growing
// up, with tree.js's panel; choosing another Base Tree Type fills again with another tree.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio } from './harness.mjs';

// The share of painted canvas pixels (neither the page's background nor white) in a part of the
// fill's rectangle given in fractions of it, and a hash of them.
function painted(page, [fx0, fy0, fx1, fy1]) {
  return page.evaluate(([fx0, fy0, fx1, fy1]) => {
    const { view, fill } = window.decoStudio;
    const r = fill.result, t = view.transform, dpr = view.dpr;
    const a = t.sceneToScreen(r.width * fx0, r.height * fy0), b = t.sceneToScreen(r.width * fx1, r.height * fy1);
    const x0 = Math.ceil(Math.min(a.x, b.x) * dpr), y0 = Math.ceil(Math.min(a.y, b.y) * dpr);
    const x1 = Math.floor(Math.max(a.x, b.x) * dpr), y1 = Math.floor(Math.max(a.y, b.y) * dpr);
    const data = view.canvas.getContext('2d').getImageData(x0, y0, Math.max(1, x1 - x0), Math.max(1, y1 - y0)).data;
    let n = 0, hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r8, g8, b8] = [data[i], data[i + 1], data[i + 2]];
      const background = Math.abs(r8 - 233) + Math.abs(g8 - 236) + Math.abs(b8 - 239) < 6;
      if (!background && !(r8 > 250 && g8 > 250 && b8 > 250)) n++;
      hash = (hash * 31 + r8 * 7 + g8 * 3 + b8) >>> 0;
    }
    return { share: n / (data.length / 4), hash };
  }, [fx0, fy0, fx1, fy1]);
}

async function waitForTree(page, type) {
  await page.waitForFunction((wanted) => {
    const f = window.decoStudio.fill;
    const item = f.result?.panels.flatMap((p) => p.items).find((i) => i.name === 'mTreeType');
    return item?.value === wanted && f.result === f.pending && f.store.images.bitmap(f.key) && !window.decoStudio.view.dirty;
  }, type, { timeout: 60_000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

test('pattern fill mode: tree.js grows a tree up from the bottom centre; another type, another tree', () => withStudio('tree', async ({ page, screenshot }) => {
  await page.waitForSelector('#library-list button[data-path]');
  await page.click('button[data-action="patternFill"]');
  await page.waitForSelector('#fill-form:not([hidden]) [name=fill-scriptal] option', { state: 'attached' });
  await page.fill('[name=fill-width]', '400');
  await page.fill('[name=fill-height]', '300');
  await page.selectOption('[name=fill-pattern]', '0/patterns/leaf.png');
  await page.selectOption('[name=fill-scriptal]', '0/patterns/tree.js');
  await waitForTree(page, 1);
  await screenshot('tree-0-oak');
  const foot = await painted(page, [0.45, 0.93, 0.55, 0.99]), crown = await painted(page, [0.3, 0.3, 0.7, 0.6]);
  const corners = await painted(page, [0, 0.9, 0.15, 1]);
  assert.ok(foot.share > 0.2, `the trunk stands at the bottom centre (${(100 * foot.share).toFixed(1)}% painted)`);
  assert.ok(crown.share > 0.3, `the crown is above it (${(100 * crown.share).toFixed(1)}% painted)`);
  assert.ok(corners.share < 0.01, 'nothing in the bottom corner');

  await page.waitForSelector('#menu-panels [name=mTreeType]');
  await page.selectOption('#menu-panels [name=mTreeType]', { label: 'Palm Tree 1' });
  await waitForTree(page, 20);
  await screenshot('tree-1-palm');
  const palm = await painted(page, [0.3, 0.3, 0.7, 0.6]);
  assert.notEqual(palm.hash, crown.hash, 'another tree');
}));
