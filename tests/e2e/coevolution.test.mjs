// coevolution.test.mjs: beyond the paper in the page (docs/model.md section 10). The mode choice runs a prey
// population against a fixed predator, and a co-evolution, in the page's Web Workers, to the same fingerprint as
// `cga evolve-prey` and `cga coevolve` print for the same seed and settings (and the golden values of
// tests/evolve_prey.rs and tests/coevolution.rs); the arena replays the pair of any generation, with the prey's table;
// a prey chromosome replayed in the page gives the same episode, step for step, as `cga replay --prey`; the CIAO matrix
// grows live and a cell replays its pair; the links carry the mode and the pair and round-trip.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openApp, runHash, settledStatus, runCga, stepTo, chooseGeneration } from './helpers.mjs';

/** tests/common/mod.rs: `small()` (2 trials of 5 generations), seed 3, the Figure 4 predator. */
const SMALL = { population: 16, generations: 5, starts_per_generation: 3, fixed_positions: 5, trials: 2 };
const SEED = 3;
const FIGURE_4 = '1573146157314615731461573146157314615731461573146157314615731461';
/** tests/evolve_prey.rs `GOLDEN_PREY`, tests/coevolution.rs `GOLDEN_COEVOLUTION`. */
const GOLDEN_PREY = 'cacc44284553621c';
const GOLDEN_COEVOLUTION = '913a641afe183ac9';
/** The CLI's flags for SMALL. */
const cliFlags = () => ['--seed', String(SEED), '--trials', String(SMALL.trials), '--generations', String(SMALL.generations),
  ...Object.entries(SMALL).filter(([k]) => k !== 'trials' && k !== 'generations').flatMap(([k, v]) => ['--set', `${k}=${v}`])];
const fingerprintOf = (stdout) => /^fingerprint ([0-9a-f]{16})$/m.exec(stdout)?.[1];

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/**
 * Runs the page's run to its end with Start at "As fast as possible", where its workers evolve whole trials
 * (www/trial-pool.js); resolves to its settled status.
 */
async function runToEnd(page) {
  await page.selectOption('#speed', 'max');
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 120_000 });
  const { trials, workers } = await page.evaluate(() => window.predatorApp.evolver.stats());
  assert.ok(trials.adopted >= 1, `the workers evolved whole trials, and the run took their states in (${JSON.stringify(trials)})`);
  if (workers > SMALL.trials) assert.ok(trials.sharedPhases > 0, `the workers without a trial helped (${JSON.stringify(trials)})`);
  return settledStatus(page);
}

test('a prey run chosen in the page (against a link\'s predator) gives the fingerprint of `cga evolve-prey`', { timeout: 300_000 }, async () => {
  const out = await import('node:os').then((os) => os.tmpdir());
  const cli = runCga(['evolve-prey', '--against', FIGURE_4, ...cliFlags(), '--out', `${out}/cga-e2e-prey-${process.pid}`]);
  cli.catch(() => {});
  // Four workers for two trials: two evolve a trial each, the other two help them (www/trial-pool.js).
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, ...SMALL, workers: 4 }));
  try {
    assert.equal(await page.evaluate(() => window.predatorApp.evolver.inWorker()), true, 'the page evaluates in its workers');
    // The link's predator to evolve against: opened as a predator link, then chosen in the mode's list.
    await page.evaluate((c) => { location.hash = `#c=${c}`; }, FIGURE_4);
    await page.waitForFunction(() => [...document.getElementById('mode-against').options].some((o) => o.value === 'link'));
    assert.equal(await page.locator('#mode-against').isVisible(), false, 'the list of predators shows only for the prey');
    await page.selectOption('#mode', 'prey');
    await page.waitForFunction(() => window.predatorApp.run.status().mode === 'prey');
    const gallery = await page.evaluate(() => window.predatorApp.run.status().against);
    const checked = await page.locator('#mode-against option:checked').evaluate((o) => `${o.parentElement.label}: ${o.textContent}`);
    assert.match(checked, /The paper's predators .*: Generation 300$/, `the paper's champion by default (${checked})`);
    await page.selectOption('#mode-against', 'link');
    await page.waitForFunction((g) => window.predatorApp.run.status().against !== g, gallery);
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().against), FIGURE_4, 'the prey evolve against the link\'s predator');
    assert.match(await page.locator('#mode-note').textContent(), /The prey evolve against the predator of the link/);
    assert.equal(await page.locator('#param-population').inputValue(), '16', 'the parameters stay the link\'s');
    const done = await runToEnd(page);
    const printed = fingerprintOf(await cli);
    assert.equal(printed, GOLDEN_PREY, 'the CLI prints the golden prey fingerprint');
    assert.equal(done.fingerprint, printed, 'the page\'s prey run has the CLI\'s fingerprint');
    // The arena replays the fixed predator against the prey champion, and shows the prey's table.
    await chooseGeneration(page, 5);
    await page.waitForFunction(() => !document.getElementById('prey-panel').hidden);
    const pair = await page.evaluate(() => {
      const { shown, run } = window.predatorApp.store.state;
      const best = run.best_policy(shown.trial, 5);
      const r = { predator: shown.policy.text(), prey: shown.prey?.text(), best: best.text() };
      best.free();
      return r;
    });
    assert.equal(pair.predator, FIGURE_4, 'the predator is the fixed one');
    assert.equal(pair.prey, pair.best, 'the prey is the best of generation 5');
    // The prey's table: rows its sectors, columns its bands, the states that never occur greyed and saying why.
    const heads = await page.locator('#prey-table thead th').allTextContents();
    assert.deepEqual(heads.slice(1).map((h) => h.replace(/\u200b/g, '')), ['0–10', '10–20', '20–30', '30–40', '40–60', '60–90', '90–120', '120–150']);
    const rows = await page.locator('#prey-table tbody th').allTextContents();
    assert.deepEqual(rows, ['nothing', 'sonar 30°', 'sonar 90°', 'sonar 150°', 'sonar 210°', 'sonar 270°', 'sonar 330°', 'antenna']);
    assert.equal(await page.locator('#prey-table .cell.unreachable').count(), 14, 'states 1–7 and 57–63 are greyed');
    assert.match(await page.locator('#prey-cell-3').getAttribute('aria-label'), /never occurs: sector "nothing"/);
    assert.match(await page.locator('#prey-cell-60').getAttribute('aria-label'), /never occurs: an antenna/);
    assert.doesNotMatch(await page.locator('#prey-cell-8').getAttribute('aria-label'), /never occurs/);
    // Editing a prey cell changes the prey replayed, and only it.
    const before = pair.prey;
    await page.locator('#prey-cell-20').click();
    const edited = await page.evaluate(() => {
      const { shown } = window.predatorApp.store.state;
      return { kind: shown.kind, prey: shown.prey.text(), predator: shown.policy.text() };
    });
    assert.equal(edited.kind, 'edited');
    assert.equal(edited.predator, FIGURE_4);
    assert.equal(edited.prey.slice(0, 20) + edited.prey.slice(21), before.slice(0, 20) + before.slice(21));
    assert.equal(Number(edited.prey[20]), (Number(before[20]) + 1) % 8, 'cell 20 moved to the next movement');
    assert.equal(await page.locator('#prey-cell-20.edited').count(), 1, 'and is marked as changed by hand');
    assert.deepEqual(errors, [], 'no console errors');
  } finally {
    await context.close();
  }
});

test('a co-evolution in the page gives the fingerprint of `cga coevolve`, and its CIAO matrix grows and replays a pair', { timeout: 300_000 }, async () => {
  const out = await import('node:os').then((os) => os.tmpdir());
  const dir = `${out}/cga-e2e-co-${process.pid}`;
  const cli = runCga(['coevolve', ...cliFlags(), '--out', dir]);
  cli.catch(() => {});
  // Four workers for two trials: two evolve a trial each, the other two help them (www/trial-pool.js).
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, mode: 'coevolve', ...SMALL, workers: 4 }));
  try {
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().mode), 'coevolve', 'the link\'s mode=coevolve');
    assert.equal(await page.getByLabel('What evolves').inputValue(), 'coevolve', 'and the choice shows it');
    assert.equal(await page.locator('#ciao-panel').isHidden(), false, 'the CIAO matrix is shown');
    const done = await runToEnd(page);
    const printed = fingerprintOf(await cli);
    assert.equal(printed, GOLDEN_COEVOLUTION, 'the CLI prints the golden co-evolution fingerprint');
    assert.equal(done.fingerprint, printed, 'the page\'s co-evolution has the CLI\'s fingerprint');

    // The matrix of the last trial: every cell computed, and the same as the CLI's ciao.csv.
    await page.waitForFunction(() => {
      const g = window.predatorApp.ciao.grid();
      return g && g.is_complete() && g.view().square.generations.length > 0;
    }, null, { timeout: 30_000 });
    const matrix = await page.evaluate(() => {
      const g = window.predatorApp.ciao.grid();
      const { generations: gens, capture_rates: rates } = g.view().square;
      return { gens, rates: gens.map((_, i) => gens.map((__, j) => rates[i * gens.length + j])) };
    });
    const { readFile, rm } = await import('node:fs/promises');
    const csv = (await readFile(`${dir}/ciao.csv`, 'utf8')).trim().split('\n').slice(1).map((l) => l.split(','));
    await rm(dir, { recursive: true, force: true });
    const last = csv.filter((r) => r[0] === String(SMALL.trials - 1));
    assert.equal(last.length, matrix.gens.length ** 2, 'as many cells as the CLI\'s matrix of that trial');
    for (const [, g, h, rate] of last) {
      const i = matrix.gens.indexOf(Number(g));
      const j = matrix.gens.indexOf(Number(h));
      assert.equal(matrix.rates[i][j], Number(rate), `cell (${g}, ${h}) equals ciao.csv's`);
    }
    // Its text alternative names the champions; its table has a row per predator champion.
    await page.waitForFunction((n) => document.getElementById('ciao-text').textContent.includes(`CIAO matrix of ${n} champions per side`),
      matrix.gens.length, { timeout: 10_000 });
    assert.equal(await page.locator('#ciao-table tbody tr').count(), matrix.gens.length);

    // Pressing a cell replays that pair: the predator champion of its row against the prey champion of its column.
    if (await page.locator('#summary').isVisible()) await page.locator('#summary-close').click();
    await page.locator('#ciao').scrollIntoViewIfNeeded();
    const box = await page.locator('#ciao').boundingBox();
    const cellPoint = await page.evaluate(({ w, h }) => {
      const g = window.predatorApp.ciao.grid();
      for (let y = h - 1; y > 0; y -= 2) {
        for (let x = 1; x < w; x += 2) {
          const c = g.cell_at(x, y);
          if (c.length === 2 && c[0] === 0 && c[1] === g.view().square.generations.length - 1) return { x, y, i: c[0], j: c[1] };
        }
      }
      return null;
    }, { w: box.width, h: box.height });
    assert.ok(cellPoint, 'the first predator\'s cell against the last prey is on the canvas');
    await page.mouse.click(box.x + cellPoint.x, box.y + cellPoint.y);
    const shown = await page.evaluate(({ i, j }) => {
      const { store, ciao } = window.predatorApp;
      const g = ciao.grid();
      const [p, q] = g.pair(i, j);
      const r = {
        kind: store.state.shown.kind, predator: store.state.shown.policy.text(), prey: store.state.shown.prey.text(),
        wantPredator: p.text(), wantPrey: q.text(), caption: document.getElementById('arena-caption').textContent,
      };
      p.free(); q.free();
      return r;
    }, cellPoint);
    assert.equal(shown.kind, 'pair');
    assert.equal(shown.predator, shown.wantPredator, 'the row\'s predator champion is replayed');
    assert.equal(shown.prey, shown.wantPrey, 'against the column\'s prey champion');
    assert.match(shown.caption, /predator champion of generation 0 against the prey champion of generation 5/);
    // The keyboard's way: the list of pairs.
    await page.selectOption('#ciao-cell', '1,0');
    assert.match(await page.locator('#arena-caption').textContent(), /generation \d+ against the prey champion of generation 0/);
    assert.deepEqual(errors, [], 'no console errors');
  } finally {
    await context.close();
  }
});

test('a prey chromosome replayed in the page gives the episode of `cga replay --prey`, step for step', { timeout: 120_000 }, async () => {
  const PREY = '2360271330706422004022270040003776227500302053673330656737675712';
  const { page, errors, context } = await openApp(env, `#c=${FIGURE_4}&prey=${PREY}&start=3`);
  try {
    const page1 = await page.evaluate(() => {
      const { shown } = window.predatorApp.store.state;
      const r = window.predatorApp.replay.player().replay();
      const start = window.predatorApp.replay.world().still(3).frame(0).poses;
      return { kind: shown.kind, prey: shown.prey?.text(), trace: r.trace_csv(), start };
    });
    assert.equal(page1.kind, 'link');
    assert.equal(page1.prey, PREY, 'the link\'s prey is replayed');
    const native = await runCga(['replay', '--chromosome', FIGURE_4, '--prey', PREY, '--start', page1.start.join(',')]);
    assert.equal(page1.trace, native, 'the same episode, line for line');
    assert.match(native.split('\n')[0], /,prey_state$/, 'with the prey\'s state in each step');
    // Evaluate scores the predator against this prey, as `cga evaluate --prey` does on the same starts.
    await page.getByRole('button', { name: 'Evaluate on the fixed starts' }).click();
    const score = await page.locator('#policy-score').textContent();
    const starts = await page.evaluate(() => {
      const w = window.predatorApp.replay.world();
      return Array.from({ length: w.fixed_count() }, (_, k) => w.still(k + 1).frame(0).poses.join(','));
    });
    const os = await import('node:os');
    const { writeFile, rm } = await import('node:fs/promises');
    const file = `${os.tmpdir()}/cga-e2e-starts-${process.pid}.csv`;
    await writeFile(file, `px,py,ph,qx,qy,qh\n${starts.join('\n')}\n`);
    const evaluated = await runCga(['evaluate', '--chromosome', FIGURE_4, '--prey', PREY, '--starts', file]);
    await rm(file, { force: true });
    const fitness = /^# fitness ([0-9.]+)/m.exec(evaluated)?.[1];
    assert.ok(fitness, evaluated.slice(-400));
    assert.match(score, new RegExp(`fitness ${Number(fitness).toFixed(1)}, captured the evolved prey`), `${score} / ${fitness}`);
    // Round trip: the page keeps the pair's link in its address.
    const hash = await page.evaluate(() => location.hash);
    assert.match(hash, new RegExp(`c=${FIGURE_4}&prey=${PREY}&start=3`));
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('run links carry the mode: the page writes them and `cga link --link` reads the same run', { timeout: 120_000 }, async () => {
  const { page, errors, context } = await openApp(env, runHash({ seed: 9, mode: 'prey', against: FIGURE_4, population: 12 }));
  try {
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().mode), 'prey');
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().against), FIGURE_4);
    const hash = await page.evaluate(() => location.hash);
    assert.equal(hash, `#seed=9&mode=prey&against=${FIGURE_4}&population=12`, 'the address keeps the run\'s link');
    // The CLI's link of the same run is the page's.
    const cli = await runCga(['link', '--seed', '9', '--set', 'population=12', '--mode', 'prey', '--against', FIGURE_4]);
    assert.equal(cli.trim(), hash);
    // Back to the paper's experiment: the link loses its mode.
    await page.selectOption('#mode', 'predator');
    await page.waitForFunction(() => window.predatorApp.run.status().mode === 'predator');
    assert.equal(await page.evaluate(() => location.hash), '#seed=9&population=12');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the run.json of `cga coevolve` opens in the page: its fingerprint, both populations and its CIAO matrix', { timeout: 300_000 }, async () => {
  const os = await import('node:os');
  const { rm } = await import('node:fs/promises');
  const dir = `${os.tmpdir()}/cga-e2e-co-file-${process.pid}`;
  const stdout = await runCga(['coevolve', ...cliFlags(), '--out', dir]);
  const { page, errors, context } = await openApp(env);
  try {
    await page.locator('#import-file').setInputFiles(`${dir}/run.json`);
    await page.waitForFunction(() => window.predatorApp.run.status().loaded);
    const st = await settledStatus(page);
    assert.equal(st.fingerprint, fingerprintOf(stdout), 'the page shows the CLI\'s fingerprint');
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().mode), 'coevolve', 'and knows it is a co-evolution');
    assert.equal(await page.getByLabel('What evolves').inputValue(), 'coevolve');
    // The replay list's generation 5 is the pair of champions of generation 5.
    await chooseGeneration(page, 5);
    const pair = await page.evaluate(() => {
      const { shown, run } = window.predatorApp.store.state;
      const p = run.predator_of(shown.trial, 5);
      const q = run.prey_of(shown.trial, 5);
      const r = { predator: shown.policy.text(), prey: shown.prey?.text(), p: p.text(), q: q.text() };
      p.free(); q.free();
      return r;
    });
    assert.equal(pair.predator, pair.p);
    assert.equal(pair.prey, pair.q);
    assert.equal(await page.locator('#prey-panel').isHidden(), false, 'the prey\'s table is shown');
    await page.waitForFunction(() => window.predatorApp.ciao.grid()?.is_complete() && window.predatorApp.ciao.grid().view().square.generations.length === 2,
      null, { timeout: 30_000 });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
    await rm(dir, { recursive: true, force: true });
  }
});

test('a co-evolution kept in the browser resumes bit for bit', { timeout: 300_000 }, async () => {
  const hash = runHash({ seed: SEED, mode: 'coevolve', ...SMALL, generations: 40 });
  const { page, errors, context } = await openApp(env, hash);
  try {
    const before = await stepTo(page, 3);
    await page.reload();
    await page.locator('#resume').waitFor({ state: 'visible', timeout: 10_000 });
    assert.match(await page.locator('#resume').textContent(), /predator and prey co-evolving/i);
    await page.getByRole('button', { name: 'Resume', exact: true }).click();
    const resumed = await settledStatus(page);
    assert.equal(resumed.fingerprint, before.fingerprint, 'the resumed run has the same fingerprint');
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().mode), 'coevolve', 'and is a co-evolution');
    const continued = await stepTo(page, 5);
    const fresh = await openApp(env, hash);
    try {
      const straight = await stepTo(fresh.page, 5);
      assert.equal(continued.fingerprint, straight.fingerprint, 'stepping on gives the fingerprint of a run never interrupted');
    } finally {
      await fresh.context.close();
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the prey may evolve against the last predator run\'s best; a finished prey run\'s card is about the prey', { timeout: 300_000 }, async () => {
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, ...SMALL, trials: 1, generations: 2 }));
  try {
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.waitForFunction(() => window.predatorApp.run.status().latest_generation !== undefined);
    const best = await page.evaluate(() => {
      const run = window.predatorApp.run;
      const p = run.predator_of(run.status().latest_trial, run.status().latest_generation);
      const t = p.text();
      p.free();
      return t;
    });
    await page.selectOption('#mode', 'prey');
    // The predator run has a generation to lose: the page asks first.
    await page.locator('#confirm-reset').waitFor({ state: 'visible' });
    await page.locator('#confirm-discard').click();
    await page.waitForFunction(() => window.predatorApp.run.status().mode === 'prey');
    // The predator run is gone, but its best is remembered as a choice.
    await page.selectOption('#mode-against', 'best');
    await page.waitForFunction((b) => window.predatorApp.run.status().against === b, best);
    assert.match(await page.locator('#mode-note').textContent(), /the predator run's best so far/);
    const done = await runToEnd(page);
    assert.equal(done.generation, 2);
    await page.locator('#summary').waitFor({ state: 'visible' });
    const card = await page.locator('#summary-list').textContent();
    assert.match(card, /Capture rate of the fittest prey/);
    assert.doesNotMatch(card, /paper:|Best predator/, 'the paper\'s figures are for the predator');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
