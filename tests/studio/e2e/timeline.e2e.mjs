// End to end (issue 13): scriptals/api/timeline.js makes timeline frames (RenderAPI.command(
// kCommandNextFrame, kEmptyFrame)); the page's timeline bar shows them: the slider picks a frame
// (a `timeline` message; the server sends that frame's scene), Play frames shows them in turn up
// to the last, and a step of the model brings the live scene back.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, settle } from './harness.mjs';

const studio = (page) => page.evaluate(() => ({ ...window.decoStudio.state, primitives: window.decoStudio.store.primitiveCount() }));

test('the frame slider and play-back show the timeline frames', () => withStudio('timeline', async ({ page, screenshot }) => {
  await openScriptal(page, /^api\/timeline\.js$/);
  // The fire burns for 14 steps and its flames rise for 16 more: a frame a step.
  await page.waitForFunction(() => window.decoStudio.state.timeline >= 25, null, { timeout: 60_000 });
  await settle(page, 1500);
  const { timeline: frames } = await studio(page);
  assert.ok(await page.isVisible('#timeline'), 'the timeline bar is shown');
  assert.equal(await page.$eval('#timeline output', (o) => o.textContent), `frame ${frames} / ${frames}`);

  const pick = (index) => page.$eval('#timeline input[type=range]', (s, i) => { s.value = String(i); s.dispatchEvent(new Event('input')); }, index);
  await pick(0);
  await page.waitForFunction(() => window.decoStudio.state.timelineFrame === 0);
  await page.waitForFunction(() => window.decoStudio.store.primitiveCount() === 6);  // the first step's six flames
  assert.equal(await page.$eval('#timeline output', (o) => o.textContent), `frame 1 / ${frames}`);
  await screenshot('timeline-0-first-frame');
  await pick(10);
  await page.waitForFunction(() => window.decoStudio.state.timelineFrame === 10);
  const middle = await studio(page);
  assert.ok(middle.primitives > 6, `frame 11 shows the fire grown: ${middle.primitives} primitives`);
  await screenshot('timeline-1-frame-11');

  // Play-back: from the start, frame after frame, to the last.
  await pick(0);
  await page.waitForFunction(() => window.decoStudio.state.timelineFrame === 0);
  const seen = new Set();
  await page.click('#timeline button');
  await page.waitForFunction(() => window.decoStudio.timeline.timer !== null);
  for (let t = 0; t < 200 && (await page.evaluate(() => window.decoStudio.timeline.timer !== null)); ++t) {
    seen.add(await page.evaluate(() => window.decoStudio.state.timelineFrame));
    await page.waitForTimeout(20);
  }
  await page.waitForFunction((last) => window.decoStudio.state.timelineFrame === last, frames - 1);
  assert.ok(seen.size >= frames / 3, `play-back went through the frames: ${[...seen].join(' ')}`);
  assert.equal(await page.$eval('#timeline button', (b) => b.textContent), 'Play frames');

  // A step draws the model again: the live scene, the slider at the last frame.
  await pick(3);
  await page.waitForFunction(() => window.decoStudio.state.timelineFrame === 3);
  await page.evaluate(() => window.decoStudio.actions.step());
  await page.waitForFunction(() => window.decoStudio.state.timelineFrame === null);
  assert.equal(await page.$eval('#timeline input[type=range]', (s) => s.value), String((await studio(page)).timeline - 1));
}));
