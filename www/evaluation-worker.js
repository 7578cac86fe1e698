// evaluation-worker.js: one of the page's evaluation Web Workers. It does two kinds of work.
// Chunks of a phase's individuals (evolver.js, at the paced speeds and for Step): chunks
// { seq, index, config, fixed, chromosomes, starts, role, opponent } (`role`: whose population, predator or prey;
// `opponent`: the 64 movement codes they face, empty for the rule prey), answered in the order they came with
// { seq, index, results, ms, waited }, { seq, index, error } or, for a chunk no longer wanted,
// { seq, index, skipped: true } (`ms`: the evaluation's milliseconds; `waited`: those it had nothing to do before
// it, for the benchmark). Two messages say what is no longer wanted: { skip: seq, index } (another worker took that
// chunk) and { stale: seq } (every chunk up to that seq: a Pause or a new run).
// A whole trial (trial-pool.js, at "As fast as possible"): { trial: { epoch, k, spec, state, every } } starts trial
// k of the run `spec` (from `state`, the trial's state as JSON, when given) in a TrialRunner, which evolves it a
// generation at a time and sends { trial: { epoch, k, state, generation, done, ms, waited, postMs, shared, helperMs } }
// (`shared`: phases shared with a helper since the last; `helperMs`: the helper's milliseconds on them) after a
// generation at most every `every` ms (and less often where writing the state would cost more than 1/POST_SHARE
// of its time), and always at its end; { every, epoch, k } changes how often, and
// { stopTrials: epoch } drops the trial of that epoch or before (a Pause, a slower speed, a new run).
// Helping (trial-pool.js, when no trial is left to hand out): { help: { epoch, k }, port } gives the worker evolving
// trial k a MessagePort to a worker with nothing else to do, which gets the other end as { helping: { epoch }, port }.
// The first then shares each phase: the first part of its individuals goes over the port (as a chunk, without seq),
// the helper answers { results, ms } or { error } on the port, and the trial takes both parts in, in order.
// Between two chunks or generations it lets those messages in. Every reply carries `memory`: the bytes of its wasm
// memory, for the benchmark.
// One BatchEvaluator per configuration: it remembers episodes per set of starts, which makes it faster,
// never different.
import init, { BatchEvaluator, TrialRunner } from '../pkg/predator_cga.js';

const ready = init();
/** The wasm module's memory, once it has loaded. */
let memory = null;
ready.then((exports) => { memory = exports.memory; }, () => {});
const memoryBytes = () => memory?.buffer.byteLength ?? 0;
let evaluator = null;
let evaluatorConfig = null;
/** When the last evaluation ended (performance.now()), or null before the first. */
let lastEnd = null;
/** Chunks waiting, in the order they came. */
const queue = [];
/** Chunks not wanted any more: every seq up to `staleUpTo`, and those `skipped` (seq → indices). */
let staleUpTo = -Infinity;
const skipped = new Map();
/**
 * Writing a trial's state costs milliseconds (about 130 KB of JSON half-way through a trial at the paper's
 * settings): the states go at most as often as keeps that cost to 1/POST_SHARE of the worker's time.
 */
const POST_SHARE = 20;
/** A phase is shared with a helper only with at least this many individuals left in it. */
const MIN_SHARED = 8;
/**
 * The trial being evolved: { epoch, k, runner, config, every, lastPost, postMs, ms, waited, shared, help }, or null;
 * `help`, when a worker helps: { port, share (the fraction of a phase it gets), waiting (resolves its reply) }.
 */
let trial = null;
/** Trials of this epoch or before are no longer wanted. */
let trialsStaleUpTo = -Infinity;
/** Helpers offered for a trial that has not started here yet: [{ epoch, k, port }]. */
let helpOffers = [];
/** The ports of the trials this worker helps: [{ epoch, port }]. */
let helping = [];
/** Whether a turn is scheduled or running (then nothing more needs scheduling). */
let busy = false;
/** Turns go through a channel of their own, so messages that came meanwhile are read first. */
const turns = new MessageChannel();
turns.port1.onmessage = () => { turn(); };

self.onmessage = (e) => {
  const msg = e.data ?? {};
  if (msg.trial) {
    startTrial(msg.trial);
  } else if (msg.help) {
    helpOffers.push({ ...msg.help, port: msg.port });
    takeHelp();
  } else if (msg.helping) {
    helping.push({ epoch: msg.helping.epoch, port: msg.port });
    msg.port.onmessage = (m) => { help(msg.port, m.data); };
  } else if (typeof msg.stopTrials === 'number') {
    trialsStaleUpTo = Math.max(trialsStaleUpTo, msg.stopTrials);
    if (trial && trial.epoch <= trialsStaleUpTo) endTrial();
    const stale = (o) => o.epoch <= trialsStaleUpTo;
    for (const o of [...helpOffers, ...helping]) if (stale(o)) o.port.close();
    helpOffers = helpOffers.filter((o) => !stale(o));
    helping = helping.filter((o) => !stale(o));
  } else if (typeof msg.every === 'number') {
    if (trial && trial.epoch === msg.epoch && trial.k === msg.k) trial.every = msg.every;
  } else if (typeof msg.stale === 'number') {
    staleUpTo = Math.max(staleUpTo, msg.stale);
  } else if (typeof msg.skip === 'number') {
    if (!skipped.has(msg.skip)) skipped.set(msg.skip, new Set());
    skipped.get(msg.skip).add(msg.index);
  } else {
    queue.push(msg);
    schedule();
  }
};

function schedule() {
  if (busy || (queue.length === 0 && trial === null)) return;
  busy = true;
  turns.port2.postMessage(null);
}

/** Answers the oldest chunk, or evolves the trial a generation, then lets waiting messages in before the next. */
async function turn() {
  try {
    if (queue.length > 0) await answer(queue.shift());
    else if (trial !== null) await trialGeneration();
  } finally {
    busy = false;
    schedule();
  }
}

async function answer({ seq, index, config, fixed, chromosomes, starts, role, opponent }) {
  for (const s of skipped.keys()) if (s < seq) skipped.delete(s); // chunks come in seq order
  if (seq <= staleUpTo || skipped.get(seq)?.delete(index)) {
    self.postMessage({ seq, index, skipped: true });
    return;
  }
  try {
    await ready;
    const { results, ms, waited } = evaluate({ config, fixed, chromosomes, starts, role, opponent });
    self.postMessage({ seq, index, results, ms, waited, memory: memoryBytes() }, [results.buffer]);
  } catch (err) {
    self.postMessage({ seq, index, error: String(err?.message ?? err) });
  }
}

/** Evaluates a chunk with the BatchEvaluator of its configuration: { results, ms, waited }. */
function evaluate({ config, fixed, chromosomes, starts, role, opponent }) {
  try {
    if (config !== evaluatorConfig) {
      evaluator?.free();
      evaluator = null;
      evaluator = new BatchEvaluator(config);
      evaluatorConfig = config;
    }
    const t0 = performance.now();
    const results = evaluator.evaluate(fixed, chromosomes, starts, role, opponent);
    const t1 = performance.now();
    const waited = lastEnd === null ? 0 : Math.max(0, t0 - lastEnd);
    lastEnd = t1;
    return { results, ms: t1 - t0, waited };
  } catch (err) {
    evaluatorConfig = null;
    throw err;
  }
}

/** As a helper: evaluates the share of a phase that came over `port`, and answers on it. */
async function help(port, chunk) {
  try {
    await ready;
    const { results, ms } = evaluate(chunk);
    port.postMessage({ results, ms }, [results.buffer]);
  } catch (err) {
    port.postMessage({ error: String(err?.message ?? err) });
  }
}

/** Starts trial `k` of the run `spec` (from `state` when given), replacing any trial under way. */
async function startTrial({ epoch, k, spec, state, every }) {
  await ready.catch(() => {});
  if (epoch <= trialsStaleUpTo) return;
  endTrial();
  // The chunks' evaluator (and its memo) is not needed while a trial runs here: freed, its memory serves the
  // trial's, so a worker that was a helper does not hold both at once.
  evaluator?.free();
  evaluator = null;
  evaluatorConfig = null;
  try {
    await ready;
    const runner = state === undefined ? TrialRunner.start(spec, k) : TrialRunner.resume(spec, k, state);
    trial = {
      epoch, k, runner, config: runner.config_json(), every, lastPost: performance.now(), postMs: 0, ms: 0, waited: 0,
      shared: 0, helperMs: 0, helpWaited: 0, help: null,
    };
  } catch (err) {
    self.postMessage({ trial: { epoch, k, error: String(err?.message ?? err) }, memory: memoryBytes() });
    return;
  }
  takeHelp();
  schedule();
}

/** Takes the helper offered for the trial under way, if one was. */
function takeHelp() {
  const i = helpOffers.findIndex((o) => trial && o.epoch === trial.epoch && o.k === trial.k);
  if (i < 0 || trial.help) return;
  const [{ port }] = helpOffers.splice(i, 1);
  const h = { port, share: 0.5, waiting: null };
  port.onmessage = (m) => { const w = h.waiting; h.waiting = null; w?.(m.data); };
  trial.help = h;
}

function endTrial() {
  if (trial?.help) {
    trial.help.waiting?.(null);
    trial.help.port.close();
  }
  trial?.runner.free();
  trial = null;
}

/**
 * Evolves trial `t` one generation with its helper: each phase's first part goes to the helper, the rest is
 * evaluated here meanwhile, and both are taken in, in order. The parts follow the two sides' speeds, so that
 * they finish together. Returns early if the trial is dropped meanwhile.
 */
async function helpedGeneration(t) {
  for (;;) {
    const left = t.runner.phase_left();
    if (left === 0) return;
    const h = left >= MIN_SHARED ? Math.max(1, Math.min(left - 1, Math.round(left * t.help.share))) : 0;
    let reply = null;
    if (h > 0) {
      const b = t.runner.share(h);
      const { fixed, role } = b.key();
      const chunk = { config: t.config, fixed, chromosomes: b.chromosomes(), starts: b.starts(), role, opponent: b.opponent() };
      b.free();
      reply = new Promise((resolve) => { t.help.waiting = resolve; });
      t.help.port.postMessage(chunk, [chunk.chromosomes.buffer]);
    }
    const a = performance.now();
    t.runner.evaluate_rest(h);
    const own = performance.now() - a;
    let results = new Float64Array(0);
    if (reply) {
      const w = performance.now();
      const r = await reply;
      t.helpWaited += performance.now() - w;
      if (trial !== t) return;
      if (r === null || r.error !== undefined) throw new Error(`its helper ${r ? `stopped: ${r.error}` : 'is gone'}`);
      results = r.results;
      t.shared += 1;
      if (Number.isFinite(r.ms)) t.helperMs += r.ms;
      // Individuals per ms on each side; the next share is what would make both finish together.
      if (r.ms > 0 && own > 0) {
        const theirs = h / r.ms;
        const ours = (left - h) / own;
        t.help.share = Math.min(0.9, Math.max(0.1, 0.5 * t.help.share + 0.5 * (theirs / (theirs + ours))));
      }
    }
    if (t.runner.complete_shared(results) > 0) return;
  }
}

/** Evolves the trial one generation (with its helper, if it has one); sends its state when due or at its end. */
async function trialGeneration() {
  const t = trial;
  const t0 = performance.now();
  if (lastEnd !== null) t.waited += Math.max(0, t0 - lastEnd);
  try {
    if (t.help) await helpedGeneration(t);
    else t.runner.step_generation();
  } catch (err) {
    if (trial !== t) return;
    endTrial();
    self.postMessage({ trial: { epoch: t.epoch, k: t.k, error: String(err?.message ?? err) }, memory: memoryBytes() });
    return;
  }
  if (trial !== t) return; // dropped while its helper evaluated
  const t1 = performance.now();
  lastEnd = t1;
  t.ms += t1 - t0 - t.helpWaited; // the time it waited for its helper is the helper's
  t.helpWaited = 0;
  const done = t.runner.is_done();
  if (!done && t1 - t.lastPost < Math.max(t.every, POST_SHARE * t.postMs)) return;
  const state = t.runner.state_json();
  const t2 = performance.now();
  lastEnd = t2;
  self.postMessage({
    trial: {
      epoch: t.epoch, k: t.k, state, generation: t.runner.generation, done, ms: t.ms + (t2 - t1), waited: t.waited, postMs: t2 - t1,
      shared: t.shared, helperMs: t.helperMs,
    },
    memory: memoryBytes(),
  });
  t.lastPost = t2;
  t.postMs = t2 - t1;
  t.ms = 0;
  t.waited = 0;
  t.shared = 0;
  t.helperMs = 0;
  if (done) endTrial();
}
