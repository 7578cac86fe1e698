// time-left.js: how fast a run's work (its episodes, as `Run.status().work_done` counts them) is being done, and so
// how long the rest will take. At "As fast as possible" the workers evolve whole trials side by side (trial-pool.js)
// and the pace changes as they do: n trials on c cores each get c / n of a core, at most one (their worker's) and a
// half (with a helper, a worker that has no trial left). So while four trials share two cores each goes at half the
// pace of a trial that has a core to itself, and the last, alone with a helper, at three times that. The time left
// plays the rest of the run out that way: the trials being evolved, then those waiting for a worker, at the pace
// measured since the number of trials being evolved last changed.

/** The pace is measured over at most this long (ms). */
export const RATE_WINDOW_MS = 8000;
/** A pace is trusted once measured over this long (ms); until then the one before it stands. */
export const MIN_WINDOW_MS = 1500;
/** The speed shown (generations a second) is the work done over about this long (ms). */
export const SPEED_WINDOW_MS = 3000;

/**
 * What a helper adds to a trial, in cores: it shares each phase with the trial's worker, which waits for its part, so
 * it gives less than a core of its own (the last of the paper's five trials with a helper, at full speed on two busy
 * cores, went at 0.7 to 2 times the pace of one core: half a core is the middle).
 */
export const HELPER_CORES = 0.5;

/**
 * The cores each of `trials` trials being evolved has, with `workers` workers on `cores` cores: a trial's worker has
 * at most one, and a worker left without a trial helps one that has none helping it (trial-pool.js).
 */
export function coresEach(trials, workers, cores) {
  if (trials === 0) return 0;
  const helped = Math.min(trials, Math.max(0, workers - trials));
  return Math.min(cores / trials, 1 + (HELPER_CORES * helped) / trials);
}

/**
 * Milliseconds until the work left is done: `running`, the work left of each trial being evolved; `queued`, that of
 * each trial waiting for one of the `workers`; `cores` cores; `pace`, the work a trial gets done per ms on a core of
 * its own. A worker whose trial ends takes the next one waiting, or helps one still running.
 */
export function playOut({ running, queued, workers }, cores, pace) {
  const busy = running.filter((w) => w > 0);
  const waiting = queued.filter((w) => w > 0);
  const fill = () => { while (busy.length < Math.max(1, workers) && waiting.length > 0) busy.push(waiting.shift()); };
  fill();
  let ms = 0;
  while (busy.length > 0) {
    const least = Math.min(...busy);
    ms += least / (pace * coresEach(busy.length, workers, cores));
    for (let i = busy.length - 1; i >= 0; i--) {
      busy[i] -= least;
      if (busy[i] <= 0) busy.splice(i, 1);
    }
    fill();
  }
  return ms;
}

/**
 * The pace of a run, from samples of its work done: `sample(now, done, schedule, cores)` adds one and returns the
 * milliseconds left (undefined until a pace is known); `perMs()` is the work done per ms over the last
 * SPEED_WINDOW_MS (undefined until a second of it); `reset()` forgets it all (a pause, a new run). `schedule` is
 * what is left ({ running, queued, workers }, see `playOut`); at the paced speeds, one trial's worth on one core.
 */
export function createPace() {
  /** Recent [time, work done]. */
  let samples = [];
  /** The trials being evolved when the pace was last measured from its start, and when that began. */
  let regime = { trials: -1, since: 0 };
  /** The latest trusted pace of one trial on a core of its own (work per ms). */
  let pace;

  /**
   * The first sample at or after `t` (the last one when none is) from which work was done: a start spent waiting
   * for the workers to load is not counted.
   */
  function from(t) {
    let i = samples.findIndex(([s]) => s >= t);
    if (i < 0) i = samples.length - 1;
    while (i + 1 < samples.length && samples[i + 1][1] === samples[i][1]) i += 1;
    return samples[i];
  }

  return {
    reset() { samples = []; regime = { trials: -1, since: 0 }; pace = undefined; },
    sample(now, done, schedule, cores) {
      samples.push([now, done]);
      while (samples.length > 2 && now - samples[1][0] > RATE_WINDOW_MS) samples.shift();
      const trials = schedule.running.filter((w) => w > 0).length;
      if (trials !== regime.trials) {
        // The pace changes with the number of trials being evolved: it is measured again from here.
        const before = samples.length > 1 ? samples[samples.length - 2][0] : now;
        regime = { trials, since: before };
      }
      const [t0, w0] = from(Math.max(regime.since, now - RATE_WINDOW_MS));
      const using = trials * coresEach(trials, schedule.workers, cores);
      if (now - t0 >= MIN_WINDOW_MS && done > w0 && using > 0) pace = (done - w0) / (now - t0) / using;
      return pace === undefined ? undefined : playOut(schedule, cores, pace);
    },
    perMs() {
      const now = samples.length > 0 ? samples[samples.length - 1][0] : 0;
      const last = samples[samples.length - 1];
      if (!last) return undefined;
      const [t0, w0] = from(now - SPEED_WINDOW_MS);
      return last[0] - t0 >= 1000 ? (last[1] - w0) / (last[0] - t0) : undefined;
    },
  };
}
