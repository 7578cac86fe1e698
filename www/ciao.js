// ciao.js: a co-evolution's arms race, live (docs/model.md section 10): the CIAO matrix (Cliff & Miller's "current
// individual vs ancestral opponents") of one trial, drawn beside Figure 5 as it grows. Every time both populations
// have a champion evaluated on the fixed positions (every 10th generation at the paper's settings), the matrix gains a
// row and a column; the core computes the new cells a few milliseconds a frame (src/cga/ciao.rs, GrowingCiao) and draws them with
// the drawing of the command line's ciao.svg. Pressing a cell, or choosing a pair in the list (the keyboard's and
// screen reader's way), replays that predator champion against that prey champion in the arena. The text alternative
// is a sentence for screen readers and a table of every cell.

import { MODE } from './modes.js';
import { pct } from './status.js';

/** How often the matrix takes new champions and redraws (ms). */
const REDRAW_MS = 300;
/** Milliseconds a frame may spend computing cells. */
const CELL_BUDGET_MS = 3;

const $ = (id) => document.getElementById(id);
/** The canvas's name (the pair chosen is added to it). */
const CANVAS_LABEL = 'Heatmap of the capture rate of each predator champion (rows, by generation) against each prey champion (columns), on the trial\'s fixed start positions.';

/** Wires the CIAO panel to `store`; `ui` holds notify and the replay. Returns `{ tick(now), grid() }`. */
export function createCiao(wasm, store, ui) {
  const els = {
    panel: $('ciao-panel'), canvas: $('ciao'), text: $('ciao-text'), table: $('ciao-table'), trial: $('ciao-trial'),
    cell: $('ciao-cell'),
  };
  /** The matrix shown: { key: "runId/trial", trial, grid } or null. */
  let shown = null;
  /** The trial chosen in the list, or null to follow the latest. */
  let chosenTrial = null;
  let last = 0;
  let drawn = -1;

  const active = () => store.state.run.status().mode === MODE.coevolve;

  /** The trial to show: the chosen one, else the latest with records. */
  function trial() {
    const { run } = store.state;
    const latest = Math.max(0, run.status().trials_started - 1);
    return chosenTrial === null ? latest : Math.min(chosenTrial, latest);
  }

  /** The grid of the current run and trial (a new one when either changed). */
  function grid() {
    const { run, runId } = store.state;
    const t = trial();
    const key = `${runId}/${t}`;
    if (shown?.key !== key) {
      shown?.grid.free();
      shown = null;
      try {
        shown = { key, trial: t, grid: new wasm.CiaoGrid(run, t) };
      } catch (e) {
        ui.notify(e.message ?? String(e));
        return null;
      }
      drawn = -1;
    }
    return shown.grid;
  }

  function fillTrials() {
    const n = store.state.run.status().trials_started;
    if (els.trial.options.length === n + 1) return;
    const options = [new Option('The latest', 'latest')];
    for (let k = 0; k < n; k++) options.push(new Option(`Trial ${k + 1}`, String(k)));
    els.trial.replaceChildren(...options);
    els.trial.value = chosenTrial === null ? 'latest' : String(chosenTrial);
  }
  els.trial.addEventListener('change', () => {
    chosenTrial = els.trial.value === 'latest' ? null : Number(els.trial.value);
    drawn = -1;
  });

  /** Redraws the matrix and its text alternative when more of it is computed. */
  function draw(g) {
    const k = g.computed();
    if (k === drawn) return;
    drawn = k;
    const view = g.view();
    try {
      const [i, j] = chosenCell ? chosenCell.split(',').map(Number) : [];
      g.draw(els.canvas, els.canvas.clientWidth || 420, els.canvas.clientHeight || 400, window.devicePixelRatio || 1, i, j);
    } catch (e) {
      ui.notify(e.message ?? String(e));
    }
    describe(view);
  }

  /** The sentence, the table and the list of pairs for the computed square (`view`: `CiaoGrid.view()`). */
  function describe({ square, summary }) {
    const { generations: gens, capture_rates: rates } = square;
    const k = gens.length;
    const rate = (i, j) => rates[i * k + j];
    const t = shown.trial + 1;
    if (k === 0) {
      els.text.textContent = `Trial ${t}: no champions to compare yet (the first come with generation 0's fixed evaluation).`;
      els.table.replaceChildren(els.table.caption ?? document.createElement('caption'));
      els.cell.replaceChildren(new Option('No pair yet', ''));
      return;
    }
    // The means below, on and above the diagonal (the core's); a single champion has only the diagonal.
    const part = (name, mean, some = k > 1) => (some ? `${name} ${pct(mean)}` : '');
    els.text.textContent = `Trial ${t}, CIAO matrix of ${k} champions per side (generations ${gens[0]} to ${gens[k - 1]}): `
      + `mean capture rate ${[part('of later predators against earlier prey', summary.later_predators),
        part('within the same generation', summary.diagonal, true),
        part('of earlier predators against later prey', summary.later_prey)].filter(Boolean).join(', ')}.`;
    // The table: predator champions down the side, prey champions along the top.
    const caption = els.table.caption;
    const head = document.createElement('thead');
    const hr = head.insertRow();
    const corner = document.createElement('th');
    corner.textContent = 'predator ↓ prey →';
    hr.append(corner);
    for (let j = 0; j < k; j++) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = String(gens[j]);
      hr.append(th);
    }
    const body = document.createElement('tbody');
    for (let i = k - 1; i >= 0; i--) {
      const row = body.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = String(gens[i]);
      row.append(th);
      for (let j = 0; j < k; j++) {
        const cell = row.insertCell();
        cell.textContent = pct(rate(i, j));
        // The pair chosen, marked for a screen reader too (the canvas outlines it).
        if (chosenCell === `${i},${j}`) { cell.setAttribute('aria-current', 'true'); cell.className = 'chosen'; }
      }
    }
    els.table.replaceChildren(caption, head, body);
    const options = [new Option('Choose a pair…', '')];
    for (let i = 0; i < k; i++) {
      for (let j = 0; j < k; j++) {
        options.push(new Option(`Predator of generation ${gens[i]} against prey of generation ${gens[j]}: caught ${pct(rate(i, j))}`, `${i},${j}`));
      }
    }
    els.cell.replaceChildren(...options);
    // The pair replayed stays chosen in the list as the matrix grows, and the canvas's description names it.
    const chosen = options.find((o) => o.value === chosenCell && chosenCell);
    if (chosen) els.cell.value = chosenCell;
    els.canvas.setAttribute('aria-label', `${CANVAS_LABEL}${chosen ? ` The pair chosen, outlined: ${chosen.textContent}.` : ''}`);
  }

  /** The list's value of the pair replayed last ("i,j"), or ''. */
  let chosenCell = '';

  /** Replays the pair of cell (i, j) in the arena. */
  function replayCell(i, j) {
    const g = shown?.grid;
    if (!g) return;
    const { generations: gens, capture_rates: rates } = g.view().square;
    let policy;
    let prey;
    try {
      [policy, prey] = g.pair(i, j);
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return;
    }
    const note = `The predator champion of generation ${gens[i]} against the prey champion of generation ${gens[j]} (trial ${shown.trial + 1}), caught on ${pct(rates[i * gens.length + j])} of the fixed starts`;
    ui.replay.showPair({ trial: shown.trial, generation: gens[i], start: { fixed: 1 }, policy, prey, note });
    // A pressed cell is the pair chosen in the list too.
    chosenCell = `${i},${j}`;
    els.cell.value = chosenCell;
    drawn = -1; // outlined at the next frame, and marked in the table
    ui.announce?.(`${note}: replaying it in the arena.`);
  }

  els.canvas.addEventListener('click', (e) => {
    const g = shown?.grid;
    if (!g) return;
    const rect = els.canvas.getBoundingClientRect();
    const cell = g.cell_at(e.clientX - rect.left, e.clientY - rect.top);
    if (cell.length === 2) replayCell(cell[0], cell[1]);
  });
  els.cell.addEventListener('change', () => {
    if (!els.cell.value) return;
    const [i, j] = els.cell.value.split(',').map(Number);
    replayCell(i, j);
  });

  store.on('run', () => {
    els.canvas.setAttribute('aria-label', CANVAS_LABEL);
    chosenTrial = null;
    chosenCell = '';
    drawn = -1;
    els.panel.hidden = !active();
    document.body.classList.toggle('with-ciao', active());
  });
  new ResizeObserver(() => { drawn = -1; }).observe(els.canvas);

  return {
    /** One animation frame: take new champions, compute a few cells, redraw now and then. */
    tick(now) {
      if (!active()) return;
      const g = grid();
      if (!g) return;
      const due = now - last >= REDRAW_MS || drawn < 0;
      if (due) {
        last = now;
        fillTrials();
        g.sync(store.state.run);
      }
      if (!g.is_complete()) g.advance(CELL_BUDGET_MS);
      // Redrawn now and then while it grows, and at once when it is complete.
      if (due || g.is_complete()) draw(g);
    },
    /** The matrix shown (for tests): borrowed. */
    grid: () => shown?.grid ?? null,
    /** Replays the pair of cell (i, j) of the matrix shown. */
    replayCell,
  };
}
