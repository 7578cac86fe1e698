// evaluation-worker.js: one of the page's evaluation Web Workers (see evolver.js, which hands each worker
// chunks of a phase's individuals). It gets { seq, config, fixed, chromosomes, starts } and answers
// { seq, results, ms } or { seq, error }, in the order the messages came.
// One BatchEvaluator per configuration: it remembers episodes per set of starts, which makes it faster,
// never different.
import init, { BatchEvaluator } from '../pkg/predator_cga.js';

const ready = init();
let evaluator = null;
let evaluatorConfig = null;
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
    const ms = performance.now() - t0;
    self.postMessage({ seq, results, ms }, [results.buffer]);
  } catch (err) {
    evaluatorConfig = null;
    self.postMessage({ seq, error: String(err?.message ?? err) });
  }
}
