// workers.test.mjs: the page's pool of evaluation Web Workers. The number of workers changes the speed and
// never a bit of the run: with 1, 2 and 4 workers (the link's `workers=N`) the page's fingerprint is the one
// `cga experiment` prints for the same seed and settings, at "As fast as possible" (every worker evolves a whole
// trial, and the run takes in their states: trial-pool.js; with more workers than trials, the others help, each
// sharing a trial's phases) and at a paced speed (phases cut into chunks).
// Pause stops applying work: at a paced speed chunks still being evaluated are dropped when they come back; at
// full speed the run stays at the generation it shows, whatever the workers send after; either way the run then
// goes on to the same fingerprint. A worker that stops leaves the others to carry on; one that answers with
// impossible results is refused by the run's checks: the evolution stops and says why; one that sends a forged
// or garbled trial state is refused, dropped with a notice, and the others finish the run to the same bits.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, settledStatus, cliExperiment } from './helpers.mjs';

// 90 individuals: with 2 or 4 workers every phase is cut into several chunks, the last one shorter.
const CONFIG = { population: 90, starts_per_generation: 4, fixed_positions: 8, fixed_interval: 3 };
const TRIALS = 2;
const GENERATIONS = 6;
const SEED = 7;
const HASH = runHash({ seed: SEED, generations: GENERATIONS, trials: TRIALS, ...CONFIG });

// Trials long enough (a few hundred ms in a worker) that the run takes in states part-way through them.
const LONG = { population: 200, starts_per_generation: 10, fixed_positions: 20, fixed_interval: 3 };
const LONG_GENERATIONS = 30;
const LONG_HASH = runHash({ seed: SEED, generations: LONG_GENERATIONS, trials: TRIALS, ...LONG });

let env;
let native;
let nativeLong;
before(async () => {
  native = cliExperiment({ trials: TRIALS, generations: GENERATIONS, seed: SEED, config: CONFIG });
  native.catch(() => {}); // reported by the tests
  nativeLong = cliExperiment({ trials: TRIALS, generations: LONG_GENERATIONS, seed: SEED, config: LONG });
  nativeLong.catch(() => {});
  env = await setup();
});
after(async () => { await env?.close(); });

const finished = (page) => page.waitForFunction(
  () => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 120_000 });

/**
 * Waits for the run in `page` to finish after one of its two workers was dropped: the notice matches `notice`, one
 * worker is left, the fingerprint is the CLI's (`cli`, a cliExperiment promise) and nothing went to the console.
 */
async function endsWithOneWorker(page, errors, notice, cli) {
  await finished(page);
  const done = await settledStatus(page);
  const text = (await page.locator('#notice-text').textContent()) ?? '';
  assert.match(text, notice, `the page says so (${text})`);
  assert.equal(await page.evaluate(() => window.predatorApp.evolver.workers()), 1, 'one worker is left');
  const { fingerprint } = await cli;
  assert.equal(done.fingerprint, fingerprint, 'the run ends with the CLI\'s fingerprint');
  assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
}

/** After a Pause: Start is offered again, and pressed, the run ends with the CLI's fingerprint (`cli`). */
async function resumesToTheEnd(page, errors, cli) {
  assert.equal(await page.getByRole('button', { name: 'Start', exact: true }).isVisible(), true, 'the button offers Start again');
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await finished(page);
  const done = await settledStatus(page);
  const { fingerprint } = await cli;
  assert.equal(done.fingerprint, fingerprint, 'resumed after the pause, the run ends with the CLI\'s fingerprint');
  assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
}

/** Opens the run with `workers` workers at `speed` ('max' or generations a second) and presses Start. */
async function startRun(hash, speed, opts = {}) {
  const opened = await openApp(env, hash, opts);
  await opened.page.selectOption('#speed', speed);
  await opened.page.getByRole('button', { name: 'Start', exact: true }).click();
  return opened;
}

for (const workers of [1, 2, 4]) {
  test(`with ${workers} worker${workers === 1 ? '' : 's'} at "As fast as possible", each evolving whole trials, the page's fingerprint equals the CLI's`, { timeout: 300_000 }, async () => {
    const { context, page, errors } = await startRun(`${HASH}&workers=${workers}`, 'max');
    try {
      assert.equal(await page.evaluate(() => window.predatorApp.evolver.workers()), workers, `the link started ${workers} workers`);
      await finished(page);
      const done = await settledStatus(page);
      const stats = await page.evaluate(() => window.predatorApp.evolver.stats());
      assert.equal(stats.workers, workers, 'every worker is still there at the end');
      assert.equal(stats.phases, 0, 'no phase was cut into chunks');
      assert.ok(stats.trials.handedOut >= TRIALS, `every trial went to a worker (${stats.trials.handedOut})`);
      assert.ok(stats.trials.adopted >= TRIALS, `the run took in every trial's end (${stats.trials.adopted} states)`);
      assert.ok(stats.busyMs.every((ms) => ms > 0), `every worker evolved a trial or helped one (${stats.busyMs.map((x) => x.toFixed(1))} ms)`);
      if (workers > TRIALS) {
        assert.ok(stats.trials.helpers >= workers - TRIALS, `the workers without a trial helped one (${stats.trials.helpers} helpers)`);
        assert.ok(stats.trials.sharedPhases > 0, `phases were shared with a helper (${stats.trials.sharedPhases})`);
      }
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

for (const workers of [1, 2]) {
  test(`with ${workers} worker${workers === 1 ? '' : 's'} at 60 generations a second, phases cut into chunks, the page's fingerprint equals the CLI's`, { timeout: 300_000 }, async () => {
    const { context, page, errors } = await startRun(`${HASH}&workers=${workers}`, '60');
    try {
      await finished(page);
      const done = await settledStatus(page);
      const stats = await page.evaluate(() => window.predatorApp.evolver.stats());
      assert.equal(stats.trials.handedOut, 0, 'no whole trial was handed out');
      assert.ok(stats.phases >= TRIALS * (GENERATIONS + 1), `every phase went through the workers (${stats.phases})`);
      if (workers > 1) assert.ok(stats.chunks > stats.phases, `phases were cut into chunks (${stats.chunks} chunks, ${stats.phases} phases)`);
      assert.ok(stats.busyMs.every((ms) => ms > 0), `every worker evaluated something (${stats.busyMs.map((x) => x.toFixed(1))} ms)`);
      const { fingerprint } = await native;
      assert.equal(done.fingerprint, fingerprint, 'the page\'s fingerprint equals the CLI\'s');
      assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
    } finally {
      await context.close();
    }
  });
}

test('Pause at "As fast as possible" leaves the run at the generation it shows; resumed, it ends with the CLI\'s fingerprint', { timeout: 300_000 }, async () => {
  const { context, page, errors } = await openApp(env, `${LONG_HASH}&workers=2`);
  try {
    await page.selectOption('#speed', 'max');
    // Pause in the very task that sees the run take in a state part-way through the first trial, so the
    // workers are still evolving (theirs come after the pause).
    const paused = await page.evaluate(() => new Promise((resolve) => {
      const app = window.predatorApp;
      let done = false;
      app.store.on('generations', () => {
        if (done || app.run.status().current_generation < 1 || app.run.status().trial_number !== 1 || app.run.status().done) return;
        done = true;
        document.getElementById('start').click(); // Pause
        resolve({
          running: app.running, fingerprint: app.run.status().fingerprint, generation: app.run.status().current_generation,
          trial: app.run.status().trial_number, dropped: app.evolver.stats().trials.dropped,
          shown: document.getElementById('status-generation').textContent,
        });
      });
      document.getElementById('start').click();
    }));
    assert.equal(paused.running, false, 'paused');
    // The workers were told to stop; what they send from the generation they were on is dropped.
    await page.waitForTimeout(1500);
    const after = await page.evaluate(() => {
      const app = window.predatorApp;
      return {
        running: app.running, fingerprint: app.run.status().fingerprint, generation: app.run.status().current_generation,
        trial: app.run.status().trial_number, stats: app.evolver.stats(),
      };
    });
    assert.equal(after.fingerprint, paused.fingerprint, 'nothing was taken in after the pause: the same fingerprint');
    assert.equal(after.generation, paused.generation, 'the same generation');
    assert.equal(after.trial, paused.trial, 'the same trial');
    assert.equal(after.stats.trialsActive, false, 'no trial is out');
    await resumesToTheEnd(page, errors, nativeLong);
  } finally {
    await context.close();
  }
});

for (const [what, forge] of [
  ['garbled', 'state.slice(0, state.length / 2)'],
  ['forged (another seed)', 'state.replace(/"seed":(\\d+)/, (m, x) => `"seed":${Number(x) + 1}`)'],
]) {
  test(`a worker that sends a ${what} trial state is refused and dropped with a notice; the other finishes the run to the same bits`, { timeout: 300_000 }, async () => {
    const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
    // The real worker, except that the second one (evolving trial 2) spoils the state it sends at the trial's end
    // (the page keeps only the latest state of a trial, so an earlier one would be replaced before it is taken in).
    await context.route('**/evaluation-worker.js', (route) => route.fulfill({
      status: 200, contentType: 'text/javascript',
      body: `const post = self.postMessage.bind(self);
      let n = 0;
      self.postMessage = (m, t) => {
        if (m?.trial?.done && self.name === 'evaluation 2' && ++n === 1) {
          const { state } = m.trial;
          m = { ...m, trial: { ...m.trial, state: ${forge} } };
        }
        post(m, t);
      };
      await import('./evaluation-worker.js?real');`,
    }));
    const { page, errors } = await startRun(`${LONG_HASH}&workers=2`, 'max', { context });
    try {
      await endsWithOneWorker(page, errors, /An evaluation worker sent a trial state the run refused \(The trial state (cannot be read|was not taken): .*\); the evolution goes on in the page with 1 worker\./,
        nativeLong);
    } finally {
      await context.close();
    }
  });
}

test('Pause at a paced speed stops applying results: chunks still being evaluated are dropped, and the run goes on to the same bits', { timeout: 300_000 }, async () => {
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
          running: app.running, fingerprint: app.run.status().fingerprint, progress: app.run.status().progress,
          generation: app.run.status().current_generation, trial: app.run.status().trial_number, dropped: s.dropped, chunks: s.chunks,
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
        running: app.running, fingerprint: app.run.status().fingerprint, progress: app.run.status().progress,
        generation: app.run.status().current_generation, trial: app.run.status().trial_number, dropped: s.dropped, chunks: s.chunks,
      };
    });
    assert.ok(after.dropped > paused.dropped, `replies that came after the pause were dropped (${after.dropped - paused.dropped})`);
    assert.equal(after.chunks, paused.chunks, 'no chunk was taken after the pause');
    assert.equal(after.fingerprint, paused.fingerprint, 'nothing was applied after the pause: the same fingerprint');
    assert.equal(after.progress, paused.progress, 'the same progress');
    assert.equal(after.generation, paused.generation, 'the same generation');
    assert.equal(after.trial, paused.trial, 'the same trial');
    await resumesToTheEnd(page, errors, native);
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
    await endsWithOneWorker(page, errors, /An evaluation worker stopped: .*goes on in the page with 1 worker\./, native);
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
    const before = await page.evaluate(() => window.predatorApp.run.status().fingerprint);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.locator('#notice').waitFor({ state: 'visible', timeout: 10_000 });
    const notice = await page.locator('#notice-text').textContent();
    assert.match(notice, /The evolution stopped: .*not taken.*not possible: its fitness NaN/, `the page says the results were refused (${notice})`);
    const s = await page.evaluate(() => ({
      running: window.predatorApp.running, fingerprint: window.predatorApp.run.status().fingerprint,
      progress: window.predatorApp.run.status().progress,
    }));
    assert.equal(s.running, false, 'the evolution stopped');
    assert.equal(s.fingerprint, before, 'nothing was applied');
    assert.equal(s.progress, 0, 'no individual counts as evaluated');
  } finally {
    await context.close();
  }
});
