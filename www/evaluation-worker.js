// evaluation-worker.js: one of the page's evaluation Web Workers (see evolver.js, which hands each worker
// chunks of a phase's individuals). It gets { seq, config, fixed, chromosomes, starts } and answers
// { seq, results, ms, waited } or { seq, error }, in the order the messages came (`ms`: the evaluation's
// milliseconds; `waited`: those it had nothing to do before it, for the benchmark).
// One BatchEvaluator per configuration: it remembers episodes per set of starts, which makes it faster,
// never different.
import init, { BatchEvaluator } from '../pkg/predator_cga.js';

const ready = init();
let evaluator = null;
let evaluatorConfig = null;
/** When the last evaluation ended (performance.now()), or null before the first. */
let lastEnd = null;
/** Messages are answered one at a time, in the order they came. */
let queue = Promise.resolve();

self.onmessage = (e) => {
  queue = queue.then(() => answer(e.data));
};

async function answer({ seq, config, fixed, chromosomes, starts }) {
  try {
    await ready;
    if (config !== evaluatorConfig) {
      evaluator?.free();
      evaluator = null;
      evaluator = new BatchEvaluator(config);
      evaluatorConfig = config;
    }
    const t0 = performance.now();
    const results = evaluator.evaluate(fixed, chromosomes, starts);
    const t1 = performance.now();
    const waited = lastEnd === null ? 0 : Math.max(0, t0 - lastEnd);
    lastEnd = t1;
    self.postMessage({ seq, results, ms: t1 - t0, waited }, [results.buffer]);
  } catch (err) {
    evaluatorConfig = null;
    self.postMessage({ seq, error: String(err?.message ?? err) });
  }
}
