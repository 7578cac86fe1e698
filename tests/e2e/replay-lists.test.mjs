// replay-lists.test.mjs: the replay's generation keeps up with a running evolution. Its number and slider run from 0
// to the last generation recorded and grow as generations are recorded; the paper's generations the trial has
// (1, 50, 130, 270) are offered as quick choices beside them; a new trial gets a range of its own. A run of 100,000
// generations is a number to type, not 100,005 options to build (open-large.test.mjs), and the control is used by
// keyboard: the slider's arrow keys replay the next generation.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  setup, openApp, runHash, SMALL, settledStatus, waitGeneration, waitPaused, generationChoices, chooseGeneration,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** The paper's generations a trial of `n` recorded generations offers. */
const paperOf = (n) => [1, 50, 130, 270].filter((g) => g < n);

/** The generation the replay shows (its caption's number), once it says one. */
const shownGeneration = (page) => page.evaluate(() => window.predatorApp.store.state.shown.generation);

test('the generation grows with the run, the paper\'s first as quick choices, a range per trial', { timeout: 120_000 }, async () => {
  const params = { ...SMALL, generations: 60, fixed_positions: 4, fixed_interval: 20 };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    // 30 generations a second: about 2 s a trial, slow enough to watch the range grow.
    await page.selectOption('#speed', '30');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    let seen = 0;
    for (const g of [5, 30, 55]) {
      await waitGeneration(page, g, { timeout: 60_000 });
      await page.evaluate(() => window.predatorApp.replay.refreshLists());
      const c = await generationChoices(page);
      const n = c.max + 1;
      assert.ok(n >= seen, `the range does not shrink (${seen} → ${n})`);
      assert.ok(n >= g, `with generation ${g} recorded the range reaches it (0 to ${c.max})`);
      assert.equal(c.min, 0);
      assert.equal(c.disabled, false);
      assert.deepEqual(c.paper, paperOf(n), `with ${n} generations recorded the quick choices are the paper's it has`);
      seen = n;
    }
    // Into trial 2: its own range, which starts again.
    await waitGeneration(page, 3, { trial: 2, timeout: 60_000 });
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    await waitPaused(page);
    const paused = await settledStatus(page);
    assert.equal(paused.trial, 2);
    await page.selectOption('#replay-trial', '1');
    const second = await generationChoices(page);
    assert.ok(second.max >= paused.generation && second.max < 60, `trial 2 has its ${second.max + 1} generations, not trial 1's`);
    await page.selectOption('#replay-trial', '0');
    const first = await generationChoices(page);
    assert.equal(first.max, 60, 'trial 1 offers all its 61 generations');
    assert.deepEqual(first.paper, [1, 50], 'the quick choices are 1 and 50 (the run has 60 generations)');
    assert.equal(await page.locator('#replay-generation-range').textContent(), '0 to 60');

    // A quick choice replays the paper's generation, and says it is the one shown.
    await page.getByRole('group', { name: 'In the paper:' }).getByRole('button', { name: '50' }).click();
    await page.waitForFunction(() => window.predatorApp.store.state.shown.generation === 50, null, { timeout: 5_000 });
    assert.equal(await page.locator('#replay-generation').inputValue(), '50');
    assert.equal(await page.locator('#replay-generation-paper button[data-generation="50"]').getAttribute('aria-pressed'), 'true');
    // By keyboard: the slider's arrow key replays the next generation; a typed number out of range is brought into it.
    await page.locator('#replay-generation-slider').focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.predatorApp.store.state.shown.generation === 51, null, { timeout: 5_000 });
    assert.equal(await page.locator('#replay-generation').inputValue(), '51', 'the number follows the slider');
    await chooseGeneration(page, 999);
    await page.waitForFunction(() => window.predatorApp.store.state.shown.generation === 60, null, { timeout: 5_000 });
    assert.equal(await page.locator('#replay-generation').inputValue(), '60', 'past the last, the last');
    assert.equal(await page.locator('#replay-generation-slider').inputValue(), '60');
    assert.equal(await shownGeneration(page), 60);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
