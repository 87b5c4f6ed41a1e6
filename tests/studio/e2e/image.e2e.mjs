// End to end: a model that draws an Image (paper Appendix F) — the server sends the picture once
// (an `image` message) and an image op (8); the page decodes it and paints it where the op maps
// it: tile.png (blue, with a white L) drawn 4× scaled, centred at (50, 50) in a 100 × 100 scene.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { withStudio, openScriptal } from './harness.mjs';

const folder = fs.mkdtempSync(path.join(os.tmpdir(), 'deco-image-e2e-'));
fs.copyFileSync('scriptals/patterns/tile.png', path.join(folder, 'tile.png'));
fs.writeFileSync(path.join(folder, 'picture.js'), `// picture.js — one image in the model
var tile = new Image("tile.png")
function Picture() {}
Picture.prototype.render = function (api) {
  api.translate(50, 50)
  api.scale(2, 2)
  tile.render(api)
}
Engine.addModule(new Picture())
Engine.setSceneBBox(0, 100, 0, 100)
`);

// Share of blue pixels (the tile's ground) in the canvas square of scene [x0, x1] × [y0, y1].
function blueShare(page, x0, y0, x1, y1) {
  return page.evaluate(([x0, y0, x1, y1]) => {
    const { view } = window.decoStudio;
    const a = view.transform.sceneToScreen(x0, y0), b = view.transform.sceneToScreen(x1, y1), d = view.dpr;
    const left = Math.ceil(Math.min(a.x, b.x) * d), top = Math.ceil(Math.min(a.y, b.y) * d);
    const w = Math.floor(Math.abs(b.x - a.x) * d), h = Math.floor(Math.abs(b.y - a.y) * d);
    const data = view.canvas.getContext('2d').getImageData(left, top, w, h).data;
    let blue = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 2] > data[i] + 40) blue++;
    return blue / (data.length / 4);
  }, [x0, y0, x1, y1]);
}

test('an image the model draws is painted where its op puts it', () => withStudio('image', async ({ page, screenshot }) => {
  try {
    await openScriptal(page, /^picture\.js$/);
    await page.waitForFunction(() => {
      const { store, view } = window.decoStudio;
      const key = [...store.images.sizes.keys()][0];
      return key !== undefined && store.images.bitmap(key) && !view.dirty;
    });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await screenshot('image-0-tile');
    const size = await page.evaluate(() => [...window.decoStudio.store.images.sizes.values()][0]);
    assert.deepEqual(size, { width: 32, height: 32 });
    const bounds = await page.evaluate(() => [...window.decoStudio.store.modules.values()].map((m) => m.bounds).find(Boolean));
    for (const [k, v] of Object.entries({ minX: 18, minY: 18, maxX: 82, maxY: 82 })) assert.ok(Math.abs(bounds[k] - v) < 1e-3, `${k} ${bounds[k]}`);
    assert.ok(await blueShare(page, 20, 20, 80, 80) > 0.4, 'the tile is painted over its 64 × 64 square');
    assert.ok(await blueShare(page, 2, 2, 14, 14) < 0.01, 'nothing outside it');
  } finally {
    fs.rmSync(folder, { recursive: true, force: true });
  }
}, [folder]));
