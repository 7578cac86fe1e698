// plot.js: Figure 5, redrawn from the run at most every 300 ms while it changes, and whenever its box is resized.

const PLOT_MS = 300;

/** Wires the plot canvas to `store`; returns `{ draw(), due(now), costMs(), tick(now) }`. */
export function createPlot(wasm, store, { notify }) {
  const canvas = document.getElementById('plot');
  let dirty = true;
  let last = 0;
  /** What drawing the plot costs (ms, a running average), so the evolver can leave room for it in a frame. */
  let cost = 8;

  /** Draws Figure 5 now. */
  function draw() {
    const width = canvas.clientWidth || 600;
    const height = canvas.clientHeight || 360;
    const t0 = performance.now();
    try {
      wasm.draw_figure5(canvas, store.state.run, width, height, window.devicePixelRatio || 1);
    } catch (e) {
      notify(e.message ?? String(e));
    }
    dirty = false;
    last = performance.now();
    cost = Math.min(25, 0.7 * cost + 0.3 * (last - t0));
  }

  new ResizeObserver(() => { dirty = true; }).observe(canvas);
  for (const topic of ['run', 'generations']) store.on(topic, () => { dirty = true; });

  return {
    draw,
    /** Whether this frame (at `now`) will probably redraw the plot: it is due and the run is moving or it changed. */
    due: (now) => (dirty || store.state.running || store.state.stepsPending > 0) && now - last >= PLOT_MS,
    costMs: () => cost,
    /** Redraws when the plot changed and is due. */
    tick(now) { if (dirty && now - last >= PLOT_MS) draw(); },
  };
}
