// saved-runs.test.mjs: runs saved in IndexedDB, one per run (issue 20, items 4 and 5). Two tabs run two runs (seeds
// 42 and 43) and are closed in either order: a new tab offers both, each where its tab left it and named by mode,
// seed, trial, generation and age, and each resumes bit for bit; while a tab holds its run no other tab offers it,
// and a tab already open offers it once its tab closes; the offer of two runs has no axe violation. A 50-trial
// co-evolution saves to its end, and its saves at trial 50 cost what those of trial 1 did (bytes and time, medians).
// The one run an earlier version kept in localStorage is offered once, moved into IndexedDB.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, waitGeneration, waitPaused, settledStatus, storedRuns, offeredRun, axeViolations,
  screenshot,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const LONG = { ...SMALL, generations: 300 };
const median = (xs) => { const v = [...xs].sort((a, b) => a - b); return v[v.length >> 1]; };

async function pause(page) {
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await waitPaused(page);
  return settledStatus(page);
}

/** Waits until `page` offers a run whose text matches `pattern`; returns that text. */
async function offers(page, pattern, timeout = 10_000) {
  const item = offeredRun(page, pattern);
  await item.waitFor({ state: 'visible', timeout });
  return (await item.locator('p').textContent()).trim();
}

for (const order of [['A', 'B'], ['B', 'A']]) {
  test(`two tabs, two runs, closed ${order.join(' then ')}: a new tab offers both, and each resumes as it was`, async () => {
    const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 }, bypassCSP: true });
    try {
      const tabs = {
        A: await openApp(env, runHash({ ...LONG, seed: 42 }), { context }),
        B: await openApp(env, runHash({ ...LONG, seed: 43 }), { context }),
      };
      for (const t of Object.values(tabs)) await t.page.getByRole('button', { name: 'Start', exact: true }).click();
      await waitGeneration(tabs.A.page, 12, { timeout: 30_000 });
      await waitGeneration(tabs.B.page, 12, { timeout: 30_000 });
      const at = { A: await pause(tabs.A.page), B: await pause(tabs.B.page) };
      // A third tab while both are open: both runs are stored, and neither is offered (each tab holds its own).
      const third = await openApp(env, runHash(LONG), { context });
      await third.page.waitForFunction(() => document.getElementById('loading').hidden);
      let stored = [];
      for (let i = 0; i < 100 && stored.length < 2; i += 1) {
        await third.page.waitForTimeout(100);
        stored = await storedRuns(third.page);
      }
      assert.deepEqual(stored.map((r) => r.seed).sort(), ['42', '43'], 'each tab saves its own run');
      await third.page.waitForTimeout(500);
      assert.equal(await third.page.locator('#resume').isVisible(), false, 'a run another tab holds is not offered');

      const seedOf = { A: '42', B: '43' };
      const named = (k) => new RegExp(`seed ${seedOf[k]}: trial ${at[k].trial} of 2, generation ${at[k].generation} of 300, saved less than a minute ago\\..*fingerprint ${at[k].fingerprint}`);
      const [first, second] = order;
      await tabs[first].page.close();
      // The tab already open offers the run its tab let go, without a reload.
      await offers(third.page, named(first));
      assert.equal(await offeredRun(third.page, new RegExp(`seed ${seedOf[second]}:`)).count(), 0, 'but not the one still held');
      assert.match(await third.page.locator('#resume-text').textContent(), /One more run is open in another tab/);
      await tabs[second].page.close();
      await offers(third.page, named(second));
      await third.page.close();

      const fresh = await openApp(env, runHash(LONG), { context });
      const texts = { A: await offers(fresh.page, named('A')), B: await offers(fresh.page, named('B')) };
      assert.match(texts.A, /^Predators evolving against the rule prey \(the paper\), seed 42: /, `the mode is named ("${texts.A}")`);
      assert.equal(await fresh.page.locator('#resume-list li').count(), 2, 'two runs are offered');
      assert.match(await fresh.page.locator('#resume-text').textContent(), /2 runs are saved in this browser/);
      await screenshot(fresh.page, `saved-runs-two-${order.join('')}`);
      assert.deepEqual(await axeViolations(fresh.page), [], 'the offer of two runs has no axe violation');

      // Each resumes as its tab left it; the other stays offered.
      await offeredRun(fresh.page, named(second)).getByRole('button', { name: 'Resume', exact: true }).click();
      await fresh.page.waitForFunction((n) => document.querySelectorAll('#resume-list li').length === n, 1, { timeout: 5_000 });
      const resumed = await settledStatus(fresh.page);
      assert.deepEqual([resumed.generation, resumed.fingerprint], [at[second].generation, at[second].fingerprint]);
      assert.equal(await fresh.page.locator('#param-seed').inputValue(), seedOf[second]);
      await offers(fresh.page, named(first));
      for (const t of Object.values(tabs)) assert.deepEqual(t.errors, [], 'no errors in the running tabs');
      assert.deepEqual([...third.errors, ...fresh.errors], [], 'nor in the others');
    } finally {
      await context.close();
    }
  });
}

test('a 50-trial co-evolution saves to its end; a save at trial 50 costs what one at trial 1 did', { timeout: 600_000 }, async (t) => {
  const hash = runHash({
    seed: 11, mode: 'coevolve', trials: 50, population: 8, generations: 10, starts_per_generation: 2,
    fixed_positions: 4, fixed_interval: 5,
  });
  const { context, page, errors } = await openApp(env, hash);
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null,
      { timeout: 540_000, polling: 500 });
    const done = await settledStatus(page);
    // The save when it finished is the last one written.
    await page.waitForFunction(() => {
      const w = performance.getEntriesByName('run-save-written');
      return w.length > 0 && w.length === performance.getEntriesByName('run-save').length;
    }, null, { timeout: 10_000 });
    const saves = await page.evaluate(() => performance.getEntriesByName('run-save')
      .map((m) => ({ ms: m.duration, ...m.detail })));
    const written = await page.evaluate(() => performance.getEntriesByName('run-save-written').map((m) => m.duration));
    const usage = await page.evaluate(async () => (await navigator.storage.estimate()).usage);
    assert.ok(saves.length >= 10, `saved as it ran (${saves.length} saves)`);
    assert.equal(saves.at(-1).trial, 50, 'the last save is of trial 50');
    // The first and the last third of the saves. On a shared machine the same save takes 0.5 to 15 ms of the page's
    // thread (the renderer is descheduled within it), so the time compared is each third's lower quartile.
    const few = Math.max(1, Math.floor(saves.length / 3));
    const [early, late] = [saves.slice(0, few), saves.slice(-few)];
    const cost = (xs, f) => median(xs.map(f));
    const quartile = (xs) => { const v = xs.map((x) => x.ms).sort((p, q) => p - q); return v[Math.floor(v.length / 4)]; };
    t.diagnostic(`${saves.length} saves; the first ${few} of trials ${early[0].trial}-${early.at(-1).trial}, the last ${few} of trials `
      + `${late[0].trial}-${late.at(-1).trial}; median bytes ${cost(early, (s) => s.bytes)} then ${cost(late, (s) => s.bytes)}; `
      + `ms of the page's thread, median ${cost(early, (s) => s.ms).toFixed(2)} then ${cost(late, (s) => s.ms).toFixed(2)}, lower quartile `
      + `${quartile(early).toFixed(2)} then ${quartile(late).toFixed(2)}; median ms until written `
      + `${median(written.slice(0, few)).toFixed(1)} then ${median(written.slice(-few)).toFixed(1)}; storage used ${usage} bytes; `
      + `each save (trial:ms) ${saves.map((s) => `${s.trial}:${s.ms.toFixed(1)}`).join(' ')}`);
    assert.ok(saves.at(-1).trial === 50 && late.at(-1).trial === 50);
    assert.ok(cost(late, (s) => s.bytes) < 2 * cost(early, (s) => s.bytes), 'a late save writes under twice the bytes of an early one');
    // Generous: under twice as long, or under 6 ms.
    assert.ok(quartile(late) < 2 * Math.max(quartile(early), 3), 'a late save costs the page under twice what an early one did');
    assert.equal(await page.locator('#notice').isVisible(), false, 'no save failed');

    // The whole run is kept: a new tab offers it finished, and it resumes with the same fingerprint.
    await page.close();
    const fresh = await openApp(env, '', { context });
    const text = await offers(fresh.page, /co-evolving, seed 11: finished \(trial 50 of 50, generation 10 of 10\)/);
    assert.match(text, new RegExp(`fingerprint ${done.fingerprint}`));
    await fresh.page.getByRole('button', { name: 'Resume', exact: true }).click();
    const resumed = await settledStatus(fresh.page);
    assert.equal(resumed.fingerprint, done.fingerprint, 'the resumed run is the finished one');
    assert.deepEqual([...errors, ...fresh.errors], []);
  } finally {
    await context.close();
  }
});

test('the run an earlier version kept in localStorage is offered once, from IndexedDB, and resumes', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const old = await page.evaluate(async () => {
      const wasm = await import('/pkg/predator_cga.js');
      const run = new wasm.Run(window.predatorApp.run.params());
      for (let g = 0; g < 3; g += 1) run.step_generation();
      const text = run.state_json();
      localStorage.setItem('predator-cga.run.v1', text);
      const fingerprint = run.status().fingerprint;
      run.free();
      return { fingerprint, text };
    });
    await page.reload();
    const text = await offers(page, /seed 42: trial 1 of 2, generation 2 of 300, saved by an earlier version of this page/);
    assert.match(text, new RegExp(`fingerprint ${old.fingerprint}`));
    assert.equal(await page.evaluate(() => localStorage.getItem('predator-cga.run.v1')), null, 'the old save is removed');
    assert.equal((await storedRuns(page)).length, 1, 'and kept in IndexedDB');
    await page.reload();
    await offers(page, /seed 42:/);
    assert.equal(await page.locator('#resume-list li').count(), 1, 'it is moved once');
    // A tab that wrote the move but closed before removing the old save: the next tab moves it again, over itself.
    await page.evaluate((t) => localStorage.setItem('predator-cga.run.v1', t), old.text);
    await page.reload();
    await offers(page, /seed 42:/);
    assert.equal(await page.evaluate(() => localStorage.getItem('predator-cga.run.v1')), null, 'the old save is removed again');
    assert.equal((await storedRuns(page)).length, 1, 'and no second copy is kept');
    assert.equal(await page.locator('#resume-list li').count(), 1, 'nor offered');
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    const resumed = await settledStatus(page);
    assert.deepEqual([resumed.generation, resumed.fingerprint], [2, old.fingerprint]);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
