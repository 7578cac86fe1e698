// evaluation-worker.js: one of the page's evaluation Web Workers (see evolver.js, which hands each worker
// chunks of a phase's individuals). It gets chunks { seq, index, config, fixed, chromosomes, starts, role, opponent }
// (`role`: whose population, predator or prey; `opponent`: the 64 movement codes they face, empty for the rule prey) and
// answers each, in the order they came, with { seq, index, results, ms, waited }, { seq, index, error } or,
// for a chunk no longer wanted, { seq, index, skipped: true } (`ms`: the evaluation's milliseconds; `waited`:
// those it had nothing to do before it, for the benchmark). Two messages say what is no longer wanted:
// { skip: seq, index } (another worker took that chunk) and { stale: seq } (every chunk up to that seq:
// a Pause or a new run). Between two chunks it lets those messages in, so a chunk queued behind the one
// being evaluated can still be skipped.
// One BatchEvaluator per configuration: it remembers episodes per set of starts, which makes it faster,
// never different.
import init, { BatchEvaluator } from '../pkg/predator_cga.js';

const ready = init();
let evaluator = null;
let evaluatorConfig = null;
/** When the last evaluation ended (performance.now()), or null before the first. */
let lastEnd = null;
/** Chunks waiting, in the order they came. */
const queue = [];
/** Chunks not wanted any more: every seq up to `staleUpTo`, and those `skipped` (seq → indices). */
let staleUpTo = -Infinity;
const skipped = new Map();
/** Whether a turn is scheduled or running (then nothing more needs scheduling). */
let busy = false;
/** Turns go through a channel of their own, so messages that came meanwhile are read first. */
const turns = new MessageChannel();
turns.port1.onmessage = () => { turn(); };

self.onmessage = (e) => {
  const msg = e.data ?? {};
  if (typeof msg.stale === 'number') {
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
  if (busy || queue.length === 0) return;
  busy = true;
  turns.port2.postMessage(null);
}

/** Answers the oldest chunk, then lets waiting messages in before the next. */
async function turn() {
  const msg = queue.shift();
  try {
    await answer(msg);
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
    self.postMessage({ seq, index, results, ms: t1 - t0, waited }, [results.buffer]);
  } catch (err) {
    evaluatorConfig = null;
    self.postMessage({ seq, index, error: String(err?.message ?? err) });
  }
}
