// defects.test.mjs: one test per defect found in a classroom (issue 10, item 3), each failing before its fix:
// (a) Play before any evolution no longer leaves the arena stuck on "nothing has been evaluated"; (b) hand-edited
// policy cells are marked; (c) the page does not shift while a run evaluates its fixed starts; (d) Space starts and
// pauses after a click on Step or on a policy cell; (e) an evaluation's result goes when another predator is
// chosen; (f) a resumed finished run does not say "Press Start"; (g) Start while the resume offer is shown starts a
// run beside it, and Resume then asks before replacing that one (run-loss.test.mjs has the rest); (i) the key hint is not shown on phones;
// (j) the speeds give different rates. (h), the generation list's groups, is in replay-lists.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, waitGeneration, settledStatus, stepTo, waitIdle, readStatus, waitPaused, chooseGeneration,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const LONG = { ...SMALL, generations: 300 };
const startLabel = (page) => page.locator('#start').textContent().then((t) => t.trim());

test('(a) Play before any evolution, then Start: the arena follows the evolution', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    // Whatever Play does with nothing to play, it must not leave the arena on the still picture.
    await page.locator('#replay-play').click({ force: true, timeout: 2_000 }).catch(() => {});
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 6, { timeout: 20_000 });
    await page.waitForTimeout(300);
    const seen = await page.evaluate(() => ({
      follow: document.getElementById('follow').checked,
      caption: document.getElementById('arena-caption').textContent,
    }));
    assert.equal(seen.follow, true, '"Follow the evolution" is still ticked');
    assert.doesNotMatch(seen.caption, /nothing has been evaluated/i, `the arena shows an evolved predator (caption: "${seen.caption}")`);
    assert.match(seen.caption, /generation \d+/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(b) a cell changed by hand is marked (a dashed border the unchanged cells do not have)', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    await stepTo(page, 0);
    await page.locator('#cell-12').click();
    const styles = await page.evaluate(() => ['cell-12', 'cell-13'].map((id) => {
      const b = document.getElementById(id);
      const cs = getComputedStyle(b);
      return { edited: b.classList.contains('edited'), style: cs.borderTopStyle, colour: cs.borderTopColor };
    }));
    assert.equal(styles[0].edited, true, 'the changed cell has the class "edited"');
    assert.equal(styles[0].style, 'dashed', `and a dashed border (got ${styles[0].style})`);
    assert.notEqual(styles[1].style, 'dashed', 'an unchanged cell has none');
    assert.notEqual(styles[0].colour, styles[1].colour, 'and its border has a colour of its own');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(c) at 1280 px nothing shifts while a run evaluates its fixed starts: cumulative layout shift < 0.1 over 10 s', { timeout: 90_000 }, async () => {
  const { context, page, errors } = await openApp(env, '#seed=3', { viewport: { width: 1280, height: 720 } });
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 1, { timeout: 20_000 });
    const { cls, shifts, lines } = await page.evaluate(() => new Promise((resolve) => {
      let sum = 0;
      const shifts = [];
      const status = document.getElementById('status');
      const line = parseFloat(getComputedStyle(status).lineHeight) || 20;
      const lines = new Set();
      const observer = new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          if (e.hadRecentInput) continue;
          sum += e.value;
          shifts.push(`${e.value.toFixed(4)}: ${e.sources.map((s) => s.node?.id || s.node?.className || s.node?.nodeName).join(', ')}`);
        }
      });
      observer.observe({ type: 'layout-shift', buffered: false });
      const sample = setInterval(() => lines.add(Math.round(status.getBoundingClientRect().height / line)), 50);
      // At least 10 s, and until generation 11 (past generation 10's fixed evaluation) on a slow machine.
      const t0 = performance.now();
      const done = setInterval(() => {
        const g = Number(/Generation (\d+)/.exec(document.getElementById('status-generation').textContent)?.[1] ?? 0);
        if (performance.now() - t0 < 10_000 || (g < 11 && performance.now() - t0 < 40_000)) return;
        clearInterval(done); observer.disconnect(); clearInterval(sample);
        resolve({ cls: sum, shifts, lines: [...lines] });
      }, 100);
    }));
    assert.deepEqual(lines, [1], 'the status line stays on one line');
    assert.ok(cls < 0.1, `cumulative layout shift ${cls.toFixed(4)} < 0.1 (${shifts.slice(0, 8).join('; ')})`);
    const s = await readStatus(page);
    assert.ok(s.generation >= 10, `the run went through fixed evaluations meanwhile (generation ${s.generation})`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(d) Space starts and pauses after a click on Step or on a policy cell (it does not press them again)', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await waitGeneration(page, 0, { timeout: 10_000 });
    await waitIdle(page);
    const stepped = await settledStatus(page);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.getElementById('start').textContent.trim() === 'Pause', null, { timeout: 10_000 }).catch(() => {});
    assert.equal(await startLabel(page), 'Pause', 'Space after clicking Step starts the run');
    await page.keyboard.press('Space');
    await waitPaused(page);
    const paused = await settledStatus(page);
    assert.ok(paused.generation >= stepped.generation, 'and Space pauses it again');

    const before = await page.locator('#cell-20').getAttribute('aria-label');
    await page.locator('#cell-20').click();
    const clicked = await page.locator('#cell-20').getAttribute('aria-label');
    assert.notEqual(clicked, before, 'the click changed the cell');
    await page.keyboard.press('Space');
    await page.waitForFunction(() => document.getElementById('start').textContent.trim() === 'Pause', null, { timeout: 10_000 }).catch(() => {});
    assert.equal(await startLabel(page), 'Pause', 'Space after clicking a cell starts the run');
    await page.keyboard.press('Space');
    await waitPaused(page);
    // The edited predator stays in view while the run goes on (it is no longer following).
    const after = await page.locator('#cell-20').getAttribute('aria-label');
    assert.equal(after.split(':')[1].split(';')[0], clicked.split(':')[1].split(';')[0], 'and does not change the cell again');

    // Keyboard users still press a focused button with Space.
    await page.locator('#replay-back').click(); // pauses the replay
    await page.keyboard.press('Tab'); // to "Next step", with the keyboard
    const frame = await page.locator('#replay-scrub').inputValue();
    await page.keyboard.press('Space');
    await page.waitForFunction((f) => Number(document.getElementById('replay-scrub').value) === f + 1, Number(frame), { timeout: 10_000 }).catch(() => {});
    assert.equal(Number(await page.locator('#replay-scrub').inputValue()), Number(frame) + 1, 'Space on a button reached by the keyboard presses it');
    assert.equal(await startLabel(page), 'Start');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(e) the result of "Evaluate on the fixed starts" goes when another predator is chosen', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    await stepTo(page, 2);
    await chooseGeneration(page, 2);
    await page.getByRole('button', { name: 'Evaluate on the fixed starts' }).click();
    const shown = (await page.locator('#policy-score').textContent()).trim();
    assert.match(shown, /fitness/, `the evaluation is shown (${shown})`);
    await chooseGeneration(page, 0);
    const after = (await page.locator('#policy-score').textContent()).trim();
    assert.equal(after, '', `after choosing generation 0 the result for generation 2 is gone (got "${after}")`);
    await page.getByRole('button', { name: 'Evaluate on the fixed starts' }).click();
    assert.match(await page.locator('#policy-score').textContent(), /fitness/);
    await page.locator('#cell-3').click();
    assert.equal((await page.locator('#policy-score').textContent()).trim(), '', 'and when the predator is edited');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

/** Accepts the resume offer after a reload. */
async function reloadAndOffer(page) {
  await page.reload();
  await page.waitForFunction(() => document.getElementById('loading')?.hidden === true, null, { timeout: 20_000 });
  await page.locator('#resume').waitFor({ state: 'visible', timeout: 10_000 });
}

test('(f) a resumed finished run does not say "Press Start to continue" while Start is disabled', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 3, trials: 1 }));
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 20_000 });
    await reloadAndOffer(page);
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    await page.locator('#share-status').waitFor({ state: 'visible', timeout: 5_000 });
    const said = await page.locator('#share-status').textContent();
    assert.equal(await page.locator('#start').isDisabled(), true, 'a finished run cannot be started');
    assert.doesNotMatch(said, /Press Start/i, `so the page does not ask for it (said "${said}")`);
    assert.match(said, /finished/i, 'it says the run is finished');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(g) Start while the resume offer is shown starts a new run beside it; Resume then asks first, and resumes the saved run', async () => {
  const { context, page, errors } = await openApp(env, runHash(LONG));
  try {
    await stepTo(page, 1);
    await reloadAndOffer(page);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    const dialog = page.locator('#confirm-reset');
    await dialog.waitFor({ state: 'visible', timeout: 2_000 }).catch(() => {});
    assert.equal(await dialog.isVisible(), false, 'Start asks nothing: the saved run is kept beside the new one');
    await waitGeneration(page, 2, { timeout: 20_000 });
    assert.equal(await page.locator('#resume').isVisible(), true, 'and is still offered');
    // A run is in progress now, so Resume asks before replacing it; "Keep it" keeps both.
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    await dialog.waitFor({ state: 'visible', timeout: 3_000 });
    await page.locator('#confirm-keep').click();
    await dialog.waitFor({ state: 'hidden', timeout: 3_000 });
    assert.equal(await page.locator('#resume').isVisible(), true, '"Keep it": the saved run is still offered');
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    await dialog.waitFor({ state: 'visible', timeout: 3_000 });
    await page.locator('#confirm-discard').click();
    await page.locator('#resume').waitFor({ state: 'hidden', timeout: 5_000 });
    const resumed = await settledStatus(page);
    assert.equal(resumed.generation, 1, 'the saved run is resumed');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('(i) the Space/N/R key hint is not shown on a phone', async () => {
  const context = await env.browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
  try {
    const { page, errors } = await openApp(env, '', { context });
    assert.equal(await page.locator('.keys').isVisible(), false, 'no key hint on a touch screen');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const desk = await openApp(env, '', { viewport: { width: 1280, height: 720 } });
  try {
    assert.equal(await desk.page.locator('.keys').isVisible(), true, 'the hint is shown on a desktop');
  } finally {
    await desk.context.close();
  }
});

test('(j) speeds 1, 2, 5 and "As fast as possible" give visibly different rates (paper settings)', { timeout: 120_000 }, async () => {
  const rates = {};
  for (const speed of ['1', '2', '5', 'max']) {
    const { context, page, errors } = await openApp(env, '#seed=4');
    try {
      await page.selectOption('#speed', speed);
      await page.getByRole('button', { name: 'Start', exact: true }).click();
      await waitGeneration(page, 0, { timeout: 20_000 });
      // Generations since the run began (at full speed a trial of 301 ends within the 4 s, and the count of the
      // next trial starts again from 0).
      const done = (st) => (st.trial - 1) * (st.generations + 1) + st.generation;
      const g0 = done(await readStatus(page));
      const t0 = Date.now();
      await page.waitForTimeout(4000);
      const g1 = done(await readStatus(page));
      rates[speed] = (g1 - g0) / ((Date.now() - t0) / 1000);
      assert.deepEqual(errors, []);
    } finally {
      await context.close();
    }
  }
  const text = Object.entries(rates).map(([k, v]) => `${k}: ${v.toFixed(1)}/s`).join(', ');
  assert.ok(rates['2'] >= 1.4 * rates['1'], `2 is faster than 1 (${text})`);
  assert.ok(rates['5'] >= 1.6 * rates['2'], `5 is faster than 2 (${text})`);
  assert.ok(rates.max >= 1.5 * rates['5'], `"As fast as possible" is faster than 5 (${text})`);
  assert.ok(rates['1'] >= 0.5 && rates['1'] <= 1.6, `speed 1 is about one generation a second (${text})`);
});
