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
// generation at a time and sends { trial: { epoch, k, state, generation, done, ms, waited, postMs } } after a
// generation at most every `every` ms (and less often where writing the state would cost more than 1/POST_SHARE
// of its time), and always at its end; { every, epoch, k } changes how often, and
// { stopTrials: epoch } drops the trial of that epoch or before (a Pause, a slower speed, a new run).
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
/** The trial being evolved: { epoch, k, runner, every, lastPost, postMs, ms, waited } or null. */
let trial = null;
/** Trials of this epoch or before are no longer wanted. */
let trialsStaleUpTo = -Infinity;
/** Whether a turn is scheduled or running (then nothing more needs scheduling). */
let busy = false;
/** Turns go through a channel of their own, so messages that came meanwhile are read first. */
const turns = new MessageChannel();
turns.port1.onmessage = () => { turn(); };

self.onmessage = (e) => {
  const msg = e.data ?? {};
  if (msg.trial) {
    startTrial(msg.trial);
  } else if (typeof msg.stopTrials === 'number') {
    trialsStaleUpTo = Math.max(trialsStaleUpTo, msg.stopTrials);
    if (trial && trial.epoch <= trialsStaleUpTo) endTrial();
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
    else if (trial !== null) trialGeneration();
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
    self.postMessage({ seq, index, results, ms: t1 - t0, waited, memory: memoryBytes() }, [results.buffer]);
  } catch (err) {
    evaluatorConfig = null;
    self.postMessage({ seq, index, error: String(err?.message ?? err) });
  }
}

/** Starts trial `k` of the run `spec` (from `state` when given), replacing any trial under way. */
async function startTrial({ epoch, k, spec, state, every }) {
  await ready.catch(() => {});
  if (epoch <= trialsStaleUpTo) return;
  endTrial();
  try {
    await ready;
    const runner = state === undefined ? TrialRunner.start(spec, k) : TrialRunner.resume(spec, k, state);
    trial = { epoch, k, runner, every, lastPost: performance.now(), postMs: 0, ms: 0, waited: 0 };
  } catch (err) {
    self.postMessage({ trial: { epoch, k, error: String(err?.message ?? err) }, memory: memoryBytes() });
    return;
  }
  schedule();
}

function endTrial() {
  trial?.runner.free();
  trial = null;
}

/** Evolves the trial one generation; sends its state when it is due or the trial has ended. */
function trialGeneration() {
  const t = trial;
  const t0 = performance.now();
  if (lastEnd !== null) t.waited += Math.max(0, t0 - lastEnd);
  try {
    t.runner.step_generation();
  } catch (err) {
    endTrial();
    self.postMessage({ trial: { epoch: t.epoch, k: t.k, error: String(err?.message ?? err) }, memory: memoryBytes() });
    return;
  }
  const t1 = performance.now();
  lastEnd = t1;
  t.ms += t1 - t0;
  const done = t.runner.is_done();
  if (!done && t1 - t.lastPost < Math.max(t.every, POST_SHARE * t.postMs)) return;
  const state = t.runner.state_json();
  const t2 = performance.now();
  lastEnd = t2;
  self.postMessage({
    trial: {
      epoch: t.epoch, k: t.k, state, generation: t.runner.generation, done, ms: t.ms + (t2 - t1), waited: t.waited, postMs: t2 - t1,
    },
    memory: memoryBytes(),
  });
  t.lastPost = t2;
  t.postMs = t2 - t1;
  t.ms = 0;
  t.waited = 0;
  if (done) endTrial();
}
