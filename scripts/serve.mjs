// serve.mjs: static server for what the page loads (index.html, www/, pkg/) on http://127.0.0.1:$PORT (default 8080);
// every other path of the repository (target/, src/, .git/, …) is a 404.
// Also exports startServer() for the e2e tests. .wasm is served as application/wasm.
// Every response carries the page's Content-Security-Policy (the one index.html also sets
// as a meta tag, plus frame-ancestors, which only a header can set), so the worker script
// gets it too, and the page's own files are the only script, style and WebAssembly it runs.
import http from 'node:http';
import { fileURLToPath } from 'node:url';
import sirv from 'sirv';

const root = fileURLToPath(new URL('..', import.meta.url));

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

/** Whether a request path is one of the page's own files: `/`, `/index.html`, or under `/www/` or `/pkg/`. */
export function servesPage(url) {
  let path;
  try {
    path = decodeURIComponent(new URL(url, 'http://x').pathname);
  } catch {
    return false;
  }
  if (path.split('/').some((part) => part === '..' || part.startsWith('.'))) return false;
  return path === '/' || path === '/index.html' || path.startsWith('/www/') || path.startsWith('/pkg/');
}

/** Start serving the page's files; port 0 picks a free port. Resolves to {url, port, close()}. */
export function startServer(port = 0, host = '127.0.0.1') {
  const assets = sirv(root, { dev: true }); // dev: no caching, re-reads files (pkg/ is rebuilt in place)
  const notFound = (res) => { res.statusCode = 404; res.end('not found'); };
  const server = http.createServer((req, res) => {
    res.setHeader('Content-Security-Policy', CSP);
    res.setHeader('X-Content-Type-Options', 'nosniff');
    if (!servesPage(req.url ?? '')) return notFound(res);
    assets(req, res, () => notFound(res));
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const { port: actual } = server.address();
      resolve({
        url: `http://${host}:${actual}/`,
        port: actual,
        close: () => new Promise((done) => { server.close(done); server.closeAllConnections(); }),
      });
    });
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { url } = await startServer(Number(process.env.PORT ?? 8080));
  console.log(`serving ${root} at ${url}  (Ctrl-C to stop)`);
}
