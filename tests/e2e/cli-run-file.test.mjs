// cli-run-file.test.mjs: the run.json that `cga experiment` writes is the page's run file. The
// release CLI runs a small experiment into a temporary folder; its run.json is opened through the
// page's "Open run file…" control, and the page shows that run: the fingerprint the CLI printed,
// Figure 5 drawn from its records, and its generations offered for replay, whose best predators
// are the CLI's.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import {
  setup, openApp, readStatus, canvasStats, policyDigits, screenshot, MOVES, runCga, generationChoices, chooseGeneration,
} from './helpers.mjs';

const GENERATIONS = 12;
const ARGS = ['experiment', '--trials', '1', '--generations', String(GENERATIONS), '--seed', '7',
  '--set', 'population=16', '--set', 'starts_per_generation=3', '--set', 'fixed_positions=4',
  '--set', 'fixed_interval=4', '--set', 'mutation_rate=1/100'];


let env;
let out;
let cli;
before(async () => {
  out = await mkdtemp(path.join(os.tmpdir(), 'cga-run-file-'));
  cli = runCga([...ARGS, '--out', out]); // in parallel with the browser (cargo may have to build it first)
  cli.catch(() => {}); // reported by the test
  env = await setup();
});
after(async () => {
  await env?.close();
  if (out) await rm(out, { recursive: true, force: true });
});

test('the run.json of `cga experiment` opens in the page: its fingerprint, Figure 5 and its generations for replay', { timeout: 600_000 }, async () => {
  const stdout = await cli;
  const printed = /^fingerprint ([0-9a-f]{16})$/m.exec(stdout)?.[1];
  assert.ok(printed, `cga experiment prints "fingerprint <16 hex>" (stdout: ${stdout.slice(0, 300)})`);
  const file = path.join(out, 'run.json');
  const json = JSON.parse(await readFile(file, 'utf8'));
  assert.equal(json.fingerprint, printed, 'run.json holds the printed fingerprint');

  const { context, page, errors } = await openApp(env);
  try {
    const plotBefore = await canvasStats(page, 'plot');
    await page.locator('#files-panel > summary').click();
    await page.locator('#import-file').setInputFiles(file);
    await page.waitForFunction((fp) => document.getElementById('fingerprint').textContent.trim() === fp, printed, { timeout: 10_000 })
      .catch(() => {});
    assert.equal(await page.locator('#import-error').textContent(), '', 'no import error');
    const opened = await readStatus(page);
    assert.equal(opened.fingerprint, printed, 'the page shows the fingerprint the CLI printed');
    assert.match(opened.state, /file/i, `the status says the run was opened from a file (got "${opened.state}")`);
    assert.equal(opened.generation, GENERATIONS, `the status shows its last generation (status: "${opened.text}")`);
    assert.equal(opened.generations, GENERATIONS, 'of its 12');

    // Figure 5 is drawn from the file's records (the plot is redrawn at most every 300 ms).
    await page.waitForFunction((h) => {
      const c = document.getElementById('plot');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let x = 2166136261;
      for (let i = 0; i < d.length; i += 16) { x ^= d[i] | (d[i + 1] << 8) | (d[i + 2] << 16); x = Math.imul(x, 16777619); }
      return (x >>> 0) !== h;
    }, plotBefore.hash, { timeout: 10_000 }).catch(() => {});
    const plot = await canvasStats(page, 'plot');
    assert.notEqual(plot.hash, plotBefore.hash, 'the plot changed once the file was opened');
    assert.ok(plot.distinct > plotBefore.distinct && plot.nonBackground > plotBefore.nonBackground,
      `the plot gained its curves: ${plotBefore.distinct} → ${plot.distinct} colours, ${(100 * plotBefore.nonBackground).toFixed(2)}% → ${(100 * plot.nonBackground).toFixed(2)}% drawn`);

    // Its generations are offered for replay, the paper's first, and each replays the CLI's best.
    await page.evaluate(() => window.predatorApp.replay.refreshLists(true));
    const trials = await page.evaluate(() => [...document.getElementById('replay-trial').options].map((o) => o.value));
    assert.deepEqual(trials, ['0'], 'its one trial is offered');
    const generations = await generationChoices(page);
    assert.deepEqual([generations.min, generations.max], [0, GENERATIONS], 'generations 0…12 can be chosen');
    assert.deepEqual(generations.paper, [1], 'generation 1 (the paper\'s) is a quick choice');
    for (const g of [GENERATIONS, 5]) {
      const best = String(json.trials[0].history[g].best_chromosome);
      await chooseGeneration(page, g);
      await page.waitForFunction((c) => {
        const cells = [...document.querySelectorAll('#policy-table button[data-state]')];
        return cells.length === 64 && cells.every((b) => b.getAttribute('aria-label')?.includes(`: ${c[Number(b.dataset.state)]};`));
      }, [...best].map((d) => MOVES[Number(d)]), { timeout: 5_000 }).catch(() => {});
      assert.equal(await policyDigits(page), best, `generation ${g} replays the best chromosome the CLI recorded`);
    }
    await screenshot(page, 'cli-run-file-opened', { fullPage: true });
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});
