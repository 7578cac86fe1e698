// run-whole.test.mjs: the run as a whole. A progress bar counts the whole experiment (trials × generations, the
// fixed evaluations included) and says how long the rest should take; at the end of each trial and of the run a
// card sums it up (generation 0 and 50, 170 → last, the best capture rate, the running time, the best predator with
// one click to replay it and one to share it); Figure 5 has a text alternative that states its numbers.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, SMALL, screenshot, waitGeneration } from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Episodes of one whole trial of `p`, counted independently of the page: own starts every generation, fixed ones every fixed_interval-th and the last. */
function trialEpisodes(p) {
  let n = 0;
  for (let g = 0; g <= p.generations; g++) {
    n += p.population * (p.starts_per_generation + (g % p.fixed_interval === 0 || g === p.generations ? p.fixed_positions : 0));
  }
  return n;
}

const progress = (page) => page.evaluate(() => ({
  value: Number(document.getElementById('run-progress').value),
  text: document.getElementById('run-progress-text').textContent,
  status: window.predatorApp.run.status(),
}));

test('the progress bar counts the whole experiment, fixed evaluations included, with the time left', { timeout: 60_000 }, async () => {
  const params = { ...SMALL, generations: 40 };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    const p0 = await progress(page);
    assert.equal(p0.value, 0);
    assert.equal(p0.status.work_total, params.trials * trialEpisodes(params), 'the whole experiment in episodes');
    assert.match(p0.text, /^0% of the experiment · 2 × 41 generations$/);
    await page.selectOption('#speed', '10');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitGeneration(page, 20, { timeout: 20_000 });
    const p1 = await progress(page);
    assert.ok(p1.value > 0 && p1.value < 0.5, `part of trial 1 is done (${p1.value})`);
    // Within a refresh (100 ms, one generation at this speed, three with a fixed evaluation) of the work done.
    assert.ok(Math.abs(p1.value - p1.status.work_done / p1.status.work_total) < 0.05, 'the bar shows the work done');
    // Generations 0…19 done (or a little more): the share of trial 1's work they are.
    let done = 0;
    for (let g = 0; g < p1.status.current_generation; g++) {
      done += params.population * (params.starts_per_generation + (g % params.fixed_interval === 0 ? params.fixed_positions : 0));
    }
    assert.ok(p1.status.work_done >= done, `at least generations 0–${p1.status.current_generation - 1} are counted (${p1.status.work_done} ≥ ${done})`);
    assert.match(p1.text, /about (\d+ min )?\d+ s left/, `the time left is shown (${p1.text})`);
    const left = /about (?:(\d+) min )?(\d+) s left/.exec(p1.text);
    const seconds = Number(left[1] ?? 0) * 60 + Number(left[2]);
    // At 10 generations a second, 82 − 21 generations are about 6 s away.
    assert.ok(seconds >= 3 && seconds <= 12, `and it is about right (${seconds} s for ~${82 - p1.status.current_generation} generations at 10/s)`);
    await page.selectOption('#speed', 'max');
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
    const p2 = await progress(page);
    assert.equal(p2.value, 1, 'the bar is full at the end');
    assert.match(p2.text, /100% of the experiment .* finished after/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a card sums up each trial and the run, and replays or shares the best predator in one click', { timeout: 60_000 }, async () => {
  const params = { ...SMALL, generations: 30 };
  const { context, page, errors } = await openApp(env, runHash(params));
  try {
    const card = page.locator('#summary');
    assert.equal(await card.isVisible(), false, 'no card before a trial ends');
    // The page looks for a trial's best predator a few predators a task (www/summary-card.js), not in one call of
    // Run.summary(…, true), which at the paper's settings took 40–100 ms at a trial's end.
    await page.evaluate(() => {
      const proto = Object.getPrototypeOf(window.predatorApp.run);
      const summary = proto.summary;
      window.__bestInOneCall = 0;
      proto.summary = function counted(trials, findBest) {
        if (findBest) window.__bestInOneCall += 1;
        return summary.call(this, trials, findBest);
      };
    });
    await page.selectOption('#speed', '30');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await card.waitFor({ state: 'visible', timeout: 20_000 });
    assert.match(await page.locator('#summary-title').textContent(), /^Trial 1 of 2 is finished$/);
    const rows = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#summary-list dt')]
      .map((dt) => [dt.textContent, dt.nextElementSibling.textContent])));
    const g0 = await page.evaluate(() => window.predatorApp.run.summary(Uint32Array.of(0), false).start.mean);
    assert.match(rows['Generation 0'], new RegExp(`^${g0.toFixed(1)} mean fitness`), `generation 0's fixed mean (${rows['Generation 0']})`);
    // A run of 30 generations has no generation 50 nor 170: the card leaves those rows out.
    assert.equal(rows['Generation 50'], undefined, 'a short run has no generation 50 row');
    assert.equal(Object.keys(rows).some((k) => k.startsWith('Generation 170')), false, 'nor a 170 → end row');
    assert.match(rows['Highest capture rate'], /%/);
    assert.match(rows['Running time'], /\d+ s/);
    assert.match(rows['Fittest predator'], /^trial 1, generation \d+: fitness \d+\.\d, captures in/);
    assert.equal(await page.evaluate(() => window.__bestInOneCall), 0, 'the best predator was looked for in slices');
    // The same predator as Run.summary finds in one call (src/summary.rs): the first of the fittest.
    const one = await page.evaluate(() => window.predatorApp.run.summary(Uint32Array.of(0), true).best);
    assert.match(rows['Fittest predator'], new RegExp(`^trial 1, generation ${one.generation}: fitness ${one.fitness.toFixed(1)}, captures in`));
    await screenshot(page, 'summary-trial');

    await page.waitForFunction(() => /The run is finished/.test(document.getElementById('summary-title').textContent), null, { timeout: 30_000 });
    await screenshot(page, 'summary-run');
    const best = await page.evaluate(() => {
      const run = window.predatorApp.run;
      const bests = [0, 1].map((k) => run.summary(Uint32Array.of(k), true).best);
      return bests.reduce((a, b) => (b.fitness > a.fitness ? b : a));
    });
    const text = await page.locator('#summary-list').textContent();
    assert.match(text, new RegExp(`trial ${best.trial + 1}, generation ${best.generation}:`), 'the run\'s best predator is the best of its trials\'');

    await page.getByRole('button', { name: 'Replay the best predator' }).click();
    const shown = await page.evaluate(() => {
      const s = window.predatorApp.store.state.shown;
      return { kind: s.kind, trial: s.trial, generation: s.generation, text: s.policy.text() };
    });
    assert.deepEqual(shown, { kind: 'best', trial: best.trial, generation: best.generation, text: best.chromosome }, 'one click replays it');
    await page.getByRole('button', { name: 'Share it' }).click();
    await page.waitForFunction(() => document.getElementById('share-output').value.includes('#c='), null, { timeout: 5_000 });
    const link = await page.locator('#share-output').inputValue();
    assert.ok(link.includes(`#c=${best.chromosome}`), `one click shares it (${link})`);
    assert.ok(link.includes(`seed=${42 + best.trial}`), 'in its trial\'s world');
    await page.getByRole('button', { name: 'Close' }).click();
    assert.equal(await card.isVisible(), false, 'Close puts the card away');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('Figure 5 has a text alternative stating its numbers, and a table of them', { timeout: 60_000 }, async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 12 }));
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
    await page.waitForTimeout(400); // the plot's next redraw
    const alt = await page.evaluate(() => {
      const canvas = document.getElementById('plot');
      const ids = canvas.getAttribute('aria-describedby').split(/\s+/);
      const numbers = window.predatorApp.run.summary(new Uint32Array(0), false);
      const history = JSON.parse(window.predatorApp.run.export_json()).trials.map((t) => t.history.filter((r) => r.fixed));
      return {
        described: ids.includes('plot-text'),
        text: document.getElementById('plot-text').textContent,
        rows: [...document.querySelectorAll('#plot-table tbody tr')].map((tr) => [...tr.children].map((c) => c.textContent)),
        head: [...document.querySelectorAll('#plot-table thead th')].map((c) => c.textContent),
        history: history.map((h) => h.map((r) => [r.generation, r.fixed.mean, r.fixed.capture_rate])),
        start: numbers.start.mean,
      };
    });
    assert.ok(alt.described, 'the canvas is described by the text');
    for (const [k, h] of alt.history.entries()) {
      const [g0, m0] = h[0];
      const [gl, ml] = h[h.length - 1];
      assert.ok(alt.text.includes(`trial ${k + 1}: ${m0.toFixed(1)} at generation ${g0}`), `the text states trial ${k + 1}'s first point (${alt.text})`);
      assert.ok(alt.text.includes(`${ml.toFixed(1)} at generation ${gl}`), `and its last one (generation ${gl})`);
    }
    assert.match(alt.text, /mean of the 2 trials: /);
    assert.deepEqual(alt.head, ['Generation', 'Trial 1', 'Trial 2', 'Mean']);
    assert.deepEqual(alt.rows.map((r) => Number(r[0])), alt.history[0].map((p) => p[0]), 'the table has a row per fixed evaluation');
    assert.equal(alt.rows[0][1], `${alt.history[0][0][1].toFixed(1)} (${(100 * alt.history[0][0][2]).toFixed(1)}%)`);
    assert.equal(alt.rows[0][3].split(' ')[0], alt.start.toFixed(1), 'and their mean');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
