// fingerprint.test.mjs: the page and the native command line agree bit for bit. A seed+parameters
// link for a small configuration is run to completion in the page; `cga experiment` with the same
// seed and settings must print the same fingerprint, and each trial's fingerprint, best chromosome
// per generation and final best must match the page's exported run file. It runs three ways: with
// the evaluation in the page's Web Workers at "As fast as possible", each evolving whole trials (workers.test.mjs
// varies their number and the speed);
// in a page without Workers, where it evaluates on the page's own thread; and with workers that break,
// where the page says so and carries on by itself without losing the run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { setup, openApp, runHash, settledStatus, cliExperiment, ARTIFACTS } from './helpers.mjs';

const CONFIG = { population: 24, starts_per_generation: 4, fixed_positions: 8, fixed_interval: 3 };
const TRIALS = 2;
const GENERATIONS = 6;
const SEED = 42;

/** Runs the native CLI (see cliExperiment); resolves to {stdout, runJson, csv}. */
const nativeRun = () => cliExperiment({ trials: TRIALS, generations: GENERATIONS, seed: SEED, config: CONFIG });

let env;
let native;
before(async () => {
  native = nativeRun(); // in parallel with the browser (cargo may have to build it first)
  native.catch(() => {}); // reported by the test
  env = await setup();
});
after(async () => { await env?.close(); });

const MODES = {
  worker: 'evaluating in its Web Worker',
  'no-worker': 'evaluating on its own thread (no Worker)',
  'broken-worker': 'after its Web Worker breaks',
};
for (const [mode, where] of Object.entries(MODES)) {
  const inWorker = mode === 'worker';
  test(`the page's fingerprint, ${where}, equals the one \`cga experiment\` prints for the same seed and settings`, { timeout: 600_000 }, async () => {
    const hash = runHash({ seed: SEED, generations: GENERATIONS, trials: TRIALS, ...CONFIG });
    const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
    if (mode === 'no-worker') await context.addInitScript(() => { Object.defineProperty(window, 'Worker', { value: undefined }); });
    // A worker whose script fails as it loads (as on a browser without module workers).
    if (mode === 'broken-worker') {
      await context.route('**/evaluation-worker.js', (route) => route.fulfill({
        status: 200, contentType: 'text/javascript', body: 'throw new Error("this worker is broken");',
      }));
    }
    const { page, errors } = await openApp(env, hash, { context });
    try {
      if (mode !== 'broken-worker') {
        assert.equal(await page.evaluate(() => window.predatorApp.evolver.inWorker()), inWorker,
          inWorker ? 'the evaluation runs in a Web Worker' : 'without Workers the page evaluates on its own thread');
      }
      assert.equal(await page.locator('#param-population').inputValue(), '24', 'the link set population 24');
      assert.equal(await page.locator('#param-seed').inputValue(), String(SEED), 'and seed 42');
      // At "As fast as possible" the workers evolve whole trials (www/trial-pool.js; workers.test.mjs also runs the
      // paced speeds' chunks); without them the page evaluates within a budget per frame.
      await page.selectOption('#speed', 'max');
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 60_000 });
      if (inWorker) {
        const trials = await page.evaluate(() => window.predatorApp.evolver.stats().trials);
        assert.ok(trials.adopted >= TRIALS, `the workers evolved whole trials (${JSON.stringify(trials)})`);
      }
      const done = await settledStatus(page);
      assert.equal(await page.evaluate(() => window.predatorApp.evolver.inWorker()), inWorker,
        inWorker ? 'and still does at the end (the worker never failed)' : 'the run was evaluated on the page\'s thread');
      const notice = (await page.locator('#notice-text').textContent()) ?? '';
      if (mode === 'broken-worker') {
        assert.match(notice, /evaluation worker failed.*goes on in the page/, 'the page says the worker broke and it carries on');
      } else {
        assert.equal(await page.locator('#notice').isHidden(), true, `no notice (${notice})`);
      }
      assert.match(done.fingerprint, /^[0-9a-f]{16}$/, 'the page shows a 16-hex-digit fingerprint');
      assert.equal(done.trial, TRIALS, 'the last trial is shown');
      assert.equal(done.generation, GENERATIONS, 'at the last generation');

      const [download] = await Promise.all([
        page.waitForEvent('download', { timeout: 10_000 }),
        page.getByRole('button', { name: 'Export', exact: true }).click(),
      ]);
      const file = path.join(ARTIFACTS, `fingerprint-run-${mode}.json`);
      await download.saveAs(file);
      const exported = JSON.parse(await readFile(file, 'utf8'));

      const { stdout, runJson, csv } = await native;
      const printed = /^fingerprint ([0-9a-f]{16})$/m.exec(stdout)?.[1];
      assert.ok(printed, `cga experiment prints "fingerprint <16 hex>" (stdout: ${stdout.slice(0, 300)})`);
      assert.equal(runJson.fingerprint, printed, 'run.json holds the printed fingerprint');
      assert.equal(done.fingerprint, printed, 'the page\'s fingerprint equals the native CLI\'s');
      assert.equal(exported.fingerprint, printed, 'the exported run file carries the same fingerprint');

      // Trial by trial.
      assert.equal(exported.trials.length, runJson.trials.length, 'the same number of trials');
      for (const [k, t] of runJson.trials.entries()) {
        const mine = exported.trials[k];
        assert.equal(String(mine.seed), String(t.seed), `trial ${k + 1}: the same seed`);
        assert.equal(mine.fingerprint, t.fingerprint, `trial ${k + 1}: the same trial fingerprint`);
        const lastBest = mine.history.at(-1).best_chromosome;
        assert.ok(lastBest, 'the exported history holds the best chromosome of each generation');
      }
      // Generation by generation: the best chromosome the CLI wrote to generations.csv.
      const rows = csv.trim().split('\n');
      const header = rows.shift().split(',');
      const col = (name) => header.indexOf(name);
      assert.ok(col('best_chromosome') >= 0 && col('trial') >= 0 && col('generation') >= 0, `generations.csv has trial, generation, best_chromosome (${header})`);
      for (const row of rows) {
        const f = row.split(',');
        const [trial, generation, chromosome] = [Number(f[col('trial')]), Number(f[col('generation')]), f[col('best_chromosome')]];
        const rec = exported.trials[trial].history.find((h) => h.generation === generation);
        assert.ok(rec, `the page recorded trial ${trial + 1}, generation ${generation}`);
        assert.equal(String(rec.best_chromosome), chromosome, `trial ${trial + 1}, generation ${generation}: the same best chromosome`);
      }
      assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
    } finally {
      await context.close();
    }
  });
}
