// run-loss.test.mjs: nothing loses a run without a question (issue 8, section 2; issue 20). (1) A run link opened in
// the address bar of the open page asks before it replaces the run in progress, as Reset does; declined, the run,
// its saved copy and its address stay. (2) Start while a saved run is offered starts a new run beside it: nothing is
// overwritten, so nothing is asked, and a reload offers both. (3) A save that fails (storage full) is said at the
// time, and a reload, or a new tab once the tab is closed, says that the offered save is older than the run was and
// why. (4) After a crash, a new tab says how far the run went beyond its last save. (5) The "Skip to the experiment"
// link (`#main`) is no run link: it neither asks nor shows an error.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, waitGeneration, settledStatus, readStatus, stepTo, waitPaused, screenshot, storedRuns,
  offeredRun,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const LONG = { ...SMALL, generations: 300 };
const hashOf = (page) => page.evaluate(() => decodeURIComponent(location.hash));
/** The saved runs of seed `seed`, once the store has (or has no longer) one: waits until `present` holds. */
async function savedOf(page, seed, present = true) {
  for (let i = 0; i < 100; i += 1) {
    const runs = (await storedRuns(page)).filter((r) => r.seed === seed);
    if ((runs.length > 0) === present) return runs;
    await page.waitForTimeout(100);
  }
  return (await storedRuns(page)).filter((r) => r.seed === seed);
}

/** From now on the page's storage refuses the run (as a full storage would): its trial in progress does not fit. */
const refuseSaves = (page) => page.evaluate(() => {
  const { put } = IDBObjectStore.prototype;
  IDBObjectStore.prototype.put = function guarded(...args) {
    if (this.name === 'current') throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    return put.apply(this, args);
  };
});

/** Whether the page's question (its <dialog>) opens within a moment. */
async function asked(page) {
  const dialog = page.locator('#confirm-reset');
  await dialog.waitFor({ state: 'visible', timeout: 3_000 }).catch(() => {});
  return dialog.isVisible();
}

/** Answers the page's question: 'discard' or 'keep'; returns its text. */
async function answer(page, choice) {
  const text = (await page.locator('#confirm-reset-text').textContent()).trim();
  await page.locator(choice === 'discard' ? '#confirm-discard' : '#confirm-keep').click();
  await page.locator('#confirm-reset').waitFor({ state: 'hidden', timeout: 3_000 });
  return text;
}

/** Reloads and waits for the resume offer; returns its text. */
async function reloadToOffer(page) {
  await page.reload();
  await page.waitForFunction(() => document.getElementById('loading')?.hidden === true, null, { timeout: 20_000 });
  await page.locator('#resume').waitFor({ state: 'visible', timeout: 10_000 });
  return (await page.locator('#resume').textContent()).replace(/\s+/g, ' ').trim();
}

async function pause(page) {
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await waitPaused(page);
  return settledStatus(page);
}

/** Starts, runs to generation ≥ `g` and pauses (pausing saves); returns the status. */
async function runTo(page, g) {
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await waitGeneration(page, g, { timeout: 20_000 });
  return pause(page);
}

test('a run link opened in the address bar asks first; "Keep it" keeps the run, its saved copy and its address', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const address = await hashOf(page);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 3, { timeout: 20_000 });
    const other = runHash({ ...LONG, seed: 7 });
    await page.evaluate((h) => { location.hash = h; }, other); // as if typed in the address bar
    assert.equal(await asked(page), true, 'opening another run\'s link asks before replacing the run in progress');
    await screenshot(page, 'run-loss-link-asks');
    const during = await settledStatus(page); // the question pauses the run (and pausing saves it)
    assert.equal((await savedOf(page, '42')).length, 1, 'the run in progress is saved while the question is open');
    const text = await answer(page, 'keep');
    assert.match(text, /link/i, `the question says a link would replace the run ("${text}")`);
    assert.equal(await hashOf(page), address, 'declined, the address names the run shown again, not the other link');
    assert.equal(await page.locator('#start').textContent().then((t) => t.trim()), 'Pause', 'the run goes on running');
    const kept = await pause(page);
    assert.ok(kept.generation >= during.generation, 'it is the same run, gone on');
    assert.equal(await page.locator('#param-seed').inputValue(), '42', 'with its own seed');
    const [copy] = await savedOf(page, '42');
    assert.equal(copy?.generation, kept.generation, 'its saved copy is still there, where it was paused');

    // The saved copy is of this run: a reload offers it, at the generation it was paused at.
    const offer = await reloadToOffer(page);
    assert.match(offer, new RegExp(`generation ${kept.generation}\\b.*fingerprint ${kept.fingerprint}`),
      `the reload offers the run that was kept ("${offer}")`);
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    // Resuming reads the store first: the link is opened once the resumed run is the one shown (under load the
    // read took long enough for the link to come first, and replace the empty run it found without asking).
    await page.waitForFunction((f) => window.predatorApp.run.status().fingerprint === f, kept.fingerprint);

    // Agreed, the link replaces the run, and the saved copy goes with it (as after Reset).
    await page.evaluate((h) => { location.hash = h; }, other);
    assert.equal(await asked(page), true, 'the resumed run is not replaced without asking either');
    await answer(page, 'discard');
    const opened = await settledStatus(page);
    assert.equal(opened.generation, -1, 'the link\'s run is new');
    assert.equal(await page.locator('#param-seed').inputValue(), '7', 'and has the link\'s seed');
    assert.match(await hashOf(page), /^#seed=7&/, 'the address names it');
    assert.deepEqual(await savedOf(page, '42', false), [], 'the discarded run\'s saved copy is gone');

    // A run with nothing evaluated is replaced by a link without a question.
    await page.evaluate((h) => { location.hash = h; }, runHash({ ...LONG, seed: 8 }));
    await page.waitForFunction(() => document.getElementById('param-seed').value === '8', null, { timeout: 3_000 });
    assert.equal(await page.locator('#confirm-reset').isVisible(), false, 'nothing to lose, nothing asked');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Start while a saved run is offered starts a new run beside it: nothing is asked, and a reload offers both', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const first = await stepTo(page, 2);
    const offer = await reloadToOffer(page); // the reload saved it
    assert.match(offer, /generation 2\b/);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    assert.equal(await asked(page), false, 'nothing is asked: the new run is saved under its own id');
    await waitGeneration(page, 4, { timeout: 20_000 });
    const ran = await pause(page);
    assert.equal(await page.locator('#resume').isVisible(), true, 'the saved run is still offered');
    const again = await reloadToOffer(page);
    assert.match(again, /2 runs are saved/, `a reload offers both ("${again}")`);
    for (const s of [first, ran]) {
      assert.equal(await offeredRun(page, new RegExp(`generation ${s.generation} of 300\\b.*fingerprint ${s.fingerprint}`)).count(), 1,
        `the run at generation ${s.generation} is offered ("${again}", ${s.fingerprint})`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a save that fails (storage full) is said at the time, and a reload says the offered save is older', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const first = await runTo(page, 2);
    assert.equal((await savedOf(page, '42'))[0]?.generation, first.generation, 'the paused run is saved');
    await refuseSaves(page);
    const reached = await runTo(page, first.generation + 3); // this save fails
    await page.locator('#notice').waitFor({ state: 'visible', timeout: 5_000 });
    const notice = (await page.locator('#notice-text').textContent()).trim();
    await screenshot(page, 'run-loss-save-failed');
    assert.match(notice, /could not be saved.*storage for this page is full/i, `the page says saving failed ("${notice}")`);
    assert.match(notice, new RegExp(`generation ${first.generation}\\b`), 'and which generation the saved copy holds');

    const offer = await reloadToOffer(page);
    await screenshot(page, 'run-loss-stale-offer');
    assert.match(offer, new RegExp(`generation ${first.generation} of 300\\b.*older than the run was: it went on to trial 1, `
      + `generation ${reached.generation}, which could not be saved \\(the browser's storage for this page is full\\)`),
    `the offer is the older save, and says how far the run went and why it was not saved ("${offer}")`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the note of a failed save outlives its tab: a new tab says it too', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const first = await runTo(page, 2);
    await refuseSaves(page);
    const reached = await runTo(page, first.generation + 2);
    assert.match(await page.locator('#notice-text').textContent(), /could not be saved.*storage for this page is full/i);
    await page.close(); // saving on the way out fails too
    const tab = await context.newPage();
    await tab.goto(env.base + runHash(LONG));
    await tab.locator('#resume').waitFor({ state: 'visible', timeout: 20_000 });
    const offer = (await tab.locator('#resume').textContent()).trim();
    assert.match(offer, new RegExp(`generation ${first.generation} of 300\\b.*went on to trial 1, generation ${reached.generation}, which could not be saved`),
      `the new tab's offer says its save is older ("${offer}")`);
    await tab.close();
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('after a crash, a new tab offers the last save and says how far the run went beyond it', async () => {
  const { context, page } = await openApp(env, runHash(LONG));
  try {
    const saved = await runTo(page, 3); // pausing saves
    // Two generations more while running, at 2 a second: not saved yet (a save comes every 10 generations or 5 s,
    // a step or a pause at once).
    await page.locator('#speed').selectOption('2');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, saved.generation + 2, { timeout: 20_000 });
    await page.waitForTimeout(300); // the note of how far it went is at most 250 ms behind
    const reached = await readStatus(page);
    page.goto('chrome://crash').catch(() => {}); // the renderer dies: no pagehide, no last save
    await page.waitForEvent('crash', { timeout: 10_000 }).catch(() => {});
    const tab = await context.newPage();
    await tab.goto(env.base + runHash(LONG));
    await tab.locator('#resume').waitFor({ state: 'visible', timeout: 20_000 });
    const offer = (await tab.locator('#resume').textContent()).trim();
    await screenshot(tab, 'run-loss-after-crash');
    const lost = new RegExp(`generation ${saved.generation} of 300\\b.*older than the run was: it went on to trial 1, `
      + 'generation (\\d+), which was not saved \\(the tab was closed or crashed before its next save\\)').exec(offer);
    assert.ok(lost, `the offer says what the crash lost ("${offer}")`);
    // Running on until the crash, it may have gone a generation further than was read.
    assert.ok(Number(lost[1]) >= reached.generation, `as far as it went (${lost[1]}, at least ${reached.generation})`);
  } finally {
    await context.close();
  }
});

test('the "Skip to the experiment" link is no run link: no question, no error, the run and its address stay', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const address = await hashOf(page);
    await stepTo(page, 1);
    await page.locator('a.skip').focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.activeElement?.id === 'main', null, { timeout: 3_000 });
    assert.equal(await asked(page), false, 'the anchor asks nothing');
    assert.equal(await page.locator('#notice').isVisible(), false, 'and shows no error');
    assert.equal((await settledStatus(page)).generation, 1, 'the run is untouched');
    await page.waitForFunction((a) => decodeURIComponent(location.hash) === a, address, { timeout: 3_000 });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
