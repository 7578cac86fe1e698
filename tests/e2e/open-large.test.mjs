// open-large.test.mjs: opening a run file does not freeze the page, however large (issue 20, defect 2). The release
// CLI writes the file: 1 trial × 100,000 generations of a tiny configuration, a valid run.json of about
// 43 MB. Opened through "Open run file…", it is read and checked in a worker and taken in by the page a chunk a task
// (www/open-file.js), so while it opens, and while its generations are then replayed:
// - no long task of the page is over 200 ms (a PerformanceObserver of "longtask" entries);
// - the page answers within 250 ms throughout (a timer that asks every 20 ms never waits longer);
// - the page's wasm memory after opening is under 3× the file's size.
// Hostile files just under the 50 MiB limit (a 26M-element array, 17M empty objects) are refused with their
// sentence, by the same measure; so are a file over the limit, bad JSON and a run changed by hand.
// A sweep's bands file goes the same way (src/opened.rs): read and checked in the worker, handed over as compact bytes,
// taken in a chunk a task. Near the limit it opens (small bands in 50 MB of whitespace) or is refused (a million
// points, 5.2 million: more than the 50,000 a bands file may hold); the most a bands file may hold opens and is drawn;
// and no task of the page is long at all (50 ms, the shortest a PerformanceObserver reports), but for the 5.2 million
// points (see below). On main the page parsed such a file again, a task of a second or more.
// These are the bounds for a quiet machine; this 2-core one is shared, so each file is opened three times,
// in a fresh page each, and the medians are held to them (every run is printed). On main the 43 MB file gives
// tasks of 1.2–2.75 s.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createWriteStream } from 'node:fs';
import { mkdtemp, readFile, rm, stat, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { setup, openApp, readStatus, runCga, chooseGeneration, screenshot } from './helpers.mjs';

const LONG_TASK_MS = 200;
/** A bands file's opening has no long task at all: none of 50 ms or more. */
const BANDS_LONG_TASK_MS = 50;
const ANSWER_MS = 250;
/** Openings of each file measured; their medians are held to the bounds. */
const ROUNDS = 3;
/** The probe's timer asks every TICK_MS: an answer later than that by ANSWER_MS breaks the bound. */
const TICK_MS = 20;
const ARGS = ['experiment', '--trials', '1', '--generations', '100000', '--seed', '3',
  '--set', 'population=4', '--set', 'steps=5', '--set', 'starts_per_generation=1', '--set', 'fixed_positions=1',
  '--set', 'fixed_interval=1000'];

let env;
let dir;
before(async () => {
  dir = await mkdtemp(path.join(os.tmpdir(), 'cga-open-large-'));
  env = await setup();
});
after(async () => {
  await env?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

/** Writes `count` copies of `item` as one JSON array into `name`, a piece at a time, between `before` and `after`. */
async function writeArray(name, item, count, before = '', after = '') {
  const file = path.join(dir, name);
  const out = createWriteStream(file);
  const piece = `${item},`.repeat(100_000);
  out.write(`${before}[`);
  for (let left = count - 1; left > 0; left -= 100_000) {
    const n = Math.min(left, 100_000);
    if (!out.write(n === 100_000 ? piece : `${item},`.repeat(n))) await new Promise((r) => out.once('drain', r));
  }
  out.write(`${item}]${after}`);
  await new Promise((resolve, reject) => out.end((e) => (e ? reject(e) : resolve())));
  return file;
}

/** Starts watching the page: long tasks and how late a TICK_MS timer fires. */
const watch = (page) => page.evaluate((tickMs) => {
  const w = { longest: 0, longTasks: [], latest: 0, last: performance.now(), stop: false };
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) { w.longTasks.push(Math.round(e.duration)); w.longest = Math.max(w.longest, e.duration); }
  }).observe({ type: 'longtask' });
  const tick = () => {
    const now = performance.now();
    w.latest = Math.max(w.latest, now - w.last - tickMs);
    w.last = now;
    if (!w.stop) setTimeout(tick, tickMs);
  };
  setTimeout(tick, tickMs);
  window.openWatch = w;
}, TICK_MS);

/** What the watch saw since it started (and a new start). */
const seen = (page) => page.evaluate(() => {
  const w = window.openWatch;
  const out = { longest: Math.round(w.longest), longTasks: w.longTasks.slice(), latest: Math.round(w.latest) };
  Object.assign(w, { longest: 0, longTasks: [], latest: 0 });
  return out;
});

/** Opens `file` through the page's control. */
async function open(page, file) {
  await page.locator('#import-file').setInputFiles(file);
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Holds the medians of what `rounds` (the watch's findings) saw to the bounds (tasks under `under` ms, if given). */
function assertResponsive(what, rounds, under = null) {
  const longest = median(rounds.map((s) => s.longest));
  const latest = median(rounds.map((s) => s.latest));
  console.log(`${what}: longest task ${rounds.map((s) => s.longest).join(', ')} ms (median ${longest}), longest wait ${rounds.map((s) => s.latest).join(', ')} ms (median ${latest})`);
  if (under !== null) {
    assert.ok(longest < under, `${what}: no long task (${under} ms or more; medians; got ${JSON.stringify(rounds.map((s) => s.longTasks))} ms)`);
  }
  assert.ok(longest <= LONG_TASK_MS, `${what}: no long task over ${LONG_TASK_MS} ms (medians; got ${JSON.stringify(rounds.map((s) => s.longTasks))} ms)`);
  assert.ok(latest <= ANSWER_MS, `${what}: the page answered within ${ANSWER_MS} ms throughout (median longest wait ${latest} ms)`);
}

test('a 43 MB run file opens without freezing the page, and its generations replay', { timeout: 600_000 }, async () => {
  const out = path.join(dir, 'big');
  const stdout = await runCga([...ARGS, '--out', out]);
  const fingerprint = /^fingerprint ([0-9a-f]{16})$/m.exec(stdout)?.[1];
  const file = path.join(out, 'run.json');
  const bytes = (await stat(file)).size;
  assert.ok(bytes > 40e6, `the file is the issue's size (${bytes} bytes)`);

  const opening = [];
  let last = null;
  try {
    for (let round = 1; round <= ROUNDS; round++) {
      await last?.context.close();
      last = await openApp(env);
      const { page } = last;
      await page.locator('#files-panel > summary').click();
      await watch(page);
      const t0 = Date.now();
      await open(page, file);
      await page.waitForFunction((fp) => document.getElementById('fingerprint').textContent.trim() === fp, fingerprint, { timeout: 120_000 });
      const openMs = Date.now() - t0;
      // Figure 5, the summary and the replay's choices catch up in the next frames.
      await page.waitForTimeout(2_000);
      opening.push(await seen(page));
      assert.equal(await page.locator('#import-error').textContent(), '', 'no import error');
      const memory = await page.evaluate(() => window.predatorApp.wasmMemory());
      console.log(`round ${round}: opened ${bytes} bytes in ${openMs} ms, wasm memory ${(memory / 1e6).toFixed(1)} MB`);
      assert.ok(memory < 3 * bytes, `the page's wasm memory after opening (${memory} bytes) is under 3× the file's ${bytes}`);
      const status = await readStatus(page);
      assert.equal(status.generation, 100_000, `it shows the last of its generations (${status.text})`);
    }
    assertResponsive('opening', opening);

    // Replaying its generations in the last page: the paper's, the last, one typed in; each plays for a while.
    const { page, errors } = last;
    const replaying = [];
    for (const g of [50, 100_000, 77_777]) {
      await chooseGeneration(page, g);
      await page.waitForTimeout(1_500);
      replaying.push(await seen(page));
    }
    assertResponsive('replaying', replaying);
    assert.equal(await page.locator('#replay-generation').inputValue(), '77777');
    assert.equal(await page.evaluate(() => window.predatorApp.store.state.shown.generation), 77_777);
    await screenshot(page, 'open-large-opened');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await last?.context.close();
  }
});

test('files near the limit, over it, or not a run are refused with their sentence, the page free meanwhile', { timeout: 600_000 }, async () => {
  const limit = 50 * 1024 * 1024;
  const array = await writeArray('array.json', '0', 26_000_000);
  const objects = await writeArray('objects.json', '{}', 17_000_000);
  for (const f of [array, objects]) {
    const { size } = await stat(f);
    assert.ok(size < limit && size > 0.96 * limit, `${path.basename(f)} is just under the limit (${size} bytes)`);
  }
  const over = path.join(dir, 'over.json');
  await writeFile(over, Buffer.alloc(limit + 1, 0x20));
  const notJson = path.join(dir, 'not-json.json');
  await writeFile(notJson, '{"format": "predator-cga run", ');
  // A small run of the CLI with one statistic changed by hand.
  const small = path.join(dir, 'small');
  await runCga(['experiment', '--trials', '1', '--generations', '4', '--set', 'population=4', '--set', 'steps=5',
    '--set', 'starts_per_generation=1', '--set', 'fixed_positions=1', '--out', small]);
  const run = JSON.parse(await readFile(path.join(small, 'run.json'), 'utf8'));
  run.trials[0].history[2].stats.mean += 1;
  const changed = path.join(dir, 'changed.json');
  await writeFile(changed, JSON.stringify(run));

  const cases = [
    [array, /^This file cannot be opened: it is not a predator-cga run/],
    [objects, /^This file cannot be opened: it is not a predator-cga run/],
    [over, /^This file cannot be opened: it is 52 MB, more than a run file can be\.$/],
    [notJson, /^This file cannot be opened: it is not valid JSON \(EOF while parsing/],
    [changed, /^This file cannot be opened: the records of trial 1 \(.*\) were changed after export/],
  ];
  const { context, page, errors } = await openApp(env);
  try {
    const before = (await readStatus(page)).fingerprint;
    await page.locator('#files-panel > summary').click();
    await watch(page);
    for (const [file, message, under] of cases) {
      // The near-limit files are measured ROUNDS times, the small ones once.
      const big = (await stat(file)).size > 1e6;
      const rounds = [];
      for (let round = 0; round < (big ? ROUNDS : 1); round++) {
        await page.evaluate(() => { document.getElementById('import-error').textContent = ''; });
        await seen(page);
        await open(page, file);
        await page.waitForFunction(() => document.getElementById('import-error').textContent !== '', null, { timeout: 120_000 });
        rounds.push(await seen(page));
        assert.match(await page.locator('#import-error').textContent(), message, path.basename(file));
      }
      assertResponsive(path.basename(file), rounds);
    }
    assert.equal((await readStatus(page)).fingerprint, before, 'the run shown is still the one before');
    assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
  } finally {
    await context.close();
  }
});

/** Writes a bands file into `name`: `settings` of `points` points each, then `pad` spaces; returns its path. */
async function writeBands(name, settings, points, pad = 0) {
  const file = path.join(dir, name);
  const out = createWriteStream(file);
  const write = async (text) => { if (!out.write(text)) await new Promise((r) => out.once('drain', r)); };
  await write('{"kind": "cga sweep bands", "command": "experiment", "generations": ' + 10 * points
    + ', "statistic": "median over seeds, bootstrap 95% percentile band", "settings": [');
  for (let k = 0; k < settings; k++) {
    await write(`${k ? ',' : ''}{"label": "prey_hazard=${k}", "values": [["prey_hazard", "${k}"]], "seeds": [1, 2, 3], "points": [`);
    for (let at = 0; at < points; at += 10_000) {
      const part = [];
      for (let i = at; i < Math.min(points, at + 10_000); i++) {
        const m = 300 + 40 * Math.sin(i / 997 + k) + 10 * Math.sin(i * 1.7);
        part.push(`[${10 * i},${m.toFixed(7)},${(m - 20 - (i % 13)).toFixed(7)},${(m + 20 + (i % 11)).toFixed(7)}]`);
      }
      await write((at ? ',' : '') + part.join(','));
    }
    await write(']}');
  }
  await write(']}');
  for (let left = pad; left > 0; left -= 1 << 20) await write(' '.repeat(Math.min(left, 1 << 20)));
  await new Promise((resolve, reject) => out.end((e) => (e ? reject(e) : resolve())));
  return file;
}

test("a sweep's bands file near the limit opens, or is refused, with no long task of the page", { timeout: 600_000 }, async () => {
  const limit = 50 * 1024 * 1024;
  const padded = await writeBands('padded-bands.json', 2, 31, limit - 10_000);
  const dense = await writeBands('dense-bands.json', 1, 1_000_000);
  const many = await writeArray('many-points.json', '[0,0,0,0]', 5_200_000,
    '{"kind":"cga sweep bands","command":"experiment","generations":10,"statistic":"","settings":[{"label":"a","values":[],"seeds":[1],"points":', '}]}');
  // The most points a bands file may hold, in one band: far from the limit, the most the page draws.
  const most = await writeBands('most-bands.json', 1, 50_000);
  const refused = (points) => new RegExp(`^This bands file cannot be opened: a bands file of ${points} points, more than the 50000 the page takes\\.$`);
  // Each file, what the page says, and the longest task allowed (medians). The worker counts a file's points before it
  // builds them (src/sweep/bands.rs), so millions are refused without taking their memory: built, 5.2 million points
  // took 166 MB, and letting that go when the worker ended cost the page a task of 60 to 110 ms.
  const cases = [
    [padded, /^Figure 5 of a sweep of cga experiment, 2 settings: prey_hazard=0: median/, BANDS_LONG_TASK_MS],
    [dense, refused(1_000_000), BANDS_LONG_TASK_MS],
    [many, refused(5_200_000), BANDS_LONG_TASK_MS],
    [most, /^Figure 5 of a sweep of cga experiment, 1 settings: prey_hazard=0: median [\d.]+ at generation 0 to [\d.]+ at generation 499990 /, BANDS_LONG_TASK_MS],
  ];
  const measured = [];
  for (const [file, message, under] of cases) {
    const { size } = await stat(file);
    const opens = message.source.startsWith('^Figure 5');
    console.log(`${path.basename(file)}: ${size} bytes`);
    if (file !== most) assert.ok(size < limit && size > 0.8 * limit, `${path.basename(file)} is near the limit (${size} bytes)`);
    const rounds = [];
    for (let round = 1; round <= ROUNDS; round++) {
      const { context, page, errors } = await openApp(env);
      try {
        await page.locator('#files-panel > summary').click();
        await watch(page);
        const t0 = Date.now();
        await open(page, file);
        await page.waitForFunction(() => document.getElementById('import-error').textContent !== ''
          || document.getElementById('plot-text').textContent.includes('sweep'), null, { timeout: 120_000 });
        const openMs = Date.now() - t0;
        // The plot is drawn, and its text written, in the next frames.
        await page.waitForTimeout(1_500);
        rounds.push(await seen(page));
        const memory = await page.evaluate(() => window.predatorApp.wasmMemory());
        console.log(`${path.basename(file)} round ${round}: ${opens ? 'opened' : 'refused'} in ${openMs} ms, wasm memory ${(memory / 1e6).toFixed(1)} MB`);
        if (opens) {
          assert.equal(await page.locator('#import-error').textContent(), '', 'no import error');
          assert.match(await page.locator('#plot-text').textContent(), message);
        } else {
          assert.match(await page.locator('#import-error').textContent(), message);
        }
        assert.deepEqual(errors, [], 'no console errors or uncaught page errors');
      } finally {
        await context.close();
      }
    }
    measured.push([path.basename(file), rounds, under]);
  }
  // Every file's medians are printed before the first that breaks a bound fails the test.
  const broken = measured.map(([name, rounds, under]) => {
    try { assertResponsive(name, rounds, under); return null; } catch (e) { return e; }
  }).filter(Boolean);
  if (broken.length) throw broken[0];
});
