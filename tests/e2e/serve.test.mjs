// serve.test.mjs: the dev server serves the page's own files (index.html, www/, pkg/) and nothing else of the
// repository, whatever the raw request path (`//..`, %-encoded dots and slashes, backslashes) or symlink, and only
// to a Host it listens on.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, rm, symlink, writeFile } from 'node:fs/promises';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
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

/** Sends `target` as the raw request target (no URL normalisation) with this Host header; resolves to the status. */
function rawStatus(port, target, host = `127.0.0.1:${port}`) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, '127.0.0.1', () => {
      socket.write(`GET ${target} HTTP/1.1\r\nHost: ${host}\r\nConnection: close\r\n\r\n`);
    });
    let reply = '';
    socket.on('data', (d) => { reply += d; });
    socket.on('error', reject);
    socket.on('close', () => resolve(Number(/^HTTP\/1\.1 (\d{3})/.exec(reply)?.[1] ?? 0)));
  });
}

test('raw requests outside index.html, www/ and pkg/ get 404, and a symlink out of www/ is not followed', async () => {
  const root = await mkdtemp(path.join(os.tmpdir(), 'cga-serve-'));
  await mkdir(path.join(root, 'www'));
  await mkdir(path.join(root, 'pkg'));
  await mkdir(path.join(root, 'src'));
  await writeFile(path.join(root, 'index.html'), '<!doctype html>');
  await writeFile(path.join(root, 'www', 'main.js'), '// main');
  await writeFile(path.join(root, 'pkg', 'a.wasm'), 'wasm');
  await writeFile(path.join(root, 'Cargo.toml'), 'secret');
  await writeFile(path.join(root, 'src', 'lib.rs'), 'secret');
  await symlink(path.join(root, 'Cargo.toml'), path.join(root, 'www', 'out.js'));
  await symlink(path.join(root, 'src'), path.join(root, 'www', 'src'));
  await symlink(path.join(root, 'www', 'main.js'), path.join(root, 'www', 'in.js'));
  const server = await startServer(0, '127.0.0.1', { root });
  try {
    for (const ok of ['/', '/index.html', '/www/main.js', '/pkg/a.wasm', '/www/in.js', '/www/main.js?x=1']) {
      assert.equal(await rawStatus(server.port, ok), 200, ok);
    }
    for (const refused of ['/www//../Cargo.toml', '/www//../src/lib.rs', '/pkg//../Cargo.toml', '/www/../Cargo.toml',
      '/www/%2e%2e/Cargo.toml', '/www/%2E%2E/src/lib.rs', '/www%2f..%2fCargo.toml', '/www/..%2fCargo.toml',
      '/www/..%5cCargo.toml', '/www\\..\\Cargo.toml', '/www/%5c..%5cCargo.toml', '/Cargo.toml', '/src/lib.rs',
      '/www/out.js', '/www/src/lib.rs', '//Cargo.toml', '/www/', '/www', '/pkg/%00', '/www/%zz', 'Cargo.toml',
      'http://127.0.0.1/Cargo.toml', '/./Cargo.toml', '/www/./main.js/../../Cargo.toml']) {
      const status = await rawStatus(server.port, refused);
      assert.ok(status === 404 || status === 400, `${refused}: ${status}`); // 400: Node's parser refuses it first
    }
    for (const host of ['evil.example', `evil.example:${server.port}`, '127.0.0.1:1', '']) {
      assert.notEqual(await rawStatus(server.port, '/index.html', host), 200, `Host: ${host}`);
    }
    assert.equal(await rawStatus(server.port, '/index.html', `localhost:${server.port}`), 200);
  } finally {
    await server.close();
    await rm(root, { recursive: true, force: true });
  }
});
