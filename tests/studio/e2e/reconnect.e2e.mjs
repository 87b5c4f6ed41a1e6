// End to end: the page outlives its server. When `deco studio` stops, the page says it is
// offline and retries; when a server is back on the same port, the page reconnects (a new
// session) and opens the scriptal that was open again. The new server has the old one's token
// (DECO_STUDIO_TOKEN), as the page's URL carries it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { requireChromium, parseArgs, startStudio, openPage, openScriptal, settle } from './harness.mjs';

test('the page reconnects to a restarted server and re-opens its scriptal', async () => {
  requireChromium();
  const { deco, artifacts } = parseArgs();
  let studio = await startStudio(deco);
  const session = await openPage(studio.url, artifacts);
  try {
    const { page } = session;
    await openScriptal(page, /^paper\/tree\.js$/);
    await settle(page, 300);
    await studio.stop();
    await page.waitForFunction(() => !window.decoStudio.state.connected);
    assert.equal(await page.textContent('#connection'), 'offline');
    assert.equal(await page.isDisabled('button[data-action="step"]'), true, 'no run control while offline');
    await session.screenshot('reconnect-0-offline');

    const version = await page.evaluate(() => window.decoStudio.store.version);
    const { port, searchParams } = new URL(studio.url);
    studio = await startStudio(deco, [], Number(port), searchParams.get('token'));
    await page.waitForFunction(() => window.decoStudio.state.connected, null, { timeout: 20_000 });
    // The new session opened the tree again and sent its scene.
    await page.waitForFunction((v) => window.decoStudio.state.opened?.path === 'paper/tree.js' && window.decoStudio.store.version > v, version);
    assert.equal(await page.isDisabled('button[data-action="step"]'), false);
    const problems = session.problems.filter((p) => !/WebSocket|ERR_CONNECTION_REFUSED/.test(p));
    assert.deepEqual(problems, [], 'nothing but the refused connections while offline');
  } catch (error) {
    await session.screenshot('reconnect-failure').catch(() => {});
    throw error;
  } finally {
    await session.close();
    await studio.stop();
  }
});
