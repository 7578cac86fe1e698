// frame-budget.js: what the current animation frame has spent, so that the panels' work that can wait a frame (Figure 5,
// the next episode the arena follows, the replay lists) does not pile onto a frame the evolver (taking a trial's state
// in) or another panel has already made long: each waits for a frame with room, but never more than a few frames.

/** A frame that has spent this long (ms, from its start) has no room left for work that can wait. */
export const BUSY_MS = 8;
/** Work that can wait waits at most this many frames, then runs all the same. */
export const MAX_DEFER = 4;

/**
 * Creates the budget: `begin()` at the start of each frame; `mayRun(key)` when `key`'s deferrable work is due, true when
 * it should run in this frame: the frame has spent less than `busyMs` and no other deferrable work ran in it, or `key`
 * has already waited `maxDefer` frames. `clock` gives milliseconds (performance.now).
 */
export function createFrameBudget({ clock = () => performance.now(), busyMs = BUSY_MS, maxDefer = MAX_DEFER } = {}) {
  let start = clock();
  /** Whether deferrable work already ran in this frame. */
  let used = false;
  /** Frames each key has waited. */
  const waited = new Map();
  return {
    begin() {
      start = clock();
      used = false;
    },
    mayRun(key) {
      const n = waited.get(key) ?? 0;
      if ((!used && clock() - start < busyMs) || n >= maxDefer) {
        waited.delete(key);
        used = true;
        return true;
      }
      waited.set(key, n + 1);
      return false;
    },
  };
}
