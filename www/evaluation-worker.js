// evaluation-worker.js: the Web Worker that evaluates the run's batches (see evolver.js). It gets
// { seq, config, fixed, chromosomes, starts } and answers { seq, results, ms } or { seq, error }, in order.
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
