// replay.js: what the arena shows: it follows the evolution (the latest best, from one fixed start after another) or
// replays the predator the store names, and says which in the caption, the policy table's heading and the table.
import { createLists } from './lists.js';
import { createPlayer } from './player.js';
import { MODE } from './modes.js';

const $ = (id) => document.getElementById(id);
const els = {
  caption: $('arena-caption'), follow: $('follow'), origin: $('policy-origin'), visitsSource: $('visits-source'),
};

/** How long a finished episode stays in view before the next one, when following the evolution or looping. */
const HOLD_MS = 900;

/** Sets up the arena view for `store`; `ui` holds names, the policy table, notify and announce. Returns its controller. */
export function createReplay(wasm, store, ui) {
  const { names, policyTable, notify } = ui;
  const { actions } = store;
  /** The world of one trial, cached by run and trial. */
  let world = null;
  let worldKey = '';
  /** Follow mode takes the fixed starts in turn. */
  let followStart = 0;
  let holdUntil = 0;
  /** Whether a chosen predator's replay starts again when it ends (presentation mode). */
  let loop = false;
  /** Whether the shown predator's table and lists are still to be brought up to date (see showShown). */
  let tablePending = false;

  const player = createPlayer(wasm, names, {
    onState: (state) => { policyTable.light(state); ui.preyTable?.light(player.preyState()); },
    onHandled: () => actions.setFollowing(false),
    notify,
  });

  /** The world (fixed starts) of `trial` in the current run, cached. */
  function worldFor(trial) {
    const key = `${store.state.runId}/${trial}`;
    if (worldKey !== key) {
      const w = store.state.run.world(trial);
      world?.free();
      world = w;
      worldKey = key;
    }
    return world;
  }

  const lists = createLists(wasm, store, {
    worldFor,
    choose: (trial, generation, start) => showBest(trial, generation, start),
    chooseStart: (chosen, start) => {
      const { shown } = store.state;
      if (shown.policy && shown.kind !== 'follow') actions.setStart(start);
      else if (chosen) showBest(chosen.trial, chosen.generation, start);
    },
  });

  /**
   * The pair the arena replays for `generation` of `trial`: the predator (a predator run's best, a prey run's fixed
   * predator, a co-evolution's champion) and the prey (null: the rule prey; else a prey run's best or a co-evolution's
   * champion). Throws when the generation has no record.
   */
  function pairOf(trial, generation) {
    const { run } = store.state;
    const policy = run.predator_of(trial, generation);
    let prey;
    try { prey = run.prey_of(trial, generation) ?? null; } catch (e) { policy.free(); throw e; }
    return { policy, prey };
  }

  /** Shows the best of `generation` in `trial` from `start`. */
  function showBest(trial, generation, start) {
    let pair;
    try {
      pair = pairOf(trial, generation);
    } catch (e) {
      notify(e.message ?? String(e));
      return;
    }
    actions.showBest({ trial, generation, start, ...pair });
  }

  /** Words for a start. */
  function describeStart(start, trial) {
    if (start.fixed) return `fixed start ${start.fixed} of ${worldFor(trial).fixed_count()}`;
    return `random start no. ${start.random}`;
  }

  /** A start that exists in `trial`'s world: a fixed one past the last, or any when there are none, becomes random. */
  function validStart(start, trial) {
    const n = worldFor(trial).fixed_count();
    if (start.fixed && (start.fixed > n || n === 0)) return { random: 1 };
    return start;
  }

  /**
   * What a generation's best is, for the captions: what evolves is what they name. A prey run's best prey faces its
   * fixed predator (docs/model.md section 10), the one the policy table then shows.
   */
  const bestWords = () => ({ [MODE.prey]: 'best prey, against the fixed predator', [MODE.coevolve]: 'champions, predator and prey' }[store.state.mode.kind] ?? 'best predator');

  /** Where the shown predator comes from, in words (for the policy table's heading). */
  function origin(shown) {
    const best = (s) => (store.state.mode.kind === MODE.prey
      ? `The fixed predator the prey evolve against, as generation ${s.generation}'s best prey (trial ${s.trial + 1}) faces it`
      : `Best predator of generation ${s.generation} (trial ${s.trial + 1})`);
    const own = (s) => s.note || { link: 'A predator shared by a link', pasted: 'A chromosome pasted in' }[s.kind];
    switch (shown.kind) {
      case 'none': return 'No predator yet: generation 0 has not been evaluated.';
      case 'follow': case 'best': return `${best(shown)}.`;
      case 'link': case 'pasted': case 'gallery': case 'pair': return `${own(shown)}.`;
      case 'edited': {
        const from = shown.from.kind === 'best' ? best(shown.from) : own(shown.from);
        return `Edited by hand from: ${from[0].toLowerCase()}${from.slice(1)}.`;
      }
      default: return '';
    }
  }

  /**
   * The caption in follow mode: the episode shown plays to its end before the next one starts, so once the
   * evolution has moved on it says which generation is replayed and which comes next.
   */
  function followLabel(shown) {
    const st = store.state.run.status();
    const latestTrial = st.latest_trial;
    const latest = st.latest_generation;
    const where = shown.start.fixed ? `fixed start ${shown.start.fixed} of ${worldFor(shown.trial).fixed_count()}` : 'a random start';
    const what = `trial ${shown.trial + 1}, generation ${shown.generation}'s ${bestWords()}, from ${where}`;
    if (latest === undefined || (latestTrial === shown.trial && latest === shown.generation)) return `Following the evolution: ${what}.`;
    const next = latestTrial === shown.trial ? `generation ${latest}` : `trial ${latestTrial + 1}, generation ${latest}`;
    return `Following the evolution: replaying ${what} to its end; next: ${next}.`;
  }

  /** The arena's caption for what is shown. */
  function caption(shown) {
    switch (shown.kind) {
      case 'none': return 'Fixed start 1: nothing has been evaluated yet. Press Start (or Step) to evolve.';
      case 'follow': return followLabel(shown);
      case 'best': return `Replay: trial ${shown.trial + 1}, generation ${shown.generation}'s ${bestWords()}, from ${describeStart(shown.start, shown.trial)}.`;
      case 'edited': return `Replay of the edited predator, from ${describeStart(shown.start, shown.trial)}.`;
      default: return `Replay: ${origin(shown).replace(/\.$/, '')}, from ${describeStart(shown.start, shown.trial)}.`;
    }
  }

  /** Follows the evolution: the latest best predator from the next fixed start (or says there is none yet). */
  function followNext() {
    const { latest_trial: trial, latest_generation: generation, trial_number } = store.state.run.status();
    let pair = null;
    try { if (trial !== undefined) pair = pairOf(trial, generation); } catch { pair = null; }
    if (!pair) {
      actions.nothingYet(trial_number - 1);
      return;
    }
    const n = worldFor(trial).fixed_count();
    let start;
    if (n > 0) {
      followStart = (followStart % n) + 1;
      start = { fixed: followStart };
    } else {
      start = { random: (Math.random() * 2 ** 32) >>> 0 };
    }
    actions.followed({ trial, generation, start, ...pair });
  }

  /** Records and plays what the store shows now. */
  function showShown(detail = {}) {
    const { shown } = store.state;
    holdUntil = 0;
    els.follow.checked = store.state.following;
    if (detail.following) return; // only the follow mode changed; the same predator stays in view
    let replay;
    try {
      const w = worldFor(shown.trial);
      if (shown.kind === 'none') {
        if (w.fixed_count() === 0) { els.caption.textContent = caption(shown); showPolicy(); return; }
        replay = w.still(1);
      } else {
        const start = validStart(shown.start, shown.trial);
        const prey = shown.prey?.text();
        replay = start.random !== undefined ? w.replay_random(shown.policy, start.random, prey) : w.replay(shown.policy, start.fixed, prey);
      }
    } catch (e) {
      notify(e.message ?? String(e));
      return;
    }
    player.load(replay, { still: shown.kind === 'none', playing: shown.kind === 'edited' ? player.playing() : true, keepFrame: Boolean(detail.keepFrame) });
    els.caption.textContent = caption(shown);
    els.origin.textContent = origin(shown);
    // Following the evolution, the new predator's table and lists come a frame or so after its episode starts
    // (tick, www/frame-budget.js): filling the 64 cells is the costliest layout of the page (tens of ms under load),
    // and in the same frame as the arena's first draw it made one long frame. A predator a person chose shows at once.
    tablePending = true;
    if (shown.kind !== 'follow') showTable();
  }

  /** Brings the policy table and the lists up to date with the shown predator. */
  function showTable() {
    tablePending = false;
    lists.refresh();
    lists.sync();
    showPolicy();
  }

  /** Shows the current policy in the table with the chosen visit counts. */
  function showPolicy() {
    const { shown } = store.state;
    ui.preyTable?.show(shown, player, worldFor(shown.trial));
    if (!shown.policy) { policyTable.show(null); els.origin.textContent = origin(shown); return; }
    policyTable.show(shown.policy.blocks(), visits(), store.editedCells());
    policyTable.light(player.state());
  }

  /** Visit counts for the table: this episode's, or over every fixed start. */
  function visits() {
    const { shown } = store.state;
    const replay = player.replay();
    if (!replay || player.still()) return new Uint32Array(64);
    const w = worldFor(shown.trial);
    if (els.visitsSource.value === 'fixed' && w.fixed_count() > 0) {
      return w.fixed_visits(shown.policy, shown.prey?.text(), false);
    }
    return replay.visits(false);
  }

  store.on('shown', showShown);
  // In presentation mode a chosen predator's replay starts again whenever it ends, for a class to watch.
  store.on('present', () => { loop = store.state.present; holdUntil = 0; });
  store.on('run', () => {
    worldKey = '';
    followStart = 0;
    lists.refresh(true);
    if (store.state.following) followNext();
    else lists.sync();
  });
  els.follow.addEventListener('change', () => {
    actions.setFollowing(els.follow.checked);
    if (els.follow.checked) followNext();
  });
  els.visitsSource.addEventListener('change', () => showPolicy());

  return {
    /** One animation frame: play the episode, move on in follow mode (or loop), draw when needed. */
    tick(dt, now) {
      const { shown, following, run } = store.state;
      // Moving on to the next episode (a new predator: its replay, the policy table, the lists) waits for a frame
      // with room (www/frame-budget.js), as the first one does (it also compiles what it runs).
      const mayFollow = () => ui.budget?.mayRun('follow') ?? true;
      if (shown.kind === 'none' && run.status().latest_generation !== undefined) {
        // Something to show at last: follow it (there was nothing else to show).
        if (mayFollow()) {
          actions.setFollowing(true);
          followNext();
        }
      } else if (following) {
        if (shown.kind !== 'none' && player.atEnd() && player.playing()) {
          if (!holdUntil) holdUntil = now + HOLD_MS;
          else if (now >= holdUntil && mayFollow()) followNext();
        }
        if (shown.kind === 'follow') {
          const label = followLabel(shown);
          if (els.caption.textContent !== label) els.caption.textContent = label;
        }
      } else if (loop && shown.kind !== 'none' && player.atEnd()) {
        if (!holdUntil) holdUntil = now + HOLD_MS;
        else if (now >= holdUntil) { holdUntil = 0; player.restart(); }
      }
      if (player.tick(dt, now) && !following && !loop) player.pause();
      if (tablePending && (ui.budget?.mayRun('table') ?? true)) showTable();
    },
    refreshLists: (force) => lists.refresh(force),
    /** The pair of `generation` in `trial` (see pairOf; owned policies), and shows one (the CIAO matrix's cells). */
    pairOf,
    showPair: (pair) => actions.showPair({ ...pair, start: validStart(pair.start ?? { fixed: 1 }, pair.trial) }),
    /** The episode shown and its step (the prey's table lights the prey's state). */
    player: () => player,
    followNext,
    /** The world of the shown predator's trial. */
    world: () => worldFor(store.state.shown.trial),
    /** Gives the start a link, a pasted chromosome or the gallery asks for, made valid for `trial`'s world (trial 1's). */
    validStart: (start, trial = 0) => validStart(start, trial),
  };
}
