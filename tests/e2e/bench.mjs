// bench.mjs: browser benchmark (not a test; `npm run bench:browser`). Prints a report:
//  - generations per second overall at the paper's settings with rendering on (the page's own
//    loop at "As fast as possible", including the generations that run the 100 fixed starts);
//  - the wasm time of one generation's evaluation (256 × 10 × 100, no fixed evaluation),
//    median of ≥ 20 runs, timed with performance.now() around BatchEvaluator.evaluate() (what the
//    page's Web Worker runs), and beside it Run.step_generation() (evaluation and breeding);
//  - the native criterion figure for the same work (benches/generation.rs, `generation/random`),
//    and the ratio wasm / native;
//  - the longest main-thread task during the run, and how many took over 50 ms.
//
// Options (environment): BENCH_SECONDS (run length, default 25), BENCH_REPS (wasm timings,
// default 30), BENCH_DEFAULT_SECONDS (the run at the default speed, default 10), NATIVE_MS (skip cargo bench and use this native median, in ms), or the
// argument --native-ms=<ms>. Requires a built pkg/ (bash scripts/build-wasm.sh).
import { spawnSync } from 'node:child_process';
import { writeFile, mkdir } from 'node:fs/promises';
import { existsSync, readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { setup, readStatus, ROOT, ARTIFACTS } from './helpers.mjs';

const SECONDS = Number(process.env.BENCH_SECONDS ?? 25);
const DEFAULT_SECONDS = Number(process.env.BENCH_DEFAULT_SECONDS ?? 10);
const REPS = Math.max(20, Number(process.env.BENCH_REPS ?? 30));
const nativeArg = process.argv.find((a) => a.startsWith('--native-ms='))?.split('=')[1];

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};
const fmt = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : 'n/a');

/**
 * Native medians (ms) of one generation's evaluation from benches/generation.rs: `random`
 * (every episode simulated) and, when the bench has it, `random_memo` (what a trial runs:
 * remembered episodes, one thread), which is what the wasm `BatchEvaluator` (the page's worker) does.
 * NATIVE_MS / --native-ms=<ms> skips cargo and is taken as the matching (trial) figure.
 */
function nativeMedians() {
  const given = nativeArg ?? process.env.NATIVE_MS;
  if (given !== undefined) return { trial: Number(given), plain: NaN, source: 'given' };
  if (!existsSync(path.join(ROOT, 'benches/generation.rs'))) return { trial: NaN, plain: NaN, source: 'no benches/generation.rs' };
  console.error('bench: running `cargo bench --bench generation -- --noplot generation/random` (native) …');
  const r = spawnSync('cargo', ['bench', '--bench', 'generation', '--', '--noplot', 'generation/random'], {
    cwd: ROOT, encoding: 'utf8', env: { ...process.env, PATH: `${process.env.HOME}/.cargo/bin:${process.env.PATH}` },
    maxBuffer: 64 << 20,
  });
  const out = `${r.stdout}\n${r.stderr}`;
  const captures = Number(/random: (\d+) captures/.exec(out)?.[1] ?? NaN);
  const one = (name) => {
    // Criterion's own median estimate (ns), else the middle figure of its printed line.
    const est = path.join(ROOT, `target/criterion/generation/${name}/new/estimates.json`);
    if (r.status === 0 && existsSync(est)) {
      try { return JSON.parse(readFileSync(est, 'utf8')).median.point_estimate / 1e6; } catch { /* below */ }
    }
    const m = new RegExp(`generation/${name}\\s[\\s\\S]*?time:\\s*\\[\\s*[\\d.]+\\s*\\S+\\s+([\\d.]+)\\s*(ns|µs|us|ms|s)\\b`).exec(out);
    if (!m) return NaN;
    return Number(m[1]) * { ns: 1e-6, µs: 1e-3, us: 1e-3, ms: 1, s: 1e3 }[m[2]];
  };
  const plain = one('random');
  const memo = one('random_memo');
  const hasMemo = /random_memo/.test(out);
  if (!Number.isFinite(plain) && !Number.isFinite(memo)) {
    return { trial: NaN, plain: NaN, captures, source: `cargo bench failed (status ${r.status}): ${out.slice(-400)}` };
  }
  return {
    trial: hasMemo ? memo : plain,
    plain,
    captures,
    source: hasMemo ? 'criterion medians of generation/random_memo (as a trial runs) and generation/random (every episode simulated)'
      : 'criterion median of generation/random',
  };
}

/**
 * Opens the page (paper settings), picks speed `speed`, runs `seconds`, pauses. Returns
 * generations per second, the page's own shown rate, and the long tasks during the run.
 */
async function pageRun(env, speed, seconds) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.addInitScript(() => {
      window.__longtasks = [];
      window.__frames = [];
      try {
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) window.__longtasks.push({ start: e.startTime, duration: e.duration });
        }).observe({ type: 'longtask', buffered: true });
      } catch (e) { window.__longtasks = null; }
      let last = 0;
      const f = (t) => { if (last) window.__frames.push(t - last); last = t; requestAnimationFrame(f); };
      requestAnimationFrame(f);
    });
    await page.goto(env.base);
    await page.waitForFunction(() => !document.getElementById('start')?.disabled, null, { timeout: 30_000 });
    const s0 = await readStatus(page);
    if (s0.generations !== 300) console.error(`bench: warning: the page opened with ${s0.generations} generations, not the paper's 300`);
    await page.selectOption('#speed', speed);
    const G = s0.generations + 1; // generations 0..G-1 per trial
    const total = (s) => (s.trial - 1) * G + Math.max(s.generation, -1);
    const runStart = await page.evaluate(() => { window.__frames.length = 0; return performance.now(); });
    await page.click('#start');
    const t0 = Date.now();
    const first = await readStatus(page);
    const samples = [];
    let last = first;
    while (Date.now() - t0 < seconds * 1000) {
      await page.waitForTimeout(500);
      last = await readStatus(page);
      samples.push(Number(last.speed));
      if (/finished/i.test(last.state)) break;
    }
    const elapsed = (Date.now() - t0) / 1000;
    await page.click('#start'); // pause
    const [runEnd, frames, inWorker, workerMs] = await page.evaluate(() => [performance.now(), window.__frames.slice(),
      window.predatorApp.evolver.inWorker(), window.predatorApp.evolver.generationMs()]);
    const tasks = await page.evaluate(([a, b]) => (window.__longtasks === null ? null
      : window.__longtasks.filter((t) => t.start >= a && t.start <= b)), [runStart, runEnd]);
    const gens = total(last) - total(first);
    const durations = (tasks ?? []).map((t) => t.duration);
    return {
      speed,
      generations: gens,
      seconds: elapsed,
      gps: gens / elapsed,
      shownSpeedMedian: median(samples.filter(Number.isFinite)),
      frameMedianMs: median(frames),
      frameP95Ms: [...frames].sort((x, y) => x - y)[Math.floor(0.95 * frames.length)] ?? NaN,
      longtasksSupported: tasks !== null,
      longTasks: durations.length,
      longestTask: durations.length ? Math.max(...durations) : 0,
      longTaskMedian: median(durations),
      tasksOver50: durations.filter((d) => d > 50).length,
      inWorker,
      workerGenerationMs: median(workerMs),
      workerGenerations: workerMs.length,
      pageErrors: errors,
    };
  } finally {
    await context.close();
  }
}

async function main() {
  const env = await setup();
  const report = {};
  try {
    // 1. One generation's evaluation in wasm, first and on a page of its own (nothing else running).
    const ctx2 = await env.browser.newContext();
    const p2 = await ctx2.newPage();
    await p2.goto(`${env.base}pkg/`); // any same-origin document; the module is imported below
    let times = await p2.evaluate(async (reps) => {
      const wasm = await import('/pkg/predator_cga.js');
      await wasm.default();
      const params = new wasm.Params();
      params.set('fixed_positions', '0'); // no fixed evaluation: 256 × 10 × 100 only
      params.set('seed', '1');
      const out = [];
      const withBreeding = [];
      let captures = NaN;
      // V8 compiles wasm lazily and tiers hot functions up (Liftoff → TurboFan) in the
      // background: on this 2-CPU machine the first ~25 generations are noisy and up to 2.5×
      // slower, so time only after a generous warm-up, and report the cold runs apart.
      const WARM = 30;
      const cold = [];
      for (let i = 0; i < reps + WARM; i++) {
        // What the page's worker does for a generation: its BatchEvaluator (fresh, so nothing
        // is remembered from the previous rep) on generation 0 of seed 1, all 256 individuals.
        const run = new wasm.Run(params);
        const batch = run.next_batch(1e9);
        const evaluator = new wasm.BatchEvaluator(run.config_json());
        const [fixed, chromosomes, starts] = [batch.fixed, batch.chromosomes(), batch.starts()];
        const a = performance.now();
        const results = evaluator.evaluate(fixed, chromosomes, starts);
        const b = performance.now();
        if (results.length !== 4 * 256) throw new Error(`${results.length / 4} results`);
        captures = 0;
        for (let k = 1; k < results.length; k += 4) captures += results[k];
        evaluator.free();
        batch.free();
        // And the same generation evaluated and bred on the page's thread (Run.step_generation).
        const c = performance.now();
        const g = run.step_generation();
        const d = performance.now();
        if (g !== 1) throw new Error(`step_generation completed ${g} generations`);
        run.free();
        if (i >= WARM) { out.push(b - a); withBreeding.push(d - c); } else cold.push(b - a);
        await new Promise((r) => setTimeout(r, 0)); // let the background compiler finish
      }
      return { out, captures, cold, withBreeding };
    }, REPS);
    report.wasmCaptures = times.captures;
    report.wasmColdFirst = times.cold[0];
    report.wasmColdMedian = median(times.cold);
    report.wasmStepMs = median(times.withBreeding);
    times = times.out;
    report.wasmMs = median(times);
    report.wasmMin = Math.min(...times);
    report.wasmReps = times.length;
    await ctx2.close();

    // 2. The page's own loop at the paper's settings, rendering on: first "As fast as
    //    possible" (generations per second), then the default "1 generation per frame".
    report.max = await pageRun(env, 'max', SECONDS);
    report.perFrame = await pageRun(env, '1', DEFAULT_SECONDS);
  } finally {
    await env.close();
  }

  const native = nativeMedians();
  report.nativeMs = native.trial;
  report.nativePlainMs = native.plain;
  report.nativeCaptures = native.captures;
  report.nativeSource = native.source;
  report.ratio = report.wasmMs / report.nativeMs;
  report.loadavg = os.loadavg();
  report.cpus = os.cpus().length;

  const ok = (b) => (b ? 'OK  ' : 'MISS');
  const tasks = (r) => (r.longtasksSupported
    ? `longest task ${fmt(r.longestTask, 0)} ms, ${r.tasksOver50} tasks over 50 ms (median long task ${fmt(r.longTaskMedian, 0)} ms)`
    : 'long tasks not observable');
  const m = report.max;
  const d = report.perFrame;
  const same = Number.isFinite(report.nativeCaptures)
    ? (report.nativeCaptures === report.wasmCaptures
      ? `; the same work: ${report.wasmCaptures} captures in 2560 episodes in both`
      : `; NOTE captures differ: wasm ${report.wasmCaptures}, native ${report.nativeCaptures} (not the same population/starts)`)
    : '';
  const lines = [
    'Browser benchmark: paper settings (population 256, 10 starts × 100 steps, 100 fixed starts every 10th generation), Chromium headless',
    `  machine: ${report.cpus} CPUs, load average ${report.loadavg.map((x) => x.toFixed(2)).join(' / ')} (1/5/15 min) at the end`,
    `  generations/s, "As fast as possible", rendering on: ${fmt(m.gps, 1)} (${m.generations} generations in ${fmt(m.seconds, 1)} s; the page showed a median ${fmt(m.shownSpeedMedian, 1)})   ${ok(m.gps >= 30)} target ≥ 30`,
    `      frames: median ${fmt(m.frameMedianMs, 1)} ms, 95th percentile ${fmt(m.frameP95Ms, 1)} ms; ${tasks(m)}   ${ok(m.tasksOver50 === 0)} target no task > 50 ms`,
    `      evaluation ${m.inWorker ? `in the Web Worker: median ${fmt(m.workerGenerationMs)} ms for a generation's own starts (the evolving population, last ${m.workerGenerations} generations)` : 'on the page\'s thread (no worker started)'}`,
    `  generations/s, "1 generation per frame" (default): ${fmt(d.gps, 1)} (${d.generations} in ${fmt(d.seconds, 1)} s)`,
    `      frames: median ${fmt(d.frameMedianMs, 1)} ms, 95th percentile ${fmt(d.frameP95Ms, 1)} ms; ${tasks(d)}   ${ok(d.tasksOver50 === 0)} target no task > 50 ms`,
    `  wasm, one generation's evaluation (256 × 10 × 100, no fixed; the worker's BatchEvaluator, seed 1 generation 0): median ${fmt(report.wasmMs)} ms, min ${fmt(report.wasmMin)} ms over ${report.wasmReps} runs after a warm-up of 30   ${ok(report.wasmMs <= 12)} target ≤ 12 ms`,
    `      (evaluated and bred on the page's thread, Run.step_generation: median ${fmt(report.wasmStepMs)} ms)`,
    `      (cold: the very first run ${fmt(report.wasmColdFirst)} ms, median of the 30 warm-up runs ${fmt(report.wasmColdMedian)} ms)`,
    `  native, same work: ${fmt(report.nativeMs)} ms${Number.isFinite(report.nativePlainMs) && report.nativePlainMs !== report.nativeMs ? ` (every episode simulated: ${fmt(report.nativePlainMs)} ms)` : ''} — ${report.nativeSource}${same}`,
    `  ratio wasm / native (medians): ${fmt(report.ratio)}×   ${ok(report.ratio <= 1.3)} target ≤ 1.3×`,
    [...m.pageErrors, ...d.pageErrors].length ? `  page errors: ${[...m.pageErrors, ...d.pageErrors].join(' | ')}` : '  page errors: none',
  ];
  console.log(lines.join('\n'));
  await mkdir(ARTIFACTS, { recursive: true });
  await writeFile(path.join(ARTIFACTS, 'bench.json'), JSON.stringify(report, null, 2));
}

main().catch((e) => { console.error(e); process.exit(1); });
