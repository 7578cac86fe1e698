// sweep-bands.test.mjs: a sweep's report opens in the page. The CLI runs a small sweep of two settings
// (`cga sweep run … --all`, then `cga sweep report`); its report/bands.json is opened through "Open run file…",
// and Figure 5 shows a band per setting in the setting's colour, its text naming each setting's parameters.
// A damaged bands file is refused with a sentence.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { setup, openApp, canvasStats, runCga } from './helpers.mjs';

const PLAN = `command = "experiment"
seeds = [1, 2, 3]
trials = 1
generations = 10
[set]
population = 24
fixed_positions = 10
[vary]
prey_hazard = [30, 40]
`;

let env;
let dir;
let sweep;
before(async () => {
  dir = await mkdtemp(path.join(os.tmpdir(), 'cga-sweep-bands-'));
  const plan = path.join(dir, 'plan.toml');
  await writeFile(plan, PLAN);
  const out = path.join(dir, 'sweep');
  sweep = runCga(['sweep', 'run', plan, '--out', out, '--all', '--jobs', '2'])
    .then(() => runCga(['sweep', 'report', plan, '--out', out]));
  sweep.catch(() => {}); // reported by the test
  env = await setup();
});
after(async () => {
  await env?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

/** The share of the plot's pixels within 12 of `rgb` on each channel. */
const colourShare = (page, rgb) => page.evaluate(([r, g, b]) => {
  const c = document.getElementById('plot');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - r) <= 12 && Math.abs(d[i + 1] - g) <= 12 && Math.abs(d[i + 2] - b) <= 12) n += 1;
  }
  return n / (d.length / 4);
}, rgb);

test("a sweep's bands.json opens on Figure 5: a band per setting, named by its parameters", { timeout: 600_000 }, async () => {
  await sweep;
  const file = path.join(dir, 'sweep', 'report', 'bands.json');
  const bands = JSON.parse(await readFile(file, 'utf8'));
  assert.equal(bands.kind, 'cga sweep bands');
  assert.deepEqual(bands.settings.map((s) => s.label), ['prey_hazard=30', 'prey_hazard=40']);

  const { context, page, errors } = await openApp(env);
  try {
    const before = await canvasStats(page, 'plot');
    const orangeBefore = await colourShare(page, [255, 127, 14]);
    await page.locator('#files-panel > summary').click();
    await page.locator('#import-file').setInputFiles(file);
    await page.waitForFunction(() => document.getElementById('plot-text').textContent.includes('sweep'), null, { timeout: 10_000 })
      .catch(() => {});
    assert.equal(await page.locator('#import-error').textContent(), '', 'no import error');
    const said = await page.locator('#plot-text').textContent();
    assert.match(said, /Figure 5 of a sweep of cga experiment, 2 settings/, said);
    assert.match(said, /prey_hazard=30: median [\d.]+ at generation 0 to [\d.]+ at generation 10 \(95% band [\d.]+ to [\d.]+\), 3 seeds/, said);
    assert.match(said, /prey_hazard=40: median/, said);
    const after = await canvasStats(page, 'plot');
    assert.notEqual(after.hash, before.hash, 'the plot was redrawn');
    // The second setting's colour (orange, 255,127,14: its median line, legend mark and band) appears.
    const orange = await colourShare(page, [255, 127, 14]);
    assert.ok(orange > orangeBefore + 0.0005, `the second setting's orange is drawn (${orangeBefore} → ${orange})`);

    // A damaged bands file is refused with a sentence, the plot left as it was.
    const bad = path.join(dir, 'bad-bands.json');
    await writeFile(bad, JSON.stringify({ ...bands, settings: 'none' }, null, 2));
    await page.locator('#import-file').setInputFiles(bad);
    await page.waitForFunction(() => document.getElementById('import-error').textContent !== '', null, { timeout: 10_000 });
    assert.match(await page.locator('#import-error').textContent(), /^This bands file cannot be opened: /);
    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await context.close();
  }
});
