// workers.test.mjs: the page's pool of evaluation Web Workers. The number of workers changes the speed and
// never a bit of the run: with 1, 2 and 4 workers (the link's `workers=N`) the page's fingerprint is the one
// `cga experiment` prints for the same seed and settings. Pause stops applying results (those still being
// evaluated are dropped when they come back), and the run then goes on to the same fingerprint. A worker
// that stops leaves the others to carry on; one that answers with impossible results is refused by the
// run's checks: the evolution stops and says why.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, settledStatus, cliExperiment } from './helpers.mjs';

// 90 individuals: with 2 or 4 workers every phase is cut into several chunks, the last one shorter.
const CONFIG = { population: 90, starts_per_generation: 4, fixed_positions: 8, fixed_interval: 3 };
const TRIALS = 2;
const GENERATIONS = 6;
const SEED = 7;
const HASH = runHash({ seed: SEED, generations: GENERATIONS, trials: TRIALS, ...CONFIG });

let env;
let native;
before(async () => {
  native = cliExperiment({ trials: TRIALS, generations: GENERATIONS, seed: SEED, config: CONFIG });
  native.catch(() => {}); // reported by the tests
  env = await setup();
});
after(async () => { await env?.close(); });

const finished = (page) => page.waitForFunction(
  () => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 120_000 });

for (const workers of [1, 2, 4]) {
  test(`with ${workers} worker${workers === 1 ? '' : 's'} the page's fingerprint equals the CLI's`, { timeout: 300_000 }, async () => {
    const { context, page, errors } = await openApp(env, `${HASH}&workers=${workers}`);
    try {
      assert.equal(await page.evaluate(() => window.predatorApp.evolver.workers()), workers, `the link started ${workers} workers`);
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await finished(page);
      const done = await settledStatus(page);
      const stats = await page.evaluate(() => window.predatorApp.evolver.stats());
      assert.equal(stats.workers, workers, 'every worker is still there at the end');
      assert.ok(stats.phases >= TRIALS * (GENERATIONS + 1), `every phase went through the workers (${stats.phases})`);
      if (workers > 1) assert.ok(stats.chunks > stats.phases, `phases were cut into chunks (${stats.chunks} chunks, ${stats.phases} phases)`);
      assert.ok(stats.busyMs.every((ms) => ms > 0), `every worker evaluated something (${stats.busyMs.map((x) => x.toFixed(1))} ms)`);
      const { fingerprint } = await native;
      assert.match(fingerprint ?? '', /^[0-9a-f]{16}$/, 'cga experiment printed a fingerprint');
      assert.equal(done.fingerprint, fingerprint, 'the page\'s fingerprint equals the CLI\'s');
      assert.equal(await page.locator('#notice').isHidden(), true, 'no notice');
      assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
    } finally {
      await context.close();
    }
  });
}

test('Pause stops applying results: chunks still being evaluated are dropped, and the run goes on to the same bits', { timeout: 300_000 }, async () => {
  const { context, page, errors } = await openApp(env, `${HASH}&workers=2`);
  try {
    // Pause in the very task that sees a phase in flight, so that its chunks come back after the pause.
    const paused = await page.evaluate(() => new Promise((resolve) => {
      const app = window.predatorApp;
      document.getElementById('start').click();
      const look = () => {
        const s = app.evolver.stats();
        if (!s.inFlight) { setTimeout(look, 0); return; }
        document.getElementById('start').click(); // Pause
        resolve({
          running: app.running, fingerprint: app.run.fingerprint(), progress: app.run.progress(),
          generation: app.run.current_generation(), trial: app.run.trial_number(), dropped: s.dropped, chunks: s.chunks,
        });
      };
      look();
    }));
    assert.equal(paused.running, false, 'paused');
    // Wait until the workers have answered the chunks they held (they are dropped, not applied).
    await page.waitForFunction((d) => window.predatorApp.evolver.stats().dropped > d, paused.dropped, { timeout: 10_000 });
    await page.waitForTimeout(300);
    const after = await page.evaluate(() => {
      const app = window.predatorApp;
      const s = app.evolver.stats();
      return {
        running: app.running, fingerprint: app.run.fingerprint(), progress: app.run.progress(),
        generation: app.run.current_generation(), trial: app.run.trial_number(), dropped: s.dropped, chunks: s.chunks,
      };
    });
    assert.ok(after.dropped > paused.dropped, `replies that came after the pause were dropped (${after.dropped - paused.dropped})`);
    assert.equal(after.chunks, paused.chunks, 'no chunk was taken after the pause');
    assert.equal(after.fingerprint, paused.fingerprint, 'nothing was applied after the pause: the same fingerprint');
    assert.equal(after.progress, paused.progress, 'the same progress');
    assert.equal(after.generation, paused.generation, 'the same generation');
    assert.equal(after.trial, paused.trial, 'the same trial');
    assert.equal(await page.getByRole('button', { name: 'Start', exact: true }).isVisible(), true, 'the button offers Start again');

    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await finished(page);
    const done = await settledStatus(page);
    const { fingerprint } = await native;
    assert.equal(done.fingerprint, fingerprint, 'resumed after the pause, the run ends with the CLI\'s fingerprint');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

test('a worker that stops leaves the others to finish the run, with a notice, to the same bits', { timeout: 300_000 }, async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  // The real worker, except that the second one fails on its third chunk (in turn, as a real failure would).
  await context.route('**/evaluation-worker.js', (route) => route.fulfill({
    status: 200, contentType: 'text/javascript',
    body: `import './evaluation-worker.js?real';
    const real = self.onmessage;
    let n = 0;
    self.onmessage = (e) => {
      if (e.data.chromosomes) n += 1; // a chunk (not a chunk to skip, or a pause)
      real(self.name === 'evaluation 2' && n === 3 && e.data.chromosomes ? { data: { ...e.data, config: 'not a configuration' } } : e);
    };`,
  }));
  const { page, errors } = await openApp(env, `${HASH}&workers=2`, { context });
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await finished(page);
    const done = await settledStatus(page);
    const notice = (await page.locator('#notice-text').textContent()) ?? '';
    assert.match(notice, /An evaluation worker stopped: .*goes on in the page with 1 worker\./, `the page says so (${notice})`);
    assert.equal(await page.evaluate(() => window.predatorApp.evolver.workers()), 1, 'one worker is left');
    const { fingerprint } = await native;
    assert.equal(done.fingerprint, fingerprint, 'the run ends with the CLI\'s fingerprint');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

test('a worker that answers impossible results is refused by the run\'s checks, and the evolution stops saying why', { timeout: 120_000 }, async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  // A forged worker: a result for every individual of the chunk, each of the 4 episodes due, but with a
  // fitness that is not a number.
  await context.route('**/evaluation-worker.js', (route) => route.fulfill({
    status: 200, contentType: 'text/javascript',
    body: `self.onmessage = (e) => {
      if (!e.data.chromosomes) return; // not a chunk (a chunk to skip, or a pause)
      const n = e.data.chromosomes.length / 64;
      const results = new Float64Array(4 * n);
      for (let i = 0; i < n; i++) results.set([NaN, 0, 0, 4], 4 * i);
      self.postMessage({ seq: e.data.seq, index: e.data.index, results, ms: 0 });
    };`,
  }));
  const { page } = await openApp(env, `${HASH}&workers=2`, { context });
  try {
    const before = await page.evaluate(() => window.predatorApp.run.fingerprint());
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.locator('#notice').waitFor({ state: 'visible', timeout: 10_000 });
    const notice = await page.locator('#notice-text').textContent();
    assert.match(notice, /The evolution stopped: .*not taken.*not possible: its fitness NaN/, `the page says the results were refused (${notice})`);
    const s = await page.evaluate(() => ({
      running: window.predatorApp.running, fingerprint: window.predatorApp.run.fingerprint(),
      progress: window.predatorApp.run.progress(),
    }));
    assert.equal(s.running, false, 'the evolution stopped');
    assert.equal(s.fingerprint, before, 'nothing was applied');
    assert.equal(s.progress, 0, 'no individual counts as evaluated');
  } finally {
    await context.close();
  }
});
