// bench.mjs: browser benchmark (not a test; `npm run bench:browser`). Prints a report:
//  - generations per second overall at the paper's settings with rendering on (the page's own
//    loop at "As fast as possible", including the generations that run the 100 fixed starts);
//  - the wasm time of one generation's evaluation (256 × 10 × 100, no fixed evaluation): what a
//    page's Web Worker runs (BatchEvaluator.evaluate), timed with performance.now(), and beside it
//    Run.step_generation() (evaluation and breeding on the page's thread);
//  - the native time of the same work (benches/generation.rs run with GENERATION_RAW=1: the
//    `generation/random_memo` case, one thread, in the copy of its loop the processor runs, at most the one
//    CGA_CPU allows: src/cga/cpu.rs), and the ratio wasm / native. This VM's speed
//    drifts by up to 1.5× within minutes, so native and wasm are timed in alternating blocks, and
//    the ratio is the median over the blocks of each wasm block's median over the native one's;
//  - the longest main-thread task during a run, and how many took over 50 ms; for each task and each long animation
//    frame over 50 ms (the Long Animation Frame API), the scripts that ran in it (invoker, function@file, the style and
//    layout they forced, the frame's own rendering after them) and the page's parts timed in it: every call over 3 ms
//    of the panels' ticks, the evolver, the run's wasm methods (Run.*) and localStorage writes;
//  - last, the whole paper experiment (5 trials × 300 generations, fixed evaluations included) in
//    the page at "As fast as possible", rendering on, from pressing Start to the last generation,
//    and `cga experiment --trials 5 --generations 300` (target/release/cga, or CGA_BIN) on the same
//    machine, in alternating pairs; both must give the same fingerprint. It says where the page's
//    time went (the workers' busy share, the page's thread's drawing and breeding), and its last line
//    is exactly `experiment: page S1 s, cli S2 s, ratio R` (medians over the pairs).
//
// With BENCH_COEVOLUTION=1, also the wasm time of a co-evolution generation against a predator
// generation of the paper's experiment (docs/model.md section 10, "What a co-evolution generation
// costs"; benches/coevolution.rs is the native one): at generations 1 and 51 of seed 1, each restored from its saved state and
// stepped once (Run.step_generation: both populations evaluated and bred), in 30 alternating
// pairs, the ratio being the median of the pairs' ratios. Alone:
//   BENCH_COEVOLUTION=1 BENCH_TIMING=0 BENCH_SECONDS=0 BENCH_DEFAULT_SECONDS=0 BENCH_EXPERIMENT=0 npm run bench:browser
// Options (environment): BENCH_SECONDS (run length, default 25), BENCH_REPS (timed generations
// each of native and wasm, default 60), BENCH_DEFAULT_SECONDS (the run at the default speed,
// default 10), NATIVE_MS (skip the native timing and use this median, in ms), or the argument
// --native-ms=<ms>. BENCH_TIMING=0 skips the wasm and native timing of one generation;
// BENCH_EXPERIMENT=0 skips the experiment; BENCH_EXPERIMENT_RUNS (pairs of page and CLI runs,
// default 1); BENCH_WORKERS (the page's worker count, `#workers=N`; default: one per core the
// browser reports); BENCH_MEMORY_MINUTES (default 0: skipped) cycles small experiments at "As fast as possible"
// for that long and reports the wasm memory of the page and of each worker after the first minute and at the
// end. The experiment line alone:
//   BENCH_TIMING=0 BENCH_SECONDS=0 BENCH_DEFAULT_SECONDS=0 npm run bench:browser
// Requires a built pkg/ (bash scripts/build-wasm.sh) and the CLI (cargo build --release --bin cga).
import { spawn, spawnSync } from 'node:child_process';
import readline from 'node:readline';
import { writeFile, mkdir } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { setup, readStatus, cliExperiment, ROOT, ARTIFACTS } from './helpers.mjs';
import { chromiumThreads, chromiumCpuBetween, childrenCpuSeconds } from './cpu-time.mjs';

const SECONDS = Number(process.env.BENCH_SECONDS ?? 25);
const DEFAULT_SECONDS = Number(process.env.BENCH_DEFAULT_SECONDS ?? 10);
const REPS = Math.max(20, Number(process.env.BENCH_REPS ?? 60));
const TIMING = process.env.BENCH_TIMING !== '0';
const EXPERIMENT = process.env.BENCH_EXPERIMENT !== '0';
const COEVOLUTION = process.env.BENCH_COEVOLUTION === '1';
/** Alternating pairs of a predator and a co-evolution generation, at each generation timed. */
const COEVOLUTION_PAIRS = 30;
const EXPERIMENT_RUNS = Math.max(1, Number(process.env.BENCH_EXPERIMENT_RUNS ?? 1));
const MEMORY_MINUTES = Number(process.env.BENCH_MEMORY_MINUTES ?? 0);
const WORKERS = process.env.BENCH_WORKERS ? Number(process.env.BENCH_WORKERS) : undefined;
/** The page's link: only the worker count, when one is given (the run is the paper's, seed 1). */
const LINK = WORKERS === undefined ? '' : `#workers=${WORKERS}`;
/** Alternating blocks of native and wasm timings (the ratio is taken block by block). */
const ROUNDS = 10;
const nativeArg = process.argv.find((a) => a.startsWith('--native-ms='))?.split('=')[1];

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};
const fmt = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : 'n/a');

/**
 * The native side: builds benches/generation.rs and starts it with GENERATION_RAW=1, which times
 * blocks of `generation/random_memo` on request. Returns { block(n) → {captures, times}, close() },
 * or { error } when it cannot be built.
 */
function nativeTimer() {
  const env = { ...process.env, PATH: `${process.env.HOME}/.cargo/bin:${process.env.PATH}` };
  console.error('bench: building benches/generation.rs (cargo bench --no-run) …');
  const build = spawnSync('cargo', ['bench', '--bench', 'generation', '--no-run', '--message-format=json'], {
    cwd: ROOT, encoding: 'utf8', env, maxBuffer: 64 << 20,
  });
  const exe = build.stdout.split('\n').map((l) => { try { return JSON.parse(l); } catch { return null; } })
    .filter((m) => m?.reason === 'compiler-artifact' && m.target?.name === 'generation' && m.executable)
    .at(-1)?.executable;
  if (build.status !== 0 || !exe) return { error: `cargo bench --no-run failed (status ${build.status}): ${build.stderr.slice(-400)}` };
  const child = spawn(exe, [], { cwd: ROOT, env: { ...env, GENERATION_RAW: '1' }, stdio: ['pipe', 'pipe', 'inherit'] });
  const lines = readline.createInterface({ input: child.stdout });
  // Its first line names the copy of the loop that runs (src/cga/cpu.rs; CGA_CPU sets the highest allowed).
  const waiting = [];
  const copy = new Promise((resolve) => waiting.push((line) => resolve(line.replace(/^copy /, '').trim())));
  lines.on('line', (line) => waiting.shift()?.(line));
  return {
    copy,
    block: (n) => new Promise((resolve) => {
      waiting.push((line) => {
        const [captures, ...times] = line.trim().split(/\s+/).map(Number);
        resolve({ captures, times });
      });
      child.stdin.write(`${n}\n`);
    }),
    close: () => { child.stdin.end(); },
  };
}

/** A new page in `context`, with the page errors and console errors it reports collected in `errors`. */
async function benchPage(context) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  return { page, errors };
}

/**
 * Opens the page (paper settings), picks speed `speed`, runs `seconds`, pauses. Returns
 * generations per second, the page's own shown rate, and the long tasks during the run.
 */
async function pageRun(env, speed, seconds) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const { page, errors } = await benchPage(context);
    await page.addInitScript(() => {
      window.__longtasks = [];
      window.__frames = [];
      try {
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) window.__longtasks.push({ start: e.startTime, duration: e.duration });
        }).observe({ type: 'longtask', buffered: true });
      } catch (e) { window.__longtasks = null; }
      // Long animation frames over 50 ms, with the scripts that ran in them: who to blame.
      window.__loaf = [];
      try {
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) {
            if (e.duration <= 50) continue;
            // Each script: what invoked it, its function and file (sourceURL's last part), its time and the style and
            // layout it forced; and the frame's rendering (style, layout, paint) after the scripts and rAF callbacks.
            const where = (x) => [x.sourceFunctionName, (x.sourceURL || '').split('/').at(-1)].filter(Boolean).join('@');
            window.__loaf.push({
              start: e.startTime,
              duration: e.duration,
              scripts: (e.scripts ?? []).map((x) => `${x.invoker || '?'}${where(x) ? ` (${where(x)})` : ''} ${Math.round(x.duration)} ms`
                + (x.forcedStyleAndLayoutDuration >= 1 ? ` (forced layout ${Math.round(x.forcedStyleAndLayoutDuration)} ms)` : '')),
              render: e.styleAndLayoutStart > 0 ? Math.round(e.startTime + e.duration - e.styleAndLayoutStart) : 0,
            });
          }
        }).observe({ type: 'long-animation-frame', buffered: true });
      } catch { /* not supported */ }
      let last = 0;
      const f = (t) => { if (last) window.__frames.push(t - last); last = t; requestAnimationFrame(f); };
      requestAnimationFrame(f);
    });
    await page.goto(env.base + LINK);
    await page.waitForFunction(() => !document.getElementById('start')?.disabled, null, { timeout: 30_000 });
    const s0 = await readStatus(page);
    if (s0.generations !== 300) console.error(`bench: warning: the page opened with ${s0.generations} generations, not the paper's 300`);
    await page.selectOption('#speed', speed);
    // The page's own parts, timed: each call over 3 ms of the panels' ticks, the evolver's frame, the run's wasm
    // methods and localStorage writes is kept with its start, so a long frame can say which of them it ran.
    await page.evaluate(() => {
      window.__calls = [];
      const wrap = (obj, name, label) => {
        const f = obj[name];
        if (typeof f !== 'function') return;
        obj[name] = function wrapped(...args) {
          const a = performance.now();
          try { return f.apply(this, args); } finally {
            const d = performance.now() - a;
            if (d > 3) window.__calls.push({ name: label, start: a, duration: d });
          }
        };
      };
      const app = window.predatorApp;
      for (const [obj, label] of [[app.evolver, 'evolver'], [app.replay, 'replay'], [app.status, 'status'], [app.plot, 'plot'], [app.ciao, 'ciao']]) {
        for (const name of Object.keys(obj)) wrap(obj, name, `${label}.${name}`);
      }
      const proto = Object.getPrototypeOf(app.run);
      for (const name of Object.getOwnPropertyNames(proto)) {
        if (name !== 'constructor' && typeof Object.getOwnPropertyDescriptor(proto, name).value === 'function') wrap(proto, name, `Run.${name}`);
      }
      wrap(Storage.prototype, 'setItem', 'localStorage.setItem');
    });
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
    if (!/finished/i.test(last.state)) await page.click('#start'); // pause
    const [runEnd, frames, inWorker, workerMs, workers, trials] = await page.evaluate(() => [performance.now(), window.__frames.slice(),
      window.predatorApp.evolver.inWorker(), window.predatorApp.evolver.generationMs(), window.predatorApp.evolver.workers(),
      window.predatorApp.evolver.stats().trials]);
    const tasks = await page.evaluate(([a, b]) => (window.__longtasks === null ? null
      : window.__longtasks.filter((t) => t.start >= a && t.start <= b)), [runStart, runEnd]);
    const callsIn = await page.evaluate(() => window.__calls);
    const gens = total(last) - total(first);
    const durations = (tasks ?? []).map((t) => t.duration);
    const frameBlame = await page.evaluate(([a, b]) => window.__loaf
      .filter((f) => f.start >= a && f.start <= b)
      .map((f) => {
        // The page's timed parts that ran in this frame, longest first (nested ones are listed too).
        const calls = window.__calls.filter((c) => c.start >= f.start && c.start < f.start + f.duration)
          .sort((x, y) => y.duration - x.duration).slice(0, 6).map((c) => `${c.name} ${Math.round(c.duration)}`);
        return `${Math.round(f.duration)} ms frame at ${(f.start / 1000).toFixed(1)} s: ${f.scripts.join(', ') || 'no script (style, layout, paint or the machine)'}`
          + `${f.render ? `; rendering ${f.render} ms` : ''}${calls.length ? `; in it: ${calls.join(', ')} ms` : ''}`;
      }), [runStart, runEnd]);
    const taskBlame = (tasks ?? []).filter((t) => t.duration > 50).map((t) => {
      const calls = (callsIn ?? []).filter((c) => c.start >= t.start && c.start < t.start + t.duration)
        .sort((x, y) => y.duration - x.duration).slice(0, 6).map((c) => `${c.name} ${Math.round(c.duration)}`);
      return `${Math.round(t.duration)} ms task at ${(t.start / 1000).toFixed(1)} s${calls.length ? `: ${calls.join(', ')} ms` : ''}`;
    });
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
      longFrames: frameBlame,
      longTaskBlame: taskBlame,
      inWorker,
      workers,
      workerGenerationMs: median(workerMs),
      workerGenerations: workerMs.length,
      trials,
      pageErrors: errors,
    };
  } finally {
    await context.close();
  }
}

/**
 * The whole paper experiment in the page at "As fast as possible", rendering on: from pressing Start to
 * the last generation, timed in the page. Returns { seconds, fingerprint, stats, main } where `stats` is
 * the evolver's (workers, their busy milliseconds, breeding) and `main` the page's thread's milliseconds
 * in the arena replay, the rest of the frame's drawing, and the plot.
 */
async function pageExperiment(env) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const { page, errors } = await benchPage(context);
    await page.goto(env.base + LINK);
    await page.waitForFunction(() => !document.getElementById('start')?.disabled, null, { timeout: 30_000 });
    const s0 = await readStatus(page);
    if (s0.generations !== 300 || s0.trials !== 5) throw new Error(`the page opened with ${s0.trials} trials of ${s0.generations} generations, not the paper's 5 of 300`);
    await page.selectOption('#speed', 'max');
    const cpuBefore = chromiumThreads();
    const r = await page.evaluate(() => new Promise((resolve) => {
      const app = window.predatorApp;
      const main = { replayMs: 0, uiMs: 0, plotMs: 0, frames: 0 };
      const timed = (obj, name, key, count = false) => {
        const f = obj[name].bind(obj);
        obj[name] = (...args) => {
          const a = performance.now();
          try { return f(...args); } finally { main[key] += performance.now() - a; if (count) main.frames += 1; }
        };
      };
      timed(app.replay, 'tick', 'replayMs', true);
      timed(app.status, 'tick', 'uiMs');
      timed(app.plot, 'tick', 'plotMs');
      const before = app.evolver.stats();
      let t0 = 0;
      // The store says when generations are done; the last one ends the run.
      app.store.on('generations', () => {
        if (app.run.status().done && t0 > 0) {
          const ms = performance.now() - t0;
          t0 = 0;
          setTimeout(() => resolve({ ms, before, after: app.evolver.stats(), main, fingerprint: app.run.status().fingerprint }), 0);
        }
      });
      t0 = performance.now();
      document.getElementById('start').click();
    }));
    const cpu = chromiumCpuBetween(cpuBefore, chromiumThreads());
    const { before, after } = r;
    const trials = Object.fromEntries(Object.keys(after.trials).map((k) => [k, after.trials[k] - before.trials[k]]));
    const stats = {
      trials,
      workers: after.workers,
      busyMs: after.busyMs.map((x, i) => x - (before.busyMs[i] ?? 0)),
      completeMs: after.completeMs - before.completeMs,
      sendMs: after.sendMs - before.sendMs,
      phases: after.phases - before.phases,
      chunks: after.chunks - before.chunks,
      takenOver: after.takenOver - before.takenOver,
      waitedBetweenMs: after.waitedBetweenMs - before.waitedBetweenMs,
      waitedWithinMs: after.waitedWithinMs - before.waitedWithinMs,
    };
    return { seconds: r.ms / 1000, fingerprint: r.fingerprint, stats, main: r.main, cpu, errors };
  } finally {
    await context.close();
  }
}

/**
 * Cycles small experiments (2 trials × 20 generations, population 64) at "As fast as possible" for `minutes`,
 * each a new run once the last has finished; returns the wasm memory (bytes) of the page and of each worker after
 * the first minute and at the end, the JS heap, and the runs finished.
 */
async function memoryRun(env, minutes) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const { page, errors } = await benchPage(context);
    const small = '#seed=3&trials=2&generations=20&population=64&starts_per_generation=4&fixed_positions=8&fixed_interval=5';
    await page.goto(env.base + small + (WORKERS === undefined ? '' : `&workers=${WORKERS}`));
    await page.waitForFunction(() => !document.getElementById('start')?.disabled, null, { timeout: 30_000 });
    await page.selectOption('#speed', 'max');
    // In the page: a new run of the same parameters each time the last one finishes.
    await page.evaluate(() => {
      const app = window.predatorApp;
      window.__runs = 0;
      app.store.on('finished', () => {
        window.__runs += 1;
        setTimeout(() => { app.store.actions.newRun(); app.setRunning(true); }, 0);
      });
      app.setRunning(true);
    });
    const read = () => page.evaluate(() => ({
      page: window.predatorApp.wasmMemory(),
      workers: window.predatorApp.evolver.stats().workerMemory,
      heap: performance.memory?.usedJSHeapSize ?? NaN,
      runs: window.__runs,
    }));
    const t0 = Date.now();
    await page.waitForTimeout(Math.min(60_000, minutes * 60_000));
    const first = await read();
    const samples = [first];
    while (Date.now() - t0 < minutes * 60_000) {
      await page.waitForTimeout(Math.min(30_000, minutes * 60_000 - (Date.now() - t0)));
      samples.push(await read());
    }
    return { minutes, first, last: samples.at(-1), samples, errors };
  } finally {
    await context.close();
  }
}

async function main() {
  const env = await setup();
  const report = {};
  try {
    // 1. One generation's evaluation in wasm, first and on a page of its own (nothing else running).
    if (TIMING) await timing(env, report);
    if (COEVOLUTION) report.coevolution = await coevolutionTiming(env);

    // 2. The page's own loop at the paper's settings, rendering on: first "As fast as
    //    possible" (generations per second), then the default "60 generations a second" (about one a frame).
    // (A length of 0 skips a run, for a quick look at the wasm and native timings alone.)
    report.max = SECONDS > 0 ? await pageRun(env, 'max', SECONDS) : null;
    report.perFrame = DEFAULT_SECONDS > 0 ? await pageRun(env, '60', DEFAULT_SECONDS) : null;
    report.memory = MEMORY_MINUTES > 0 ? await memoryRun(env, MEMORY_MINUTES) : null;

    // 3. The whole experiment, page and CLI in alternating pairs.
    report.experiment = [];
    for (let k = 0; EXPERIMENT && k < EXPERIMENT_RUNS; k++) {
      console.error(`bench: experiment ${k + 1} of ${EXPERIMENT_RUNS}: the page …`);
      const page = await pageExperiment(env);
      console.error(`bench: experiment ${k + 1} of ${EXPERIMENT_RUNS}: the page took ${fmt(page.seconds, 1)} s; the CLI …`);
      const cpu0 = childrenCpuSeconds();
      const cli = await cliExperiment({ trials: 5, generations: 300 });
      cli.cpuSeconds = childrenCpuSeconds() - cpu0;
      console.error(`bench: experiment ${k + 1} of ${EXPERIMENT_RUNS}: the CLI took ${fmt(cli.seconds, 1)} s`);
      report.experiment.push({ page, cli: { seconds: cli.seconds, cpuSeconds: cli.cpuSeconds, fingerprint: cli.fingerprint } });
    }
  } finally {
    await env.close();
  }
  await print(report);
}

/** Section 1: one generation's evaluation, wasm against native, into `report`. */
async function timing(env, report) {
  {
    const ctx2 = await env.browser.newContext();
    const p2 = await ctx2.newPage();
    await p2.goto(`${env.base}pkg/`); // any same-origin document; the module is imported below
    await p2.evaluate(async () => {
      const wasm = await import('/pkg/predator_cga.js');
      await wasm.default();
      const params = new wasm.Params();
      params.set('fixed_positions', '0'); // no fixed evaluation: 256 × 10 × 100 only
      params.set('seed', '1');
      /** Times `n` generations: the worker's evaluation, and evaluation with breeding. */
      window.__wasmBlock = async (n) => {
        const evaluation = [];
        const withBreeding = [];
        let captures = NaN;
        for (let i = 0; i < n; i++) {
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
          evaluation.push(b - a);
          withBreeding.push(d - c);
          await new Promise((r) => setTimeout(r, 0)); // let the background compiler work
        }
        return { evaluation, withBreeding, captures };
      };
    });
    const wasmBlock = (n) => p2.evaluate((k) => window.__wasmBlock(k), n);
    // V8 compiles wasm lazily and tiers hot functions up (Liftoff → TurboFan) in the background:
    // the first ~25 generations are noisy and up to 2.5× slower, so time only after a warm-up
    // of 30, and report the cold runs apart.
    const cold = (await wasmBlock(30)).evaluation;
    const given = nativeArg ?? process.env.NATIVE_MS;
    const native = given === undefined ? nativeTimer() : { given: Number(given) };
    const nativeTimes = [];
    const wasmTimes = [];
    const stepTimes = [];
    const roundRatios = [];
    const per = Math.ceil(REPS / ROUNDS);
    if (native.block) await native.block(5); // its warm-up
    for (let r = 0; r < ROUNDS; r++) {
      if (native.block) {
        const n = await native.block(per);
        nativeTimes.push(...n.times);
        report.nativeCaptures = n.captures;
      }
      const w = await wasmBlock(per);
      if (native.block) roundRatios.push(median(w.evaluation) / median(nativeTimes.slice(-per)));
      wasmTimes.push(...w.evaluation);
      stepTimes.push(...w.withBreeding);
      report.wasmCaptures = w.captures;
    }
    native.close?.();
    report.wasmColdFirst = cold[0];
    report.wasmColdMedian = median(cold);
    report.wasmStepMs = median(stepTimes);
    report.wasmMs = median(wasmTimes);
    report.wasmMin = Math.min(...wasmTimes);
    report.wasmReps = wasmTimes.length;
    report.nativeMs = native.given ?? median(nativeTimes);
    // Each wasm block against the native block just before it: the machine's drift between
    // blocks then cancels, where the ratio of the overall medians still carries it.
    report.roundRatios = roundRatios;
    report.nativeMin = nativeTimes.length ? Math.min(...nativeTimes) : NaN;
    report.nativeSource = native.given !== undefined ? 'given'
      : native.error ?? `benches/generation.rs (GENERATION_RAW; the ${await native.copy} copy of the loop, CGA_CPU sets the highest allowed), ${nativeTimes.length} generations in ${ROUNDS} blocks alternating with the wasm ones`;
    await ctx2.close();
  }
}

/** The memory run's lines (see memoryRun). */
function memoryLines(m) {
  if (!m) return ['  wasm memory over a long run: skipped (BENCH_MEMORY_MINUTES=0)'];
  const mib = (b) => `${fmt(b / 2 ** 20, 1)} MiB`;
  const change = (a, b) => `${b >= a ? '+' : ''}${fmt((100 * (b - a)) / a, 1)}%`;
  const within = [m.first.page, ...m.first.workers].every((a, i) => {
    const b = i === 0 ? m.last.page : m.last.workers[i - 1];
    return Math.abs(b - a) <= 0.05 * a;
  });
  return [
    `  wasm memory, small experiments one after the other at "As fast as possible" for ${m.minutes} min (${m.last.runs} runs):`,
    `      the page ${mib(m.first.page)} after the first minute, ${mib(m.last.page)} at the end (${change(m.first.page, m.last.page)}); the workers ${m.first.workers.map(mib).join(', ')} → ${m.last.workers.map(mib).join(', ')} (${m.first.workers.map((a, i) => change(a, m.last.workers[i])).join(', ')}); JS heap ${mib(m.first.heap)} → ${mib(m.last.heap)}   ${within ? 'OK  ' : 'MISS'} target ± 5%`,
  ];
}

/**
 * A co-evolution generation against a predator generation in wasm, on a page of its own: for
 * generations 1 and 51 of seed 1, the medians of each and the median of the 30 pairs' ratios.
 */
async function coevolutionTiming(env) {
  const context = await env.browser.newContext();
  const page = await context.newPage();
  await page.goto(`${env.base}pkg/`); // any same-origin document; the module is imported below
  const result = await page.evaluate(async (pairs) => {
    const wasm = await import('/pkg/predator_cga.js');
    await wasm.default();
    const params = new wasm.Params();
    params.set('seed', '1');
    const median = (xs) => { const v = [...xs].sort((a, b) => a - b); return v[v.length >> 1]; };
    /** The saved state of a run of `make` at the start of `generation` of its first trial. */
    const savedAt = (make, generation) => {
      const run = make();
      while (run.status().current_generation < generation) run.step_generation();
      const state = run.state_json();
      run.free();
      return state;
    };
    /** One generation from `state`, in milliseconds (restoring it is not timed). */
    const one = (state) => {
      const run = wasm.Run.restore(state);
      const a = performance.now();
      const g = run.step_generation();
      const b = performance.now();
      run.free();
      if (g !== 1) throw new Error(`step_generation completed ${g} generations`);
      return b - a;
    };
    const out = [];
    for (const at of [1, 51]) {
      const predator = savedAt(() => new wasm.Run(params), at);
      const coevolution = savedAt(() => new wasm.Run(params, 'coevolve'), at);
      for (let k = 0; k < 5; k++) { one(predator); one(coevolution); } // V8's tiering up
      const p = [];
      const c = [];
      for (let k = 0; k < pairs; k++) {
        p.push(one(predator));
        c.push(one(coevolution));
        await new Promise((r) => setTimeout(r, 0));
      }
      const ratios = p.map((x, k) => c[k] / x);
      out.push({ at, predatorMs: median(p), coevolutionMs: median(c), ratio: median(ratios),
        min: Math.min(...ratios), max: Math.max(...ratios) });
    }
    return out;
  }, COEVOLUTION_PAIRS);
  await context.close();
  return result;
}

/**
 * Where the page's experiment time goes, in CPU seconds (tests/e2e/cpu-time.mjs): the workers against the CLI's
 * threads, and what the page's thread and the rest of Chromium took from the same cores. The floor is the page's time
 * had its workers had every core to themselves: their CPU over the cores they could use.
 */
function cpuLines(p, c) {
  const u = p.cpu;
  if (!u || !(u.workers > 0)) return [];
  const cores = Math.min(os.cpus().length, Math.max(1, p.stats.workers));
  const floor = u.workers / cores;
  return [
    `       CPU: the workers ${fmt(u.workers, 1)} s${Number.isFinite(c.cpuSeconds) && c.cpuSeconds > 0 ? ` (${fmt(u.workers / c.cpuSeconds)}× the CLI's ${fmt(c.cpuSeconds, 1)} s)` : ''}, the page's thread ${fmt(u.page, 1)} s, the rest of Chromium ${fmt(u.rest, 1)} s (the largest threads: ${u.threads.map((t) => `${t.name} ${fmt(t.seconds, 2)} s`).join(', ')})`,
    `       with the page's thread and the rest idle, the workers alone on ${cores} core${cores === 1 ? '' : 's'}: ${fmt(floor, 1)} s, ratio ${fmt(floor / c.seconds)} (the floor this machine allows the page)`,
  ];
}

/** Prints the report (the experiment line last) and writes test-artifacts/bench.json. */
async function print(report) {
  report.ratio = report.roundRatios?.length ? median(report.roundRatios) : report.wasmMs / report.nativeMs;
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
  const pageLines = (r, label, target) => (r === null ? [`  ${label}: skipped (length 0)`] : [
    `  ${label}: ${fmt(r.gps, 1)} generations/s (${r.generations} in ${fmt(r.seconds, 1)} s; the page showed a median ${fmt(r.shownSpeedMedian, 1)})${target ? `   ${ok(r.gps >= 30)} target ≥ 30` : ''}`,
    `      frames: median ${fmt(r.frameMedianMs, 1)} ms, 95th percentile ${fmt(r.frameP95Ms, 1)} ms; ${tasks(r)}   ${ok(r.tasksOver50 === 0)} target no task > 50 ms`,
    ...(r.longTaskBlame ?? []).slice(0, 5).map((t) => `      long task: ${t}`),
    ...r.longFrames.slice(0, 5).map((f) => `      long animation frame: ${f}`),
    r.trials?.handedOut > 0
      ? `      evaluation in ${r.workers} Web Worker${r.workers === 1 ? '' : 's'}, each evolving whole trials: ${r.trials.handedOut} handed out, ${r.trials.adopted} states taken in (${fmt(r.trials.adoptMs / Math.max(1, r.trials.adopted))} ms each on the page's thread, at most ${fmt(r.trials.adoptMaxMs)} ms)`
      : `      evaluation ${r.inWorker ? `in ${r.workers} Web Worker${r.workers === 1 ? '' : 's'}: median ${fmt(r.workerGenerationMs)} ms for a generation's own starts, handed out to all results in (the evolving population, last ${r.workerGenerations} generations)` : 'on the page\'s thread (no worker started)'}`,
  ]);
  const pageErrors = [m, d].flatMap((r) => r?.pageErrors ?? []).concat((report.experiment ?? []).flatMap((e) => e.page.errors), report.memory?.errors ?? []);
  const timingLines = report.wasmMs === undefined ? ['  wasm and native timing of one generation: skipped (BENCH_TIMING=0)'] : [
    `  wasm, one generation's evaluation (256 × 10 × 100, no fixed; the worker's BatchEvaluator, seed 1 generation 0): median ${fmt(report.wasmMs)} ms, min ${fmt(report.wasmMin)} ms over ${report.wasmReps} generations after a warm-up of 30   ${ok(report.wasmMs <= 12)} target ≤ 12 ms`,
    `      (evaluated and bred on the page's thread, Run.step_generation: median ${fmt(report.wasmStepMs)} ms)`,
    `      (cold: the very first run ${fmt(report.wasmColdFirst)} ms, median of the 30 warm-up runs ${fmt(report.wasmColdMedian)} ms)`,
    `  native, same work: median ${fmt(report.nativeMs)} ms${Number.isFinite(report.nativeMin) ? `, min ${fmt(report.nativeMin)} ms` : ''} — ${report.nativeSource}${same}`,
    report.roundRatios?.length
      ? `  ratio wasm / native: ${fmt(report.ratio)}× (the median over ${report.roundRatios.length} pairs of blocks, each wasm block's median over the native block's just before it; range ${fmt(Math.min(...report.roundRatios))}–${fmt(Math.max(...report.roundRatios))}×; overall medians ${fmt(report.wasmMs / report.nativeMs)}×)   ${ok(report.ratio <= 1.3)} target ≤ 1.3×`
      : `  ratio wasm / native (medians): ${fmt(report.ratio)}×   ${ok(report.ratio <= 1.3)} target ≤ 1.3×`,
  ];
  const runs = report.experiment ?? [];
  const experimentLines = runs.length === 0 ? ['  the whole experiment: skipped (BENCH_EXPERIMENT=0)'] : [
    `  the whole experiment (5 trials × 300 generations, fixed evaluations included), the page at "As fast as possible" against \`cga experiment\`, ${runs.length} pair${runs.length === 1 ? '' : 's'}:`,
    ...runs.flatMap(({ page: p, cli: c }, k) => {
      const wall = p.seconds * 1000;
      const busy = p.stats.busyMs.reduce((a, b) => a + b, 0);
      const workers = p.stats.workers;
      const t = p.stats.trials;
      return [
        `    ${k + 1}. page ${fmt(p.seconds, 1)} s, cli ${fmt(c.seconds, 1)} s, ratio ${fmt(p.seconds / c.seconds)}; fingerprints ${p.fingerprint === c.fingerprint ? `the same (${p.fingerprint})` : `DIFFER: page ${p.fingerprint}, cli ${c.fingerprint}`}`,
        workers > 0 && t.handedOut > 0
          ? [`       ${workers} worker${workers === 1 ? '' : 's'} busy ${(100 * busy / (workers * wall)).toFixed(0)}% of the time (each ${p.stats.busyMs.map((x) => `${fmt(x / 1000, 1)} s`).join(', ')}), evolving whole trials: ${t.handedOut} handed out, ${t.helpers} helper${t.helpers === 1 ? '' : 's'} given to a trial still running (${t.sharedPhases} phases shared), ${t.states} states sent (writing them: ${fmt(t.postMs / 1000, 2)} s of the workers' time), ${t.adopted} taken in, ${t.dropped} dropped; the workers waited ${fmt(t.waitedMs / 1000, 2)} s between generations`,
            `       the page's thread: taking the states in ${fmt(t.adoptMs / 1000, 2)} s (at most ${fmt(t.adoptMaxMs, 1)} ms at once), arena replay ${fmt(p.main.replayMs / 1000, 2)} s, status line ${fmt(p.main.uiMs / 1000, 2)} s, Figure 5 ${fmt(p.main.plotMs / 1000, 2)} s, over ${p.main.frames} frames`].join('\n')
          : workers > 0
          ? [`       ${workers} worker${workers === 1 ? '' : 's'} busy ${(100 * busy / (workers * wall)).toFixed(0)}% of the time (each ${p.stats.busyMs.map((x) => `${fmt(x / 1000, 1)} s`).join(', ')}; ${p.stats.phases} phases in ${p.stats.chunks} chunks, ${p.stats.takenOver} taken over from another worker); idle, summed over the workers: ${fmt(p.stats.waitedBetweenMs / 1000, 2)} s waiting for a phase to start, ${fmt(p.stats.waitedWithinMs / 1000, 2)} s for their next chunk within one`,
            `       the page's thread: results to the run and breeding ${fmt(p.stats.completeMs / 1000, 2)} s, handing out ${fmt(p.stats.sendMs / 1000, 2)} s, arena replay ${fmt(p.main.replayMs / 1000, 2)} s, status line ${fmt(p.main.uiMs / 1000, 2)} s, Figure 5 ${fmt(p.main.plotMs / 1000, 2)} s, over ${p.main.frames} frames`].join('\n')
          : '       evaluated on the page\'s thread (no worker started)',
        ...cpuLines(p, c),
      ];
    }),
  ];
  const lines = [
    'Browser benchmark: paper settings (population 256, 10 starts × 100 steps, 100 fixed starts every 10th generation), Chromium headless',
    `  machine: ${report.cpus} CPUs, load average ${report.loadavg.map((x) => x.toFixed(2)).join(' / ')} (1/5/15 min) at the end${WORKERS === undefined ? '' : `; the page with ${WORKERS} workers (BENCH_WORKERS)`}`,
    ...pageLines(m, '"As fast as possible", rendering on, fixed evaluations included', true),
    ...pageLines(d, '"60 generations a second" (the default, about one a frame)', false),
    ...timingLines,
    ...(report.coevolution ?? []).map((g) => `  wasm, a co-evolution generation against a predator generation at generation ${g.at} (seed 1, one core): predator ${fmt(g.predatorMs)} ms, co-evolution ${fmt(g.coevolutionMs)} ms (medians), ratio ${fmt(g.ratio)} (median of ${COEVOLUTION_PAIRS} pairs, range ${fmt(g.min)}–${fmt(g.max)})   ${ok(g.ratio <= 2.2)} target ≤ 2.2`),
    ...experimentLines,
    ...memoryLines(report.memory),
    pageErrors.length ? `  page errors: ${pageErrors.join(' | ')}` : '  page errors: none',
  ];
  if (runs.length > 0) {
    const page = median(runs.map((r) => r.page.seconds));
    const cli = median(runs.map((r) => r.cli.seconds));
    if (runs.some((r) => r.page.fingerprint !== r.cli.fingerprint)) {
      lines.push('  FAIL: the page and the CLI gave different fingerprints');
      process.exitCode = 1;
    }
    lines.push(`experiment: page ${fmt(page, 1)} s, cli ${fmt(cli, 1)} s, ratio ${fmt(page / cli)}`);
  }
  console.log(lines.join('\n'));
  await mkdir(ARTIFACTS, { recursive: true });
  await writeFile(path.join(ARTIFACTS, 'bench.json'), JSON.stringify(report, null, 2));
}

main().catch((e) => { console.error(e); process.exit(1); });
