// plot.js: Figure 5, redrawn from the run at most every 300 ms while it changes, and whenever its box is resized; and
// its text alternative: a sentence with its numbers for screen readers and a table of all of them. Beyond the paper
// (docs/model.md section 10) a prey run's Figure 5 is the prey's (its rate the escape rate) and a co-evolution's has
// a panel per population, the predators' above the prey's: the text, the table and the note under the plot say so.

import { MODE } from './modes.js';
import { pct } from './status.js';
import { textScale } from './text-scale.js';

const PLOT_MS = 300;

/** A panel's population, as its columns in the table name it. */
const NAMES = { predator: 'Predators', prey: 'Prey' };

/** The canvas's name, by mode. */
const LABELS = {
  predator: 'Plot of fitness against generation: the population mean on the fixed start positions for each trial and '
    + 'their mean, the best and mean of each generation, and the capture rate.',
  prey: 'Plot of the prey\'s fitness against generation: the prey population\'s mean on the fixed start positions for '
    + 'each trial and their mean, the best and mean of each generation, and the escape rate.',
  coevolve: 'Two plots of fitness against generation, the predators\' above the prey\'s: each population\'s mean on the '
    + 'fixed start positions for each trial and their mean, the best and mean of each generation, and the predators\' '
    + 'capture rate and the prey\'s escape rate.',
};

/** The note under the plot beyond the paper (docs/model.md section 10), by mode. */
const MODE_NOTES = {
  prey: 'This run evolves the prey: the plot is the prey population\'s mean fitness on the fixed start positions, and '
    + 'the dashed orange line is the rate at which it escapes the fixed predator (right axis). A prey\'s fitness is on '
    + 'its own scale: if never caught, the closest the predator came (19.26 to 424.26); if caught at step t, 19.26 · t / 100, '
    + 'so any escape beats any capture.',
  coevolve: 'A co-evolution has two populations, so Figure 5 has two panels: above, the predators (fitness as in the '
    + 'paper, their capture rate dashed red); below, the prey (their own fitness: the closest the predator came, 19.26 to '
    + '424.26, or under 19.26 when caught; their escape rate dashed orange). Each population faces the other\'s champion '
    + 'of the previous generation, so neither curve need rise: one side\'s progress is the other\'s setback.',
};

/** Wires the plot canvas to `store`; returns `{ draw(), due(now), costMs(), tick(now) }`. */
export function createPlot(wasm, store, { notify, budget }) {
  const canvas = document.getElementById('plot');
  const text = document.getElementById('plot-text');
  const table = document.getElementById('plot-table');
  const modeNote = document.getElementById('plot-note-mode');
  /** How many fixed evaluations the text alternative shows (it changes only when that does). */
  let described = '';
  let dirty = true;
  let last = 0;
  /** What drawing the plot costs (ms, a running average), so the evolver can leave room for it in a frame. */
  let cost = 8;
  /** A sweep's bands shown instead of the run's Figure 5 (www/sweep-bands.js), until the run changes. */
  let bands = null;

  /** Draws Figure 5 now. */
  function draw() {
    const width = canvas.clientWidth || 600;
    const height = canvas.clientHeight || 360;
    const t0 = performance.now();
    try {
      const dpr = window.devicePixelRatio || 1;
      // In presentation mode its text grows with the view (www/text-scale.js).
      if (bands) bands.draw(canvas, width, height, dpr);
      else wasm.draw_figure5(canvas, store.state.run, width, height, dpr, textScale(1.7));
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
    if (bands) {
      text.textContent = bands.summary();
      canvas.setAttribute('aria-label', 'Plot of a sweep\'s bands: for each setting, the median over seeds of the population mean fitness on the fixed start positions against generation, inside its 95% band.');
      described = '';
      return;
    }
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
    const count = numbers.panels.map((p) => p.trials.map((t) => t.length).join(',')).join(';');
    if (`${key}:${count}` === described) return;
    described = `${key}:${count}`;
    const several = numbers.panels.length > 1;
    text.textContent = numbers.panels.map((p) => sentence(p, st.fixed_positions, several)).join(' ');
    fillTable(numbers.panels);
    const mode = run.status().mode;
    modeNote.hidden = mode === MODE.predator;
    modeNote.textContent = MODE_NOTES[mode] ?? '';
    canvas.setAttribute('aria-label', LABELS[mode] ?? LABELS.predator);
  }

  /** What a panel's population is called: the predators, the prey. */
  const who = (panel) => `the ${NAMES[panel.role].toLowerCase()}`;

  /**
   * One panel of Figure 5 in words: each trial's mean at its first, 50th (if any) and latest fixed evaluation, and
   * their mean, with its rate (a predator's capture rate, a prey's escape rate). `several`: the figure has a panel
   * per population, so the sentence names it.
   */
  function sentence(panel, fixed, several) {
    const title = several
      ? `Figure 5, ${panel.role === 'prey' ? 'lower' : 'upper'} panel, ${who(panel)}: population mean fitness`
      : `Figure 5, ${panel.role === 'prey' ? 'the prey\'s ' : ''}population mean fitness`;
    const trials = panel.trials.filter((t) => t.length > 0);
    if (trials.length === 0) return `${title}: no points yet: no fixed evaluation has been made.`;
    const series = (points) => {
      const picks = [points[0], points.find((p) => p.generation === 50), points[points.length - 1]]
        .filter((p, i, all) => p && all.indexOf(p) === i);
      const first = points[0];
      const lastPoint = points[points.length - 1];
      return `${picks.map((p) => `${p.mean.toFixed(1)} at generation ${p.generation}`).join(', ')}; ${panel.rate_name} ${pct(first.rate)} to ${pct(lastPoint.rate)}`;
    };
    const parts = trials.map((t, k) => `trial ${k + 1}: ${series(t)}`);
    if (trials.length > 1 && panel.mean.length) parts.push(`mean of the ${trials.length} trials: ${series(panel.mean)}`);
    return `${title} on the ${fixed} fixed start positions: ${parts.join('. ')}.`;
  }

  /**
   * The table: one row per fixed evaluation, a column per trial and their mean, for each panel (a co-evolution's
   * columns name the predators and the prey); each cell the mean fitness and, in brackets, the panel's rate.
   */
  function fillTable(panels) {
    const several = panels.length > 1;
    const caption = table.querySelector('caption');
    caption.textContent = `${panels.map((p) => `${several ? `${NAMES[p.role]}: p` : 'P'}opulation mean fitness on the fixed start positions (${p.rate_name})`)
      .join('; ')}, by generation and trial`;
    const head = document.createElement('thead');
    const hr = head.insertRow();
    const th = (t, scope) => { const c = document.createElement('th'); c.scope = scope; c.textContent = t; return c; };
    hr.append(th('Generation', 'col'));
    const columns = [];
    for (const panel of panels) {
      const trials = panel.trials.filter((t) => t.length > 0);
      const name = (words) => (several ? `${NAMES[panel.role]}, ${words.toLowerCase()}` : words);
      trials.forEach((t, k) => columns.push({ head: name(`Trial ${k + 1}`), points: t }));
      if (trials.length > 1) columns.push({ head: name('Mean'), points: panel.mean });
    }
    hr.append(...columns.map((c) => th(c.head, 'col')));
    const body = document.createElement('tbody');
    const gens = [...new Set(columns.flatMap((c) => c.points.map((p) => p.generation)))].sort((a, b) => a - b);
    const cell = (p) => (p ? `${p.mean.toFixed(1)} (${pct(p.rate)})` : '–');
    for (const g of gens) {
      const tr = body.insertRow();
      tr.append(th(String(g), 'row'));
      for (const c of columns) tr.insertCell().textContent = cell(c.points.find((p) => p.generation === g));
    }
    table.replaceChildren(caption, head, body);
  }

  new ResizeObserver(() => { dirty = true; }).observe(canvas);
  for (const topic of ['run', 'generations']) store.on(topic, () => { dirty = true; });
  store.on('run', () => { bands?.free(); bands = null; });

  return {
    draw,
    /** Whether this frame (at `now`) will probably redraw the plot: it is due and the run is moving or it changed. */
    due: (now) => (dirty || store.state.running || store.state.stepsPending > 0) && now - last >= PLOT_MS,
    costMs: () => cost,
    /** Shows a sweep's bands (a `SweepBands`, owned) on the plot until the run changes. */
    showBands(b) { bands?.free(); bands = b; draw(); },
    /** The numbers Figure 5 draws (`figure5_numbers`: a panel per population), for its text and for tests. */
    numbers: () => wasm.figure5_numbers(store.state.run),
    /** Redraws when the plot changed and is due, in a frame with room for it (www/frame-budget.js). */
    tick(now) { if (dirty && now - last >= PLOT_MS && (budget?.mayRun('plot') ?? true)) draw(); },
  };
}
