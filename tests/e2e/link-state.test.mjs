// link-state.test.mjs: the link is the state. Opening a link keeps its fragment in the address bar, and the address
// bar follows what the page shows (history.replaceState, no new history entries): the predator chosen, its start,
// an edit, presentation mode; following the evolution gives the run's link back. Reloading that address opens the
// page as it was.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, knownChromosome, stepTo, policyDigits, chooseGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const hashOf = (page) => page.evaluate(() => decodeURIComponent(location.hash));
const historyLength = (page) => page.evaluate(() => history.length);

test('a predator link stays in the address bar and follows the start, an edit and presentation mode', async () => {
  const digits = knownChromosome();
  const { context, page, errors } = await openApp(env, `#c=${digits}&start=2`);
  try {
    assert.equal(await hashOf(page), `#c=${digits}&start=2`, 'the link opened stays in the address bar');
    const entries = await historyLength(page);
    await page.selectOption('#replay-start', '5');
    assert.equal(await hashOf(page), `#c=${digits}&start=5`, 'another start is in the link');
    await page.locator('h1').click();
    await page.keyboard.press('p');
    assert.equal(await hashOf(page), `#c=${digits}&start=5&present`, 'presentation mode is in the link');
    await page.keyboard.press('Escape');
    assert.equal(await hashOf(page), `#c=${digits}&start=5`);
    await page.locator('#cell-0').click();
    const edited = await policyDigits(page);
    assert.notEqual(edited, digits);
    assert.equal(await hashOf(page), `#c=${edited}&start=5`, 'an edited predator is in the link');
    assert.equal(await historyLength(page), entries, 'the history gets no new entries (the address is replaced)');

    // The address is the state: reloading it opens the same predator from the same start.
    await page.reload();
    await page.waitForFunction(() => !document.getElementById('start').disabled);
    assert.equal(await policyDigits(page), edited, 'reloading shows the edited predator');
    assert.match(await page.locator('#arena-caption').textContent(), /fixed start 5 of 100/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a run link stays; choosing a generation gives its predator\'s link, following the evolution the run\'s again', async () => {
  const params = { ...SMALL, generations: 300 };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    const run = await hashOf(page);
    // (generations=300 is the paper's, which a link does not name.)
    for (const [k, v] of Object.entries(SMALL).filter(([k]) => k !== 'generations')) {
      assert.ok(run.includes(`${k}=${v}`), `the run link keeps ${k}=${v} (${run})`);
    }
    await stepTo(page, 2);
    assert.equal(await hashOf(page), run, 'following the evolution, the link is the run\'s');
    await chooseGeneration(page, 1);
    const chosen = await page.evaluate(() => window.predatorApp.run.best_policy(0, 1).text());
    const hash = await hashOf(page);
    assert.ok(hash.startsWith(`#c=${chosen}&start=`), `the chosen generation's best is in the link (${hash})`);
    assert.ok(hash.includes('seed=42') && hash.includes('population=24'), 'in its trial\'s world');
    await page.locator('#follow').check();
    assert.equal(await hashOf(page), run, 'following again gives the run\'s link back');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a link to a run\'s generation keeps its name: the page that opens it says "generation 4, trial 1"', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, seed: 42 }));
  let hash;
  try {
    await stepTo(page, 5);
    // Generation 4's best, as the generation list or the summary's card chooses it.
    await page.evaluate(() => {
      const { store, replay } = window.predatorApp;
      store.actions.showBest({ trial: 0, generation: 4, start: { fixed: 2 }, ...replay.pairOf(0, 4) });
    });
    hash = await hashOf(page);
    assert.match(hash, /&generation=4&trial=1/, `the link says whose best it is (${hash})`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
  const opened = await openApp(env, hash);
  try {
    const seen = await opened.page.evaluate(() => ({
      caption: document.getElementById('arena-caption').textContent, origin: document.getElementById('policy-origin').textContent,
    }));
    assert.match(seen.caption, /generation 4, trial 1/, `the caption keeps the name (${seen.caption})`);
    assert.match(seen.origin, /generation 4, trial 1/, `and so does the table's heading (${seen.origin})`);
    assert.doesNotMatch(seen.caption, /shared by a link/);
    assert.deepEqual(opened.errors, []);
  } finally {
    await opened.context.close();
  }
});

test('the paper\'s settings need no link; presentation mode alone is #present', async () => {
  const { context, page, errors } = await openApp(env, '');
  try {
    assert.equal(await hashOf(page), '');
    await page.getByRole('button', { name: 'Present', exact: true }).click();
    assert.equal(await hashOf(page), '#present');
    await page.keyboard.press('Escape');
    assert.equal(await hashOf(page), '');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
