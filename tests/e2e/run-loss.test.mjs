// run-loss.test.mjs: nothing loses a run without a question (issue 8, section 2). (1) A run link opened in the
// address bar of the open page asks before it replaces the run in progress, as Reset does; declined, the run, its
// saved copy and its address stay. (2) Start while the resume offer is unanswered asks before the saved run goes;
// agreed, the new run is saved and a reload offers it. (3) A save that fails (storage full) is said at the time,
// and a reload says that the offered save is older than the run was. (4) The "Skip to the experiment" link
// (`#main`) is no run link: it neither asks nor shows an error.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, waitGeneration, settledStatus, stepTo, waitPaused, screenshot,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const LONG = { ...SMALL, generations: 300 };
const KEY = 'predator-cga.run.v1';
const hashOf = (page) => page.evaluate(() => decodeURIComponent(location.hash));
const saved = (page) => page.evaluate((k) => localStorage.getItem(k), KEY);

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
  return (await page.locator('#resume-text').textContent()).trim();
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
    const copy = await saved(page);
    assert.ok(copy, 'the run in progress is saved while the question is open');
    const text = await answer(page, 'keep');
    assert.match(text, /link/i, `the question says a link would replace the run ("${text}")`);
    assert.equal(await hashOf(page), address, 'declined, the address names the run shown again, not the other link');
    assert.equal(await page.locator('#start').textContent().then((t) => t.trim()), 'Pause', 'the run goes on running');
    const kept = await pause(page);
    assert.ok(kept.generation >= during.generation, 'it is the same run, gone on');
    assert.equal(await page.locator('#param-seed').inputValue(), '42', 'with its own seed');
    assert.equal(await saved(page) !== null, true, 'its saved copy is still there');

    // The saved copy is of this run: a reload offers it, at the generation it was paused at.
    const offer = await reloadToOffer(page);
    assert.match(offer, new RegExp(`generation ${kept.generation}\\b.*fingerprint ${kept.fingerprint}`),
      `the reload offers the run that was kept ("${offer}")`);
    await page.getByRole('button', { name: 'Resume', exact: true }).click();

    // Agreed, the link replaces the run, and the saved copy goes with it (as after Reset).
    await page.evaluate((h) => { location.hash = h; }, other);
    assert.equal(await asked(page), true, 'the resumed run is not replaced without asking either');
    await answer(page, 'discard');
    const opened = await settledStatus(page);
    assert.equal(opened.generation, -1, 'the link\'s run is new');
    assert.equal(await page.locator('#param-seed').inputValue(), '7', 'and has the link\'s seed');
    assert.match(await hashOf(page), /^#seed=7&/, 'the address names it');
    assert.equal(await saved(page), null, 'the discarded run\'s saved copy is gone');

    // A run with nothing evaluated is replaced by a link without a question.
    await page.evaluate((h) => { location.hash = h; }, runHash({ ...LONG, seed: 8 }));
    await page.waitForFunction(() => document.getElementById('param-seed').value === '8', null, { timeout: 3_000 });
    assert.equal(await page.locator('#confirm-reset').isVisible(), false, 'nothing to lose, nothing asked');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Start while the resume offer is unanswered asks before the saved run goes; the new run is then saved', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    await stepTo(page, 2);
    const offer = await reloadToOffer(page); // the reload saved it
    assert.match(offer, /generation 2\b/);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    assert.equal(await asked(page), true, 'Start on a new run asks while a saved run waits for an answer');
    const text = await answer(page, 'keep');
    assert.match(text, /saved run.*generation 2\b/i, `the question names the saved run ("${text}")`);
    const still = await settledStatus(page);
    assert.equal(still.generation, -1, '"Keep it": the new run has not started');
    assert.equal(await page.locator('#resume').isVisible(), true, 'and the offer is still there');

    await page.getByRole('button', { name: 'Start', exact: true }).click();
    assert.equal(await asked(page), true);
    await answer(page, 'discard');
    assert.equal(await page.locator('#resume').isVisible(), false, 'agreed, the offer is answered');
    await waitGeneration(page, 4, { timeout: 20_000 });
    const ran = await pause(page);
    const again = await reloadToOffer(page);
    assert.match(again, new RegExp(`generation ${ran.generation}\\b.*fingerprint ${ran.fingerprint}`),
      `a reload offers the new run, which was saved ("${again}")`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a save that fails (storage full) is said at the time, and a reload says the offered save is older', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const first = await runTo(page, 2);
    assert.ok(await saved(page), 'the paused run is saved');
    // Fill the rest of this origin's localStorage, so that the next (larger) save does not fit.
    const filled = await page.evaluate(() => {
      let chunk = 'x'.repeat(1 << 20);
      let i = 0;
      while (chunk.length > 0) {
        try { localStorage.setItem(`filler-${i}`, chunk); i += 1; } catch { chunk = chunk.slice(0, chunk.length >> 1); }
      }
      return i;
    });
    assert.ok(filled > 0);
    const reached = await runTo(page, first.generation + 3); // this save fails
    await page.locator('#notice').waitFor({ state: 'visible', timeout: 5_000 });
    const notice = (await page.locator('#notice-text').textContent()).trim();
    await screenshot(page, 'run-loss-save-failed');
    assert.match(notice, /could not be saved/i, `the page says saving failed ("${notice}")`);
    assert.match(notice, new RegExp(`generation ${first.generation}\\b`), 'and which generation the saved copy holds');

    const offer = await reloadToOffer(page);
    await screenshot(page, 'run-loss-stale-offer');
    assert.match(offer, new RegExp(`generation ${first.generation}\\b`), `the offer is the older save ("${offer}")`);
    assert.match(offer, /could not be saved/i, 'it says the run went on but could not be saved');
    assert.match(offer, new RegExp(`generation ${reached.generation}\\b`), 'and how far the run went');
    assert.ok(errors.every((e) => /quota|setItem/i.test(e)), `no errors but the storage's own (${errors})`);
  } finally {
    await context.close();
  }
});

test('with only the run refused by the storage, the note of the failed save stays in localStorage: a new tab says it too', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    const first = await runTo(page, 2);
    // From now on the browser refuses the run (as a full storage would), and only the run.
    await page.evaluate((k) => {
      const setItem = Storage.prototype.setItem;
      Storage.prototype.setItem = function guarded(key, value) {
        if (key === k) throw new DOMException(`Setting the value of '${k}' exceeded the quota.`, 'QuotaExceededError');
        return setItem.call(this, key, value);
      };
    }, KEY);
    const reached = await runTo(page, first.generation + 2);
    assert.match(await page.locator('#notice-text').textContent(), /could not be saved.*storage for this page is full/i);
    // A new tab (no sessionStorage of its own) is told as well.
    const tab = await context.newPage();
    await tab.goto(env.base + runHash(LONG));
    await tab.locator('#resume').waitFor({ state: 'visible', timeout: 20_000 });
    const offer = (await tab.locator('#resume-text').textContent()).trim();
    assert.match(offer, new RegExp(`generation ${first.generation}\\b.*went on to trial 1, generation ${reached.generation}\\b.*could not be saved`),
      `the new tab's offer says its save is older ("${offer}")`);
    await tab.close();
    assert.deepEqual(errors, []);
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
