// loop.js: the animation loop: every frame the evolver paces the run (evaluating here only without a worker), then the arena plays and the status and plot refresh.

/** Starts the loop for `app`: `app.evolver.frame(now)`, `app.replay.tick(dt, now)` and `app.tickUi(now)` every frame. */
export function startLoop(app) {
  let last = performance.now();

  function frame(now) {
    const dt = Math.min(now - last, 100);
    last = now;
    try {
      app.evolver.frame(now);
    } catch (e) {
      app.setRunning(false);
      app.notify(`The evolution stopped: ${e.message ?? e}`);
    }
    app.replay.tick(dt, now);
    app.tickUi(now);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}
