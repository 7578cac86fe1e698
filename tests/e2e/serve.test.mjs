// serve.test.mjs: the dev server serves the page's own files (index.html, www/, pkg/) and nothing else of the repository.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { startServer } from '../../scripts/serve.mjs';

test('the server serves the page and refuses the rest of the repository', async () => {
  const server = await startServer();
  try {
    const get = async (path) => (await fetch(server.url.replace(/\/$/, '') + path)).status;
    for (const ok of ['/', '/index.html', '/www/main.js', '/www/style.css', '/pkg/predator_cga.js']) {
      assert.equal(await get(ok), 200, ok);
    }
    const wasm = await fetch(server.url + 'pkg/predator_cga_bg.wasm');
    assert.equal(wasm.status, 200);
    assert.equal(wasm.headers.get('content-type'), 'application/wasm');
    for (const refused of ['/Cargo.toml', '/src/lib.rs', '/target/', '/target/release/cga', '/.git/config',
      '/package.json', '/scripts/serve.mjs', '/www/../Cargo.toml', '/www/%2e%2e/Cargo.toml', '/pkg/%2e%2e/%2e%2e/etc/passwd']) {
      assert.equal(await get(refused), 404, refused);
    }
  } finally {
    await server.close();
  }
});
