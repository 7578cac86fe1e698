// wasm-trial.mjs: one whole trial of the paper's experiment (seed 1), run in Node on the wasm in pkg/ exactly as a
// page's worker runs it (TrialRunner.start, then step_generation until done), timed, to set beside
// `cga experiment --trials 1 --threads 1` for the wasm/native ratio on the same work (scripts/in-turn.sh times both in turn).
// Usage: node scripts/wasm-trial.mjs [TRIAL (0)] [TRIALS (5)], after scripts/build-wasm.sh.
import fs from 'node:fs';
import path from 'node:path';
const dir = path.resolve('pkg');
const wasm = await import(path.join(dir, 'predator_cga.js'));
wasm.initSync({ module: fs.readFileSync(path.join(dir, 'predator_cga_bg.wasm')) });
const params = new wasm.Params();
params.set('seed', '1');
params.set('trials', process.argv[3] ?? '5');
const run = new wasm.Run(params);
const spec = run.trial_spec_json();
const k = Number(process.argv[2] ?? 0);
const t0 = performance.now();
const tr = wasm.TrialRunner.start(spec, k);
let g = 0;
while (!tr.is_done()) { tr.step_generation(); g++; }
const t1 = performance.now();
console.log(`trial ${k}: ${g} steps in ${((t1 - t0) / 1000).toFixed(2)} s`);
