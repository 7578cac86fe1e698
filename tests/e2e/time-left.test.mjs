// time-left.test.mjs: the time left's model (www/time-left.js) on a run played out in numbers, without a browser:
// five trials on four workers and two cores, a start spent loading the workers, four trials side by side and then
// the last one alone with a helper, at the pace the model gives it. Sampled every 100 ms, the time left is within
// 10% of the truth once 10% is done, except in the 1.5 s after the number of trials being evolved changes (when the
// pace is measured again); at full speed on a real machine results.test.mjs judges it against the run's actual end.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createPace, playOut, coresEach, MIN_WINDOW_MS } from '../../www/time-left.js';

test('the trials are played out over the workers and cores', () => {
  assert.equal(coresEach(4, 4, 2), 0.5, 'four trials on two cores: half a core each');
  assert.equal(coresEach(1, 4, 2), 1.5, 'the last trial, with a helper: a core and a half');
  assert.equal(coresEach(1, 1, 8), 1, 'a trial without a helper: one core at most');
  // Four trials with 10 left at half a core each (pace 1 a core): 20; then the fifth, 30 at 1.5: 20 more.
  assert.equal(playOut({ running: [10, 10, 10, 10], queued: [30], workers: 4 }, 2, 1), 40);
  assert.equal(playOut({ running: [], queued: [], workers: 4 }, 2, 1), 0);
});

test('the time left follows the pace of the trials being evolved', () => {
  const W = 100; // one trial's work
  const perCore = 0.01; // work a ms on a core of its own
  const idleMs = 2000;
  const workers = 4;
  const cores = 2;
  const pace = createPace();
  const left = [W, W, W, W, W];
  let t = 0;
  const seen = [];
  for (; left.some((w) => w > 0); t += 100) {
    // The first four trials not yet done are being evolved (the fifth waits for a worker).
    const trials = Math.min(workers, left.filter((w) => w > 0).length);
    if (t >= idleMs) {
      const each = perCore * coresEach(trials, workers, cores) * 100;
      let n = 0;
      for (let k = 0; k < left.length && n < trials; k++) if (left[k] > 0) { left[k] = Math.max(0, left[k] - each); n += 1; }
    }
    const done = 5 * W - left.reduce((a, b) => a + b, 0);
    const busy = left.filter((w) => w > 0);
    const schedule = { running: busy.slice(0, workers), queued: busy.slice(workers), workers };
    seen.push({ t, done, trials: schedule.running.length, ms: pace.sample(t, done, schedule, cores) });
  }
  const end = t;
  let changed = -Infinity;
  let judged = 0;
  for (let i = 1; i < seen.length; i++) {
    const s = seen[i];
    if (s.trials !== seen[i - 1].trials) changed = s.t;
    if (s.done < 0.1 * 5 * W || s.t - changed <= MIN_WINDOW_MS) continue;
    const truth = end - s.t;
    assert.ok(s.ms !== undefined && Math.abs(s.ms - truth) <= 0.1 * truth + 200, `at ${s.t} ms: ${Math.round(s.ms)} ms left, truly ${truth}`);
    judged += 1;
  }
  assert.ok(judged > 100, `judged ${judged} samples`);
});
