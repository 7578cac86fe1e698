// replay-lists.test.mjs: the replay's generation list keeps up with a running evolution. It grows as
// generations are recorded (the page appends to it rather than rebuilding it), offers the paper's
// generations in a group of their own ("Described in the paper": 1, 50, 130, 270), then every
// generation in order in a second group, and a new trial gets a list of its own.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, settledStatus, waitGeneration, waitPaused } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** The values of a select's options, and of the selected one, and its groups: { label: values }. */
const optionsOf = (page, id) => page.evaluate((i) => {
  const s = document.getElementById(i);
  const groups = Object.fromEntries([...s.querySelectorAll('optgroup')].map((g) => [g.label, [...g.children].map((o) => o.value)]));
  return { values: [...s.options].map((o) => o.value), texts: [...s.options].map((o) => o.text), selected: s.value, groups };
}, id);

/** The number of generations a list of `values` holds (every generation is in the second group once). */
const generationsIn = (values) => values.length - [1, 50, 130, 270].filter((g) => values.includes(String(g))).length;

/** What the list of trial `trial` (0-based) should hold once it has `n` generations recorded. */
function expected(n) {
  const paper = [1, 50, 130, 270].filter((g) => g < n);
  const all = Array.from({ length: n }, (_, g) => g);
  return [...paper, ...all].map(String);
}

test('the generation list grows with the run, paper generations first, one list per trial', { timeout: 120_000 }, async () => {
  const params = { ...SMALL, generations: 60, fixed_positions: 4, fixed_interval: 20 };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    // 30 generations a second: about 2 s a trial, slow enough to watch the list grow.
    await page.selectOption('#speed', '30');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    // Watched a few times while it runs: the list always holds every generation recorded so far,
    // once each, in the order the page promises.
    let seen = 0;
    for (const g of [5, 30, 55]) {
      await waitGeneration(page, g, { timeout: 60_000 });
      await page.evaluate(() => window.predatorApp.replay.refreshLists());
      const { values, groups } = await optionsOf(page, 'replay-generation');
      const n = generationsIn(values);
      assert.ok(n >= seen, `the list does not shrink (${seen} → ${n})`);
      assert.deepEqual(values, expected(n), `with ${n} generations recorded the list is the paper's first, then every one in order`);
      assert.deepEqual(Object.keys(groups), n > 1 ? ['Described in the paper', 'Every generation'] : ['Every generation'],
        'the paper\'s generations are a group of their own');
      assert.deepEqual(groups['Every generation'], Array.from({ length: n }, (_, g) => String(g)), 'the second group reads 0, 1, 2, … in order');
      seen = n;
    }
    // Into trial 2: its own list, which starts again.
    await waitGeneration(page, 3, { trial: 2, timeout: 60_000 });
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    await waitPaused(page);
    const paused = await settledStatus(page);
    assert.equal(paused.trial, 2);
    await page.selectOption('#replay-trial', '1');
    const second = await optionsOf(page, 'replay-generation');
    const n2 = generationsIn(second.values);
    assert.deepEqual(second.values, expected(n2), 'trial 2 lists its own generations');
    assert.ok(n2 >= paused.generation + 1 && n2 < 60, `trial 2 has its ${n2} generations, not trial 1's`);
    await page.selectOption('#replay-trial', '0');
    const first = await optionsOf(page, 'replay-generation');
    assert.deepEqual(first.values, expected(61), 'trial 1 lists all its 61 generations');
    assert.equal(first.texts[0], '1 (paper)');
    assert.equal(first.texts[1], '50 (paper)');
    assert.deepEqual(first.groups['Described in the paper'], ['1', '50'], 'the paper group holds 1 and 50 (the run has 60 generations)');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
