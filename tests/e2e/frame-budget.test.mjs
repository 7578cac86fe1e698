// frame-budget.test.mjs: www/frame-budget.js in Node, on a simulated clock: deferrable work waits for a frame with room,
// one piece a frame, and never more than MAX_DEFER frames.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createFrameBudget, BUSY_MS, MAX_DEFER } from '../../www/frame-budget.js';

test('work that can wait runs in a frame with room, one piece a frame', () => {
  let now = 0;
  const budget = createFrameBudget({ clock: () => now });
  budget.begin();
  assert.equal(budget.mayRun('plot'), true, 'a fresh frame has room');
  assert.equal(budget.mayRun('follow'), false, 'the second piece waits for the next frame');
  now += 16;
  budget.begin();
  assert.equal(budget.mayRun('follow'), true);
});

test('a frame already long defers it, but at most MAX_DEFER frames', () => {
  let now = 0;
  const budget = createFrameBudget({ clock: () => now });
  let ran = -1;
  for (let frame = 0; frame < 10 && ran < 0; frame++) {
    budget.begin();
    now += BUSY_MS + 20; // the evolver took a trial's state in: this frame is long already
    if (budget.mayRun('plot')) ran = frame;
    now += 1;
  }
  assert.equal(ran, MAX_DEFER, `ran at frame ${ran}`);
  // And a frame with room runs it at once.
  budget.begin();
  now += 1;
  assert.equal(budget.mayRun('plot'), true);
});
