// helpers.mjs: what every e2e test file shares: one server + Chromium per file, opening the
// app with a URL fragment, collecting console/page errors, reading the status line, pixel
// checks on canvases, screenshots into test-artifacts/.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, readFile, rm } from 'node:fs/promises';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { launchBrowser, startServer } from './browser.mjs';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const ARTIFACTS = path.join(ROOT, 'test-artifacts');

/** Movement names by code, as the paper's Table 1 gives them for the predator (docs/model.md section 2). */
export const MOVES = [
  'Forwards', 'Backwards', 'Right-Forward', 'Left-Forward',
  'Rotate-Right', 'Rotate-Left', 'Backup-Right', 'Backup-Left',
];

/** The screens every view is looked at on: a laptop, a projector (1920×1080) and a phone. */
export const VIEWPORTS = [
  { name: 'desktop', width: 1280, height: 720 },
  { name: 'fullhd', width: 1920, height: 1080 },
  { name: 'phone', width: 390, height: 844 },
];

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

/**
 * Runs axe-core in `page` with every rule, the experimental ones too; returns the violations in short. The page's
 * context must bypass the CSP (`openApp(…, { bypassCSP: true })` or a context made so), as the script is injected.
 */
export async function axeViolations(page) {
  await page.addScriptTag({ path: AXE });
  return page.evaluate(async () => {
    const experimental = window.axe.getRules(['experimental']).map((r) => r.ruleId);
    const result = await window.axe.run(document, { rules: Object.fromEntries(experimental.map((id) => [id, { enabled: true }])) });
    return result.violations.map((v) => `${v.id} ×${v.nodes.length} (${v.nodes[0].target.join(' ')}: ${v.nodes[0].failureSummary.replace(/\s+/g, ' ').slice(0, 160)})`);
  });
}

/** A small run (seconds, not minutes) for tests that do not need the paper's settings. */
export const SMALL = {
  seed: 42, population: 24, generations: 40, starts_per_generation: 4,
  fixed_positions: 8, fixed_interval: 3, trials: 2,
};

/** `#seed=…&population=…` from an object, in the link format of docs/url-format.md. */
export function runHash(params) {
  return '#' + Object.entries(params)
    .map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(String(v))}`).join('&');
}

/**
 * Runs `cga args…`: CGA_BIN if set, else target/release/cga if it is built, else `cargo run --release`.
 * Resolves to its stdout; rejects with its stderr's end when it fails.
 */
export async function runCga(args) {
  const release = path.join(ROOT, 'target', 'release', 'cga');
  const [cmd, cmdArgs] = process.env.CGA_BIN ? [process.env.CGA_BIN, args]
    : existsSync(release) ? [release, args]
      : ['cargo', ['run', '--quiet', '--release', '--bin', 'cga', '--', ...args]];
  const env = { ...process.env, PATH: `${process.env.HOME}/.cargo/bin:${process.env.PATH}` };
  const { code, stdout, stderr } = await new Promise((resolve, reject) => {
    const p = spawn(cmd, cmdArgs, { cwd: ROOT, env, stdio: ['ignore', 'pipe', 'pipe'] });
    let so = ''; let se = '';
    p.stdout.on('data', (d) => { so += d; });
    p.stderr.on('data', (d) => { se += d; });
    p.on('error', reject);
    p.on('close', (c) => resolve({ code: c, stdout: so, stderr: se }));
  });
  if (code !== 0) throw new Error(`${cmd} ${cmdArgs.join(' ')} failed (${code}):\n${stderr.slice(-2000)}`);
  return stdout;
}

/**
 * Runs `cga experiment` with these trials, generations, seed and `--set` values: CGA_BIN if set, else
 * target/release/cga if it is built, else `cargo run --release`. Resolves to {stdout, runJson, csv, seconds,
 * fingerprint} (seconds: the command's wall time).
 */
export async function cliExperiment({ trials, generations, seed, config = {} }) {
  const out = await mkdtemp(path.join(os.tmpdir(), 'cga-e2e-'));
  const args = ['experiment', '--trials', String(trials), '--generations', String(generations),
    ...(seed === undefined ? [] : ['--seed', String(seed)]),
    ...Object.entries(config).flatMap(([k, v]) => ['--set', `${k}=${v}`]), '--out', out];
  const t0 = performance.now();
  try {
    const stdout = await runCga(args);
    const seconds = (performance.now() - t0) / 1000;
    const runJson = JSON.parse(await readFile(path.join(out, 'run.json'), 'utf8'));
    const csv = await readFile(path.join(out, 'generations.csv'), 'utf8');
    const fingerprint = /^fingerprint ([0-9a-f]{16})$/m.exec(stdout)?.[1];
    return { stdout, runJson, csv, seconds, fingerprint };
  } finally {
    await rm(out, { recursive: true, force: true });
  }
}

/** Starts the static server and Chromium; `close()` stops both. */
export async function setup() {
  const server = await startServer(0);
  const browser = await launchBrowser();
  return {
    server, browser, base: server.url,
    close: async () => { await browser.close(); await server.close(); },
  };
}

/**
 * Opens the app in a fresh context (its own localStorage) at `base` + `hash`; waits for the
 * wasm to load (the Start button becomes enabled). Returns {context, page, errors}, where
 * `errors` collects console errors and uncaught page errors as strings.
 */
export async function openApp(env, hash = '', opts = {}) {
  const context = opts.context ?? await env.browser.newContext({
    viewport: opts.viewport ?? { width: 1280, height: 720 },
    permissions: ['clipboard-read', 'clipboard-write'],
    // Only for tests that inject a script of their own (axe-core): the page's CSP refuses inline scripts.
    bypassCSP: opts.bypassCSP ?? false,
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  // A native confirm() (if the page uses one) is accepted; the page's <dialog> is handled
  // where a test expects it.
  page.on('dialog', (d) => d.accept());
  await page.goto(env.base + hash);
  if (opts.wait !== false) await waitReady(page);
  return { context, page, errors };
}

/**
 * Replays `generation` of the trial chosen: types it into the replay's generation and presses Enter, as a person
 * does (the paper's generations also have buttons: `#replay-generation-paper button[data-generation="50"]`).
 */
export async function chooseGeneration(page, generation) {
  const input = page.locator('#replay-generation');
  await input.fill(String(generation));
  await input.press('Enter');
}

/** What the replay's generation offers: { min, max, value, disabled, paper } (paper: the quick choices' numbers). */
export function generationChoices(page) {
  return page.evaluate(() => {
    const input = document.getElementById('replay-generation');
    const group = document.getElementById('replay-generation-paper-group');
    const paper = group.hidden ? [] : [...document.querySelectorAll('#replay-generation-paper button')].map((b) => Number(b.dataset.generation));
    return { min: Number(input.min), max: Number(input.max), value: input.value, disabled: input.disabled, paper };
  });
}

/**
 * The runs saved in the page's IndexedDB (www/run-store.js), as the offer describes them: [{ id, savedAt, seed, mode,
 * trial, generation, done, fingerprint, … }], oldest first.
 */
export async function storedRuns(page) {
  return page.evaluate(async () => {
    // Opening a database that does not exist would make an empty one, which the page could not upgrade.
    if (!(await indexedDB.databases()).some((d) => d.name === 'predator-cga')) return [];
    const db = await new Promise((resolve, reject) => {
      const open = indexedDB.open('predator-cga');
      open.onsuccess = () => resolve(open.result);
      open.onerror = () => reject(open.error);
    });
    const runs = await new Promise((resolve, reject) => {
      const all = db.transaction('runs').objectStore('runs').getAll();
      all.onsuccess = () => resolve(all.result);
      all.onerror = () => reject(all.error);
    });
    db.close();
    return runs.map((r) => ({ id: r.id, savedAt: r.savedAt, ...r.summary })).sort((x, y) => (x.savedAt ?? 0) - (y.savedAt ?? 0));
  });
}

/** The offer's item (a list item with its Resume and Discard buttons) whose text matches `pattern`. */
export function offeredRun(page, pattern) {
  return page.locator('#resume-list li').filter({ hasText: pattern });
}

/** Waits until the app has loaded its wasm: the Start button is enabled. */
export async function waitReady(page, timeout = 20_000) {
  await page.waitForFunction(() => {
    const b = document.getElementById('start');
    return b && !b.disabled;
  }, null, { timeout });
}

/** The status line read as numbers/text. */
export async function readStatus(page) {
  return page.evaluate(() => {
    const t = (id) => document.getElementById(id)?.textContent?.trim() ?? '';
    const num = (s) => { const m = /(\d+)/.exec(s); return m ? Number(m[1]) : NaN; };
    const gen = t('status-generation');
    const trial = t('status-trial');
    // "Generation 0 of 300 not yet evaluated" before anything ran: -1 (nothing evaluated).
    const latest = /not yet evaluated/.test(gen) ? -1 : num(gen);
    return {
      text: document.getElementById('status')?.textContent?.replace(/\s+/g, ' ').trim() ?? '',
      state: t('status-state'),
      generation: latest,
      generations: num(/of\s+(\d+)/.exec(gen)?.[1] ?? ''),
      trial: num(trial),
      trials: num(/of\s+(\d+)/.exec(trial)?.[1] ?? ''),
      best: t('status-best'),
      mean: t('status-mean'),
      capture: t('status-capture'),
      speed: t('status-speed'),
      fingerprint: t('fingerprint'),
    };
  });
}

/** Waits until the status line shows generation ≥ `min` (of trial ≥ `trial`, if given); with `pause`, presses Pause then. */
export async function waitGeneration(page, min, { trial = 1, timeout = 30_000, pause = false } = {}) {
  await page.waitForFunction(([lo, tr, stop]) => {
    const s = document.getElementById('status-generation')?.textContent ?? '';
    const t = Number(/(\d+)/.exec(document.getElementById('status-trial')?.textContent ?? '')?.[1]);
    const m = /(\d+)/.exec(s);
    if (!m) return false;
    const g = /not yet evaluated/.test(s) ? -1 : Number(m[1]);
    const reached = t > tr || (t === tr && g >= lo);
    if (!reached || !stop) return reached;
    // `pause`: press Pause in the same frame (the run must still be running then).
    const b = document.getElementById('start');
    if (b.disabled || b.textContent.trim() !== 'Pause') throw new Error(`no Pause to press at ${s}`);
    b.click();
    return true;
  }, [min, trial, pause], { timeout, polling: pause ? 'raf' : 50 });
}

/**
 * Waits until nothing is being evaluated: the status is not "Stepping" and the status line
 * has no "evaluating …" part. (The status line shows generation g as soon as its
 * selection phase is recorded, while its fixed evaluation may still be running.)
 */
export async function waitIdle(page, timeout = 30_000) {
  await page.waitForFunction(() => {
    const state = document.getElementById('status-state')?.textContent ?? '';
    const gen = document.getElementById('status')?.parentElement?.textContent ?? '';
    return !/Stepping|Running/.test(state) && !/evaluating/.test(gen);
  }, null, { timeout, polling: 50 });
}

/** Presses Step once and waits until that generation is complete; returns the status. */
export async function stepOnce(page) {
  await waitIdle(page);
  const before = await readStatus(page);
  await page.getByRole('button', { name: 'Step', exact: true }).click();
  await page.waitForFunction((fp) => {
    const state = document.getElementById('status-state')?.textContent ?? '';
    const gen = document.getElementById('status')?.parentElement?.textContent ?? '';
    return !/Stepping|Running/.test(state) && !/evaluating/.test(gen)
      && document.getElementById('fingerprint').textContent.trim() !== fp;
  }, before.fingerprint, { timeout: 30_000, polling: 50 });
  return readStatus(page);
}

/**
 * Presses Step until the status line shows generation `target` of trial `trial` (1-based; default 1), complete.
 * A run already past that point (a later trial, or a later generation of that trial) is an error: the caller
 * would compare two different points of the run.
 */
export async function stepTo(page, target, { trial = 1 } = {}) {
  await waitIdle(page);
  for (let guard = 0; guard < 400 * trial; guard++) {
    const s = await readStatus(page);
    if (s.trial > trial || (s.trial === trial && s.generation > target)) {
      throw new Error(`the run is at trial ${s.trial}, generation ${s.generation}: past trial ${trial}, generation ${target}`);
    }
    if (s.trial === trial && s.generation === target) return s;
    await stepOnce(page);
  }
  throw new Error(`could not step to trial ${trial}, generation ${target}`);
}

/** Waits until the run is paused (the Start button says "Start" again) and the counter is still. */
export async function waitPaused(page, timeout = 10_000) {
  await page.waitForFunction(() => {
    const b = document.getElementById('start');
    return b && /^\s*(Start|Resume)\b/i.test(b.textContent) && !/Pause/i.test(b.textContent);
  }, null, { timeout });
}

/** Resolves once the status line (generation and fingerprint) stays the same for `frames` animation frames. */
export async function settledStatus(page, frames = 10) {
  return page.evaluate(async (n) => {
    const read = () => document.getElementById('status-generation').textContent
      + document.getElementById('fingerprint').textContent;
    let last = read();
    for (let i = 0; i < n; i++) {
      await new Promise((r) => requestAnimationFrame(() => r()));
      const now = read();
      if (now !== last) { last = now; i = 0; }
    }
    return last;
  }, frames).then(() => readStatus(page));
}

/** Pixel statistics of a canvas: {width, height, distinct colours, non-background share}. */
export async function canvasStats(page, id) {
  return page.evaluate((cid) => {
    const c = document.getElementById(cid);
    if (!c || !(c instanceof HTMLCanvasElement)) return { missing: true };
    const ctx = c.getContext('2d');
    const { width, height } = c;
    const d = ctx.getImageData(0, 0, width, height).data;
    const counts = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3];
      counts.set(k, (counts.get(k) ?? 0) + 1);
    }
    let bgCount = 0;
    for (const v of counts.values()) bgCount = Math.max(bgCount, v);
    const total = width * height;
    // A cheap hash of the pixels, to tell whether the picture changed.
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 16) { h ^= d[i] | (d[i + 1] << 8) | (d[i + 2] << 16); h = Math.imul(h, 16777619); }
    return { width, height, distinct: counts.size, nonBackground: (total - bgCount) / total, hash: h >>> 0 };
  }, id);
}

/** Saves a screenshot under test-artifacts/ and returns its path. */
export async function screenshot(page, name, opts = {}) {
  await mkdir(ARTIFACTS, { recursive: true });
  const file = path.join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path: file, ...opts });
  return file;
}

/** Saves a screenshot of one element (a locator) under test-artifacts/ and returns its path. */
export async function elementShot(locator, name) {
  await mkdir(ARTIFACTS, { recursive: true });
  const file = path.join(ARTIFACTS, `${name}.png`);
  await locator.screenshot({ path: file });
  return file;
}

/**
 * The policy table's 64 cells in state order (8·obstacle + target): each cell's accessible
 * name ("<short word>: <movement>, obstacle …; visited …") and its visible text (glyph + short word).
 */
export async function policyCells(page) {
  return page.evaluate(() => {
    const cells = [...document.querySelectorAll('#policy-table button')];
    const labels = new Array(64).fill(null);
    const texts = new Array(64).fill(null);
    cells.forEach((b, i) => {
      const s = b.dataset.state !== undefined ? Number(b.dataset.state) : i;
      labels[s] = b.getAttribute('aria-label') ?? b.textContent;
      texts[s] = (b.textContent ?? '').replace(/\s+/g, ' ').trim();
    });
    return { count: cells.length, labels, texts };
  });
}

/** The movement code a cell's accessible name names (-1 if none): "Bk L: Backup-Left, obstacle …; visited …". */
export function cellCode(label) {
  if (label == null) return -1;
  const m = /^[^:]*:\s*([A-Za-z-]+)/.exec(label);
  return m ? MOVES.indexOf(m[1]) : -1;
}

/** The 64 codes the table shows, as a 64-digit string ('?' where a cell names no movement). */
export async function policyDigits(page) {
  const { labels } = await policyCells(page);
  return labels.map((l) => { const c = cellCode(l); return c < 0 ? '?' : String(c); }).join('');
}

/** A reproducible 64-digit octal chromosome with every code present. */
export function knownChromosome() {
  let s = '';
  for (let i = 0; i < 64; i++) s += String((i * 5 + (i >> 3)) % 8);
  return s;
}

/** Confirms the page's reset question (its <dialog>); resolves to whether it was asked. */
export async function confirmResetIfAsked(page) {
  const dialog = page.locator('#confirm-reset');
  if (await dialog.count() === 0) return false;
  try {
    await dialog.waitFor({ state: 'visible', timeout: 2_000 });
  } catch { return false; }
  await page.locator('#confirm-discard').click();
  await dialog.waitFor({ state: 'hidden', timeout: 2_000 });
  return true;
}
