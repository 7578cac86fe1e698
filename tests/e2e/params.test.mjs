// params.test.mjs: the parameters form validates (a message beside the field, the run unchanged)
// and applies a good value; the CSV, PNG and SVG downloads hold what they say; before anything is
// evaluated the policy table does not pretend to show a predator.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import {
  setup, openApp, runHash, SMALL, readStatus, settledStatus, policyCells, cellCode, ARTIFACTS,
} from './helpers.mjs';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('the parameters form shows why a value is refused and applies a good one', async () => {
  const { context, page, errors } = await openApp(env, runHash(SMALL));
  try {
    await page.locator('#params-panel > summary').click();
    const before = await readStatus(page);
    for (const [name, value, mention] of [
      ['population', '1', /population.*(range|2)/i],
      ['population', '12.5', /population/i],
      // 0 and -4 are refused alike, naming the allowed range (defect 9 of the classroom issue).
      ['population', '0', /population: 0 is out of range \(allowed 2 to 10000\)/],
      ['population', '-4', /population: '-4' is out of range \(allowed 2 to 10000\)/],
      ['mutation_rate', '2', /mutation_rate.*(range|1)/i],
      ['seed', '-4', /seed/i],
      ['generations', 'many', /generations/i],
    ]) {
      const input = page.locator(`#param-${name}`);
      await input.fill(value);
      await input.press('Tab'); // change event
      const error = page.locator(`#param-${name}-error`);
      await page.waitForFunction((id) => document.getElementById(id).textContent.length > 0, `param-${name}-error`, { timeout: 5_000 }).catch(() => {});
      const text = (await error.textContent()).trim();
      assert.match(text, mention, `${name}=${value} is refused with a reason beside the field (got "${text}")`);
      assert.equal(await input.getAttribute('aria-invalid'), 'true', `${name} is marked aria-invalid`);
      const now = await readStatus(page);
      assert.equal(now.fingerprint, before.fingerprint, `a refused ${name} leaves the run as it was`);
    }
    // A good value: nothing evaluated yet, so it applies at once.
    const gens = page.locator('#param-generations');
    await gens.fill('17');
    await gens.press('Tab');
    await page.waitForFunction(() => /of 17\b/.test(document.getElementById('status-generation').textContent), null, { timeout: 5_000 }).catch(() => {});
    const applied = await readStatus(page);
    assert.equal(applied.generations, 17, `generations=17 applies to the run (status: "${applied.text}")`);
    assert.equal(await page.locator('#param-generations-error').textContent(), '', 'and its error is cleared');
    assert.equal(await gens.getAttribute('aria-invalid'), 'false');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('CSV, PNG and SVG downloads hold the statistics and the plot', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 4 }));
  try {
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await page.waitForFunction(() => /Finished/.test(document.getElementById('status-state').textContent), null, { timeout: 30_000 });
    await settledStatus(page);
    // The run's summary card comes over the corner of the page at the end: put it away first.
    await page.locator('#summary').waitFor({ state: 'visible', timeout: 5_000 });
    await page.locator('#summary-close').click();
    const save = async (id, name) => {
      const [d] = await Promise.all([page.waitForEvent('download', { timeout: 10_000 }), page.locator(id).click()]);
      const file = path.join(ARTIFACTS, name);
      await d.saveAs(file);
      return { file, suggested: d.suggestedFilename() };
    };
    const csv = await save('#export-csv', 'statistics.csv');
    assert.match(csv.suggested, /\.csv$/, `the CSV download is named *.csv (${csv.suggested})`);
    const lines = (await readFile(csv.file, 'utf8')).trim().split(/\r?\n/);
    const header = lines[0].split(',');
    for (const col of ['trial', 'generation', 'mean', 'best']) assert.ok(header.includes(col), `the CSV has a ${col} column (${lines[0]})`);
    assert.equal(lines.length - 1, 2 * 5, 'one row per generation: 2 trials × generations 0..4');
    const png = await save('#export-png', 'plot.png');
    assert.match(png.suggested, /\.png$/, `the PNG download is named *.png (${png.suggested})`);
    const bytes = await readFile(png.file);
    assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'it is a PNG file');
    assert.ok(bytes.length > 5_000, `and not an empty picture (${bytes.length} bytes)`);
    const svg = await save('#export-svg', 'plot.svg');
    assert.match(svg.suggested, /^figure5-[0-9a-f]{16}\.svg$/, `the SVG download is named figure5-<fingerprint>.svg (${svg.suggested})`);
    const text = await readFile(svg.file, 'utf8');
    assert.match(text, /^<svg[^>]*width="900"[^>]*height="560"/, 'it is a 900×560 SVG picture');
    for (const words of ['GENERATIONS', 'FITNESS', 'trial 1', 'trial 2', 'mean of 2 trials']) assert.ok(text.includes(words), `with "${words}"`);
    assert.ok((text.match(/<polyline/g) ?? []).length >= 4, 'and its lines');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('before anything is evaluated the policy table shows no movements (there is no predator yet)', async () => {
  const { context, page, errors } = await openApp(env, runHash(SMALL));
  try {
    const origin = (await page.locator('#policy-origin').textContent()).trim();
    assert.match(origin, /no predator/i, `the caption says there is no predator yet (got "${origin}")`);
    const { labels, texts, count } = await policyCells(page);
    assert.equal(count, 64);
    const named = labels.filter((l) => cellCode(l) >= 0).length;
    assert.equal(named, 0,
      `no cell names a movement while there is no predator (${named} of 64 do, e.g. "${labels[0]}", showing "${texts[0]}")`);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('"New seed" draws a fresh seed (from the browser\'s random numbers) for a new run, in the form and the link', async () => {
  const { context, page, errors } = await openApp(env, runHash({ ...SMALL, generations: 300 }));
  try {
    await page.locator('#params-panel > summary').click();
    const seeds = [];
    const prints = [];
    for (let i = 0; i < 3; i++) {
      await page.getByRole('button', { name: 'New seed', exact: true }).click();
      seeds.push(await page.locator('#param-seed').inputValue());
      await page.waitForFunction((s) => decodeURIComponent(location.hash).includes(`seed=${s}`), seeds[i], { timeout: 5_000 });
      prints.push((await page.locator('#fingerprint').textContent()).trim());
    }
    for (const s of seeds) assert.match(s, /^\d+$/, `a whole number (${s})`);
    assert.equal(new Set(seeds).size, 3, `three different seeds (${seeds.join(', ')})`);
    assert.equal(new Set(prints).size, 3, 'each applied at once to the run not yet evaluated (its fingerprint changes)');
    const run = await page.evaluate(() => window.predatorApp.run.params().seed());
    assert.equal(run, seeds[2], 'the run has the last seed');
    // Once something is evaluated, a new seed waits for Reset like any parameter.
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.waitForFunction(() => !/not yet evaluated/.test(document.getElementById('status-generation').textContent), null, { timeout: 10_000 });
    await page.getByRole('button', { name: 'New seed', exact: true }).click();
    assert.match(await page.locator('#params-note').textContent(), /press Reset/);
    assert.equal(await page.evaluate(() => window.predatorApp.run.params().seed()), seeds[2], 'the run in progress keeps its seed');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
