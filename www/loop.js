// loop.js: the animation loop: every frame the evolver paces the run (evaluating here only without a worker), then the arena plays and the status and plot refresh.

/** Starts the loop: `app.frame(now)` (its errors go to `app.fail`), then `app.tick(dt, now)`, every animation frame. */
export function startLoop(app) {
  let last = performance.now();

  function frame(now) {
    const dt = Math.min(now - last, 100);
    last = now;
    try {
      app.frame(now, dt);
    } catch (e) {
      app.fail(e);
    }
    app.tick(dt, now);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}
