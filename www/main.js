// main.js: start-up: load the wasm module, create the store, wire the panels to it, then open a link or offer to
// resume a saved run.
import init, * as wasm from '../pkg/predator_cga.js';
import { createCiao } from './ciao.js';
import { createCompare } from './compare.js';
import { createControls } from './controls.js';
import { createEmbed, wantsEmbed } from './embed.js';
import { createEvolver } from './evolver.js';
import { createExplain } from './explain.js';
import { createFrameBudget } from './frame-budget.js';
import { createGallery } from './gallery-panel.js';
import { createGlossary } from './glossary.js';
import { createLesson } from './lesson.js';
import { splitLessonLink } from './lesson-link.js';
import { startLoop } from './loop.js';
import { createMode } from './mode.js';
import { createPlot } from './plot.js';
import { createPresentView } from './present-view.js';
import { createPolicyTable } from './policy.js';
import { createPrintCaption } from './print.js';
import { createReplay } from './replay.js';
import { createSavedRun } from './saved-run.js';
import { createSharing } from './share.js';
import { createStatus } from './status.js';
import { createStore } from './state.js';
import { createSummary } from './summary-card.js';
import { createUndo } from './undo.js';

const $ = (id) => document.getElementById(id);
const els = {
  loading: $('loading'), notice: $('notice'), noticeText: $('notice-text'), noticeClose: $('notice-close'),
  announcer: $('announcer'), policyTable: $('policy-table'), evaluate: $('policy-evaluate'), score: $('policy-score'),
};

/** Spoken summaries while running come this rarely (ms); the replay lists catch up this often. */
const ANNOUNCE_MS = 15000;
const LISTS_MS = 1000;

const wasmExports = await init();

const store = createStore(wasm);
const { actions } = store;
const { situations, predator_actions: predatorActions, prey_actions: preyActions } = wasm.constants();
const names = { situations, predatorActions, preyActions };

/** Shows a message that stays until dismissed (errors from links, files, storage). */
function notify(text) {
  els.noticeText.textContent = text;
  els.notice.hidden = false;
}
els.noticeClose.addEventListener('click', () => { els.notice.hidden = true; });

/** Says something to screen readers (politely). */
function announce(text) {
  els.announcer.textContent = text;
}

/** What each frame has spent: Figure 5, the next followed episode and the lists wait for a frame with room. */
const budget = createFrameBudget();
const ui = { notify, announce, names, budget };
const plot = createPlot(wasm, store, ui);
// The progress bar counts the trials the workers evolve ahead of the run too (the evolver exists further down).
let evolverReady = false;
const status = createStatus(store, {
  ...ui,
  workElsewhere: () => (evolverReady ? evolver.workElsewhere() : 0),
  schedule: (st) => (evolverReady ? evolver.schedule(st) : null),
});
ui.policyTable = createPolicyTable(els.policyTable, names.situations, names.predatorActions, (state, step, code) => {
  try {
    actions.edit(state, step, code);
  } catch (e) {
    notify(e.message ?? String(e));
    return;
  }
  announce(`State ${state} now does ${names.predatorActions[store.state.shown.policy.action(state)]}.`);
});
// What evolves (www/mode.js) and the evolved prey's table; its discard question and messages come from the controls
// and the sharing below, which exist by the time a person can choose.
ui.preyTable = createMode(wasm, store, {
  ...ui, mayDiscard: (why) => controls.mayDiscard(why), say: (text) => sharing.say(text), clear: () => saved.clear(),
});
const replay = createReplay(wasm, store, ui);
// `setWorkers`, `forgetSaved` and `mayDiscard` are called only once the page runs, after the modules below exist.
const mayDiscard = (why) => controls.mayDiscard(why);
// `&embed`: the view for a frame (www/embed.js); the page's links then keep it.
const embedded = wantsEmbed(location.hash);
const sharing = createSharing(wasm, store, {
  ...ui, embedded, replay, plot, mayDiscard, forgetSaved: () => saved.clear(), setWorkers: (n) => evolver.setWorkers(n),
});
const saved = createSavedRun(wasm, store, { ...ui, say: sharing.say, mayDiscard });
const controls = createControls(wasm, store, { ...ui, sharing, saved });
createSummary(store, { ...ui, status, sharing, replay, plot });
const gallery = createGallery(wasm, store, { ...ui, replay });
const compare = createCompare(wasm, store, { ...ui, replay, sharing, gallery });
createUndo(store, ui);
createExplain(store, ui);
const ciao = createCiao(wasm, store, { ...ui, replay });
createPresentView(store);
createGlossary();
const lesson = createLesson(wasm, store, { ...ui, replay, saved, gallery });

/** The length of the current animation frame (ms), which turns the speed into generations per frame. */
let frameMs = 1000 / 60;

/**
 * What the evolver reads and calls (its interface predates the store): the run, the running and step state and the
 * speed, all read from the store, and the store's actions for what it reports. The evolver paces generations per
 * frame; the store's speed is per second, so each frame asks for speed × its length: 1, 2 and 5 a second are then
 * as different as they read, while the page's thread could never do 2 or 5 generations a frame at the paper's
 * settings (one takes ~10 ms).
 */
const evolverHost = {
  get run() { return store.state.run; },
  get runId() { return store.state.runId; },
  get running() { return store.state.running; },
  get stepsPending() { return store.state.stepsPending; },
  get speed() { const { speed } = store.state; return speed === Infinity ? Infinity : (speed * frameMs) / 1000; },
  get plotCostMs() { return plot.costMs(); },
  plotDue: (now) => plot.due(now),
  onGenerations: (n) => actions.generationsDone(n),
  setRunning: (on) => actions.setRunning(on),
  notify,
};
const evolver = createEvolver(evolverHost);
evolverReady = true;

// Pausing drops the batch being evaluated (a paused run stays exactly where it was) and saves; a new run drops it too.
store.on('running', ({ changed }) => {
  if (changed && !store.state.running) evolver.cancel();
});
store.on('run', () => { evolver.cancel(); els.score.textContent = ''; });
// An evaluation's result belongs to the predator it was made for.
store.on('shown', ({ following }) => { if (!following) els.score.textContent = ''; });

els.evaluate.addEventListener('click', () => {
  const { shown } = store.state;
  if (!shown.policy) { notify('There is no predator to evaluate yet.'); return; }
  try {
    // Against the evolved prey shown beside it, if any (docs/model.md section 10), else the rule prey.
    const s = replay.world().evaluate(shown.policy, shown.prey?.text());
    const steps = s.mean_steps_to_capture;
    els.score.textContent = `On the ${s.episodes} fixed start positions of trial ${shown.trial + 1}: fitness ${s.fitness.toFixed(1)}, `
      + `captured ${shown.prey ? 'the evolved prey' : 'the prey'} in ${s.captures} of ${s.episodes} episodes (${status.pct(s.capture_rate)})`
      + `${steps === undefined ? '' : `, after ${steps.toFixed(1)} steps on average`}.`;
  } catch (e) {
    els.score.textContent = e.message ?? String(e);
  }
});

let lastAnnounce = 0;
let lastLists = 0;
/** Called every frame: the evolver paces the run, the arena plays, then the status, plot and lists refresh. */
const app = {
  frame(now, dt) {
    budget.begin();
    frameMs = Math.max(1, Math.min(dt, 100));
    actions.checkFinished();
    evolver.frame(now);
  },
  tick(dt, now) {
    replay.tick(dt, now);
    compare.tick(dt, now);
    actions.checkFinished();
    status.tick(now);
    plot.tick(now);
    ciao.tick(now);
    if (now - lastLists >= LISTS_MS && budget.mayRun('lists')) { lastLists = now; replay.refreshLists(); }
    if (store.state.running && now - lastAnnounce >= ANNOUNCE_MS) { lastAnnounce = now; announce(status.summary()); }
  },
  fail(e) {
    actions.setRunning(false);
    notify(`The evolution stopped: ${e.message ?? e}`);
  },
};

controls.fillParams();
actions.newRun();

window.addEventListener('pagehide', () => saved.save());
document.addEventListener('visibilitychange', () => { if (document.hidden) saved.save(); });

// The tour's step (`&lesson=N`, www/lesson-link.js) opens once the link's predator or run is set up.
const lessonLink = splitLessonLink(location.hash);
sharing.openLink(location.hash);
saved.offerResume();
createPrintCaption(() => sharing.predatorUrl());
createEmbed(store, sharing, embedded);
if (lessonLink.error) notify(lessonLink.error);
if (lessonLink.step) lesson.then((l) => l.open(lessonLink.step));
els.loading.hidden = true;
controls.ready();
startLoop(app);

// For the end-to-end tests and curious students: the store and a few handles in the console.
window.predatorApp = {
  store,
  evolver,
  replay,
  status,
  plot,
  ciao,
  get run() { return store.state.run; },
  get running() { return store.state.running; },
  setRunning: (on) => actions.setRunning(on),
  /** The bytes of the page's wasm memory (the workers' are in `evolver.stats().workerMemory`). */
  wasmMemory: () => wasmExports.memory.buffer.byteLength,
};
