// state.test.mjs: one-way state in the page's shell. One store owns the run, the parameters, the running and step
// state and the shown predator: its fields cannot be assigned from outside, every change goes through an action, and
// what the arena shows has an explicit kind (none, follow, best, link, pasted, edited) rather than one read out of
// a caption's words. The status line reads the run as one `Run.status()` object per refresh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, stepTo, knownChromosome, waitGeneration, chooseGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const shownKind = (page) => page.evaluate(() => {
  const { shown, following } = window.predatorApp.store.state;
  return { kind: shown.kind, from: shown.from?.kind, following, generation: shown.generation, trial: shown.trial };
});

test('the store owns the state: nothing outside it can assign its fields, and the shown predator has a kind', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }));
  try {
    const assigned = await page.evaluate(() => {
      const { state } = window.predatorApp.store;
      const before = [state.run, state.params, state.running];
      const tries = ['run', 'params', 'running', 'stepsPending', 'shown'].map((k) => {
        // In strict mode (as every ES module is) a refused assignment throws.
        try { (function assign() { 'use strict'; state[k] = null; }()); return 'assigned'; } catch { return 'refused'; }
      });
      return { tries, same: state.run === before[0] && state.params === before[1] && state.running === before[2] };
    });
    assert.ok(assigned.same, 'assigning the store\'s fields from outside changes nothing');
    assert.deepEqual(assigned.tries, ['refused', 'refused', 'refused', 'refused', 'refused'], 'and is refused');
    assert.equal((await shownKind(page)).kind, 'none', 'before anything is evaluated the arena shows nothing yet');

    await stepTo(page, 1);
    await page.waitForFunction(() => window.predatorApp.store.state.shown.kind === 'follow', null, { timeout: 5_000 });
    assert.equal((await shownKind(page)).following, true, 'then it follows the evolution');

    await chooseGeneration(page, 0);
    const best = await shownKind(page);
    assert.deepEqual([best.kind, best.generation, best.following], ['best', 0, false], 'choosing a generation shows its best');

    await page.locator('#cell-9').click();
    const edited = await shownKind(page);
    assert.deepEqual([edited.kind, edited.from], ['edited', 'best'], 'editing a cell makes an edited predator, from a generation\'s best');
    await page.locator('#cell-10').click();
    assert.deepEqual(Object.values(await shownKind(page)).slice(0, 2), ['edited', 'best'], 'and a second edit keeps where it came from');
    assert.match(await page.locator('#policy-origin').textContent(), /^Edited by hand from: best predator of generation 0 \(trial 1\)\.$/);

    await page.locator('#chromosome-input').fill(knownChromosome());
    await page.locator('#chromosome-load').click();
    assert.equal((await shownKind(page)).kind, 'pasted', 'a pasted chromosome has a kind of its own');
    await page.locator('#replay-start').selectOption('3');
    const moved = await shownKind(page);
    assert.equal(moved.kind, 'pasted', 'another start keeps the kind');
    assert.match(await page.locator('#arena-caption').textContent(), /fixed start 3 of 8/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a #c= link shows a predator of kind "link"', async () => {
  const { context, page, errors } = await openApp(env, `#c=${knownChromosome()}&start=2`);
  try {
    const k = await shownKind(page);
    assert.deepEqual([k.kind, k.following], ['link', false]);
    await page.locator('#cell-0').click();
    assert.deepEqual(Object.values(await shownKind(page)).slice(0, 2), ['edited', 'link']);
    assert.match(await page.locator('#policy-origin').textContent(), /^Edited by hand from: a predator shared by a link\.$/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the status line reads one Run.status() object per refresh instead of a call per number', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }));
  try {
    // Count the calls the page makes to the run while it runs for a second.
    await page.evaluate(() => {
      const proto = Object.getPrototypeOf(window.predatorApp.run);
      window.__calls = {};
      for (const name of ['status', 'fingerprint']) {
        const original = proto[name];
        proto[name] = function counted(...args) {
          window.__calls[name] = (window.__calls[name] ?? 0) + 1;
          return original.apply(this, args);
        };
      }
    });
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 3, { timeout: 20_000 });
    await page.waitForTimeout(1000);
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    const calls = await page.evaluate(() => window.__calls);
    assert.ok((calls.status ?? 0) >= 5, `the status line refreshed from Run.status() (${calls.status ?? 0} calls)`);
    assert.equal(calls.fingerprint ?? 0, 0, `no separate fingerprint() call (got ${calls.fingerprint ?? 0})`);
    const gone = await page.evaluate(() => ['latest_best', 'latest_mean', 'latest_capture_rate', 'latest_best_capture_rate']
      .filter((name) => name in Object.getPrototypeOf(window.predatorApp.run)));
    assert.deepEqual(gone, [], 'the statistics are read from the status object only: the run has no getter per number');
    const shown = await page.evaluate(() => ({ fp: document.getElementById('fingerprint').textContent, status: window.predatorApp.run.status() }));
    assert.equal(shown.fp, shown.status.fingerprint, 'the fingerprint shown is the status object\'s');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
