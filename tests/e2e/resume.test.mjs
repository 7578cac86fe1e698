// resume.test.mjs: a run kept in this browser (IndexedDB, www/run-store.js) is offered after a reload and, resumed,
// continues bit for bit: the same generation and fingerprint as before the reload, and after stepping on, the
// fingerprint of an uninterrupted run of the same seed and settings at the same generation. Discarded, it is gone.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, readStatus, waitGeneration, settledStatus, screenshot, stepTo, storedRuns,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Accepts the resume offer after a reload; returns the offer's text. */
async function acceptResume(page) {
  const offer = page.locator('#resume');
  await offer.waitFor({ state: 'visible', timeout: 10_000 });
  const text = (await page.locator('#resume-list').textContent()).replace(/\s+/g, ' ').trim();
  await page.getByRole('button', { name: 'Resume', exact: true }).click();
  await offer.waitFor({ state: 'hidden', timeout: 5_000 });
  return text;
}

/**
 * The status of a fresh, uninterrupted run of `hash` at generation `g` of trial `trial` (complete): stepped there
 * with the Step button in trial 1; in a later trial (a run paused at "As fast as possible" may have gone on past
 * trial 1) by the core's own `Run.step_generation` in a fresh page, as stepping through a whole trial by the button
 * would take minutes.
 */
async function uninterrupted(hash, g, trial = 1) {
  const { context, page, errors } = await openApp(env, hash);
  try {
    if (trial === 1) {
      const s = await stepTo(page, g);
      assert.deepEqual(errors, [], 'no errors in the uninterrupted run');
      return s;
    }
    const fingerprint = await page.evaluate(async ([g, t]) => {
      const wasm = await import('/pkg/predator_cga.js');
      const run = new wasm.Run(window.predatorApp.run.params());
      for (;;) {
        const [rt, rg] = [(run.status().latest_trial ?? -1) + 1, run.status().latest_generation ?? -1];
        if (rt > t || (rt === t && rg >= g)) return rt === t && rg === g ? run.status().fingerprint : `past ${rt}/${rg}`;
        run.step_generation();
      }
    }, [g, trial]);
    assert.deepEqual(errors, [], 'no errors in the uninterrupted run');
    return { trial, generation: g, fingerprint };
  } finally {
    await context.close();
  }
}

// At "As fast as possible" the pause may land generations after it was asked for, even in trial 2: the comparison
// is with an uninterrupted run at the same trial and generation.
for (const speed of ['60', 'max']) {
test(`pause, reload, resume (speed ${speed}): the run continues where it was and matches an uninterrupted run`, async () => {
  // At full speed every worker evolves a whole trial, and 2 trials of 300 small generations can end in under a
  // second: the run is longer there, and Pause is pressed in the page the moment generation 5 shows (a click from
  // here could come after the run had finished).
  const hash = runHash({ ...SMALL, generations: speed === 'max' ? 1000 : 300 });
  const { context, page, errors } = await openApp(env, hash);
  try {
    await page.selectOption('#speed', speed);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 5, { timeout: 20_000, pause: true }); // pausing saves
    const before = await settledStatus(page);
    assert.ok(before.generation >= 5, `ran to generation ≥ 5 (got ${before.generation})`);

    await page.reload();
    await page.waitForFunction(() => document.getElementById('loading')?.hidden === true, null, { timeout: 20_000 });
    const offer = await acceptResume(page);
    assert.match(offer, new RegExp(`generation ${before.generation}\\b`), `the offer names the generation (got "${offer}")`);
    await screenshot(page, 'resume-accepted');
    const resumed = await settledStatus(page);
    assert.equal(resumed.trial, before.trial, 'the resumed run is in the same trial');
    assert.equal(resumed.generation, before.generation, 'the resumed run shows the same generation');
    assert.equal(resumed.fingerprint, before.fingerprint, 'the resumed run shows the same fingerprint');
    assert.equal(resumed.trials, 2, 'and keeps its settings (2 trials)');
    assert.equal(resumed.generations, speed === 'max' ? 1000 : 300, 'and its generations');

    // Step on, then compare with a run that was never interrupted.
    const target = Math.min(before.generation + 3, resumed.generations);
    const continued = await stepTo(page, target, { trial: before.trial });
    const fresh = await uninterrupted(hash, target, before.trial);
    assert.equal(continued.generation, target);
    assert.equal(fresh.generation, target);
    assert.equal(continued.fingerprint, fresh.fingerprint,
      `at generation ${target} the resumed run's fingerprint equals an uninterrupted run's`);
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});
}

test('a reload in the middle of a running generation (paper settings) resumes bit for bit', async (t) => {
  // The paper's settings: generation 0 also runs the 100 fixed starts (~10× the work), so it
  // spans several frames and the page is reloaded while evaluations are under way.
  const hash = '#seed=5';
  const { context, page, errors } = await openApp(env, hash);
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 2, { timeout: 30_000 });
    const seen = await readStatus(page);
    await page.reload(); // saved on pagehide, not paused first
    await page.waitForFunction(() => document.getElementById('loading')?.hidden === true, null, { timeout: 20_000 });
    await acceptResume(page);
    const resumed = await settledStatus(page);
    const progress = await page.evaluate(() => window.predatorApp?.run?.progress?.());
    t.diagnostic(`reloaded at generation ${seen.generation}; resumed at ${resumed.generation} with ${Math.round(100 * (progress ?? 0))}% of the next one done`);
    assert.ok(resumed.generation >= seen.generation,
      `the resumed run is not behind what was shown before the reload (${resumed.generation} ≥ ${seen.generation})`);
    assert.equal(resumed.generations, 300, 'the paper\'s settings are kept');
    // The same fingerprint as an uninterrupted run at that generation, and two generations on.
    const target = resumed.generation + 2;
    const continued = await stepTo(page, target, { trial: resumed.trial });
    const fresh = await uninterrupted(hash, target, resumed.trial);
    assert.equal(continued.fingerprint, fresh.fingerprint,
      `at generation ${target} the resumed run's fingerprint equals an uninterrupted run's`);
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

test('"Discard" starts afresh, the offer does not come back and nothing is kept', async () => {
  const hash = runHash({ ...SMALL, generations: 300 });
  const { context, page, errors } = await openApp(env, hash);
  try {
    await stepTo(page, 1);
    await page.reload();
    await page.locator('#resume').waitFor({ state: 'visible', timeout: 10_000 });
    await page.getByRole('button', { name: 'Discard', exact: true }).click();
    await page.locator('#resume').waitFor({ state: 'hidden', timeout: 5_000 });
    const s = await settledStatus(page);
    assert.equal(s.generation, -1, 'after discarding, nothing is evaluated');
    assert.equal(s.generations, 300, 'the page has the paper settings again');
    await page.reload();
    await page.waitForFunction(() => document.getElementById('loading')?.hidden === true, null, { timeout: 20_000 });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.equal(await page.locator('#resume').isVisible(), false, 'no resume offer after the saved run was discarded');
    assert.deepEqual(await storedRuns(page), [], 'nothing is kept of it');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
