// summary-card.js: the card shown at the end of each trial and of the run: the fixed-position mean at generations 0 and
// 50, its change from 170 to the last generation, the best capture rate, the running time and the best predator,
// with one click to replay it and one to share it (the numbers come from `Run.summary`, see src/summary.rs). The best
// predator is the fittest, on its trial's fixed starts, of the bests of the generations with a fixed evaluation, as
// `Run.summary(…, true)` finds it, but evaluated a few at a time in tasks of at most SLICE_MS (at the paper's settings
// 31 predators × 100 episodes, 40–100 ms in one piece at a trial's end): the card shows when it is found.
import { MODE } from './modes.js';
import { duration, pct } from './status.js';
import { scrollBehavior } from './motion.js';

const $ = (id) => document.getElementById(id);
const els = {
  card: $('summary'), title: $('summary-title'), list: $('summary-list'),
  replay: $('summary-replay'), share: $('summary-share'), close: $('summary-close'), arena: $('arena-panel'),
};

/** The best predator's search runs in tasks of at most this many milliseconds (one predator's 100 episodes each, at least). */
export const SLICE_MS = 4;
/** A trial's card stays at least this long (ms) before the next trial's progress takes it away. */
export const SHOWN_MS = 5000;

/**
 * Wires the card to `store`; `ui` holds announce, notify, the status (for the running time), the sharing helpers and
 * the plot (`numbers()`: which generations had a fixed evaluation).
 */
export function createSummary(store, ui) {
  const { actions } = store;
  /** Each finished trial's summary (with its best predator), by trial; cleared for a new run. */
  let trials = new Map();
  /** Trials finished when last looked, and the running time then (for a trial's own time). */
  let seenFinished = 0;
  let elapsedAtLast = 0;
  /** The best predator the card offers: { trial, generation, chromosome }. */
  let best = null;
  /** The trial the card shown is of (undefined: the run's, or no card). */
  let shownTrial;
  /** When it was shown (performance.now()). */
  let shownAt = 0;

  /** The searches for trials' best predators not yet done, in trial order: { k, generations, i, best, world }. */
  let searches = [];
  /** The card waiting for them: { title, k (undefined: the run's), elapsedMs }, or null. */
  let waiting = null;
  /** Counts the runs: a slice scheduled for a run since replaced does nothing. */
  let epoch = 0;
  /** Whether a slice is scheduled (one chain of slices at a time). */
  let scheduled = false;

  /** The summary of trial `k`, computed once; its best predator is looked for apart (`search`), in the paper's run. */
  function trialSummary(k) {
    if (!trials.has(k)) {
      trials.set(k, { ...store.state.run.summary(Uint32Array.of(k), false), elapsedMs: undefined, best: undefined });
      // The best predator is looked for in the paper's experiment only (it is scored against the rule prey).
      if (paperRun()) {
        const panel = ui.plot.numbers().panels[0];
        const generations = (panel?.trials[k] ?? []).map((p) => p.generation);
        searches.push({ k, generations, i: 0, best: null, world: null });
      }
    }
    return trials.get(k);
  }

  /**
   * One slice of the searches: evaluates bests of generations with a fixed evaluation on their trial's fixed starts
   * for up to SLICE_MS, keeping the first of the fittest (as src/summary.rs does); when all are done, shows the card
   * that waits for them, else schedules the next slice.
   */
  function searchSlice(at) {
    if (at !== epoch) return;
    scheduled = false;
    const { run } = store.state;
    const until = performance.now() + SLICE_MS;
    while (searches.length > 0 && performance.now() < until) {
      const s = searches[0];
      if (s.i < s.generations.length) {
        const generation = s.generations[s.i++];
        let policy = null;
        try {
          s.world ??= run.world(s.k);
          policy = run.predator_of(s.k, generation);
          const { fitness, capture_rate } = s.world.evaluate(policy);
          if (!s.best || fitness > s.best.fitness) s.best = { trial: s.k, generation, chromosome: policy.text(), fitness, capture_rate };
        } catch (e) {
          // The card still shows, without a best predator for this trial.
          ui.notify(`The best predator of trial ${s.k + 1} could not be found: ${e.message ?? e}`);
          s.i = s.generations.length;
          s.best = null;
        } finally {
          policy?.free();
        }
      } else {
        s.world?.free();
        trials.get(s.k).best = s.best ?? undefined;
        searches.shift();
      }
    }
    if (searches.length > 0) { schedule(); return; }
    if (waiting) { const w = waiting; waiting = null; showCard(w); }
  }

  /** Shows `card` ({ title, k, elapsedMs }) now if no search is left, else once they are done. */
  function whenFound(card) {
    waiting = card;
    if (searches.length === 0) { waiting = null; showCard(card); return; }
    schedule();
  }

  /** Schedules the next slice of the searches, unless one is. */
  function schedule() {
    if (scheduled) return;
    scheduled = true;
    const at = epoch;
    setTimeout(() => searchSlice(at), 0);
  }

  /** Shows a trial's card (`k`) or the run's. */
  function showCard({ title, k, elapsedMs }) {
    if (k !== undefined) { show(title, trialSummary(k), elapsedMs, k); return; }
    const st = store.state.run.status();
    const run = { ...store.state.run.summary(new Uint32Array(0), false) };
    // The run's best is the best of its trials' bests (each was evaluated when its trial ended).
    const bests = [...Array(st.trials).keys()].map((j) => trials.get(j)?.best).filter(Boolean);
    run.best = bests.reduce((a, b) => (!a || b.fitness > a.fitness ? b : a), null) ?? undefined;
    show(title, run, elapsedMs);
  }

  /** Whether the run is the paper's experiment (beyond it, docs/model.md section 10, the paper's figures do not apply). */
  const paperRun = () => store.state.run.status().mode === MODE.predator;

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
  function show(title, summary, elapsedMs, k) {
    const g = summary.generations;
    const missing = (at) => `– (this run has ${g} generations, no fixed evaluation at ${at})`;
    // Milestones past the run's last generation are left out (a short run has no generation 170).
    const rows = [
      row('Generation 0', summary.start ? `${summary.start.mean.toFixed(1)} mean fitness on the fixed starts` : missing(0), 'about 260–290'),
      g >= 50 ? row('Generation 50', summary.rise
        ? `${summary.rise.mean.toFixed(1)}${summary.start ? ` (${summary.rise.mean >= summary.start.mean ? '+' : ''}${(summary.rise.mean - summary.start.mean).toFixed(1)})` : ''}`
        : missing(50), 'about 430') : [],
      g > 170 ? row(`Generation 170 → ${g}`, summary.plateau
        ? `${summary.plateau.change_percent >= 0 ? '+' : ''}${summary.plateau.change_percent.toFixed(1)}%`
        : missing(170), '"did not improve significantly"') : [],
      row({ predator: 'Highest capture rate', prey: 'Capture rate of the fittest prey', coevolve: 'Highest capture rate of the predators' }[store.state.run.status().mode],
        summary.best_capture_rate === undefined ? '–' : `${pct(summary.best_capture_rate)} (of a generation's fittest predator, on the fixed starts)`),
      row('Running time', elapsedMs === undefined ? '–' : duration(elapsedMs)),
    ];
    best = paperRun() ? summary.best ?? null : null;
    if (paperRun()) {
      // Fitness counts how close a predator gets as well as its captures, so the fittest need not catch the most.
      rows.push(row('Fittest predator', best
        ? `trial ${best.trial + 1}, generation ${best.generation}: fitness ${best.fitness.toFixed(1)}, captures in ${pct(best.capture_rate)} of its trial's fixed starts (fitness also counts how close it gets, so the fittest need not catch the most)`
        : '–'));
    } else {
      rows.push(row('Watch', `choose a generation under "Replay a predator"${store.state.run.status().mode === MODE.coevolve ? ' or a cell of the CIAO matrix' : ''} to replay its pair`));
    }
    els.title.textContent = title;
    els.list.replaceChildren(...rows.flat());
    // Without a best predator to offer (beyond the paper's experiment) the card has only Close.
    els.replay.hidden = els.share.hidden = !best;
    els.card.hidden = false;
    shownTrial = k;
    shownAt = performance.now();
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
      for (let k = 0; k < st.trials; k++) trialSummary(k); // a resumed run's earlier trials too
      whenFound({ title: `The run is finished: ${st.trials} trial${st.trials > 1 ? 's' : ''} of ${st.generations} generations`, k: undefined, elapsedMs: elapsed });
    } else {
      const k = st.trials_finished - 1;
      whenFound({ title: `Trial ${k + 1} of ${st.trials} is finished`, k, elapsedMs: trialSummary(k).elapsedMs });
    }
  }

  /**
   * A trial's card goes when the next trial starts: at the first generation of a later trial recorded once the card
   * has been up for SHOWN_MS (at speed the next trial starts in the very next frame, before anyone could read it).
   */
  function hideWhenNextTrial() {
    if (els.card.hidden || shownTrial === undefined || performance.now() - shownAt < SHOWN_MS) return;
    const latest = store.state.run.status().latest_trial;
    if (latest !== undefined && latest > shownTrial) els.card.hidden = true;
  }
  store.on('generations', () => { hideWhenNextTrial(); setTimeout(check, 0); });
  store.on('run', () => {
    trials = new Map();
    for (const s of searches) s.world?.free();
    searches = [];
    waiting = null;
    epoch += 1;
    scheduled = false;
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
    els.arena.scrollIntoView({ block: 'start', behavior: scrollBehavior() });
  });
  els.share.addEventListener('click', () => {
    if (best) ui.sharing.copyPredator(best.chromosome, best.trial, { fixed: 1 }, best.generation);
  });

  return {
    /** Shows the run's summary now, if it is finished (for a resumed or opened run). */
    check,
  };
}
