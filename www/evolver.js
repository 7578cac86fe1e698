// evolver.js: runs the evolution at the chosen speed. The evaluation (nearly all the work) goes batch by
// batch to a Web Worker (evaluation-worker.js), so the page's thread only breeds, draws and answers; the
// results come back in order and the run goes on exactly as if it had evaluated them itself (the same
// bits, the same fingerprint). Where no worker can start, it evaluates here instead, within a time
// budget per animation frame.

/** Milliseconds of evaluation per frame at up to one generation per frame, without a worker (a frame is ~16.7 ms). */
export const FRAME_BUDGET_MS = 13;
/** The most a frame may spend evaluating at higher speeds without a worker (with the drawing it stays under 50 ms). */
export const MAX_BUDGET_MS = 26;
/**
 * Episodes per batch: a whole generation's own starts at the paper's settings (256 × 10, about 10 ms),
 * and its fixed evaluation (256 × 100) in ten parts, so the status shows its progress.
 */
export const BATCH_EPISODES = 2560;

/**
 * Creates the evolver of `app` (its `run`, `running`, `stepsPending`, `speed`, `runId`, `onGenerations`,
 * `notify`, `setRunning`). `frame(now)` is called every animation frame; it returns the generations
 * completed on the page's thread (the worker's come through `app.onGenerations` as they arrive).
 */
export function createEvolver(app) {
  /** Generations the speed allows to start: it grows by `speed` a frame, up to max(1, speed). */
  let credit = 0;
  /** Generations completed since the last frame (queued Steps go one a frame, so each shows). */
  let completedSinceFrame = 0;
  /**
   * The batch at the worker: { seq, trial, generation, fixed, first }, or null. A new run and a Pause
   * call `cancel`, so a reply whose `seq` is not this batch's belongs to a run or a pause since replaced.
   */
  let inFlight = null;
  let seq = 0;
  /** The configuration the worker is sent with each batch, read once per run: [runId, JSON]. */
  let config = [-1, ''];
  /** Milliseconds the worker took for each recent generation's own-start batch (for the benchmark). */
  const generationMs = [];
  let worker = startWorker();

  function startWorker() {
    if (typeof Worker === 'undefined') return null;
    try {
      const w = new Worker(new URL('./evaluation-worker.js', import.meta.url), { type: 'module', name: 'evaluation' });
      w.onmessage = (e) => received(e.data);
      w.onerror = (e) => {
        e.preventDefault?.();
        stopWorker(`The evaluation worker failed${e.message ? ` (${e.message})` : ''}; the evolution goes on in the page.`);
      };
      return w;
    } catch {
      return null;
    }
  }

  /** Evaluates on the page's thread from now on (nothing is lost: the batch in flight is simply redone here). */
  function stopWorker(why) {
    worker?.terminate();
    worker = null;
    inFlight = null;
    if (why) app.notify(why);
  }

  /** Whether the run wants evaluation now: running or stepping, with generations left. */
  function wanted() {
    const run = app.run;
    return (app.running || app.stepsPending > 0) && !run.is_done() && !run.is_loaded();
  }

  /** Whether another batch may start now (from the frame, or as soon as the last one's results are in). */
  function mayStart() {
    if (!wanted()) return false;
    // A generation already under way is finished at full pace, whatever the speed.
    if (app.run.progress() > 0) return true;
    if (!app.running) return completedSinceFrame === 0;
    return app.speed === Infinity || credit >= 1;
  }

  /** Whether the speed counts generations against the credit (running at a set number per frame). */
  const paced = () => app.running && app.speed !== Infinity;

  /** Tells the app of completed generations. */
  function completed(n) {
    if (n <= 0) return;
    completedSinceFrame += n;
    app.onGenerations(n);
  }

  function send() {
    const run = app.run;
    // A generation is paid for when it starts, so a frame that passes while it is being
    // evaluated still earns the next one (at one a frame, a generation a little longer than a
    // frame is followed at once by the next, not a frame later).
    if (paced() && run.progress() === 0) credit = Math.max(0, credit - 1);
    const batch = run.next_batch(BATCH_EPISODES);
    if (!batch) return;
    seq += 1;
    inFlight = { seq, trial: batch.trial, generation: batch.generation, fixed: batch.fixed, first: batch.first };
    const chromosomes = batch.chromosomes();
    const starts = batch.starts();
    batch.free();
    if (config[0] !== app.runId) config = [app.runId, run.config_json()];
    worker.postMessage({ seq, config: config[1], fixed: inFlight.fixed, chromosomes, starts },
      [chromosomes.buffer, starts.buffer]);
  }

  function received(msg) {
    const batch = inFlight;
    if (!batch || msg.seq !== batch.seq) return; // dropped (see `inFlight`)
    inFlight = null;
    if (msg.error) {
      stopWorker(`The evaluation worker stopped: ${msg.error}; the evolution goes on in the page.`);
      return;
    }
    let n = 0;
    try {
      n = app.run.complete_batch(batch.trial, batch.generation, batch.fixed, batch.first, msg.results);
    } catch (e) {
      app.setRunning(false);
      app.notify(`The evolution stopped: ${e.message ?? e}`);
      return;
    }
    if (!batch.fixed && batch.first === 0) {
      generationMs.push(msg.ms);
      if (generationMs.length > 400) generationMs.splice(0, 200);
    }
    completed(n);
    if (mayStart()) send();
  }

  /** Without a worker: evaluates on this thread within this frame's budget; returns the generations completed. */
  function evaluateHere(now) {
    const run = app.run;
    let budget = FRAME_BUDGET_MS;
    let max = 1;
    if (app.running) {
      if (app.speed === Infinity) {
        budget = MAX_BUDGET_MS;
        max = 1e9;
      } else {
        budget = Math.min(MAX_BUDGET_MS, FRAME_BUDGET_MS * Math.max(1, app.speed));
        max = Math.max(Math.floor(credit), run.progress() > 0 ? 1 : 0);
      }
    }
    if (budget > FRAME_BUDGET_MS && app.plotDue(now)) budget = Math.max(FRAME_BUDGET_MS, budget - app.plotCostMs);
    return max < 1 ? 0 : run.advance(budget, max);
  }

  return {
    /** Called every animation frame: paces the run and, without a worker, evaluates its share. */
    frame(now) {
      completedSinceFrame = 0;
      if (paced()) credit = Math.min(credit + app.speed, Math.max(1, app.speed));
      if (!wanted()) return 0;
      if (worker) {
        if (!inFlight && mayStart()) send();
        return 0;
      }
      if (!mayStart()) return 0;
      const n = evaluateHere(now);
      if (paced()) credit = Math.max(0, credit - n);
      completed(n);
      return n;
    },
    /** Forgets the batch in flight (its results are dropped when they come): after Pause or a new run. */
    cancel() {
      inFlight = null;
      credit = 0;
    },
    /** Whether evaluation runs in a Web Worker. */
    inWorker: () => worker !== null,
    /** The worker's milliseconds for recent generations' own-start evaluations. */
    generationMs: () => generationMs.slice(),
  };
}
