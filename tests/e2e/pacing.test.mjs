// pacing.test.mjs: the evolver's pacing at a set speed (www/evolver.js), in Node without a browser: no Worker exists
// here, so the evolver evaluates "on the page's thread" through the fake run below, whose generations cost a known
// number of milliseconds of work and whose every 10th generation also runs the fixed start positions (7 times the
// work, as at the paper's settings: 100 fixed starts against a generation's 10, plus its own 10). No clock is read: the
// frames are simulated, and the work is what `advance` is given.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { initSync } from '../../pkg/predator_cga.js';
import { createEvolver, CATCH_UP_FRAMES, FRAME_BUDGET_MS } from '../../www/evolver.js';

// The evolver reads the worker wire format's field counts from the core, so the wasm is loaded first.
initSync({ module: readFileSync(new URL('../../pkg/predator_cga_bg.wasm', import.meta.url)) });

/** A run whose generation k costs `ms` of work, or `fixedMs` more when k is a multiple of `interval` (k ≥ 1). */
function fakeRun({ ms = 10, fixedMs = 60, interval = 10, generations = 1e6 } = {}) {
  let done = 0; // generations completed
  let left = 0; // work left in the generation under way
  let under = false;
  return {
    completed: () => done,
    /** What the evolver reads of `Run.status()`. */
    status: () => ({ done: done >= generations, loaded: false, progress: under ? 0.5 : 0, mode: 'predator' }),
    /** Works up to `budget` ms, completing at most `max` generations; returns how many it completed. */
    advance(budget, max) {
      let n = 0;
      while (budget > 0 && n < max) {
        if (!under) { left = ms + ((done + 1) % interval === 0 ? fixedMs : 0); under = true; }
        const spend = Math.min(budget, left);
        left -= spend;
        budget -= spend;
        if (left <= 0) { under = false; done += 1; n += 1; }
      }
      return n;
    },
  };
}

/** Runs `frames` frames at `perFrame` generations a frame; returns the generations completed. */
function simulate(run, perFrame, frames) {
  const app = {
    run, running: true, stepsPending: 0, speed: perFrame, runId: 1,
    onGenerations() {}, notify(m) { throw new Error(m); }, setRunning() {},
    plotDue: () => false, plotCostMs: 0,
  };
  const evolver = createEvolver(app);
  assert.equal(evolver.workers(), 0, 'Node has no Worker: the evolver evaluates here');
  for (let f = 0; f < frames; f++) evolver.frame(f * 16.7);
  return { completed: run.completed(), app, evolver };
}

test('one generation a frame makes up after a fixed evaluation the generations its frames owed', () => {
  // 10 ms a generation fits a frame's budget; every 10th takes 70 ms, 6 frames. Before the catch-up, the speed allowed
  // one generation a frame and nothing for the frames a fixed evaluation took: 10 generations in 9 + 6 = 15 frames.
  // With it, the work is the bound: 9 × 10 + 70 = 160 ms per 10 generations at FRAME_BUDGET_MS (13) a frame.
  const frames = 600;
  const { completed } = simulate(fakeRun(), 1, frames);
  let workBound = 0; // the most generations the frames' budgets could complete
  while ((workBound + 1) * 10 + Math.floor((workBound + 1) / 10) * 60 <= frames * FRAME_BUDGET_MS) workBound += 1;
  assert.ok(completed > (frames * 10) / 15 + 40, `${completed} generations in ${frames} frames: no catch-up (one a frame between fixed evaluations gives ${(frames * 10) / 15})`);
  assert.ok(completed <= workBound && completed >= workBound - 3, `${completed} generations, the work allows ${workBound}`);
});

test('the catch-up never runs ahead of the speed, and a slower speed clamps what was banked', () => {
  // Cheap generations (1 ms, no fixed evaluation): one a frame, exactly, however many frames.
  const cheap = fakeRun({ ms: 1, fixedMs: 0 });
  assert.equal(simulate(cheap, 1, 300).completed, 300);
  // Half a generation a frame: one every other frame.
  assert.equal(simulate(fakeRun({ ms: 1, fixedMs: 0 }), 0.5, 300).completed, 150);
  // A machine too slow for the speed banks CATCH_UP_FRAMES frames' worth at most; at 1 a second (1/60 a frame) the
  // bank is one generation, so after a slow stretch the next generations come at the new speed, not at once.
  const slow = fakeRun({ ms: 40, fixedMs: 0 });
  const { app, evolver } = simulate(slow, 1, 120);
  const before = slow.completed();
  app.speed = 1 / 60;
  for (let f = 0; f < 120; f++) evolver.frame((120 + f) * 16.7);
  assert.ok(slow.completed() - before <= 3, `${slow.completed() - before} generations in 2 s at 1 a second`);
  assert.equal(CATCH_UP_FRAMES, 30);
});
