// main.js: start-up: load the wasm module, hold the app state, wire the panels, then open a link or offer to resume a saved run.
import init, * as wasm from '../pkg/predator_cga.js';
import { createControls } from './controls.js';
import { createEvolver } from './evolver.js';
import { startLoop } from './loop.js';
import { createPolicyTable } from './policy.js';
import { createReplay } from './replay.js';
import { createSharing } from './share.js';

const $ = (id) => document.getElementById(id);
const els = {
  loading: $('loading'), notice: $('notice'), noticeText: $('notice-text'), noticeClose: $('notice-close'),
  state: $('status-state'), trial: $('status-trial'), generation: $('status-generation'), best: $('status-best'),
  mean: $('status-mean'), capture: $('status-capture'), speed: $('status-speed'), fingerprint: $('fingerprint'),
  announcer: $('announcer'), plot: $('plot'), policyTable: $('policy-table'), evaluate: $('policy-evaluate'),
  score: $('policy-score'),
};

/** Status refreshes at most this often (ms); the plot and the replay lists less often; spoken summaries rarely. */
const STATUS_MS = 100;
const PLOT_MS = 300;
const LISTS_MS = 1000;
const ANNOUNCE_MS = 15000;
/** Presses of Step queue at most this many generations. */
const MAX_QUEUED_STEPS = 10;

await init();

const app = {
  wasm,
  names: {
    situations: wasm.situation_names(),
    predatorActions: wasm.predator_action_names(),
    preyActions: wasm.prey_action_names(),
  },
  params: new wasm.Params(),
  run: null,
  runId: 0,
  running: false,
  /** Generations still to complete for presses of Step (each press while one is pending queues one more). */
  stepsPending: 0,
  speed: 1,
  storageWarned: false,
};
app.run = new wasm.Run(app.params);

let dirtyPlot = true;
let lastStatus = 0;
let lastPlot = 0;
let lastLists = 0;
let lastAnnounce = 0;
/** Generations per second, measured over windows of at least a second (`rate` is undefined until the first). */
let rateWindow = { start: performance.now(), generations: 0, rate: undefined };
/** The shape of a run's generations, for the status line: [starts per generation, fixed positions]. */
const shapeOf = (params) => [Number(params.get('starts_per_generation')), Number(params.get('fixed_positions'))];
let runShape = shapeOf(app.params);

/** Shows a message that stays until dismissed (errors from links, files, storage). */
app.notify = (text) => {
  els.noticeText.textContent = text;
  els.notice.hidden = false;
};
els.noticeClose.addEventListener('click', () => { els.notice.hidden = true; });

/** Says something to screen readers (politely). */
app.announce = (text) => {
  els.announcer.textContent = text;
};

/** Starts or pauses the evolution. */
app.setRunning = (on) => {
  const next = Boolean(on) && !app.run.is_done();
  if (next === app.running) { app.controls.update(); return; }
  app.running = next;
  if (next) app.stepsPending = 0;
  // The batch being evaluated is dropped: a paused run stays exactly where it was.
  else app.evolver.cancel();
  rateWindow = { start: performance.now(), generations: 0, rate: undefined };
  app.controls.update();
  updateStatus(true);
  app.announce(next ? 'Evolution running.' : `Paused. ${summary()}`);
  if (!next) app.sharing.save();
};

/** The latest recorded generation, as "trial/generation". */
const latestKey = () => `${app.run.latest_trial()}/${app.run.latest_generation()}`;
/** The latest recorded generation when the Step under way began: it ends with a newer one. */
let stepFrom = '';

/**
 * Evaluates one more generation to its end (paced over frames), pausing a running evolution first, so
 * the status shows one generation more; a generation under way is finished on the way. A press while a
 * step is still pending queues one more, unless `repeat` (a held key keeps stepping without piling up
 * steps).
 */
app.requestStep = (repeat = false) => {
  if (app.run.is_done()) return;
  if (app.running) app.setRunning(false);
  if (repeat && app.stepsPending > 0) return;
  if (app.stepsPending === 0) stepFrom = latestKey();
  app.stepsPending = Math.min(app.stepsPending + 1, MAX_QUEUED_STEPS);
  updateStatus(true);
};

/** Resolves true when nothing would be lost or the person agrees to discard the run. */
app.mayDiscard = async (why) => {
  if (!app.run.has_progress() || app.run.is_loaded()) return true;
  const wasRunning = app.running;
  app.setRunning(false);
  const yes = await app.controls.confirmDiscard(`${why} The run in progress (trial ${app.run.trial_number()}, generation ${app.run.latest_generation() ?? 0}) will be lost; export it first if you want to keep it.`);
  if (!yes && wasRunning) app.setRunning(true);
  return yes;
};

/** Starts a new run from the parameters form (asking before discarding one in progress). */
app.requestReset = async () => {
  if (!(await app.mayDiscard('Reset starts a new run with the parameters below.'))) return;
  app.setRunning(false);
  app.newRun('A new run is ready: press Start.');
  app.sharing.clear();
};

/** Replaces the run with a new one of `app.params`. */
app.newRun = (message) => {
  let run;
  try {
    run = new wasm.Run(app.params);
  } catch (e) {
    app.notify(e.message ?? String(e));
    return;
  }
  app.setRun(run, message);
};

/** Replaces the run (new, resumed or opened) and refreshes everything that shows it. */
app.setRun = (run, message) => {
  app.running = false;
  app.stepsPending = 0;
  app.evolver.cancel();
  app.run?.free();
  app.run = run;
  app.runId += 1;
  const params = run.params();
  runShape = shapeOf(params);
  if (!params.equals(app.params)) {
    app.params.free();
    app.params = params;
    app.controls.fillParams();
  } else {
    params.free();
  }
  app.controls.note('');
  app.replay.onRunChanged();
  dirtyPlot = true;
  els.score.textContent = '';
  app.controls.update();
  updateStatus(true);
  if (message) app.sharing.say(message);
};

/** After a valid parameter change: apply at once if nothing has been evaluated, else wait for Reset. */
app.paramsChanged = () => {
  const current = app.run.params();
  const same = current.equals(app.params);
  current.free();
  if (same) { app.controls.note(''); return; }
  if (!app.run.has_progress() && !app.run.is_loaded() && !app.running) {
    app.newRun('');
    app.controls.note('Applied: nothing had been evaluated yet, so the run now uses these settings.');
  } else {
    app.controls.note('Changed: press Reset to start a new run with these settings (the run in progress keeps its own).');
  }
};

/** What drawing the plot costs (ms, a running average), so the loop can leave room for it in a frame. */
app.plotCostMs = 8;

/** Draws Figure 5 now. */
app.drawPlot = () => {
  const width = els.plot.clientWidth || 600;
  const height = els.plot.clientHeight || 360;
  const t0 = performance.now();
  try {
    wasm.draw_figure5(els.plot, app.run, width, height, window.devicePixelRatio || 1);
  } catch (e) {
    app.notify(e.message ?? String(e));
  }
  dirtyPlot = false;
  lastPlot = performance.now();
  app.plotCostMs = Math.min(25, 0.7 * app.plotCostMs + 0.3 * (lastPlot - t0));
};

/** Whether this frame (at `now`) will probably redraw the plot: it is due and the run is moving or it changed. */
app.plotDue = (now) => (dirtyPlot || app.running || app.stepsPending > 0) && now - lastPlot >= PLOT_MS;
new ResizeObserver(() => { dirtyPlot = true; }).observe(els.plot);

/** Number formatting for the status line. */
const fmt = (v, digits = 1) => (v === undefined || v === null ? '–' : v.toFixed(digits));
const pct = (v) => (v === undefined || v === null ? '–' : `${(100 * v).toFixed(1)}%`);

/** A sentence about where the run is, for the announcer. */
function summary() {
  const r = app.run;
  const g = r.latest_generation();
  if (g === undefined) return 'Nothing has been evaluated yet.';
  return `Trial ${r.latest_trial() + 1} of ${r.trials()}, generation ${g} of ${r.generations()}: best fitness ${fmt(r.latest_best(), 0)}, mean ${fmt(r.latest_mean(), 0)}, capture rate ${pct(r.latest_capture_rate())}.`;
}

/**
 * What is being evaluated now, for the status line ('' when nothing is). A generation is recorded
 * (and counted as the latest) once its own starts are done; on every fixed_interval-th generation the
 * whole population then also runs from the fixed start positions, which is the larger part of the work.
 * The word "evaluating" is what the end-to-end tests wait on.
 */
function working(latest) {
  const r = app.run;
  const progress = r.progress();
  if (!(app.running || app.stepsPending > 0) || !(progress > 0 && progress < 1)) return '';
  const current = r.current_generation();
  if (current === latest) {
    // The own-start part is done: the rest of the generation is the fixed-position evaluation.
    const [starts, fixed] = runShape;
    const own = starts + fixed > 0 ? starts / (starts + fixed) : 0;
    const share = own < 1 ? Math.max(0, (progress - own) / (1 - own)) : progress;
    return ` (evaluating it on the ${fixed} fixed start positions: ${Math.floor(share * 100)}%)`;
  }
  return ` (evaluating generation ${current}: ${Math.floor(progress * 100)}%)`;
}

/** Refreshes the status line (throttled unless `force`). */
function updateStatus(force = false) {
  const now = performance.now();
  if (!force && now - lastStatus < STATUS_MS) return;
  lastStatus = now;
  const r = app.run;
  const queued = app.stepsPending > 1 ? ` (${app.stepsPending - 1} more queued)` : '';
  let state = app.running ? 'Running' : app.stepsPending > 0 ? `Stepping${queued}` : 'Paused';
  if (r.is_loaded()) state = 'Opened from a file';
  else if (r.is_done()) state = 'Finished';
  els.state.textContent = state;
  const g = r.latest_generation();
  els.trial.textContent = `Trial ${g === undefined ? r.trial_number() : r.latest_trial() + 1} of ${r.trials()}`;
  els.generation.textContent = `${g === undefined ? `Generation 0 of ${r.generations()} not yet evaluated` : `Generation ${g} of ${r.generations()}`}${working(g)}`;
  els.best.textContent = fmt(r.latest_best());
  els.mean.textContent = fmt(r.latest_mean());
  const rate = r.latest_capture_rate();
  els.capture.textContent = rate === undefined ? '–' : `${pct(rate)} (best ${pct(r.latest_best_capture_rate())})`;
  els.speed.textContent = !app.running ? '0' : rateWindow.rate === undefined ? '–' : rateWindow.rate.toFixed(1);
  els.fingerprint.textContent = r.fingerprint();
}

/** Called by the evolver with the generations just completed. */
app.onGenerations = (n) => {
  if (n <= 0) return;
  dirtyPlot = true;
  rateWindow.generations += n;
  // A Step ends with a generation that was not yet shown when it began. One pressed while the shown
  // generation was still on its fixed evaluation finishes that first, then evaluates the next, so
  // every Step shows one generation more.
  if (app.stepsPending > 0 && latestKey() !== stepFrom) {
    app.stepsPending -= 1;
    stepFrom = latestKey();
    if (app.stepsPending === 0) app.announce(summary());
  }
  app.sharing.generationsDone(n);
};

/** Called every frame: the generation rate, and the end of the run. */
function tickRun(now) {
  const elapsed = now - rateWindow.start;
  if (elapsed >= 1000) {
    rateWindow = { start: now, generations: 0, rate: (1000 * rateWindow.generations) / elapsed };
  }
  if ((app.running || app.stepsPending > 0) && app.run.is_done()) {
    app.running = false;
    app.stepsPending = 0;
    app.controls.update();
    app.sharing.save();
    app.announce(`The run is finished. ${summary()}`);
    updateStatus(true);
  }
}

/** Called every frame after the arena: throttled status, plot, replay lists and spoken summaries. */
app.tickUi = (now) => {
  tickRun(now);
  updateStatus();
  if (dirtyPlot && now - lastPlot >= PLOT_MS) app.drawPlot();
  if (now - lastLists >= LISTS_MS) { lastLists = now; app.replay.refreshLists(); }
  if (app.running && now - lastAnnounce >= ANNOUNCE_MS) { lastAnnounce = now; app.announce(summary()); }
};

els.evaluate.addEventListener('click', () => {
  const shown = app.replay.current();
  if (!shown) { app.notify('There is no predator to evaluate yet.'); return; }
  try {
    const world = app.replay.world();
    const s = world.evaluate(shown.policy);
    const steps = s.mean_steps_to_capture();
    els.score.textContent = `On the ${s.episodes()} fixed start positions of trial ${shown.trial + 1}: fitness ${s.fitness().toFixed(1)}, `
      + `captured the prey in ${s.captures()} of ${s.episodes()} episodes (${pct(s.capture_rate())})`
      + `${steps === undefined ? '' : `, after ${steps.toFixed(1)} steps on average`}.`;
    s.free();
  } catch (e) {
    els.score.textContent = e.message ?? String(e);
  }
});

app.policyTable = createPolicyTable(els.policyTable, app.names.situations, app.names.predatorActions,
  (state, step, code) => app.replay.edit(state, step, code));
app.evolver = createEvolver(app);
app.controls = createControls(app);
app.sharing = createSharing(app);
app.replay = createReplay(app);
app.controls.fillParams();
app.replay.onRunChanged();
app.controls.update();
updateStatus(true);

window.addEventListener('pagehide', () => app.sharing.save());
document.addEventListener('visibilitychange', () => { if (document.hidden) app.sharing.save(); });

app.sharing.openLink(location.hash);
app.sharing.offerResume();
els.loading.hidden = true;
for (const id of ['start', 'step', 'reset']) $(id).disabled = false;
app.controls.update();
startLoop(app);
// For the end-to-end tests and curious students: the app object in the console.
window.predatorApp = app;
