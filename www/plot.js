// plot.js: Figure 5, redrawn from the run at most every 300 ms while it changes, and whenever its box is resized; and
// its text alternative: a sentence with its numbers for screen readers and a table of all of them.

import { pct } from './status.js';

const PLOT_MS = 300;

/** Wires the plot canvas to `store`; returns `{ draw(), due(now), costMs(), tick(now) }`. */
export function createPlot(wasm, store, { notify }) {
  const canvas = document.getElementById('plot');
  const text = document.getElementById('plot-text');
  const table = document.getElementById('plot-table');
  /** How many fixed evaluations the text alternative shows (it changes only when that does). */
  let described = '';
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
    describe();
    last = performance.now();
    cost = Math.min(25, 0.7 * cost + 0.3 * (last - t0));
  }

  /** Brings the sentence and the table up to date with the run's fixed evaluations. */
  function describe() {
    const { run, runId } = store.state;
    const st = run.status();
    const key = `${runId}/${st.trials_started}/${run.history_len(Math.max(0, st.trials_started - 1))}/${st.done}`;
    let numbers;
    try {
      numbers = wasm.figure5_numbers(run);
    } catch (e) {
      notify(e.message ?? String(e));
      return;
    }
    const count = numbers.trials.map((t) => t.length).join(',');
    if (`${key}:${count}` === described) return;
    described = `${key}:${count}`;
    text.textContent = sentence(numbers, st.fixed_positions);
    fillTable(numbers);
  }

  /** Figure 5 in words: each trial's mean at its first, 50th (if any) and latest fixed evaluation, and their mean. */
  function sentence(numbers, fixed) {
    const trials = numbers.trials.filter((t) => t.length > 0);
    if (trials.length === 0) return 'Figure 5 has no points yet: no fixed evaluation has been made.';
    const series = (points) => {
      const picks = [points[0], points.find((p) => p.generation === 50), points[points.length - 1]]
        .filter((p, i, all) => p && all.indexOf(p) === i);
      const first = points[0];
      const lastPoint = points[points.length - 1];
      return `${picks.map((p) => `${p.mean.toFixed(1)} at generation ${p.generation}`).join(', ')}; capture rate ${pct(first.capture_rate)} to ${pct(lastPoint.capture_rate)}`;
    };
    const parts = trials.map((t, k) => `trial ${k + 1}: ${series(t)}`);
    if (trials.length > 1 && numbers.mean.length) parts.push(`mean of the ${trials.length} trials: ${series(numbers.mean)}`);
    return `Figure 5, population mean fitness on the ${fixed} fixed start positions: ${parts.join('. ')}.`;
  }

  /** The table: one row per fixed evaluation, a column per trial and their mean. */
  function fillTable(numbers) {
    const trials = numbers.trials.filter((t) => t.length > 0);
    const caption = table.querySelector('caption');
    const head = document.createElement('thead');
    const hr = head.insertRow();
    const th = (t, scope) => { const c = document.createElement('th'); c.scope = scope; c.textContent = t; return c; };
    hr.append(th('Generation', 'col'), ...trials.map((_, k) => th(`Trial ${k + 1}`, 'col')));
    if (trials.length > 1) hr.append(th('Mean', 'col'));
    const body = document.createElement('tbody');
    const gens = [...new Set(trials.flatMap((t) => t.map((p) => p.generation)))].sort((a, b) => a - b);
    const cell = (p) => (p ? `${p.mean.toFixed(1)} (${pct(p.capture_rate)})` : '–');
    for (const g of gens) {
      const tr = body.insertRow();
      tr.append(th(String(g), 'row'));
      for (const t of trials) tr.insertCell().textContent = cell(t.find((p) => p.generation === g));
      if (trials.length > 1) tr.insertCell().textContent = cell(numbers.mean.find((p) => p.generation === g));
    }
    table.replaceChildren(caption, head, body);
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
