// The view's sharp repaint after a pan, with the page benchmark's 100k-primitive scene
// (bench/studio-page/scene.js) received as a server frame: 150 ms after a pan the cache is
// repainted in slices (apps/studio/web/cache-repaint.js), so a wheel input that arrives while it
// is under way is handled before it has finished, and gives it up; the sharp bitmap it leaves,
// also when an update appended modules during it, has the pixels of a repaint done at once.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { withStudio } from './harness.mjs';

const SCENE = fs.readFileSync(new URL('../../../bench/studio-page/scene.js', import.meta.url), 'utf8');

// Waits for the sharp repaint after a move to have painted part of the scene (not all of it).
const sharpeningUnderWay = (page) => page.waitForFunction(() => {
  const job = window.decoStudio.view.sharpening;
  return job && job.next > 0 && !job.done;
}, null, { timeout: 30_000 });

// Waits until the cache shows the current transform and no repaint is under way.
const sharp = (page) => page.waitForFunction(() => {
  const { view } = window.decoStudio, c = view.cacheView, t = view.transform;
  return !view.sharpening && c && c.scale === t.scale && c.tx === t.tx && c.ty === t.ty;
}, null, { timeout: 30_000 });

// The number of the cache's pixels that differ from a repaint of it done at once.
const differingPixels = (page) => page.evaluate(() => {
  const { view } = window.decoStudio;
  const read = () => view.cache.getContext('2d').getImageData(0, 0, view.cache.width, view.cache.height).data;
  const sliced = read();
  view.cacheView = null;
  view.draw();
  const whole = read();
  let differ = 0;
  for (let i = 0; i < whole.length; i += 4) {
    if (sliced[i] !== whole[i] || sliced[i + 1] !== whole[i + 1] || sliced[i + 2] !== whole[i + 2] || sliced[i + 3] !== whole[i + 3]) differ++;
  }
  return differ;
});

test('a pan during the sharp repaint is handled before it ends; its pixels are a whole repaint\'s', () => withStudio('pan', async ({ page, screenshot }) => {
  await page.addScriptTag({ type: 'module', content: `${SCENE}\nwindow.benchScene = benchScene;` });
  await page.waitForFunction(() => typeof window.benchScene === 'function');
  await page.evaluate(() => window.decoStudio.client.receive(window.benchScene(10000)));
  assert.equal(await page.evaluate(() => window.decoStudio.store.primitiveCount()), 100000);
  await sharp(page);
  // What the view was doing when each wheel event reached it.
  await page.evaluate(() => {
    const { view } = window.decoStudio;
    window.wheels = [];
    view.canvas.addEventListener('wheel', () => {
      const job = view.sharpening;
      window.wheels.push(job ? { next: job.next, of: job.modules.length } : null);
      window.interrupted ??= job;
    }, { capture: true });
  });
  const box = await page.$eval('#view', (c) => { const r = c.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; });
  await page.mouse.move(box.x, box.y);

  await page.mouse.wheel(40, 30);                 // a two-finger scroll: a pan
  await sharpeningUnderWay(page);
  await page.mouse.wheel(-20, 10);
  await page.waitForFunction(() => window.wheels.length === 2);
  const [first, during] = await page.evaluate(() => window.wheels);
  assert.equal(first, null, 'no repaint under way at the first pan');
  assert.ok(during && during.next > 0 && during.next < during.of, `the second pan is handled while the repaint is under way (${JSON.stringify(during)})`);
  await page.waitForFunction(() => window.interrupted.cancelled && window.decoStudio.view.sharpening !== window.interrupted);
  await sharp(page);
  await screenshot('pan-0-sharp');
  assert.equal(await differingPixels(page), 0, 'the sliced repaint\'s pixels equal a whole repaint\'s');

  // An update that appends modules while the repaint is under way: painted onto the moved cache
  // and by the repaint after the modules it started with.
  await page.mouse.wheel(30, -20);
  await sharpeningUnderWay(page);
  await page.evaluate(() => window.decoStudio.client.receive(window.benchScene(300, { seed: 7, firstId: 10001, full: false, frame: 2 })));
  assert.equal(await page.evaluate(() => window.decoStudio.view.sharpening?.modules.length), 10300, 'the repaint under way paints the appended modules too');
  await sharp(page);
  await screenshot('pan-1-appended');
  assert.equal(await differingPixels(page), 0, 'with appended modules, the sliced repaint\'s pixels equal a whole repaint\'s');
}));
