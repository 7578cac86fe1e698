// wasm-generation.mjs [PKG_DIR] [N]: evaluates generation 0 of seed 1 (256 × 10 × 100, no fixed evaluation) 1 + N
// times in pkg/'s wasm under Node, as the page's worker does (a fresh BatchEvaluator each time, so nothing is
// remembered from the time before), and prints the captures. scripts/wasm-instructions.sh runs it under valgrind
// with N = 0 and N > 0: the difference over N is one generation's instructions, whatever the machine's load.
import fs from 'node:fs';
import path from 'node:path';

const dir = path.resolve(process.argv[2] ?? 'pkg');
const n = Number(process.argv[3] ?? 0);
const wasm = await import(path.join(dir, 'predator_cga.js'));
wasm.initSync({ module: fs.readFileSync(path.join(dir, 'predator_cga_bg.wasm')) });
const params = new wasm.Params();
params.set('fixed_positions', '0');
params.set('seed', '1');
const run = new wasm.Run(params);
const batch = run.next_batch(1e9);
const [config, { fixed }, chromosomes, starts] = [run.config_json(), batch.key(), batch.chromosomes(), batch.starts()];
let captures = NaN;
for (let i = 0; i < 1 + n; i++) {
  const evaluator = new wasm.BatchEvaluator(config);
  const results = evaluator.evaluate(fixed, chromosomes, starts);
  evaluator.free();
  if (results.length !== 4 * 256) throw new Error(`${results.length / 4} results`);
  captures = 0;
  for (let k = 1; k < results.length; k += 4) captures += results[k];
}
console.log(`captures ${captures}`);
