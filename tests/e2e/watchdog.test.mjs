// watchdog.test.mjs: a worker that stops without an error (`self.close()`, as a crashed or killed worker does)
// does not stall the run: at "As fast as possible" the evolver's watchdog (www/evolver.js) sees it silent for longer
// than its trial's work allows, replaces it, hands its trial to the new worker from the latest state known of it,
// and says so in a notice; the run finishes with the CLI's fingerprint.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, settledStatus, cliExperiment } from './helpers.mjs';

// Trials of a few hundred ms in a worker, so the second worker is mid-trial when it stops.
const CONFIG = { population: 200, starts_per_generation: 10, fixed_positions: 20, fixed_interval: 3 };
const TRIALS = 2;
const GENERATIONS = 30;
const SEED = 7;
const HASH = runHash({ seed: SEED, generations: GENERATIONS, trials: TRIALS, ...CONFIG });

let env;
let native;
before(async () => {
  native = cliExperiment({ trials: TRIALS, generations: GENERATIONS, seed: SEED, config: CONFIG });
  native.catch(() => {}); // reported by the test
  env = await setup();
});
after(async () => { await env?.close(); });

test('a worker that closes itself mid-trial at "As fast as possible" is replaced with a notice, and the run ends with the CLI\'s fingerprint', { timeout: 300_000 }, async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  // The real worker, except that the second one closes itself, without a word, 300 ms after it is given a trial.
  await context.route('**/evaluation-worker.js', (route) => route.fulfill({
    status: 200, contentType: 'text/javascript',
    body: `import './evaluation-worker.js?real';
    const real = self.onmessage;
    self.onmessage = (e) => {
      if (self.name === 'evaluation 2' && e.data?.trial) setTimeout(() => self.close(), 300);
      real(e);
    };`,
  }));
  const { page, errors } = await openApp(env, `${HASH}&workers=2`, { context });
  try {
    await page.selectOption('#speed', 'max');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null,
      { timeout: 120_000 });
    const done = await settledStatus(page);
    const text = (await page.locator('#notice-text').textContent()) ?? '';
    assert.match(text, /An evaluation worker stopped answering \(nothing for \d+ s\): it was replaced/, `the page says so (${text})`);
    const stats = await page.evaluate(() => window.predatorApp.evolver.stats());
    assert.ok(stats.silent >= 1, `the watchdog replaced a silent worker (${stats.silent})`);
    assert.equal(stats.workers, 2, 'two workers again');
    const { fingerprint } = await native;
    assert.equal(done.fingerprint, fingerprint, 'the run ends with the CLI\'s fingerprint');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});
