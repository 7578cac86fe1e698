// frames.test.mjs: the page keeps its frames short (issue 11): following the evolution, a new predator's policy table
// (the costliest layout of the page) is filled a frame or more after its episode is loaded, not in the same frame as
// the arena's first draw of it; a predator a person chooses shows its table at once.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, waitGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** The policy table as it reads: each cell's visible word and its visit count ("visited N times"). */
const table = (page) => page.evaluate(() => [...document.querySelectorAll('#policy-table button.cell')]
  .map((b) => `${b.querySelector('.word').textContent}:${/visited (once|\d+ times)/.exec(b.getAttribute('aria-label'))?.[1] ?? '-'}`));

/** What the table should read for the shown predator and its episode. */
const expected = (page) => page.evaluate(() => {
  const app = window.predatorApp;
  const blocks = app.store.state.shown.policy.blocks();
  const visits = app.replay.player().replay().visits(false);
  const words = ['Fwd', 'Back', 'R-Fwd', 'L-Fwd', 'Rot R', 'Rot L', 'Bk R', 'Bk L'];
  return [...blocks].map((c, s) => `${words[c]}:${visits[s] === 1 ? 'once' : `${visits[s]} times`}`);
});

const frames = (page, n) => page.evaluate((k) => new Promise((r) => {
  let i = 0; const f = () => (++i >= k ? r() : requestAnimationFrame(f)); requestAnimationFrame(f);
}), n);

test('following the evolution, the next predator\'s table is filled after its episode starts, within a few frames', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }));
  try {
    await page.click('#step');
    await waitGeneration(page, 0, { timeout: 20_000 });
    await frames(page, 10);
    assert.deepEqual(await table(page), await expected(page), 'the table shows the followed predator');
    // The next episode (another fixed start: other visits), in one task: the arena has it, the table not yet.
    const [before, now, want] = await page.evaluate(() => {
      const read = () => [...document.querySelectorAll('#policy-table button.cell')].map((b) => b.getAttribute('aria-label'));
      const b = read();
      window.predatorApp.replay.followNext();
      return [b, read(), window.predatorApp.store.state.shown.start.fixed];
    });
    assert.equal(want, 2, 'the next episode is from fixed start 2');
    assert.deepEqual(now, before, 'in the frame the episode is loaded, the table is not yet redone');
    await frames(page, 6); // at most MAX_DEFER (4) frames late
    assert.deepEqual(await table(page), await expected(page), 'a few frames later it shows the new episode\'s visits');
    // A predator a person chooses (the replay lists) shows its table at once.
    await page.selectOption('#replay-start', '3');
    assert.deepEqual(await table(page), await expected(page));
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
