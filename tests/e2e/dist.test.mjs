// dist.test.mjs: the static build (scripts/build-dist.mjs, what `npm run build` writes to dist/) served by a plain
// static server under a sub-path, as GitHub Pages serves a project: it loads with no console error, asks for
// nothing outside its sub-path, and reproduces the golden run link's fingerprint. After one visit it works offline
// (the service worker): a reload shows the page, a small run finishes with its CLI fingerprint, a predator link
// opens. A new build reaches a returning visitor at the next load, with a one-line notice, and never changes an
// open page in the middle of its run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { buildDist } from '../../scripts/build-dist.mjs';
import { launchBrowser } from './browser.mjs';
import { policyDigits, readStatus, screenshot, settledStatus, waitReady } from './helpers.mjs';
import { startStaticHost } from './static-host.mjs';

/** The golden run link (tests/cli_link.rs: `cga experiment --link` prints this fingerprint for it). */
const GOLDEN = '#seed=42&population=24&generations=6&starts_per_generation=4&fixed_positions=8&fixed_interval=3&trials=2';
const GOLDEN_FINGERPRINT = 'eb2b0abb4499c314';
/** The paper's generation 130 predator (www/gallery.json). */
const CHROMOSOME = '1573146157314615731461573146157314615731461573146157314615731461';

let dir;
let host;
let browser;
before(async () => {
  dir = await mkdtemp(path.join(os.tmpdir(), 'predator-dist-'));
  await buildDist(dir);
  host = await startStaticHost(dir);
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
  await host?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

/** A page in `context` that records console errors, page errors and every URL it asks for. */
async function watched(context) {
  const page = await context.newPage();
  const errors = [];
  const urls = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => urls.push(r.url()));
  return { page, errors, urls };
}

/** Runs the link open in `page` to its end at full speed; resolves to the settled status. */
async function runToEnd(page) {
  await page.selectOption('#speed', 'max');
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 90_000 });
  return settledStatus(page);
}

/**
 * Waits until an activated service worker controls `page` (one other than `after`, the worker before an update): its
 * install has cached the whole build (cache.addAll), so from here the page opens offline. The predicate is synchronous
 * because waitForFunction takes the promise an async one returns as a true value and returns at once
 * (docs/reliability.md).
 */
async function offlineReady(page, { after = null } = {}) {
  await page.waitForFunction((old) => {
    const worker = navigator.serviceWorker?.controller;
    return Boolean(worker && worker !== old && worker.state === 'activated');
  }, after, { timeout: 30_000 });
}

test('dist/ has relative URLs only, a manifest with an icon and a versioned service worker', async () => {
  const html = await readFile(path.join(dir, 'index.html'), 'utf8');
  const version = /<meta name="build" content="([0-9a-f]{12})">/.exec(html)?.[1];
  assert.ok(version, 'index.html names its build');
  for (const [, url] of html.matchAll(/(?:href|src)="([^"]*)"/g)) {
    assert.ok(!/^(\/|https?:)/.test(url) || url.startsWith('https://'), `relative URL: ${url}`);
  }
  const manifest = JSON.parse(await readFile(path.join(dir, 'manifest.webmanifest'), 'utf8'));
  assert.equal(manifest.display, 'standalone');
  assert.equal(manifest.start_url, './');
  assert.ok(manifest.icons.some((i) => i.sizes === '512x512' && i.type === 'image/png'), 'a 512×512 PNG icon');
  for (const icon of manifest.icons) await readFile(path.join(dir, icon.src)); // each is there
  const sw = await readFile(path.join(dir, 'sw.js'), 'utf8');
  assert.ok(sw.includes(`"version":"${version}"`), 'the service worker carries the build version');
});

test('served under a sub-path by a plain static server, the build loads cleanly and reproduces the golden fingerprint', { timeout: 180_000 }, async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const { page, errors, urls } = await watched(context);
    await page.goto(host.base + GOLDEN);
    await waitReady(page);
    const done = await runToEnd(page);
    assert.equal(done.fingerprint, GOLDEN_FINGERPRINT, 'the golden run link gives the golden fingerprint');
    await screenshot(page, 'dist-subpath');
    assert.deepEqual(errors, [], 'no console error');
    const outside = urls.filter((u) => u.startsWith('http') && !u.startsWith(host.base));
    assert.deepEqual(outside, [], `every file comes from under ${host.base}`);
    assert.ok(urls.some((u) => /\/[0-9a-f]{12}\/pkg\/predator_cga_bg\.wasm$/.test(u)), 'the wasm comes from the build folder');
  } finally {
    await context.close();
  }
});

test('after one visit the build works offline: reload, a whole run, a predator link', { timeout: 240_000 }, async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const first = await watched(context);
    await first.page.goto(host.base);
    await waitReady(first.page);
    await offlineReady(first.page);

    await context.setOffline(true);
    host.down = true; // and the server gone too, so nothing can come from the network
    await first.page.reload();
    await waitReady(first.page);
    assert.match((await readStatus(first.page)).text, /Generation 0 of 300/, 'the reloaded page shows the paper\'s run');

    const run = await watched(context);
    await run.page.goto(host.base + GOLDEN);
    await waitReady(run.page);
    const done = await runToEnd(run.page);
    assert.equal(done.fingerprint, GOLDEN_FINGERPRINT, 'offline, the run finishes with the CLI\'s fingerprint');
    assert.equal(await run.page.evaluate(() => window.predatorApp.evolver.inWorker()), true, 'its Web Worker came from the cache');

    const predator = await watched(context);
    await predator.page.goto(`${host.base}#c=${CHROMOSOME}&start=3`);
    await waitReady(predator.page);
    assert.equal(await policyDigits(predator.page), CHROMOSOME, 'the predator link opens its predator');
    await predator.page.locator('#gallery-buttons button').first().waitFor({ timeout: 10_000 });
    await screenshot(predator.page, 'dist-offline-predator');
    assert.deepEqual([...first.errors, ...run.errors, ...predator.errors], [], 'no console error offline');
  } finally {
    host.down = false;
    await context.close();
  }
});

test('a new build reaches a returning visitor at the next load with a one-line notice, never during a run', { timeout: 180_000 }, async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const buildOf = (page) => page.evaluate(() => document.querySelector('meta[name="build"]').content);
  try {
    const { page, errors } = await watched(context);
    // A run long enough to be going on through the update (one generation a second).
    await page.goto(`${host.base}#seed=7&population=24&starts_per_generation=4&fixed_positions=8&trials=1`);
    await waitReady(page);
    await offlineReady(page);
    const old = await buildOf(page);
    assert.equal(await page.locator('#update-notice').count(), 0, 'no notice on a first visit');
    await page.selectOption('#speed', '1');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => !/not yet evaluated/.test(document.getElementById('status-generation').textContent));

    // A new build is published while the run goes on; the browser finds it (as it does at its next check).
    const { version } = await buildDist(dir, { stamp: 'a new build' });
    assert.notEqual(version, old);
    const oldWorker = await page.evaluateHandle(() => navigator.serviceWorker.controller);
    await page.evaluate(async () => { await (await navigator.serviceWorker.ready).update(); });
    await offlineReady(page, { after: oldWorker }); // the new build's worker has taken over the open page
    const runningGeneration = (await readStatus(page)).generation;
    await page.waitForFunction((g) => {
      const m = /(\d+)/.exec(document.getElementById('status-generation').textContent);
      return Number(m?.[1]) > g;
    }, runningGeneration, { timeout: 30_000 });
    assert.equal(await buildOf(page), old, 'the open page keeps its build');
    assert.equal(await page.locator('#update-notice').count(), 0, 'and says nothing in the middle of its run');
    assert.match((await readStatus(page)).state, /Running/, 'its run goes on');

    await page.reload();
    await waitReady(page);
    assert.equal(await buildOf(page), version, 'the next load is the new build');
    const notice = page.locator('#update-notice');
    await notice.waitFor({ state: 'visible' });
    assert.match(await notice.textContent(), /updated since your last visit/);
    const box = await notice.boundingBox();
    assert.ok(box.height < 50, `the notice is one line (${box.height} px)`);
    await screenshot(page, 'dist-update-notice');
    assert.deepEqual(errors, [], 'no console error');
  } finally {
    await context.close();
  }
});
