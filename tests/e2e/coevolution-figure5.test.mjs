// coevolution-figure5.test.mjs: Figure 5, the status line and the gallery beyond the paper (docs/model.md section 10).
// A co-evolution's Figure 5 has a panel per population, the predators' above the prey's, whose numbers (text, table,
// the series drawn) are `cga coevolve`'s predator_fixed.csv and prey_fixed.csv; its status line names both
// populations' measures (the predators' capture rate, the prey's escape rate) as prey_generations.csv has them. A prey
// run's Figure 5 is the prey's, with its escape rate (`cga evolve-prey`'s fixed.csv). The paper's predators in the
// gallery face the prey the arena shows in those modes (the same episode, step for step, as `cga replay --prey`), and
// the rule prey in the paper's mode.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, rm } from 'node:fs/promises';
import os from 'node:os';
import { setup, openApp, runHash, settledStatus, runCga, ROOT } from './helpers.mjs';

/** Two trials of 10 generations, a fixed evaluation every 5th: three points per trial and population. */
const SMALL = { population: 16, generations: 10, starts_per_generation: 3, fixed_positions: 5, trials: 2, fixed_interval: 5 };
const SEED = 3;
const FIGURE_4 = '1573146157314615731461573146157314615731461573146157314615731461';
const PREY = '2360271330706422004022270040003776227500302053673330656737675712';
const cliFlags = () => ['--seed', String(SEED), '--trials', String(SMALL.trials), '--generations', String(SMALL.generations),
  ...Object.entries(SMALL).filter(([k]) => k !== 'trials' && k !== 'generations').flatMap(([k, v]) => ['--set', `${k}=${v}`])];

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** A CSV file as objects keyed by its header. */
async function readCsv(file) {
  const [head, ...rows] = (await readFile(file, 'utf8')).trim().split('\n').map((l) => l.split(','));
  return rows.map((r) => Object.fromEntries(head.map((h, k) => [h, r[k]])));
}

/** Runs the page's run to its end and closes the end-of-run card. */
async function runToEnd(page) {
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 120_000 });
  await settledStatus(page);
  if (await page.locator('#summary').isVisible()) await page.locator('#summary-close').click();
  await page.waitForTimeout(400); // the plot's next redraw
}

/** The page's Figure 5 panels, as the plot reads them (its `numbers()`). */
async function panels(page) {
  return page.evaluate(() => window.predatorApp.plot.numbers().panels.map((p) => ({
    role: p.role, rate_name: p.rate_name, trials: p.trials.map((t) => t.map((q) => [q.generation, q.mean, q.rate])),
  })));
}

/** How many pixels of the plot canvas, in its upper and lower half, are near the colour `rgb`. */
const pixelsNear = (page, rgb) => page.evaluate(([r, g, b]) => {
  const c = document.getElementById('plot');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const half = [0, 0];
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - r) + Math.abs(d[i + 1] - g) + Math.abs(d[i + 2] - b) < 40) half[(i / 4 / c.width) < c.height / 2 ? 0 : 1] += 1;
  }
  return half;
}, rgb);
const RED = [214, 39, 40];
const ORANGE = [217, 95, 2];

/** `rows` of a population's fixed.csv as [generation, mean, rate] per trial, `rate` the column named so. */
function fixedSeries(rows, rate) {
  const out = [];
  for (const r of rows) (out[Number(r.trial)] ??= []).push([Number(r.generation), Number(r.mean), Number(r[rate])]);
  return out;
}

test('a co-evolution\'s Figure 5 has the predators\' and the prey\'s panels with `cga coevolve`\'s numbers, and the status names both', { timeout: 300_000 }, async () => {
  const dir = `${os.tmpdir()}/cga-e2e-co-figure5-${process.pid}`;
  const cli = runCga(['coevolve', ...cliFlags(), '--out', dir]);
  cli.catch(() => {});
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, mode: 'coevolve', ...SMALL }));
  try {
    await runToEnd(page);
    await cli;
    const predators = fixedSeries(await readCsv(`${dir}/predator_fixed.csv`), 'capture_rate');
    const prey = fixedSeries(await readCsv(`${dir}/prey_fixed.csv`), 'escape_rate');
    const preyGenerations = await readCsv(`${dir}/prey_generations.csv`);
    await rm(dir, { recursive: true, force: true });

    const shown = await panels(page);
    assert.deepEqual(shown.map((p) => [p.role, p.rate_name]), [['predator', 'capture rate'], ['prey', 'escape rate']], 'a panel per population');
    assert.deepEqual(shown[0].trials, predators, 'the predators\' panel is predator_fixed.csv');
    assert.deepEqual(shown[1].trials, prey, 'the prey\'s panel is prey_fixed.csv, with its escape rate');

    // Drawn: the predators' capture rate (red) in the upper half, the prey's escape rate (orange) in the lower.
    const [redUp, redDown] = await pixelsNear(page, RED);
    const [orangeUp, orangeDown] = await pixelsNear(page, ORANGE);
    assert.ok(redUp > 50 && redDown < redUp / 10, `the capture rate above (${redUp}, ${redDown})`);
    assert.ok(orangeDown > 50 && orangeUp < orangeDown / 10, `the escape rate below (${orangeUp}, ${orangeDown})`);

    // The text alternative, the table and the note say both.
    const alt = await page.evaluate(() => ({
      text: document.getElementById('plot-text').textContent,
      head: [...document.querySelectorAll('#plot-table thead th')].map((c) => c.textContent),
      rows: [...document.querySelectorAll('#plot-table tbody tr')].map((tr) => [...tr.children].map((c) => c.textContent)),
      caption: document.querySelector('#plot-table caption').textContent,
      note: document.getElementById('plot-note-mode').hidden ? '' : document.getElementById('plot-note-mode').textContent,
      label: document.getElementById('plot').getAttribute('aria-label'),
    }));
    const [g0, m0] = prey[0][0];
    assert.match(alt.text, /upper panel, the predators: population mean fitness/);
    assert.ok(alt.text.includes(`lower panel, the prey: population mean fitness on the ${SMALL.fixed_positions} fixed start positions: trial 1: ${m0.toFixed(1)} at generation ${g0}`), alt.text);
    assert.match(alt.text, /escape rate \d/);
    assert.deepEqual(alt.head, ['Generation', 'Predators, trial 1', 'Predators, trial 2', 'Predators, mean', 'Prey, trial 1', 'Prey, trial 2', 'Prey, mean']);
    const escape = (v) => `${(100 * v).toFixed(1)}%`;
    assert.equal(alt.rows[0][4], `${m0.toFixed(1)} (${escape(prey[0][0][2])})`, 'the prey\'s cell: mean fitness (escape rate)');
    assert.match(alt.caption, /Prey: population mean fitness on the fixed start positions \(escape rate\)/);
    assert.match(alt.note, /two panels/);
    assert.match(alt.label, /the predators' above the prey's/);

    // The status line: the predators' capture rate and the prey's escape rate (prey_generations.csv's last row).
    const status = await page.evaluate(() => document.getElementById('status').textContent.replace(/\s+/g, ' '));
    const last = preyGenerations[preyGenerations.length - 1];
    assert.match(status, /predators: best [\d.]+ · mean [\d.]+ · capture rate [\d.]+% \(fittest [\d.]+%\)/, status);
    assert.ok(status.includes(`prey: best ${Number(last.best).toFixed(1)} · mean ${Number(last.mean).toFixed(1)} · escape rate ${escape(Number(last.escape_rate))} (fittest `), status);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a prey run\'s Figure 5 is the prey\'s fitness and escape rate, as `cga evolve-prey`\'s fixed.csv', { timeout: 300_000 }, async () => {
  const dir = `${os.tmpdir()}/cga-e2e-prey-figure5-${process.pid}`;
  const cli = runCga(['evolve-prey', '--against', FIGURE_4, ...cliFlags(), '--out', dir]);
  cli.catch(() => {});
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, mode: 'prey', against: FIGURE_4, ...SMALL }));
  try {
    await runToEnd(page);
    await cli;
    const fixed = fixedSeries(await readCsv(`${dir}/fixed.csv`), 'escape_rate');
    await rm(dir, { recursive: true, force: true });
    const shown = await panels(page);
    assert.deepEqual(shown.map((p) => [p.role, p.rate_name]), [['prey', 'escape rate']], 'one panel: the prey\'s');
    assert.deepEqual(shown[0].trials, fixed, 'its series are fixed.csv\'s');
    const [orangeUp, orangeDown] = await pixelsNear(page, ORANGE);
    assert.ok(orangeUp + orangeDown > 50, 'the escape rate is drawn');
    const [redUp, redDown] = await pixelsNear(page, RED);
    assert.ok(redUp + redDown < 20, `no capture rate is drawn (${redUp + redDown} red pixels)`);
    const text = await page.locator('#plot-text').textContent();
    assert.match(text, /^Figure 5, the prey's population mean fitness on the 5 fixed start positions: trial 1: /);
    assert.match(text, /escape rate/);
    assert.doesNotMatch(text, /capture rate/);
    const status = await page.evaluate(() => document.getElementById('status').textContent.replace(/\s+/g, ' '));
    assert.match(status, /prey: best [\d.]+ · mean [\d.]+ · escape rate [\d.]+% \(fittest [\d.]+%\)/, status);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('the gallery\'s predators face the prey shown in a co-evolution (the episode of `cga replay --prey`), the rule prey in the paper\'s mode', { timeout: 300_000 }, async () => {
  const gallery = JSON.parse(await readFile(`${ROOT}/www/gallery.json`, 'utf8'));
  const fifty = gallery.predators.find((p) => p.generation === 50).chromosome;
  const { page, errors, context } = await openApp(env, runHash({ seed: SEED, mode: 'coevolve', ...SMALL }));
  try {
    await page.waitForFunction(() => !document.getElementById('gallery').hidden);
    await runToEnd(page);
    // The pair of generation 5 of the last trial, then the paper's generation 50 against its prey.
    await page.selectOption('#replay-trial', String(SMALL.trials - 1));
    await page.selectOption('#replay-generation', '5');
    await page.getByRole('button', { name: 'Generation 50', exact: true }).click();
    const shown = await page.evaluate(() => {
      const { store, replay } = window.predatorApp;
      const { shown: s, run } = store.state;
      const champion = run.prey_of(s.trial, 5);
      const r = {
        kind: s.kind, trial: s.trial, predator: s.policy.text(), prey: s.prey?.text(), champion: champion.text(),
        trace: replay.player().replay().trace_csv(),
        caption: document.getElementById('arena-caption').textContent, origin: document.getElementById('prey-origin').textContent,
      };
      champion.free();
      return r;
    });
    assert.equal(shown.kind, 'gallery');
    assert.equal(shown.predator, fifty, 'the paper\'s generation 50');
    assert.equal(shown.trial, SMALL.trials - 1, 'in the prey\'s trial');
    assert.equal(shown.prey, shown.champion, 'against the prey champion of the generation shown');
    assert.match(shown.caption, new RegExp(`The paper's generation 50: .*, against the prey champion of generation 5 \\(trial ${SMALL.trials}\\), from fixed start 1`));
    assert.match(shown.origin, /^The prey champion of generation 5 \(trial 2\): /);
    assert.match(await page.locator('#gallery-title').textContent(), /against the prey shown/);
    // The pair's link (Share predator) replayed by the CLI: the same predator, prey, world and start.
    await page.locator('#share-predator').click();
    await page.waitForFunction(() => document.getElementById('share-output').value.includes('&prey='));
    const link = await page.locator('#share-output').inputValue();
    assert.ok(link.includes(`c=${fifty}`) && link.includes(`prey=${shown.prey}`), link);
    const native = await runCga(['replay', '--link', link]);
    assert.equal(shown.trace, native, 'the episode of `cga replay --prey` of the pair\'s link, line for line');

    // A link's prey, shown in the co-evolution's page, is the one the gallery's predators face next.
    await page.evaluate(({ c, q }) => { location.hash = `#c=${c}&prey=${q}&start=2`; }, { c: FIGURE_4, q: PREY });
    await page.waitForFunction(() => window.predatorApp.store.state.shown.kind === 'link');
    assert.equal(await page.evaluate(() => window.predatorApp.run.status().mode), 'coevolve');
    await page.getByRole('button', { name: 'Generation 130', exact: true }).click();
    const linked = await page.evaluate(() => ({
      prey: window.predatorApp.store.state.shown.prey?.text(), caption: document.getElementById('arena-caption').textContent,
    }));
    assert.equal(linked.prey, PREY);
    assert.match(linked.caption, /The paper's generation 130: .*, against the prey shared by the link/);

    // The paper's mode: the rule prey, as in the paper.
    await page.selectOption('#mode', 'predator');
    const dialog = page.locator('#confirm-reset');
    if (await dialog.isVisible()) await page.locator('#confirm-discard').click();
    await page.waitForFunction(() => window.predatorApp.run.status().mode === 'predator');
    assert.doesNotMatch(await page.locator('#gallery-title').textContent(), /against/);
    await page.getByRole('button', { name: 'Generation 50', exact: true }).click();
    const paper = await page.evaluate(() => ({
      prey: window.predatorApp.store.state.shown.prey, caption: document.getElementById('arena-caption').textContent,
    }));
    assert.equal(paper.prey, null, 'the rule prey');
    assert.doesNotMatch(paper.caption, /against/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
