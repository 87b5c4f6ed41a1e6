// The browser tests' harness: starts `deco studio --port 0` (the binary given as argv[2]; library
// folders after it), drives Debian's chromium headless through playwright-core, and saves
// screenshots under build/test-artifacts/studio/ (argv[3]). A test file runs as
// `node FILE.e2e.mjs DECO ARTIFACTS`; it exits 77 (ctest: skipped) only when chromium is absent.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import readline from 'node:readline';

export const CHROMIUM = process.env.DECO_CHROMIUM ?? '/usr/bin/chromium';

export function requireChromium() {
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`SKIPPED: no chromium at ${CHROMIUM} (Debian package "chromium"; or set DECO_CHROMIUM)`);
    process.exit(77);
  }
}

export function parseArgs() {
  const [deco, artifacts] = process.argv.slice(2);
  if (!deco || !artifacts) throw new Error(`usage: node ${path.basename(process.argv[1])} DECO_BINARY ARTIFACT_DIR`);
  if (!fs.existsSync(deco)) throw new Error(`${deco}: no such deco binary`);
  return { deco, artifacts: path.join(artifacts, 'studio') };
}

// Starts the studio server (on `port`, 0: any free one; with `token`, else a random one);
// resolves with {url, stderr(), stop()} once it printed its URL (its first line: with ?token=…).
// stop() ends it with SIGTERM and fails unless it exits 0 (a server that crashed, or whose
// sanitizer found an error, fails the test).
export function startStudio(deco, folders = [], port = 0, token = '') {
  const env = { ...process.env };
  if (token) env.DECO_STUDIO_TOKEN = token; else delete env.DECO_STUDIO_TOKEN;
  const child = spawn(deco, ['studio', '--port', String(port), ...folders], { stdio: ['ignore', 'pipe', 'pipe'], env });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => { child.kill(); reject(new Error(`deco studio printed no URL within 20 s; stderr:\n${stderr}`)); }, 20_000);
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`deco studio exited (${code}) before printing its URL; stderr:\n${stderr}`)); });
    readline.createInterface({ input: child.stdout }).once('line', (line) => {
      clearTimeout(timer);
      const url = /https?:\/\/\S+/.exec(line)?.[0];
      if (!url || !new URL(url).searchParams.get('token')) { child.kill(); reject(new Error(`deco studio's first line is not a URL with a token: ${line}`)); return; }
      child.removeAllListeners('exit');
      const stop = () => new Promise((done, fail) => {
        const ended = (code, signal) => (code === 0 ? done() : fail(new Error(`deco studio ended with ${signal ?? `exit code ${code}`}; stderr:\n${stderr}`)));
        if (child.exitCode !== null || child.signalCode !== null) ended(child.exitCode, child.signalCode);
        else { child.once('close', ended); child.kill('SIGTERM'); }
      });
      resolve({ url, stderr: () => stderr, stop });
    });
  });
}

// Opens the page; page errors and console errors are collected (tests assert there are none).
export async function openPage(url, artifacts) {
  const { chromium } = await import('playwright-core').catch((e) => {
    throw new Error(`playwright-core is not installed (${e.message}): run \`npm ci\` in the repository root (scripts/setup does)`);
  });
  fs.mkdirSync(artifacts, { recursive: true });
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true });
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  await page.goto(url);
  await page.waitForFunction(() => window.decoStudio?.state.connected === true, null, { timeout: 10_000 });
  return {
    browser, page, problems,
    screenshot: (name) => page.screenshot({ path: path.join(artifacts, `${name}.png`) }),
    close: () => browser.close(),
  };
}

// Clicks the library entry whose path or title matches `pattern`; waits for its scene.
export async function openScriptal(page, pattern) {
  await page.waitForSelector('#library-list button[data-path]');
  const entries = await page.$$eval('#library-list button[data-path]', (bs) => bs.map((b) => ({ path: b.dataset.path, title: b.querySelector('.title').textContent })));
  const entry = entries.find((e) => pattern.test(e.path) || pattern.test(e.title));
  if (!entry) throw new Error(`no library entry matches ${pattern}; the library: ${entries.map((e) => e.path).join(', ')}`);
  const before = await page.evaluate(() => window.decoStudio.store.frame);
  await page.click(`#library-list button[data-path="${entry.path}"]`);
  await page.waitForFunction(([p, f]) => window.decoStudio.state.opened?.path === p && window.decoStudio.store.frame !== f, [entry.path, before]);
  return entry;
}

// Scene point → page (CSS px) coordinates through the view's transform.
export function toPage(page, points) {
  return page.evaluate((pts) => {
    const { view } = window.decoStudio;
    const rect = view.canvas.getBoundingClientRect();
    return pts.map(([x, y]) => { const s = view.transform.sceneToScreen(x, y); return [rect.left + s.x, rect.top + s.y]; });
  }, points);
}

// Drags the mouse through page points, a few ms apart, as a user's stroke.
export async function drag(page, pagePoints) {
  const [first, ...rest] = pagePoints;
  await page.mouse.move(first[0], first[1]);
  await page.mouse.down();
  for (const [x, y] of rest) { await page.mouse.move(x, y, { steps: 2 }); await page.waitForTimeout(8); }
  await page.mouse.up();
}

// Waits until the session has rendered what the last input asked for: no scene update for
// `quietMs` (the server sends nothing for a frame that changes nothing).
export async function settle(page, quietMs = 700, timeout = 30_000) {
  const start = Date.now();
  let last = -2, since = Date.now();
  for (;;) {
    const frame = await page.evaluate(() => window.decoStudio.store.frame);
    if (frame !== last) { last = frame; since = Date.now(); }
    if (Date.now() - since >= quietMs) return frame;
    if (Date.now() - start > timeout) throw new Error(`the scene did not settle within ${timeout} ms (frame ${frame})`);
    await page.waitForTimeout(100);
  }
}

// A stroke along a scene-space path: a gentle S-curve across the middle of the scene window.
export async function strokePath(page, samples = 24) {
  const box = await page.evaluate(() => window.decoStudio.store.sceneBBox ?? window.decoStudio.store.contentBounds());
  if (!box) throw new Error('the scene has no window and no content to place a stroke in');
  const w = box.maxX - box.minX, h = box.maxY - box.minY;
  const path = [];
  for (let i = 0; i < samples; i++) {
    const t = i / (samples - 1);
    path.push([box.minX + w * (0.2 + 0.6 * t), box.minY + h * (0.5 + 0.15 * Math.sin(2 * Math.PI * t))]);
  }
  return path;
}

// Every drawn point of the scene (polyline/polygon vertices, circle centres, bezier ends, points).
export function scenePoints(page) {
  return page.evaluate(() => {
    const out = [];
    for (const m of window.decoStudio.store.modules.values()) {
      const o = m.ops;
      for (let at = 0; at < o.length;) {
        const op = o[at];
        if (op === 1) { at += 10; continue; }
        if (op === 2 || op === 3) { for (let i = 0; i < o[at + 1]; i++) out.push([o[at + 2 + 2 * i], o[at + 3 + 2 * i]]); at += 2 + 2 * o[at + 1]; continue; }
        if (op === 4) { out.push([o[at + 1], o[at + 2]]); at += 4; continue; }
        if (op === 5) { out.push([o[at + 1], o[at + 2]], [o[at + 7], o[at + 8]]); at += 9; continue; }
        if (op === 6) { out.push([o[at + 1], o[at + 2]]); at += 3; continue; }
        if (op === 7) { for (let s = at + 3, e = at + 3 + o[at + 2]; s < e;) { const c = o[s]; if (c === 0 || c === 1) { out.push([o[s + 1], o[s + 2]]); s += 3; } else if (c === 2) { out.push([o[s + 5], o[s + 6]]); s += 7; } else s += 1; } at += 3 + o[at + 2]; continue; }
        throw new Error(`unknown opcode ${op}`);
      }
    }
    return out;
  });
}

// Distance from p to the polyline `path` (scene units).
export function distanceToPath(p, path) {
  let best = Infinity;
  for (let i = 1; i < path.length; i++) {
    const [ax, ay] = path[i - 1], [bx, by] = path[i];
    const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - ax) * dx + (p[1] - ay) * dy) / len2)) : 0;
    best = Math.min(best, Math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy));
  }
  return best;
}

// Runs `body(ctx)` with a studio server and a page, always stopping both; screenshots on failure.
export async function withStudio(name, body, folders = []) {
  requireChromium();
  const { deco, artifacts } = parseArgs();
  const studio = await startStudio(deco, folders);
  let session = null;
  try {
    session = await openPage(studio.url, artifacts);
    await body({ ...session, studio, artifacts });
    if (session.problems.length) throw new Error(`the page reported:\n${session.problems.join('\n')}`);
  } catch (error) {
    if (session) await session.screenshot(`${name}-failure`).catch(() => {});
    console.error(`deco studio stderr:\n${studio.stderr()}`);
    throw error;
  } finally {
    if (session) await session.close();
    await studio.stop();
  }
}
