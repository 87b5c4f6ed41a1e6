// End to end (issue 5): a dropped scriptal with an error shows file:line:col in the log panel
// (a button that shows the line), and each frame of its stack likewise (issue 11: the position
// comes as fields), and the last good scene stays on screen. The good scene is the
// paper's tree (scriptals/paper/tree.js) after a few steps.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, settle, scenePoints } from './harness.mjs';

const TREE = /^paper\/tree\.js$/;

async function dropFile(page, name, text) {
  await page.evaluate(([n, t]) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: 'text/javascript' }));
    for (const type of ['dragenter', 'dragover', 'drop']) document.body.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
  }, [name, text]);
}

const logLocations = (page) => page.$$eval('#log-list .log-error .log-location', (bs) => bs.map((b) => b.textContent));

test('a syntax error and a runtime error in dropped scriptals: file:line:col in the log, the scene stays', () => withStudio('error', async ({ page, screenshot }) => {
  await openScriptal(page, TREE);
  for (let i = 0; i < 6; i++) await page.click('button[data-action="step"]');
  await settle(page);
  const good = await scenePoints(page);
  const opened = await page.evaluate(() => window.decoStudio.state.opened.path);
  assert.ok(good.length > 6, `the tree drew ${good.length} points after 6 steps`);

  await dropFile(page, 'broken-syntax.js', '// a scriptal with a syntax error on line 3\nvar a = 1;\nvar b = (a + ;\n');
  await page.waitForFunction(() => [...document.querySelectorAll('#log-list .log-error .log-location')].some((b) => /broken-syntax\.js:3(:\d+)?$/.test(b.textContent)), null, { timeout: 15_000 });
  await screenshot('error-0-syntax');

  await dropFile(page, 'broken-runtime.js', '// a scriptal that fails when it runs\nvar n = 2;\n\nn = undefinedFunction(n);\n');
  await page.waitForFunction(() => [...document.querySelectorAll('#log-list .log-error .log-location')].some((b) => /broken-runtime\.js:4:\d+$/.test(b.textContent)), null, { timeout: 15_000 });
  const locations = await logLocations(page);
  assert.ok(locations.some((l) => /broken-runtime\.js:4:\d+$/.test(l)), `the log shows ${locations.join(', ')}`);

  await settle(page);
  assert.equal((await scenePoints(page)).length, good.length, 'the last good scene stays');
  assert.equal(await page.evaluate(() => window.decoStudio.state.opened.path), opened, 'the open scriptal is still the last good one');

  // The location button shows the failing line of the dropped source.
  await page.click('#log-list .log-error .log-location >> text=/broken-runtime\\.js:4/');
  await page.waitForSelector('#peek-dialog[open] .peek-hit');
  assert.match(await page.textContent('#peek-dialog .peek-hit'), /undefinedFunction\(n\)/);
  await screenshot('error-1-peek');
  await page.keyboard.press('Escape');

  // The server sends the stack as fields: each frame is a button too, and a scriptal's message
  // that only looks like a position stays text.
  await dropFile(page, 'broken-stack.js', 'function inner() {\n  return missing.x;\n}\nEngine.message("not-a-place.js:9:9: only text");\ninner();\n');
  await page.waitForFunction(() => [...document.querySelectorAll('#log-list .log-error .log-frame')].some((b) => /^inner \(.*broken-stack\.js:2:\d+\)$/.test(b.textContent)), null, { timeout: 15_000 });
  const frames = await page.$$eval('#log-list .log-error:last-child .log-frame', (bs) => bs.map((b) => b.textContent));
  assert.equal(frames.length, 2, `the frames: ${frames.join(', ')}`);
  assert.match(frames[1], /broken-stack\.js:5:\d+$/);
  const said = await page.$$eval('#log-list li', (lis) => lis.filter((li) => li.textContent.includes('not-a-place.js')).map((li) => li.querySelectorAll('button').length));
  assert.deepEqual(said, [0], 'a message that looks like a position has no location button');
  await page.click('#log-list .log-error:last-child .log-frame >> nth=1');
  await page.waitForSelector('#peek-dialog[open] .peek-hit');
  assert.match(await page.textContent('#peek-dialog .peek-hit'), /inner\(\);/);
  await screenshot('error-2-stack');
  await page.keyboard.press('Escape');
}));
