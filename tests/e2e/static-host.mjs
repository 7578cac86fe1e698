// static-host.mjs: a plain static web server for the e2e tests, as a web host serves dist/ (not scripts/serve.mjs):
// files under one sub-path (`/predator-cga/`), a content type by extension, no Content-Security-Policy or other
// header of the page's own. `down = true` makes every request fail as a dropped network would; `html(path, text)`
// serves one page of its own (the course page that embeds the app).
import http from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.json': 'application/json', '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.png': 'image/png',
  '.webmanifest': 'application/manifest+json',
};

/** Serves `dir` under `prefix` on `host` (port 0: a free one); resolves to {url, base, down, html(), close()}. */
export function startStaticHost(dir, { prefix = '/predator-cga/', host = '127.0.0.1' } = {}) {
  const pages = new Map();
  const state = { down: false };
  const server = http.createServer(async (req, res) => {
    if (state.down) { req.socket.destroy(); return; }
    const url = new URL(req.url, 'http://x');
    if (pages.has(url.pathname)) {
      res.setHeader('Content-Type', TYPES['.html']);
      res.end(pages.get(url.pathname));
      return;
    }
    let rel = decodeURIComponent(url.pathname);
    if (!dir || !rel.startsWith(prefix) || rel.split('/').includes('..')) { res.statusCode = 404; res.end('not found'); return; }
    rel = rel.slice(prefix.length);
    if (rel === '' || rel.endsWith('/')) rel += 'index.html';
    try {
      const body = await readFile(path.join(dir, rel));
      res.setHeader('Content-Type', TYPES[path.extname(rel)] ?? 'application/octet-stream');
      res.end(body);
    } catch {
      res.statusCode = 404;
      res.end('not found');
    }
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, host, () => {
      const url = `http://${host}:${server.address().port}`;
      resolve({
        url, base: url + prefix,
        get down() { return state.down; },
        set down(v) { state.down = Boolean(v); },
        html: (p, text) => { pages.set(p, text); },
        close: () => new Promise((done) => { server.close(done); server.closeAllConnections(); }),
      });
    });
  });
}
