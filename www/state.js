// state.js: the page's one store: the parameters, the run, the running and step state, the speed, the predator the
// arena shows and the view mode. Only the actions here change them; the panels call the actions and redraw from the
// state when the store says what changed (STYLE point 14: no module assigns another's fields).

import { MODE } from './modes.js';

/** Presses of Step queue at most this many generations. */
const MAX_QUEUED_STEPS = 10;

/**
 * What the arena shows, by kind:
 * - `none`: nothing has been evaluated yet (the robots stand at fixed start 1);
 * - `follow`: the latest generation's best, changing as the evolution goes on;
 * - `best`: a generation's best chosen in the replay lists;
 * - `link`: a predator opened from a `#c=` link; `pasted`: one pasted as a chromosome; `gallery`: one of the
 *   paper's predators (www/gallery.json);
 * - `pair`: a predator and a prey of a run chosen together (a cell of the CIAO matrix, www/ciao.js);
 * - `edited`: any of those changed by hand in the policy table (`from` says which).
 * Beside its predator (`policy`) the shown pair has its prey (`prey`): null for the paper's rule prey, or an evolved
 * prey's policy (a prey run's or a co-evolution's champion, a `&prey=` link's; docs/model.md section 10).
 */
export const KINDS = ['none', 'follow', 'best', 'link', 'pasted', 'gallery', 'pair', 'edited'];

/**
 * Creates the store for the wasm module `wasm`. `state` is read-only for everyone else; `on(topic, fn)`
 * subscribes to a change ('run', 'params', 'running', 'generations', 'shown', 'speed', 'present', 'finished',
 * 'compare', 'mode', 'lesson'),
 * and the actions are the only way to change anything.
 */
export function createStore(wasm) {
  const params = new wasm.Params();
  const s = {
    params,
    run: new wasm.Run(params),
    /** Counts the runs this page has had (a cache keyed by it is stale once it moves). */
    runId: 0,
    running: false,
    /** Generations still to complete for presses of Step (each press while one is pending queues one more). */
    stepsPending: 0,
    /** Generations per second (Infinity: as fast as possible). */
    speed: 60,
    /** The predator the arena shows: { kind, trial, generation, start, policy, base?, from? } (see KINDS). */
    shown: { kind: 'none', trial: 0, generation: -1, start: { fixed: 1 }, policy: null },
    /** Whether the arena follows the evolution (the latest generation's best) or shows a chosen predator. */
    following: true,
    /** Presentation mode: the arena large, the rest of the page out of the way. */
    present: false,
    /** The step of the guided tour shown (www/lesson.js), 1-based; 0 when the tour is closed. */
    lesson: 0,
    /**
     * The predator the shown one is compared with, side by side from the same start: { policy (owned), label,
     * role } (role 'original': an unedited copy of the shown one, which is then edited), or null.
     */
    compare: null,
    /**
     * What a new run evolves (www/mode.js): { kind: 'predator' (the paper's), 'prey' (against the fixed predator
     * `against`, 64 digits) or 'coevolve', against, from (words for where `against` came from) }.
     */
    mode: Object.freeze({ kind: MODE.predator, against: null, from: '' }),
  };
  /** The latest recorded generation when the Step under way began ("trial/generation"): it ends with a newer one. */
  let stepFrom = '';
  const listeners = new Map();

  /** Tells the subscribers of `topic`. */
  function emit(topic, detail) {
    for (const fn of listeners.get(topic) ?? []) fn(detail);
  }

  const latestKey = () => {
    const st = s.run.status();
    return `${st.latest_trial}/${st.latest_generation}`;
  };
  const isDone = () => s.run.status().done;

  /** Replaces the shown predator (the store owns its policy and frees the one it replaces). */
  function setShown(next, detail = {}) {
    if (s.shown.policy && s.shown.policy !== next.policy) s.shown.policy.free();
    if (s.shown.prey && s.shown.prey !== next.prey) s.shown.prey.free();
    s.shown = Object.freeze({ prey: null, ...next });
    emit('shown', detail);
  }

  const actions = {
    /** Starts or pauses the evolution (a finished run does not start). */
    setRunning(on) {
      const next = Boolean(on) && !isDone();
      if (next === s.running) { emit('running', { changed: false }); return; }
      s.running = next;
      if (next) s.stepsPending = 0;
      emit('running', { changed: true });
    },
    toggleRunning() { actions.setRunning(!s.running); },

    /**
     * Evaluates one more generation to its end (paced over frames), pausing a running evolution first, so the
     * status shows one generation more; a generation under way is finished on the way. A press while a step is
     * still pending queues one more, unless `repeat` (a held key keeps stepping without piling up steps).
     */
    requestStep(repeat = false) {
      if (isDone()) return;
      if (s.running) actions.setRunning(false);
      if (repeat && s.stepsPending > 0) return;
      if (s.stepsPending === 0) stepFrom = latestKey();
      s.stepsPending = Math.min(s.stepsPending + 1, MAX_QUEUED_STEPS);
      emit('running', { changed: true });
    },

    /**
     * `n` generations were completed. A Step ends with a generation that was not yet shown when it began: one
     * pressed while the shown generation was still on its fixed evaluation finishes that first, then evaluates
     * the next, so every Step shows one generation more.
     */
    generationsDone(n) {
      if (n <= 0) return;
      let stepEnded = false;
      if (s.stepsPending > 0 && latestKey() !== stepFrom) {
        s.stepsPending -= 1;
        stepFrom = latestKey();
        stepEnded = s.stepsPending === 0;
      }
      emit('generations', { n, stepEnded });
      if (stepEnded) emit('running', { changed: true });
    },

    /** Called every frame: a run that has just finished stops running. */
    checkFinished() {
      if ((s.running || s.stepsPending > 0) && isDone()) {
        s.running = false;
        s.stepsPending = 0;
        emit('running', { changed: true });
        emit('finished', {});
      }
    },

    /** Sets the speed: generations per second, or Infinity. */
    setSpeed(speed) {
      s.speed = speed;
      emit('speed', {});
    },

    /** Sets parameter `name` of the parameters form; throws the reason when the value is refused. */
    setParam(name, value) {
      s.params.set(name, value);
      emit('params', { from: 'form' });
    },
    /** Sets the movement tables from JSON; throws the reason when refused. */
    setMovementTables(json) {
      s.params.set_movement_tables(json);
      emit('params', { from: 'form' });
    },
    /** Sets the seed (decimal text), as the form shows it; throws the reason when refused. */
    setSeed(seed) {
      s.params.set('seed', seed);
      emit('params', { from: 'seed' });
    },
    /** The paper's settings, keeping the seed. */
    usePaperParams() {
      const seed = s.params.seed();
      replaceParams(new wasm.Params());
      s.params.set('seed', seed);
      emit('params', { from: 'paper' });
    },
    /** Takes `params` (owned), e.g. from a link. */
    useParams(params) {
      replaceParams(params);
      emit('params', { from: 'link' });
    },

    /** Replaces the run with a new one of the current parameters; returns false (with the reason thrown) if refused. */
    newRun() {
      const { kind, against } = s.mode;
      actions.setRun(new wasm.Run(s.params, kind, against ?? undefined));
    },

    /** Sets what a new run evolves (see `mode`); the run in progress keeps its own until `newRun`. */
    setMode({ kind, against = null, from = '' }) {
      s.mode = Object.freeze({ kind, against: kind === MODE.prey ? against : null, from: kind === MODE.prey ? from : '' });
      emit('mode', {});
    },

    /** Replaces the run (new, resumed or opened); the parameters become the run's. */
    setRun(run) {
      s.running = false;
      s.stepsPending = 0;
      s.run.free();
      s.run = run;
      s.runId += 1;
      const p = run.params();
      if (!p.equals(s.params)) { replaceParams(p); emit('params', { from: 'run' }); } else p.free();
      // A resumed or opened run says what it evolves.
      const kind = run.status().mode;
      const { against = null } = run.status();
      if (kind !== s.mode.kind || against !== s.mode.against) {
        s.mode = Object.freeze({ kind, against, from: against === s.mode.against ? s.mode.from : 'the run' });
        emit('mode', {});
      }
      if (s.following || s.shown.kind === 'none') {
        s.following = true;
        setShown({ kind: 'none', trial: run.status().trial_number - 1, generation: -1, start: { fixed: 1 }, policy: null });
      }
      emit('run', {});
      emit('running', { changed: true });
    },

    /** Follows the evolution again (true) or stops following it (false), keeping what is shown. */
    setFollowing(on) {
      if (s.following === Boolean(on)) return;
      if (on) actions.endCompare(); // a comparison is of two chosen predators
      s.following = Boolean(on);
      emit('shown', { following: true });
    },

    /** Shows the next episode of the evolution: the latest best (owned policy, and prey) from `start`, in follow mode. */
    followed({ trial, generation, start, policy, prey = null }) {
      setShown({ kind: 'follow', trial, generation, start, policy, prey });
    },
    /** Shows that nothing has been evaluated yet, at fixed start 1 of `trial`. */
    nothingYet(trial) {
      setShown({ kind: 'none', trial, generation: -1, start: { fixed: 1 }, policy: null });
    },

    /** Shows the best predator (owned policy) of `generation` in `trial` from `start`, leaving follow mode. */
    showBest({ trial, generation, start, policy, prey = null }) {
      s.following = false;
      setShown({ kind: 'best', trial, generation, start, policy, prey });
    },
    /**
     * Shows a predator of its own (owned policy) from a link, pasted in or from the gallery (`kind`), leaving follow
     * mode; `note` says where it comes from, if more than its kind does. Beside it `prey` (owned; null: the rule
     * prey), from `trial`'s world (the first one's unless a run's prey comes from another), `preyNote` saying which
     * prey it is when its kind does not.
     */
    showOwn(kind, policy, start, note = '', prey = null, trial = 0, preyNote = '') {
      s.following = false;
      setShown({ kind, trial, generation: -1, start, policy, note, prey, preyNote });
    },
    /** Shows a pair of `trial` (owned policies: the predator and the prey) from `start`, leaving follow mode; `note` says which. */
    showPair({ trial, generation, start, policy, prey, note }) {
      s.following = false;
      setShown({ kind: 'pair', trial, generation, start, policy, prey, note });
    },
    /** Replays the shown predator from another start. */
    setStart(start) {
      if (!s.shown.policy) return;
      s.following = false;
      setShown({ ...s.shown, kind: s.shown.kind === 'follow' ? 'best' : s.shown.kind, start, policy: s.shown.policy, prey: s.shown.prey });
    },

    /**
     * Changes cell `state` of the shown predator (`step` ±1, or `code` 0–7) and leaves follow mode; the cells
     * that differ from the predator before any edit are marked. Throws the reason when there is nothing to edit.
     */
    edit(state, step, code, side = 'predator') {
      const shown = s.shown;
      const ofPrey = side === 'prey';
      const target = ofPrey ? shown.prey : shown.policy;
      if (!target) throw new Error(`There is no ${ofPrey ? 'evolved prey' : 'predator'} to edit yet: press Step to evaluate generation 0, or load a chromosome.`);
      const before = target.text();
      let policy = shown.policy;
      let prey = shown.prey;
      const changed = target.clone();
      if (code !== null) changed.set_action(state, code); else changed.cycle(state, step);
      if (ofPrey) prey = changed; else policy = changed;
      const edited = shown.kind === 'edited';
      const base = edited ? shown.base : (ofPrey ? shown.policy.text() : before);
      const preyBase = edited ? shown.preyBase : (ofPrey ? before : shown.prey?.text() ?? null);
      const from = edited ? shown.from : {
        kind: shown.kind === 'follow' ? 'best' : shown.kind, trial: shown.trial, generation: shown.generation, note: shown.note, preyNote: shown.preyNote,
      };
      // What the predator (and the prey, in a pair) were before each edit, for Undo.
      const history = Object.freeze([...(edited ? shown.history : []),
        Object.freeze({ policy: shown.policy.text(), prey: shown.prey?.text() ?? null })]);
      s.following = false;
      setShown({ kind: 'edited', trial: shown.trial, generation: shown.generation, start: shown.start, policy, prey, base, preyBase, from, history }, { keepFrame: true });
    },
    /** Undoes the last edit of the shown predator (the first one gives back the predator as it was); false if none. */
    undoEdit() {
      const shown = s.shown;
      if (shown.kind !== 'edited' || !shown.history?.length) return false;
      const history = shown.history.slice(0, -1);
      const last = shown.history[shown.history.length - 1];
      const policy = wasm.Policy.parse(last.policy);
      const prey = last.prey === null ? null : wasm.Policy.parse(last.prey);
      setShown(history.length ? { ...shown, policy, prey, history: Object.freeze(history) } : unedited(shown, policy, prey), { keepFrame: true });
      return true;
    },
    /** Gives back the shown predator as it was before any edit; false if it was not edited. */
    revertEdit() {
      const shown = s.shown;
      if (shown.kind !== 'edited') return false;
      const prey = shown.preyBase == null ? null : wasm.Policy.parse(shown.preyBase);
      setShown(unedited(shown, wasm.Policy.parse(shown.base), prey), { keepFrame: true });
      return true;
    },

    /**
     * Compares the shown predator with `policy` (owned), side by side from the shown one's start; `label` names it
     * ('' to let the view name it), role 'original' marks an unedited copy of the shown one. Leaves follow mode.
     */
    compareWith(policy, label = '', role = '') {
      if (!s.shown.policy) { policy.free(); throw new Error('There is no predator to compare yet: choose one to replay first.'); }
      s.following = false;
      if (s.shown.kind === 'follow') setShown({ ...s.shown, kind: 'best' });
      s.compare?.policy.free();
      s.compare = Object.freeze({ policy, label, role });
      emit('compare', {});
    },
    /** Ends the comparison. */
    endCompare() {
      if (!s.compare) return;
      s.compare.policy.free();
      s.compare = null;
      emit('compare', {});
    },

    /** Opens the guided tour at step `n` (1-based), or closes it (0). */
    setLesson(n) {
      const next = Math.max(0, Math.floor(Number(n) || 0));
      if (next === s.lesson) return;
      s.lesson = next;
      emit('lesson', {});
    },

    /** Enters or leaves presentation mode. */
    setPresent(on) {
      if (s.present === Boolean(on)) return;
      s.present = Boolean(on);
      emit('present', {});
    },
  };

  /** The predator an edited one was made from, as it was shown before its first edit. */
  /** The predator shown as it was before any edit: `policy` (and the pair's `prey`, owned) with its own kind. */
  function unedited(shown, policy, prey = null) {
    const { kind, trial, generation, note, preyNote } = shown.from;
    return { kind, trial, generation, note, preyNote, start: shown.start, policy, prey };
  }

  function replaceParams(p) {
    if (p !== s.params) s.params.free();
    s.params = p;
  }

  return {
    /** The state, read-only (the fields are getters). */
    state: Object.freeze(Object.defineProperties({}, Object.fromEntries(
      Object.keys(s).map((k) => [k, { get: () => s[k], enumerable: true }]),
    ))),
    actions,
    /** Subscribes `fn(detail)` to `topic`; returns the unsubscribe function. */
    on(topic, fn) {
      if (!listeners.has(topic)) listeners.set(topic, new Set());
      listeners.get(topic).add(fn);
      return () => listeners.get(topic).delete(fn);
    },
    /** Which cells of the shown predator (or with `side` 'prey' its prey) differ from it before any edit (a Uint8Array of 64). */
    editedCells(side = 'predator') {
      const edited = new Uint8Array(64);
      const { kind } = s.shown;
      const [base, policy] = side === 'prey' ? [s.shown.preyBase, s.shown.prey] : [s.shown.base, s.shown.policy];
      if (kind !== 'edited' || !policy || !base) return edited;
      const blocks = policy.blocks();
      for (let i = 0; i < 64; i++) edited[i] = blocks[i] !== Number(base[i]) ? 1 : 0;
      return edited;
    },
  };
}
