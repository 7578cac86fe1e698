// serve.mjs: static server for the repo root (index.html, www/, pkg/) on http://127.0.0.1:$PORT (default 8080).
// Also exports startServer() for the e2e tests. .wasm is served as application/wasm.
import http from 'node:http';
import { fileURLToPath } from 'node:url';
import sirv from 'sirv';

const root = fileURLToPath(new URL('..', import.meta.url));

/** Start serving the repo root; port 0 picks a free port. Resolves to {url, port, close()}. */
export function startServer(port = 0, host = '127.0.0.1') {
  const assets = sirv(root, { dev: true }); // dev: no caching, re-reads files (pkg/ is rebuilt in place)
  const server = http.createServer((req, res) =>
    assets(req, res, () => { res.statusCode = 404; res.end('not found'); }));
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
