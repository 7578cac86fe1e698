// loop.js: the animation loop: evolve within a time budget per frame at the chosen speed, play the arena, refresh status and plot.

/** Milliseconds of evaluation per frame at up to one generation per frame (a frame is ~16.7 ms). */
export const FRAME_BUDGET_MS = 13;
/**
 * The most a frame may spend evaluating at higher speeds: with the arena, the status line and now and
 * then the plot drawn in the same frame it stays well under a 50 ms long task.
 */
export const MAX_BUDGET_MS = 26;

/** Starts the loop for `app`: `app.onGenerations(n, now)` and `app.tickUi(now)` are called every frame. */
export function startLoop(app) {
  let last = performance.now();
  let credit = 0;

  /** Runs this frame's share of evolution; returns the generations completed. */
  function evolve(now) {
    const run = app.run;
    if (!(app.running || app.stepsPending > 0) || run.is_done()) return 0;
    let budget = FRAME_BUDGET_MS;
    // Queued steps still go one generation per frame at most, so each shows.
    let max = 1;
    if (app.running) {
      const speed = app.speed;
      if (speed === Infinity) {
        budget = MAX_BUDGET_MS;
        max = 1e9;
      } else {
        credit = Math.min(credit + speed, Math.max(1, speed));
        budget = Math.min(MAX_BUDGET_MS, FRAME_BUDGET_MS * Math.max(1, speed));
        max = Math.floor(credit);
        // A generation already under way is finished at full pace, whatever the speed.
        if (max < 1 && run.progress() > 0 && run.progress() < 1) max = 1;
        if (max < 1) return 0;
      }
    }
    // The plot is redrawn a few times a second, in the same frame: leave it room so the frame stays short.
    if (budget > FRAME_BUDGET_MS && app.plotDue(now)) budget = Math.max(FRAME_BUDGET_MS, budget - app.plotCostMs);
    const n = run.advance(budget, max);
    credit = Math.max(0, credit - n);
    return n;
  }

  function frame(now) {
    const dt = Math.min(now - last, 100);
    last = now;
    let n = 0;
    try {
      n = evolve(now);
    } catch (e) {
      app.setRunning(false);
      app.notify(`The evolution stopped: ${e.message ?? e}`);
    }
    app.onGenerations(n, now);
    app.replay.tick(dt, now);
    app.tickUi(now);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}
