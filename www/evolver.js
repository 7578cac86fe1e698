// evolver.js: runs the evolution at the chosen speed. The evaluation (nearly all the work) goes to a pool of
// Web Workers (evaluation-worker.js), one per core the browser reports unless the link says `workers=N`.
// At "As fast as possible" every worker evolves a whole trial (trial-pool.js): the trial the run is on and the
// ones after it, side by side, as `cga experiment` runs them on threads (a worker left without one helps one
// still running, sharing its phases directly); the run takes in the latest state of its trial in progress every
// frame, and moves on when it ends. The workers then never wait for the page's thread, each sees a whole trial
// (its episode memo serves every generation of it), and the page's thread only takes states in and draws.
// At the paced speeds (1–60 generations a second) and for Step, the run hands out a whole phase (the current
// generation's remaining individuals on its own starts, or on the fixed positions), which is cut here into
// chunks that go to whichever worker is free, two at a time, so a worker always has the next chunk at hand.
// Chunks start large and halve as the phase runs out: few messages and an even finish. A worker left without
// work near the end takes over the chunk another one holds queued behind the one it evaluates, and that one is
// told to skip it (if it starts it all the same, whichever answers first counts). The individuals go out
// sorted by chromosome, so that near-identical ones share a chunk and its worker's episode memo. The results
// are put back in individual order and handed to the run in one piece, so the run goes on exactly as if it had
// evaluated them itself.
// Either way the bits are the same, with any number of workers, and the run is always at a state it could save.
// A worker that fails or answers what the run refuses is dropped with a notice; the others carry on. Where no
// worker can start, it evaluates here instead, within a time budget per animation frame.
import { createTrialPool } from './trial-pool.js';
import { constants } from '../pkg/predator_cga.js';

/**
 * At a set speed, the generations not yet started may bank up to this many frames' worth (at least one generation):
 * every fixed_interval-th generation also runs the fixed start positions (at the paper's settings 100 starts against
 * a generation's 10, about five frames of work), and the generations owed for those frames are made up after it, one
 * after another, so that "60 generations a second" is 60 a second over the run, not one a frame between fixed
 * evaluations (which was 38 a second). Half a second: a slower speed chosen later clamps it at once (see `frame`).
 */
export const CATCH_UP_FRAMES = 30;
/** Milliseconds of evaluation per frame at up to one generation per frame, without a worker (a frame is ~16.7 ms). */
export const FRAME_BUDGET_MS = 13;
/** The most a frame may spend evaluating at higher speeds without a worker (with the drawing it stays under 50 ms). */
export const MAX_BUDGET_MS = 26;
/**
 * A chunk is the rest of the phase shared out over the workers (at the paper's settings with two workers,
 * 128 individuals first, then 64, 32, …), and at least about SMALL_CHUNK_EPISODES episodes (16 individuals
 * on a generation's 10 own starts, half a millisecond; 2 on the 100 fixed positions).
 */
export const SMALL_CHUNK_EPISODES = 160;
/**
 * The watchdog: a worker with work out (a chunk, or a whole trial) that has said nothing for SILENT_FACTOR times
 * what that work should take (its steps at the slowest ms a step seen, at least MS_PER_STEP), and at least
 * SILENT_MS, is taken for dead (a worker can stop without an error: `self.close()`, a crash of its process): it
 * is replaced, its work goes to another worker or the page's thread, and a notice says so. The bits are the same.
 */
export const SILENT_MS = 10_000;
export const SILENT_FACTOR = 20;
/** Milliseconds a step of one episode is assumed to take at the least (about 3× a quiet machine's wasm). */
export const MS_PER_STEP = 1e-4;
/** Chunks a worker holds at once: the one it evaluates and the next, so it never waits for the page's thread. */
export const DEPTH = 2;
/** At most this many workers hold the same chunk at once (the first and the one that takes it over). */
const COPIES = 2;
/** Asks the run for all that is left of the current phase. */
const WHOLE_PHASE = 0x7fffffff;

/** The worker count the browser suggests: one per core it reports, at least 1. */
export function defaultWorkers() {
  const n = Math.floor(Number(globalThis.navigator?.hardwareConcurrency));
  return Number.isFinite(n) && n >= 1 ? Math.min(n, constants().max_workers) : 1;
}

/**
 * Creates the evolver of `app` (its `run`, `running`, `stepsPending`, `speed`, `runId`, `onGenerations`,
 * `notify`, `setRunning`). `frame(now)` is called every animation frame; it returns the generations
 * completed on the page's thread (the workers' come through `app.onGenerations` as they arrive).
 */
export function createEvolver(app) {
  /** Numbers per result and per start in the worker's arrays (the core's worker wire format, src/formats/batch.rs). */
  const { result_fields: RESULT_FIELDS, start_fields: START_FIELDS } = constants();
  /** Generations the speed allows to start: it grows by `speed` a frame, up to max(1, speed × CATCH_UP_FRAMES). */
  let credit = 0;
  /** Generations completed since the last frame (queued Steps go one a frame, so each shows). */
  let completedSinceFrame = 0;
  /** How many workers to run; the pool starts at the first frame (after the page has read its link). */
  let workerCount = defaultWorkers();
  /**
   * The workers: { worker, sent: [{ seq, index, opens, skip }] (its chunks not yet answered, in order;
   * `opens`: its first of that phase; `skip`: another worker took it over), busyMs, lastSeq }, or null before
   * they start. Empty once none could start or all broke: the page then evaluates itself.
   */
  let pool = null;
  /**
   * The phase being evaluated: { seq, key (the batch's, for `complete_batch`), trial, generation, fixed, first, size,
   * role, opponent, order (the individuals in the order they go out), chromosomes (in that order), starts,
   * perChromosome, small, next (the first place not yet in a chunk), chunks: [{ lo, hi, results, copies }] (places
   * lo..hi), answered, redo (chunks to hand out again), t0 }, or null. A new run and a Pause call `cancel`, so a reply whose `seq` is not this one's
   * belongs to a run or a pause since replaced, and is dropped.
   */
  let job = null;
  let seq = 0;
  /** The configuration sent with each chunk, read once per run: [runId, JSON]. */
  let config = [-1, ''];
  /** Workers started since the page opened (each is named by its number). */
  let created = 0;
  /** The slowest milliseconds a step has taken in a chunk, for the watchdog. */
  let msPerStep = MS_PER_STEP;
  /** The run's steps per episode and per generation, for the watchdog: [runId, { steps, generation }]. */
  let shape = [-1, null];
  /** Milliseconds each recent generation's own-start phase took, from handing it out to its last result. */
  const generationMs = [];
  /** Totals since the page opened, for the benchmark: see `stats()`. */
  const totals = {
    phases: 0, chunks: 0, takenOver: 0, dropped: 0, workerMs: 0, phaseMs: 0, completeMs: 0, sendMs: 0,
    waitedBetweenMs: 0, waitedWithinMs: 0, silent: 0,
  };

  /** Whole trials at full speed (trial-pool.js), on the same workers. */
  const trials = createTrialPool({
    app,
    slots: () => pool ?? [],
    fail: (slot, what) => fail(slot, what),
    completed: (n) => completed(n),
  });

  function startPool() {
    pool = [];
    resize(workerCount);
  }

  /** Starts or stops workers until there are `n` (a pool that could not start any stays empty). */
  function resize(n) {
    while (pool.length > n) drop(pool[pool.length - 1]);
    if (typeof Worker === 'undefined') return;
    while (pool.length < n) {
      // heard: when it last said something (or was given work with none out), for the watchdog.
      const slot = { worker: null, sent: [], busyMs: 0, lastSeq: -1, memory: 0, heard: performance.now() };
      try {
        slot.worker = new Worker(new URL('./evaluation-worker.js', import.meta.url),
          { type: 'module', name: `evaluation ${++created}` });
      } catch {
        return;
      }
      slot.worker.onmessage = (e) => received(slot, e.data);
      slot.worker.onerror = (e) => {
        e.preventDefault?.();
        fail(slot, `failed${e.message ? ` (${e.message})` : ''}`);
      };
      pool.push(slot);
    }
    trials.stop(true); // handed out again, over the workers there are now
    dispatch();
  }

  /** A worker broke: the others (or the page's thread) carry on, with the notice that says so. */
  function fail(slot, what) {
    if (!pool.includes(slot)) return;
    drop(slot);
    const left = pool.length;
    app.notify(left === 0
      ? `The evaluation worker ${what}; the evolution goes on in the page.`
      : `An evaluation worker ${what}; the evolution goes on in the page with ${left} worker${left === 1 ? '' : 's'}.`);
  }

  /** The run's steps per episode, and per generation (every population, its share of the fixed evaluation). */
  function runShape() {
    if (shape[0] !== app.runId) {
      const c = JSON.parse(app.run.config_json());
      const episodes = c.starts_per_generation + c.fixed_positions / Math.max(1, c.fixed_interval);
      const sides = app.run.status().mode === 'coevolve' ? 2 : 1;
      shape = [app.runId, { steps: c.steps, generation: sides * c.population * episodes * c.steps }];
    }
    return shape[1];
  }

  /** How long `slot` may stay silent with the work it holds (ms), or Infinity when it holds none. */
  function silenceAllowed(slot) {
    let steps = 0;
    for (const s of slot.sent) steps += job && s.seq === job.seq ? job.chunks[s.index].steps : 0;
    if (trials.holds(slot)) steps += runShape().generation;
    if (steps === 0 && slot.sent.length === 0) return Infinity;
    return Math.max(SILENT_MS, SILENT_FACTOR * steps * msPerStep);
  }

  /** The watchdog (every frame): a worker silent for longer than its work allows is replaced. */
  function watch(now) {
    for (const slot of [...(pool ?? [])]) {
      if (!pool.includes(slot)) continue;
      const allowed = silenceAllowed(slot);
      if (now - slot.heard <= allowed) continue;
      totals.silent += 1;
      const seconds = Math.round((now - slot.heard) / 1000);
      // A trial's worker waits for its helper's share: a silent owner may be waiting for a dead helper.
      const helper = trials.helperOf(slot);
      drop(slot);
      if (helper && pool.includes(helper)) drop(helper);
      resize(workerCount);
      app.notify(`An evaluation worker stopped answering (nothing for ${seconds} s): it was replaced, and its work went to ${pool.length === 0 ? 'the page' : 'another worker'}; the run is the same, bit for bit.`);
    }
  }

  /** Stops a worker; its unanswered chunks of the phase go to the others, or the page redoes the phase. */
  function drop(slot) {
    slot.worker.terminate();
    pool.splice(pool.indexOf(slot), 1);
    trials.stop(true); // its trial is handed out again from the latest state known of it
    if (!job) return;
    if (pool.length === 0) {
      job = null; // nothing of the phase was applied: the page's thread evaluates it from its start
      return;
    }
    for (const s of slot.sent) {
      if (s.seq !== job.seq) continue;
      const c = job.chunks[s.index];
      c.copies -= 1;
      if (c.results === null && c.copies === 0) job.redo.push(s.index);
    }
    dispatch();
  }

  /** Whether the run wants evaluation now: running or stepping, with generations left (`status`: the run's, if read). */
  function wanted(status) {
    if (!app.running && app.stepsPending === 0) return false;
    const { done, loaded } = status ?? app.run.status();
    return !done && !loaded;
  }

  /** Whether another phase may start now (from the frame, or as soon as the last one's results are in). */
  function mayStart() {
    const status = app.run.status();
    if (!wanted(status)) return false;
    // A generation already under way is finished at full pace, whatever the speed.
    if (status.progress > 0) return true;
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

  /** Hands the rest of the current phase to the workers. */
  function send() {
    const t0 = performance.now();
    const run = app.run;
    // A generation is paid for when it starts, so a frame that passes while it is being
    // evaluated still earns the next one (at one a frame, a generation a little longer than a
    // frame is followed at once by the next, not a frame later).
    if (paced() && run.status().progress === 0) credit = Math.max(0, credit - 1);
    const batch = run.next_batch(WHOLE_PHASE);
    if (!batch) return;
    seq += 1;
    const key = batch.key();
    const size = key.len;
    const starts = batch.starts();
    const [order, chromosomes] = sorted(batch.chromosomes(), size);
    const startCount = Math.max(1, starts.length / START_FIELDS);
    job = {
      seq, key, trial: key.trial, generation: key.generation, fixed: key.fixed, first: key.first, size,
      // Beyond the paper (www/mode.js): whose population this is and the opponent it faces (empty: the rule prey).
      role: key.role, opponent: batch.opponent(),
      order, chromosomes, starts, perChromosome: chromosomes.length / size,
      small: Math.max(1, Math.round(SMALL_CHUNK_EPISODES / startCount)),
      next: 0, chunks: [], answered: 0, redo: [], t0,
      stepsPerIndividual: startCount * runShape().steps,
    };
    batch.free();
    if (config[0] !== app.runId) config = [app.runId, run.config_json()];
    dispatch();
    totals.sendMs += performance.now() - t0;
  }

  /** The individuals in chromosome order (ties in population order), and their chromosomes in that order. */
  function sorted(chromosomes, size) {
    const per = chromosomes.length / size;
    const order = Array.from({ length: size }, (_, i) => i);
    order.sort((a, b) => {
      const x = a * per;
      const y = b * per;
      for (let k = 0; k < per; k++) {
        const d = chromosomes[x + k] - chromosomes[y + k];
        if (d !== 0) return d;
      }
      return a - b;
    });
    const out = new Uint8Array(chromosomes.length);
    order.forEach((i, p) => out.set(chromosomes.subarray(i * per, (i + 1) * per), p * per));
    return [order, out];
  }

  /** Gives free workers chunks of the phase, breadth first, until each holds DEPTH or none is left. */
  function dispatch() {
    if (!job) return;
    for (let depth = 1; depth <= DEPTH; depth++) {
      for (const slot of pool) {
        while (slot.sent.length < depth) {
          const index = nextChunk(slot);
          if (index < 0) break;
          post(slot, index);
        }
      }
    }
  }

  /** The chunk `slot` should take next: one to redo, a new one, or for an idle worker one to take over; -1 if none. */
  function nextChunk(slot) {
    if (job.redo.length > 0) return job.redo.shift();
    if (job.next < job.size) {
      const left = job.size - job.next;
      const n = Math.min(left, Math.max(job.small, Math.ceil(left / pool.length)));
      job.chunks.push({ lo: job.next, hi: job.next + n, results: null, copies: 0, steps: n * job.stepsPerIndividual });
      job.next += n;
      return job.chunks.length - 1;
    }
    if (slot.sent.length > 0) return -1;
    // The last chunks are out: take over the one another worker will come to last, of those it holds queued
    // behind the one it is evaluating (that one is not interrupted), and tell it to skip it.
    let best = -1;
    let place = 0;
    let holder = null;
    for (const other of pool) {
      if (other === slot) continue;
      other.sent.forEach((s, k) => {
        const c = s.seq === job.seq ? job.chunks[s.index] : null;
        if (c && c.results === null && c.copies < COPIES && k > place) { best = s; place = k; holder = other; }
      });
    }
    if (best === -1) return -1;
    totals.takenOver += 1;
    best.skip = true;
    holder.worker.postMessage({ skip: job.seq, index: best.index });
    return best.index;
  }

  function post(slot, index) {
    const c = job.chunks[index];
    const chromosomes = job.chromosomes.slice(c.lo * job.perChromosome, c.hi * job.perChromosome);
    c.copies += 1;
    if (slot.sent.length === 0 && !trials.holds(slot)) slot.heard = performance.now(); // its silence counts from now
    // Whether this is the worker's first chunk of the phase (what it waited for then, it waited for the phase).
    const opens = slot.lastSeq !== job.seq;
    slot.lastSeq = job.seq;
    slot.sent.push({ seq: job.seq, index, opens });
    slot.worker.postMessage({
      seq: job.seq, index, config: config[1], fixed: job.fixed, chromosomes, starts: job.starts,
      role: job.role, opponent: job.opponent,
    },
      [chromosomes.buffer]);
  }

  /** Numbers from a reply as they came (a malformed reply is left for the run's checks to refuse). */
  const numbers = (x) => (x instanceof Float64Array ? x
    : x !== null && typeof x === 'object' && Number.isInteger(x.length) ? Float64Array.from(x, Number)
      : new Float64Array(0));

  function received(slot, msg) {
    slot.heard = performance.now();
    if (Number.isFinite(msg?.memory)) slot.memory = msg.memory;
    if (msg?.trial) {
      trials.received(slot, msg.trial);
      return;
    }
    // A worker answers its chunks in the order they were sent: this reply is for the oldest unanswered one.
    const sent = slot.sent.shift();
    if (!sent) return;
    if (Number.isFinite(msg?.ms)) {
      slot.busyMs += msg.ms;
      totals.workerMs += msg.ms;
    }
    if (Number.isFinite(msg?.waited)) totals[sent.opens ? 'waitedBetweenMs' : 'waitedWithinMs'] += msg.waited;
    if (!job || sent.seq !== job.seq) { // dropped (see `job`)
      totals.dropped += 1;
      dispatch();
      return;
    }
    if (msg?.seq !== sent.seq || (msg.skipped && !sent.skip)) {
      slot.sent.unshift(sent); // so that it is handed out again
      fail(slot, msg?.seq !== sent.seq ? `answered out of turn (${msg?.seq} for ${sent.seq})` : 'skipped a chunk it was not told to');
      return;
    }
    if (msg.error) {
      slot.sent.unshift(sent); // so that it is handed out again
      const left = pool.length - 1;
      drop(slot);
      app.notify(left === 0
        ? `The evaluation worker stopped: ${msg.error}; the evolution goes on in the page.`
        : `An evaluation worker stopped: ${msg.error}; the evolution goes on in the page with ${left} worker${left === 1 ? '' : 's'}.`);
      return;
    }
    const c = job.chunks[sent.index];
    c.copies -= 1;
    if (Number.isFinite(msg.ms) && c.steps > 0) msPerStep = Math.max(msPerStep, msg.ms / c.steps);
    if (msg.skipped) { // another worker took it over
      if (c.results === null && c.copies === 0) job.redo.push(sent.index);
    } else if (c.results === null) { // else a copy answered first
      c.results = numbers(msg.results);
      job.answered += 1;
      totals.chunks += 1;
    }
    if (job.next < job.size || job.answered < job.chunks.length) {
      dispatch();
      return;
    }
    finish();
  }

  /** All of the phase's chunks are in: hands their results to the run, in order, in one piece. */
  function finish() {
    const phase = job;
    job = null;
    const t0 = performance.now();
    // Back in population order; results of the wrong length go as they came, for the run to refuse.
    const length = phase.chunks.reduce((n, c) => n + c.results.length, 0);
    const results = new Float64Array(length);
    if (length === phase.size * RESULT_FIELDS) {
      for (const c of phase.chunks) {
        for (let p = c.lo; p < c.hi; p++) {
          const r = (p - c.lo) * RESULT_FIELDS;
          results.set(c.results.subarray(r, r + RESULT_FIELDS), phase.order[p] * RESULT_FIELDS);
        }
      }
    } else {
      let at = 0;
      for (const c of phase.chunks) { results.set(c.results, at); at += c.results.length; }
    }
    let n = 0;
    try {
      n = app.run.complete_batch(phase.key, results);
    } catch (e) {
      app.setRunning(false);
      app.notify(`The evolution stopped: ${e.message ?? e}`);
      return;
    }
    const t1 = performance.now();
    totals.completeMs += t1 - t0;
    totals.phaseMs += t0 - phase.t0;
    totals.phases += 1;
    if (!phase.fixed && phase.first === 0) {
      generationMs.push(t0 - phase.t0);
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
        max = Math.max(Math.floor(credit), run.status().progress > 0 ? 1 : 0);
      }
    }
    if (budget > FRAME_BUDGET_MS && app.plotDue(now)) budget = Math.max(FRAME_BUDGET_MS, budget - app.plotCostMs);
    return max < 1 ? 0 : run.advance(budget, max);
  }

  /** Forgets the phase in flight (its chunks' replies are dropped when they come). */
  function cancelPhase() {
    job = null;
    for (const slot of pool ?? []) slot.worker.postMessage({ stale: seq });
  }

  return {
    /** Called every animation frame: paces the run and, without a worker, evaluates its share. */
    frame(now) {
      if (pool === null) startPool();
      watch(performance.now());
      completedSinceFrame = 0;
      if (paced()) credit = Math.min(credit + app.speed, Math.max(1, app.speed * CATCH_UP_FRAMES));
      const fullSpeed = wanted() && app.running && app.speed === Infinity && pool.length > 0;
      if (fullSpeed) {
        if (job) cancelPhase(); // the phase under way is evolved further by a whole trial instead
        trials.frame();
        return 0;
      }
      if (trials.active()) trials.stop(); // a slower speed: the run goes on from the last state it took in
      if (!wanted()) return 0;
      if (pool.length > 0) {
        if (!job && mayStart()) send();
        return 0;
      }
      if (!mayStart()) return 0;
      const n = evaluateHere(now);
      if (paced()) credit = Math.max(0, credit - n);
      completed(n);
      return n;
    },
    /** Forgets the phase in flight and every worker's trial (what they send later is dropped): after Pause or a new run. */
    cancel() {
      cancelPhase();
      credit = 0;
      trials.stop();
    },
    /** Sets how many workers evaluate (the link's `workers=`); the phase in flight carries on. */
    setWorkers(n) {
      workerCount = Math.max(1, Math.min(constants().max_workers, Math.floor(n)));
      if (pool !== null && pool.length > 0) resize(workerCount);
    },
    /** Whether evaluation runs in Web Workers. */
    inWorker: () => {
      if (pool === null) startPool();
      return pool.length > 0;
    },
    /** How many workers evaluate (0 when the page evaluates on its own thread). */
    workers: () => {
      if (pool === null) startPool();
      return pool.length;
    },
    /** The milliseconds of recent generations' own-start phases, from handing out to the last result. */
    generationMs: () => generationMs.slice(),
    /**
     * Totals since the page opened: phases completed, chunks taken, chunks taken over, replies dropped
     * (stale), milliseconds the workers spent evaluating (summed over workers), phases spent in flight, the
     * page spent handing results to the run (breeding included) and handing phases out, the workers waited
     * for a phase to start and for their next chunk within one; each worker's busy milliseconds (chunks and
     * whole trials); whether a phase is in flight now; the whole trials' totals (trial-pool.js) and whether
     * trials are out; and each worker's wasm memory in bytes, as it last said.
     */
    /** The work of whole trials the workers have evolved ahead of the run (trial-pool.js), counted as it is done. */
    workElsewhere: () => trials.workElsewhere(),
    /** What is left, trial by trial, while the workers evolve whole trials (trial-pool.js), or null. */
    schedule: (st) => trials.schedule(st),
    stats: () => ({
      ...totals, workers: pool?.length ?? 0, busyMs: (pool ?? []).map((s) => s.busyMs), inFlight: job !== null,
      trials: trials.stats(), trialsActive: trials.active(), workerMemory: (pool ?? []).map((s) => s.memory),
    }),
  };
}
