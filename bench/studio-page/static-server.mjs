// A static HTTP server of apps/studio/web for the page benchmark: `/` is index.html, `/static/…`
// the page's files, `/bench/…` this folder's files. Only what the benchmark needs (the real server
// is `deco studio`); 127.0.0.1, a free port.
import http from 'node:http';
import fs from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const web = path.resolve(here, '../../apps/studio/web');
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.json': 'application/json' };

export function startStaticServer() {
  const server = http.createServer(async (req, res) => {
    const url = new URL(req.url, 'http://localhost');
    const [root, rel] = url.pathname === '/' ? [web, 'index.html']
      : url.pathname.startsWith('/static/') ? [web, url.pathname.slice(8)]
      : url.pathname.startsWith('/bench/') ? [here, url.pathname.slice(7)] : [null, null];
    const file = root && path.resolve(root, decodeURIComponent(rel));
    if (!file || !file.startsWith(root + path.sep)) { res.writeHead(404).end('not found'); return; }
    try {
      const body = await fs.readFile(file);
      res.writeHead(200, { 'Content-Type': `${TYPES[path.extname(file)] ?? 'application/octet-stream'}; charset=utf-8` }).end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}
