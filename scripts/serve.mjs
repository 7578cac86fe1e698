// serve.mjs: static server for what the page loads (index.html, www/, pkg/) on http://127.0.0.1:$PORT (default 8080);
// every other path of the repository (target/, src/, .git/, node_modules/, …) is a 404.
// Also exports startServer() for the e2e tests. .wasm is served as application/wasm.
// Every request is decoded from its raw path (no URL normalisation first), resolved to a real path (after
// symlinks) and served only if that lies under index.html, www/ or pkg/ of the repository; a request whose Host
// header is not an address the server listens on is refused (DNS rebinding).
// Every response carries the page's Content-Security-Policy (the one index.html also sets
// as a meta tag, plus frame-ancestors, which only a header can set), so the worker script
// gets it too, and the page's own files are the only script, style and WebAssembly it runs.
import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

/** The Content-Security-Policy every response carries. */
export const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  // Any page may frame this one (the `&embed` view, docs/hosting.md): it reads nothing from its parent and holds
  // nothing a click-jacker could use (no account, no server-side state).
  "frame-ancestors *",
].join('; ');

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json; charset=utf-8', '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.txt': 'text/plain; charset=utf-8', '.ts': 'text/plain; charset=utf-8',
};

/**
 * The request path of a raw request target (`req.url` as sent), decoded, or null when it is not a plain path:
 * not starting with `/`, badly %-encoded, or holding a backslash, a NUL, an empty segment (`//`), or a segment that
 * is `.`, `..` or starts with a dot, before or after decoding.
 */
export function requestPath(raw) {
  const target = String(raw).split(/[?#]/, 1)[0];
  if (!target.startsWith('/')) return null;
  let decoded;
  try {
    decoded = decodeURIComponent(target);
  } catch {
    return null;
  }
  for (const p of [target, decoded]) {
    if (/[\\\0]/.test(p)) return null;
    const segments = p.slice(1).split('/');
    if (segments.slice(0, -1).some((s) => s === '') || segments.some((s) => s.startsWith('.'))) return null;
  }
  return decoded === '/' ? '/index.html' : decoded;
}

/** Whether `real` (a real path) is the page's index.html or lies under its www/ or pkg/ (also real paths). */
function inRoots(real, roots) {
  return real === roots.index || roots.dirs.some((d) => real.startsWith(d + path.sep));
}

/** The real paths of the three roots under `root` (those that exist). */
async function realRoots(root) {
  const real = async (p) => realpath(p).catch(() => null);
  const dirs = (await Promise.all(['www', 'pkg'].map((d) => real(path.join(root, d))))).filter(Boolean);
  return { index: await real(path.join(root, 'index.html')), dirs };
}

/** The host names a server listening on `host` answers to: that address, and localhost's names for a loopback one. */
export function hostNames(host) {
  const all = host === '0.0.0.0' || host === '::'
    ? Object.values(os.networkInterfaces()).flat().map((i) => i.address) : [host];
  const names = new Set(['localhost']);
  for (const a of all) names.add(a.includes(':') ? `[${a}]` : a);
  return names;
}

/**
 * Start serving the page's files; port 0 picks a free port. `root` (for tests) is the directory holding index.html,
 * www/ and pkg/. Resolves to {url, port, close()}.
 */
export function startServer(port = 0, host = '127.0.0.1', { root = ROOT } = {}) {
  const names = hostNames(host);
  let actual = port;
  const refuse = (res, code, text) => { res.statusCode = code; res.end(text); };
  const server = http.createServer(async (req, res) => {
    res.setHeader('Content-Security-Policy', CSP);
    res.setHeader('X-Content-Type-Options', 'nosniff');
    res.setHeader('Cache-Control', 'no-store'); // pkg/ is rebuilt in place
    const hostHeader = String(req.headers.host ?? '').toLowerCase();
    if (![...names].some((n) => hostHeader === `${n}:${actual}` || (actual === 80 && hostHeader === n))) {
      return refuse(res, 421, 'unknown host');
    }
    if (req.method !== 'GET' && req.method !== 'HEAD') return refuse(res, 405, 'method not allowed');
    const wanted = requestPath(req.url ?? '');
    if (wanted === null) return refuse(res, 404, 'not found');
    try {
      const roots = await realRoots(root);
      const real = await realpath(path.join(root, wanted));
      const info = await stat(real);
      if (!info.isFile() || !inRoots(real, roots)) return refuse(res, 404, 'not found');
      res.setHeader('Content-Type', TYPES[path.extname(real).toLowerCase()] ?? 'application/octet-stream');
      res.setHeader('Content-Length', info.size);
      if (req.method === 'HEAD') return res.end();
      createReadStream(real).on('error', () => res.destroy()).pipe(res);
    } catch {
      refuse(res, 404, 'not found');
    }
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      actual = server.address().port;
      const shown = host.includes(':') ? `[${host}]` : host;
      resolve({
        url: `http://${shown}:${actual}/`,
        port: actual,
        close: () => new Promise((done) => { server.close(done); server.closeAllConnections(); }),
      });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { url } = await startServer(Number(process.env.PORT ?? 8080));
  console.log(`serving ${ROOT} at ${url}  (Ctrl-C to stop)`);
}
