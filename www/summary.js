// summary.js: the card shown at the end of each trial and of the run: the fixed-position mean at generations 0 and
// 50, its change from 170 to the last generation, the best capture rate, the running time and the best predator,
// with one click to replay it and one to share it (the numbers come from `Run.summary`, see src/summary.rs).
import { duration, pct } from './status.js';

const $ = (id) => document.getElementById(id);
const els = {
  card: $('summary'), title: $('summary-title'), list: $('summary-list'),
  replay: $('summary-replay'), share: $('summary-share'), close: $('summary-close'), arena: $('arena-panel'),
};

/** Wires the card to `store`; `ui` holds announce, notify, the status (for the running time) and the sharing helpers. */
export function createSummary(store, ui) {
  const { actions } = store;
  /** Each finished trial's summary (with its best predator), by trial; cleared for a new run. */
  let trials = new Map();
  /** Trials finished when last looked, and the running time then (for a trial's own time). */
  let seenFinished = 0;
  let elapsedAtLast = 0;
  /** The best predator the card offers: { trial, generation, chromosome }. */
  let best = null;

  /** The summary of trial `k`, computed once. */
  function trialSummary(k) {
    // The best predator is looked for in the paper's experiment only (it is scored against the rule prey).
    if (!trials.has(k)) trials.set(k, { ...store.state.run.summary(Uint32Array.of(k), paperRun()), elapsedMs: undefined });
    return trials.get(k);
  }

  /** Whether the run is the paper's experiment (beyond it, docs/model.md section 11, the paper's figures do not apply). */
  const paperRun = () => store.state.run.mode() === 'predator';

  /** A row of the card. */
  function row(term, value, paperValue) {
    const paper = paperRun() ? paperValue : undefined;
    const dt = document.createElement('dt');
    dt.textContent = term;
    const dd = document.createElement('dd');
    dd.textContent = value;
    if (paper) {
      const p = document.createElement('span');
      p.className = 'paper';
      p.textContent = ` (paper: ${paper})`;
      dd.append(p);
    }
    return [dt, dd];
  }

  /** Fills and shows the card for `summary` (of one trial, or of the run). */
  function show(title, summary, elapsedMs) {
    const g = summary.generations;
    const missing = (at) => `– (this run has ${g} generations, no fixed evaluation at ${at})`;
    const rows = [
      row('Generation 0', summary.start ? `${summary.start.mean.toFixed(1)} mean fitness on the fixed starts` : missing(0), 'about 260–290'),
      row('Generation 50', summary.rise
        ? `${summary.rise.mean.toFixed(1)}${summary.start ? ` (${summary.rise.mean >= summary.start.mean ? '+' : ''}${(summary.rise.mean - summary.start.mean).toFixed(1)})` : ''}`
        : missing(50), 'about 430'),
      row(`Generation 170 → ${g}`, summary.plateau
        ? `${summary.plateau.change_percent >= 0 ? '+' : ''}${summary.plateau.change_percent.toFixed(1)}%`
        : missing(170), '"did not improve significantly"'),
      row({ predator: 'Best capture rate', prey: 'Capture rate of the fittest prey', coevolve: 'Best capture rate of the predators' }[store.state.run.mode()],
        summary.best_capture_rate === undefined ? '–' : `${pct(summary.best_capture_rate)} (a generation's fittest, on the fixed starts)`),
      row('Running time', elapsedMs === undefined ? '–' : duration(elapsedMs)),
    ];
    best = paperRun() ? summary.best ?? null : null;
    if (paperRun()) {
      rows.push(row('Best predator', best
        ? `trial ${best.trial + 1}, generation ${best.generation}: captures in ${pct(best.capture_rate)} of its trial's fixed starts (fitness ${best.fitness.toFixed(1)})`
        : '–'));
    } else {
      rows.push(row('Watch', `choose a generation under "Replay a predator"${store.state.run.mode() === 'coevolve' ? ' or a cell of the CIAO matrix' : ''} to replay its pair`));
    }
    els.title.textContent = title;
    els.list.replaceChildren(...rows.flat());
    els.replay.disabled = els.share.disabled = !best;
    els.card.hidden = false;
    ui.announce(`${title}. ${[...els.list.children].map((el) => el.textContent).join(' ')}`.slice(0, 600));
  }

  /** After generations: a trial that has just finished gets its card; the end of the run gets the run's. */
  function check() {
    const st = store.state.run.status();
    if (st.loaded || st.trials_finished <= seenFinished) return;
    const elapsed = ui.status.elapsed();
    for (let k = seenFinished; k < st.trials_finished; k++) {
      const s = trialSummary(k);
      if (k === st.trials_finished - 1) s.elapsedMs = elapsed - elapsedAtLast;
    }
    seenFinished = st.trials_finished;
    elapsedAtLast = elapsed;
    if (st.done) {
      const run = { ...store.state.run.summary(new Uint32Array(0), false) };
      // The run's best is the best of its trials' bests (each was evaluated when its trial ended).
      const bests = [...Array(st.trials).keys()].map((k) => trialSummary(k).best).filter(Boolean);
      run.best = bests.reduce((a, b) => (!a || b.fitness > a.fitness ? b : a), null) ?? undefined;
      show(`The run is finished: ${st.trials} trial${st.trials > 1 ? 's' : ''} of ${st.generations} generations`, run, elapsed);
    } else {
      const k = st.trials_finished - 1;
      show(`Trial ${k + 1} of ${st.trials} is finished`, trialSummary(k), trialSummary(k).elapsedMs);
    }
  }

  store.on('generations', () => setTimeout(check, 0));
  store.on('run', () => {
    trials = new Map();
    els.card.hidden = true;
    best = null;
    // A resumed run's finished trials are not announced again.
    seenFinished = store.state.run.status().trials_finished;
    elapsedAtLast = 0;
  });
  els.close.addEventListener('click', () => { els.card.hidden = true; });
  els.replay.addEventListener('click', () => {
    if (!best) return;
    let pair;
    try {
      // The pair of that generation (beyond the paper, a prey run's best prey faces its fixed predator).
      pair = ui.replay.pairOf(best.trial, best.generation);
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return;
    }
    actions.showBest({ trial: best.trial, generation: best.generation, start: { fixed: 1 }, ...pair });
    els.arena.scrollIntoView({ block: 'start', behavior: 'smooth' });
  });
  els.share.addEventListener('click', () => {
    if (best) ui.sharing.copyPredator(best.chromosome, best.trial, { fixed: 1 });
  });

  return {
    /** Shows the run's summary now, if it is finished (for a resumed or opened run). */
    check,
  };
}
