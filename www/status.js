// status.js: the status line (state, trial, generation, best, mean, capture rate, rate, fingerprint) and the whole
// experiment's progress with the time left, drawn from one `Run.status()` object per refresh; the run's running
// time; and the sentences the announcer speaks. Beyond the paper (docs/model.md section 10) a prey run's line gives
// the prey's escape rate, and a co-evolution's names both populations: the predators' best, mean and capture rate
// (their champion's in brackets), then the prey's best, mean and escape rate (their champion's in brackets).
import { MODE } from './modes.js';
import { createPace } from './time-left.js';

const $ = (id) => document.getElementById(id);
const els = {
  state: $('status-state'), trial: $('status-trial'), generation: $('status-generation'), work: $('status-work'),
  best: $('status-best'), mean: $('status-mean'), capture: $('status-capture'), speed: $('status-speed'),
  side: $('status-side'), rateName: $('status-rate-name'), prey: $('status-prey'), preyBest: $('status-prey-best'),
  preyMean: $('status-prey-mean'), preyEscape: $('status-prey-escape'), captureFittest: $('status-capture-fittest'),
  preyEscapeFittest: $('status-prey-escape-fittest'),
  fingerprint: $('fingerprint'), progress: $('run-progress'), progressText: $('run-progress-text'),
};

/** A duration in words: "45 s", "3 min 20 s", "1 h 5 min". */
export function duration(ms) {
  const s = Math.max(0, Math.round(ms / 1000));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min${s % 60 ? ` ${s % 60} s` : ''}`;
  return `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
}

/** The status refreshes at most this often (ms). */
const STATUS_MS = 100;

/**
 * Sets `el`'s text only when it changes: writing the same text still replaces the text node, and the page then lays
 * out and paints again (the status line refreshes ten times a second, the replay's read-out every step).
 */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/** Number formatting for the status line. */
export const fmt = (v, digits = 1) => (v === undefined || v === null ? '–' : v.toFixed(digits));
export const pct = (v) => (v === undefined || v === null ? '–' : `${(100 * v).toFixed(1)}%`);
/** An escape rate from a capture rate (undefined stays undefined). */
const escape = (capture) => (capture === undefined || capture === null ? capture : 1 - capture);
/**
 * Shows a population's rate in `el` and its fittest one's in `fittestEl`: "40.0% (fittest 55.0%)". The fittest is
 * the one with the best fitness, on its own starts: its rate can be below the population's (the glossary's
 * "fittest", linked from the status line, says why).
 */
function rates(el, fittestEl, rate, best) {
  setText(el, pct(rate));
  setText(fittestEl, rate === undefined ? '–' : pct(best));
}

/** Wires the status line to `store`; returns `{ tick(now), refresh(), summary(), pct }`. */
export function createStatus(store, { announce, workElsewhere = () => 0, schedule = () => null }) {
  let last = 0;
  /** The latest `Run.status()`, read once per refresh. */
  let status = store.state.run.status();
  /**
   * Generations per second at the paced speeds, counted over windows of at least a second (`rate` is undefined until
   * the first). At full speed the run takes in the workers' trials in jumps: the speed is then the work done.
   */
  let rateWindow = { start: performance.now(), generations: 0, rate: undefined };
  /** Milliseconds this run has been running or stepping on this page, and when that last began. */
  let elapsed = 0;
  let since = 0;
  /** The pace of the work while running, for the time left and the speed at full speed. */
  const pace = createPace();
  /** The cores the workers share (the time left plays the trials out over them). */
  const cores = Math.max(1, Math.floor(Number(globalThis.navigator?.hardwareConcurrency)) || 1);
  const busy = () => store.state.running || store.state.stepsPending > 0;
  const elapsedNow = () => elapsed + (since ? performance.now() - since : 0);

  /**
   * The work done (episodes): the run's, and that of the trials workers have evolved ahead of it (www/trial-pool.js),
   * so the bar and the time left move with every worker's work as it is done.
   */
  const workDone = (st) => (st.done || st.loaded ? st.work_done : Math.min(st.work_total, st.work_done + workElsewhere()));

  /**
   * The time left, in words, from the recent pace of work ('' until there is one): at full speed over the trials left
   * and the workers (time-left.js), else as one trial's worth on one core.
   */
  function timeLeft(st, done, plan) {
    if (!busy()) { pace.reset(); return ''; }
    const ms = pace.sample(performance.now(), done, plan ?? { running: [st.work_total - done], queued: [], workers: 1 }, plan ? cores : 1);
    return ms === undefined ? '' : ` · about ${duration(ms)} left`;
  }

  /** The whole experiment: how much is done (fixed evaluations included) and how long the rest should take. */
  function showProgress(st, plan) {
    const done = workDone(st);
    const share = st.work_total > 0 ? done / st.work_total : 1;
    if (els.progress.value !== share) els.progress.value = share;
    const pctText = `${Math.floor(100 * share)}% of the experiment`;
    let tail = '';
    if (st.loaded) tail = ' (opened from a file)';
    else if (st.done) tail = elapsed > 0 ? ` · finished after ${duration(elapsedNow())} of running` : ' · finished';
    else tail = `${timeLeft(st, done, plan)}${elapsed > 0 || since ? ` · ${duration(elapsedNow())} so far` : ''}`;
    // The time left first: on a phone the end of the line is cut.
    setText(els.progressText, `${pctText}${tail} · ${st.trials} × ${st.generations + 1} generations`);
    els.progress.setAttribute('aria-valuetext', `${pctText}${tail}`);
  }

  /** A sentence about where the run is, for the announcer. */
  function summary(st = status) {
    const g = st.latest_generation;
    if (g === undefined) return 'Nothing has been evaluated yet.';
    const where = `Trial ${st.latest_trial + 1} of ${st.trials}, generation ${g} of ${st.generations}`;
    if (st.mode === MODE.prey) {
      return `${where}: the prey's best fitness ${fmt(st.best, 0)}, mean ${fmt(st.mean, 0)}, escape rate ${pct(escape(st.capture_rate))}.`;
    }
    if (st.mode === MODE.coevolve) {
      const prey = st.prey_best === undefined ? 'the prey not yet evaluated'
        : `the prey's best fitness ${fmt(st.prey_best, 0)}, escape rate ${pct(escape(st.prey_capture_rate))} (their champion's ${pct(escape(st.prey_best_capture_rate))})`;
      return `${where}: the predators' best fitness ${fmt(st.best, 0)}, capture rate ${pct(st.capture_rate)} (their champion's ${pct(st.best_capture_rate)}); ${prey}.`;
    }
    return `${where}: best fitness ${fmt(st.best, 0)}, mean ${fmt(st.mean, 0)}, capture rate ${pct(st.capture_rate)}.`;
  }

  /**
   * What is being evaluated now ('' when nothing is). A generation is recorded (and counted as the latest) once
   * its own starts are done; on every fixed_interval-th generation the whole population then also runs from the
   * fixed start positions, which is the larger part of the work. The word "evaluating" is what the end-to-end
   * tests wait on.
   */
  function working(st) {
    const { running, stepsPending } = store.state;
    if (!(running || stepsPending > 0) || !(st.progress > 0 && st.progress < 1)) return '';
    if (st.current_generation === st.latest_generation) {
      // The own-start part is done: the rest of the generation is the fixed-position evaluation.
      const own = st.starts_per_generation + st.fixed_positions > 0 ? st.starts_per_generation / (st.starts_per_generation + st.fixed_positions) : 0;
      const share = own < 1 ? Math.max(0, (st.progress - own) / (1 - own)) : st.progress;
      return `evaluating on the ${st.fixed_positions} fixed starts: ${Math.floor(share * 100)}%`;
    }
    return `evaluating generation ${st.current_generation}: ${Math.floor(st.progress * 100)}%`;
  }

  /**
   * Generations a second (undefined until measured): at full speed the work done over the last seconds in generations'
   * worth of it, as the run takes the workers' trials in all at once; else the generations taken in.
   */
  function speed(st, plan) {
    if (!plan) return rateWindow.rate;
    const perMs = pace.perMs();
    const perGeneration = st.work_total / Math.max(1, st.trials * (st.generations + 1));
    return perMs === undefined ? undefined : (1000 * perMs) / perGeneration;
  }

  /** Redraws the status line from a fresh `Run.status()`. */
  function refresh() {
    last = performance.now();
    status = store.state.run.status();
    const st = status;
    const { running, stepsPending } = store.state;
    const queued = stepsPending > 1 ? ` (${stepsPending - 1} more queued)` : '';
    let state = running ? 'Running' : stepsPending > 0 ? `Stepping${queued}` : 'Paused';
    if (st.loaded) state = 'Opened from a file';
    else if (st.done) state = 'Finished';
    setText(els.state, state);
    const g = st.latest_generation;
    setText(els.trial, `Trial ${g === undefined ? st.trial_number : st.latest_trial + 1} of ${st.trials}`);
    setText(els.generation, g === undefined ? `Generation 0 of ${st.generations} not yet evaluated` : `Generation ${g} of ${st.generations}`);
    setText(els.work, working(st));
    setText(els.best, fmt(st.best));
    setText(els.mean, fmt(st.mean));
    // A prey population's rate is its escape rate; a co-evolution shows the prey's beside the predators'.
    const prey = st.mode === MODE.prey;
    const co = st.mode === MODE.coevolve;
    setText(els.rateName, prey ? 'escape rate' : 'capture rate');
    if (prey) rates(els.capture, els.captureFittest, escape(st.capture_rate), escape(st.best_capture_rate));
    else rates(els.capture, els.captureFittest, st.capture_rate, st.best_capture_rate);
    els.side.hidden = !(prey || co);
    setText(els.side, prey ? 'prey:' : 'predators:');
    els.prey.hidden = !co;
    if (co) {
      setText(els.preyBest, fmt(st.prey_best));
      setText(els.preyMean, fmt(st.prey_mean));
      rates(els.preyEscape, els.preyEscapeFittest, escape(st.prey_capture_rate), escape(st.prey_best_capture_rate));
    }
    const plan = schedule(st);
    showProgress(st, plan);
    setText(els.speed, !running ? '0' : speed(st, plan)?.toFixed(1) ?? '–');
    setText(els.fingerprint, st.fingerprint);
  }

  store.on('generations', ({ n, stepEnded }) => {
    rateWindow.generations += n;
    if (stepEnded) announce(summary(store.state.run.status()));
  });
  let wasRunning = false;
  store.on('running', ({ changed }) => {
    if (changed) rateWindow = { start: performance.now(), generations: 0, rate: undefined };
    if (busy() && !since) since = performance.now();
    else if (!busy() && since) { elapsed += performance.now() - since; since = 0; }
    refresh();
    const { running } = store.state;
    if (running !== wasRunning) announce(running ? 'Evolution running.' : `Paused. ${summary()}`);
    wasRunning = running;
  });
  store.on('run', () => { elapsed = 0; since = 0; pace.reset(); refresh(); });
  store.on('finished', () => announce(`The run is finished. ${summary(store.state.run.status())}`));

  return {
    /** Every frame: the generation rate, and the status line when due. */
    tick(now) {
      const elapsed = now - rateWindow.start;
      if (elapsed >= 1000) rateWindow = { start: now, generations: 0, rate: (1000 * rateWindow.generations) / elapsed };
      if (now - last >= STATUS_MS) refresh();
    },
    refresh,
    /** The latest status object. */
    current: () => status,
    /** Milliseconds this run has been running or stepping on this page. */
    elapsed: elapsedNow,
    summary: () => summary(store.state.run.status()),
    pct,
  };
}
