// replay.js: the arena view: follow the evolution or replay a chosen predator, its controls, and what the predator senses and does.
import { GLYPHS } from './policy.js';

const $ = (id) => document.getElementById(id);
const els = {
  canvas: $('arena'), caption: $('arena-caption'), follow: $('follow'),
  predatorSensors: $('show-predator-sensors'), preySensors: $('show-prey-sensors'),
  trial: $('replay-trial'), generation: $('replay-generation'), start: $('replay-start'),
  play: $('replay-play'), back: $('replay-back'), next: $('replay-next'), speed: $('replay-speed'),
  scrub: $('replay-scrub'), scrubValue: $('replay-scrub-value'),
  stepText: $('replay-step-text'), obstacle: $('replay-obstacle'), target: $('replay-target'),
  state: $('replay-state'), action: $('replay-action'), preyAction: $('replay-prey-action'),
  distance: $('replay-distance'), score: $('replay-score'),
  origin: $('policy-origin'), visitsSource: $('visits-source'),
};

/** How long a finished episode stays in view before the next one, when following the evolution. */
const HOLD_MS = 900;

/** Sets up the arena view on `app`; returns its controller. */
export function createReplay(app) {
  const { wasm, names } = app;
  const view = new wasm.ArenaView(els.canvas);
  const v = {
    mode: 'follow', replay: null, still: false, frame: 0, playing: true, holdUntil: 0, clock: 0,
    world: null, worldKey: '', trial: 0, generation: -1, start: { fixed: 1 }, followStart: 0,
    policy: null, edited: new Uint8Array(64), baseText: '', origin: '', needsDraw: true, followWhere: '',
    visitsKey: '', lastFrameShown: -1,
  };
  app.view = v;

  /** Sizes the canvas to its CSS box. */
  function resize() {
    view.resize(els.canvas.clientWidth || 420, window.devicePixelRatio || 1);
    v.needsDraw = true;
  }
  new ResizeObserver(resize).observe(els.canvas);
  resize();

  /** The world (fixed starts) of `trial` in the current run, cached. */
  function worldFor(trial) {
    const key = `${app.runId}/${trial}`;
    if (v.worldKey !== key) {
      const world = app.run.world(trial);
      v.world?.free();
      v.world = world;
      v.worldKey = key;
    }
    return v.world;
  }

  /** Records `policy` (borrowed) from `start` in the world of `trial`. */
  function record(trial, policy, start) {
    const world = worldFor(trial);
    if (start.random !== undefined) return world.replay_random(policy, start.random);
    return world.replay(policy, start.fixed);
  }

  /** Shows `replay` (owned) with its policy (owned) and where it came from. */
  function setReplay(replay, info) {
    v.replay?.free();
    v.replay = replay;
    v.still = Boolean(info.still);
    if (info.policy !== v.policy) { v.policy?.free(); v.policy = info.policy ?? null; }
    v.trial = info.trial ?? v.trial;
    v.generation = info.generation ?? v.generation;
    v.start = info.start ?? v.start;
    v.origin = info.origin ?? v.origin;
    if (info.edited === false) v.edited = new Uint8Array(64);
    v.frame = 0;
    v.clock = 0;
    v.holdUntil = 0;
    v.playing = info.playing ?? v.playing;
    v.lastFrameShown = -1;
    v.needsDraw = true;
    els.caption.textContent = info.label ?? '';
    els.origin.textContent = v.origin;
    els.scrub.max = String(replay.frames() - 1);
    refreshLists();
    syncSelects();
    showPolicy();
    updatePlayButton();
  }

  /** Shows the current policy in the table with the chosen visit counts. */
  function showPolicy() {
    if (!v.policy) { app.policyTable.show(null); return; }
    app.policyTable.show(v.policy.blocks(), visits(), v.edited);
    app.policyTable.light(v.still ? -1 : v.replay.state_at(v.frame));
  }

  /** Visit counts for the table: this episode's, or over every fixed start. */
  function visits() {
    if (!v.replay || v.still) return new Uint32Array(64);
    if (els.visitsSource.value === 'fixed' && v.world && v.world.fixed_count() > 0) {
      return v.world.fixed_visits(v.policy);
    }
    return v.replay.visits();
  }

  /** Follows the evolution: the latest best predator from the next fixed start. */
  function followNext() {
    const run = app.run;
    const policy = run.latest_policy();
    if (!policy) {
      const trial = run.trial_number() - 1;
      const world = worldFor(trial);
      if (world.fixed_count() === 0) return;
      setReplay(world.still(1), {
        still: true, trial, generation: -1, start: { fixed: 1 }, policy: null, edited: false,
        label: 'Fixed start 1: nothing has been evaluated yet. Press Start (or Step) to evolve.',
        origin: 'No predator yet: generation 0 has not been evaluated.',
      });
      return;
    }
    const trial = run.latest_trial();
    const generation = run.latest_generation();
    const n = worldFor(trial).fixed_count();
    let start;
    if (n > 0) {
      v.followStart = (v.followStart % n) + 1;
      start = { fixed: v.followStart };
    } else {
      start = { random: (Math.random() * 2 ** 32) >>> 0 };
    }
    const replay = record(trial, policy, start);
    const where = start.fixed ? `fixed start ${start.fixed} of ${n}` : 'a random start';
    setReplay(replay, {
      trial, generation, start, policy, edited: false, playing: true,
      label: followLabel(trial, generation, where),
      origin: `Best predator of generation ${generation} (trial ${trial + 1}).`,
    });
    v.followWhere = where;
  }

  /**
   * The caption in follow mode: the episode shown plays to its end before the next one starts,
   * so once the evolution has moved on it says which generation is replayed and which comes next.
   */
  function followLabel(trial, generation, where) {
    const run = app.run;
    const latestTrial = run.latest_trial();
    const latest = run.latest_generation();
    const shown = `trial ${trial + 1}, generation ${generation}'s best predator, from ${where}`;
    if (latest === undefined || (latestTrial === trial && latest === generation)) {
      return `Following the evolution: ${shown}.`;
    }
    const next = latestTrial === trial ? `generation ${latest}` : `trial ${latestTrial + 1}, generation ${latest}`;
    return `Following the evolution: replaying ${shown} to its end; next: ${next}.`;
  }

  /** Replays the generation, trial and start chosen in the selects. */
  function replayChosen(playing = true) {
    const run = app.run;
    const trial = Number(els.trial.value || 0);
    const generation = Number(els.generation.value);
    if (!Number.isFinite(generation) || els.generation.value === '') return;
    let policy;
    try {
      policy = run.best_policy(trial, generation);
    } catch (e) {
      app.notify(e.message ?? String(e));
      return;
    }
    const start = chosenStart(trial);
    if (!start) { policy.free(); return; }
    const replay = record(trial, policy, start);
    setReplay(replay, {
      trial, generation, start, policy, edited: false, playing,
      label: `Replay: trial ${trial + 1}, generation ${generation}'s best predator, from ${describeStart(start, trial)}.`,
      origin: `Best predator of generation ${generation} (trial ${trial + 1}).`,
    });
  }

  /** The start chosen in the start select. */
  function chosenStart(trial) {
    const value = els.start.value;
    if (value === 'random' || worldFor(trial).fixed_count() === 0) {
      return { random: (Math.random() * 2 ** 32) >>> 0 };
    }
    return { fixed: Number(value) || 1 };
  }

  /** Words for a start. */
  function describeStart(start, trial) {
    if (start.fixed) return `fixed start ${start.fixed} of ${worldFor(trial).fixed_count()}`;
    return `random start no. ${start.random}`;
  }

  /** Leaves follow mode (any hands-on use of the replay does). */
  function stopFollowing() {
    if (v.mode === 'replay') return;
    v.mode = 'replay';
    els.follow.checked = false;
  }

  /** Shows `policy` (owned) as a predator of its own, e.g. from a link or pasted in. */
  function showOwnPolicy(policy, origin, start = { fixed: 1 }) {
    stopFollowing();
    const trial = 0;
    const world = worldFor(trial);
    if (start.fixed && start.fixed > world.fixed_count()) start = { random: 1 };
    if (world.fixed_count() === 0 && !start.random) start = { random: 1 };
    const replay = record(trial, policy, start);
    setReplay(replay, {
      trial, generation: -1, start, policy, edited: false, playing: true, origin,
      label: `Replay: ${origin.replace(/\.$/, '')}, from ${describeStart(start, trial)}.`,
    });
  }

  /** Changes cell `state` of the shown predator (step ±1 or a code) and replays it from the same start. */
  function edit(state, step, code) {
    if (!v.policy) {
      app.notify('There is no predator to edit yet: press Step to evaluate generation 0, or load a chromosome.');
      return;
    }
    stopFollowing();
    const before = v.policy.text();
    try {
      if (code !== null) v.policy.set_action(state, code); else v.policy.cycle(state, step);
    } catch (e) {
      app.notify(e.message ?? String(e));
      return;
    }
    if (!v.baseText || !v.origin.startsWith('Edited')) v.baseText = before;
    const base = v.baseText;
    const blocks = v.policy.blocks();
    for (let s = 0; s < 64; s++) v.edited[s] = blocks[s] !== Number(base[s]) ? 1 : 0;
    const from = v.origin.startsWith('Edited') ? v.origin : `Edited by hand from: ${v.origin.replace(/\.$/, '').toLowerCase()}.`;
    const frame = v.frame;
    const replay = record(v.trial, v.policy, v.start);
    setReplay(replay, {
      policy: v.policy, playing: v.playing, origin: from,
      label: `Replay of the edited predator, from ${describeStart(v.start, v.trial)}.`,
    });
    v.frame = Math.min(frame, replay.frames() - 1);
    app.announce(`State ${state} now does ${app.names.predatorActions[v.policy.action(state)]}.`);
  }

  /** Keeps the selects showing what the arena shows. */
  function syncSelects() {
    if (document.activeElement === els.trial || document.activeElement === els.generation) return;
    if ([...els.trial.options].some((o) => o.value === String(v.trial))) els.trial.value = String(v.trial);
    if (v.generation >= 0 && [...els.generation.options].some((o) => o.value === String(v.generation))) {
      els.generation.value = String(v.generation);
    }
    if (v.start.fixed && els.start.options.length > v.start.fixed) els.start.value = String(v.start.fixed);
  }

  /**
   * Brings the trial, generation and start lists up to date with the run. Each list is rebuilt only
   * when it changed, and the generation list only grows as the run goes on (new generations are
   * appended), so a running evolution costs a few new options a second, not hundreds.
   */
  const listKeys = { trial: '', generation: '', start: '' };
  function refreshLists(force = false) {
    const run = app.run;
    const trials = run.trials_started();
    const trial = Math.min(Number(els.trial.value || v.trial || 0), Math.max(trials - 1, 0));
    const generations = run.history_len(trial);
    const fixed = worldFor(trial).fixed_count();
    if (force) { listKeys.trial = ''; listKeys.generation = ''; listKeys.start = ''; }
    const keys = {
      trial: `${app.runId}/${trials}/${trial}`,
      generation: `${app.runId}/${trial}/${generations}`,
      start: `${app.runId}/${trial}/${fixed}`,
    };
    // Not while a person is choosing from a list: it would change under them.
    if (!force && (document.activeElement === els.generation || document.activeElement === els.trial)) return;
    if (keys.trial !== listKeys.trial) {
      fill(els.trial, Array.from({ length: Math.max(trials, 1) }, (_, k) => [String(k), `${k + 1} (seed ${run.trial_seed(k)})`]), String(trial));
    }
    if (keys.generation !== listKeys.generation) {
      const gens = [...run.replay_generations(trial)];
      const paper = new Set(wasm.paper_generations());
      const options = gens.length
        ? gens.map((g) => [String(g), paper.has(g) ? `${g} (paper)` : String(g)])
        : [['', 'none yet']];
      const selected = v.generation >= 0 ? String(v.generation) : options[0][0];
      const grown = listKeys.generation.startsWith(`${app.runId}/${trial}/`) && gens.length > 0;
      if (grown) extend(els.generation, options, selected); else fill(els.generation, options, selected);
      els.generation.disabled = gens.length === 0;
    }
    if (keys.start !== listKeys.start) {
      const starts = Array.from({ length: fixed }, (_, i) => [String(i + 1), `fixed ${i + 1}`]);
      starts.push(['random', 'random']);
      fill(els.start, starts, v.start.fixed ? String(v.start.fixed) : 'random');
    }
    Object.assign(listKeys, keys);
  }

  /** Replaces a select's options, keeping `selected` if present. */
  function fill(select, options, selected) {
    const current = select.value;
    select.replaceChildren(...options.map(([value, text]) => new Option(text, value)));
    choose(select, options, selected, current);
  }

  /** Brings a select to `options` by appending, when its options are their beginning (else rebuilds it). */
  function extend(select, options, selected) {
    const have = select.options;
    const prefix = have.length <= options.length
      && options.slice(0, have.length).every(([value, text], i) => have[i].value === value && have[i].text === text);
    if (!prefix) { fill(select, options, selected); return; }
    const current = select.value;
    select.append(...options.slice(have.length).map(([value, text]) => new Option(text, value)));
    choose(select, options, selected, current);
  }

  /** Selects `selected` if it is offered, else keeps `current` if it still is. */
  function choose(select, options, selected, current) {
    const want = options.some(([value]) => value === selected) ? selected : current;
    if (options.some(([value]) => value === want) && select.value !== want) select.value = want;
  }

  /** Play or pause, in words. */
  function updatePlayButton() {
    els.play.textContent = v.playing && !atEnd() ? 'Pause replay' : 'Play';
  }

  const atEnd = () => !v.replay || v.frame >= v.replay.frames() - 1;

  /** Updates the read-out of what the predator senses and does at this frame. */
  function showSituation() {
    const r = v.replay;
    if (!r) return;
    const f = v.frame;
    els.scrub.value = String(f);
    els.scrub.setAttribute('aria-valuetext', `step ${f} of ${r.frames() - 1}`);
    els.scrubValue.textContent = `${f} / ${r.frames() - 1}`;
    if (v.still) {
      for (const el of [els.stepText, els.obstacle, els.target, els.state, els.action, els.preyAction, els.distance, els.score]) el.textContent = '–';
      els.distance.textContent = r.distance_at(0).toFixed(1);
      app.policyTable.light(-1);
      return;
    }
    const state = r.state_at(f);
    const captured = r.captured_at();
    els.stepText.textContent = `${f} of ${r.frames() - 1}${captured !== undefined ? ` (captured at step ${captured})` : ''}`;
    els.obstacle.textContent = names.situations[state >> 3];
    els.target.textContent = names.situations[state & 7];
    els.state.textContent = `${state} (= 8 × ${state >> 3} + ${state & 7})`;
    const last = r.is_last(f);
    if (last) {
      els.action.textContent = captured !== undefined ? 'nothing: it caught the prey' : 'nothing: the episode is over';
      els.preyAction.textContent = captured !== undefined ? 'nothing: it was caught' : 'nothing: the episode is over';
    } else {
      const a = r.action_at(f);
      els.action.textContent = `${GLYPHS[a]} ${names.predatorActions[a]} (${a.toString(2).padStart(3, '0')})`;
      els.preyAction.textContent = names.preyActions[r.prey_action_at(f)];
    }
    els.distance.textContent = r.distance_at(f).toFixed(1);
    els.score.textContent = r.score_at(f).toFixed(1);
    app.policyTable.light(state);
  }

  /** Moves to `frame` (clamped) and shows it. */
  function goTo(frame) {
    if (!v.replay) return;
    v.frame = Math.max(0, Math.min(frame, v.replay.frames() - 1));
    v.needsDraw = true;
    updatePlayButton();
  }

  /** One animation frame: play the replay, move on in follow mode, draw when needed. */
  function tick(dt, now) {
    if (v.mode === 'follow') {
      if (!v.replay || (v.still && app.run.latest_generation() !== undefined)) {
        followNext();
      } else if (!v.still && atEnd() && v.playing) {
        if (!v.holdUntil) v.holdUntil = now + HOLD_MS;
        else if (now >= v.holdUntil) followNext();
      }
      if (!v.still && v.followWhere) {
        const label = followLabel(v.trial, v.generation, v.followWhere);
        if (els.caption.textContent !== label) els.caption.textContent = label;
      }
    }
    if (v.replay && v.playing && !atEnd()) {
      v.clock += (dt / 1000) * Number(els.speed.value);
      while (v.clock >= 1 && !atEnd()) { v.frame += 1; v.clock -= 1; v.needsDraw = true; }
      if (atEnd()) { if (v.mode === 'replay') v.playing = false; updatePlayButton(); }
    }
    const flashing = v.replay && atEnd() && v.replay.captured_at() !== undefined;
    if (v.replay && (v.needsDraw || flashing)) {
      try {
        view.draw(v.replay, v.frame, now, els.predatorSensors.checked, els.preySensors.checked);
      } catch (e) {
        app.notify(e.message ?? String(e));
      }
      if (v.frame !== v.lastFrameShown) { showSituation(); v.lastFrameShown = v.frame; }
      v.needsDraw = false;
    }
  }

  els.follow.addEventListener('change', () => {
    v.mode = els.follow.checked ? 'follow' : 'replay';
    if (els.follow.checked) followNext();
  });
  for (const el of [els.predatorSensors, els.preySensors]) el.addEventListener('change', () => { v.needsDraw = true; });
  els.trial.addEventListener('change', () => { stopFollowing(); refreshLists(true); replayChosen(); });
  els.generation.addEventListener('change', () => { stopFollowing(); replayChosen(); });
  els.start.addEventListener('change', () => {
    stopFollowing();
    if (v.policy && v.origin.startsWith('Edited')) {
      v.start = chosenStart(v.trial);
      setReplay(record(v.trial, v.policy, v.start), { policy: v.policy, playing: true, label: `Replay of the edited predator, from ${describeStart(v.start, v.trial)}.` });
    } else if (v.policy && v.generation < 0) {
      showOwnPolicy(v.policy.clone(), v.origin, chosenStart(0));
    } else {
      replayChosen();
    }
  });
  for (const el of [els.generation, els.trial]) el.addEventListener('focus', () => refreshLists());
  els.play.addEventListener('click', () => {
    stopFollowing();
    if (!v.replay) return;
    if (atEnd()) { v.frame = 0; v.playing = true; v.needsDraw = true; }
    else v.playing = !v.playing;
    updatePlayButton();
  });
  els.next.addEventListener('click', () => { stopFollowing(); v.playing = false; goTo(v.frame + 1); });
  els.back.addEventListener('click', () => { stopFollowing(); v.playing = false; goTo(v.frame - 1); });
  els.scrub.addEventListener('input', () => { stopFollowing(); v.playing = false; goTo(Number(els.scrub.value)); });
  els.visitsSource.addEventListener('change', () => showPolicy());

  return {
    tick, edit, refreshLists, followNext, showOwnPolicy,
    /** The run was replaced: forget its worlds and follow it from the start. */
    onRunChanged() {
      v.worldKey = '';
      v.followStart = 0;
      refreshLists(true);
      if (v.mode === 'follow' || !v.policy) { v.mode = 'follow'; els.follow.checked = true; followNext(); }
      else refreshLists(true);
    },
    /** The shown predator (borrowed), its start and trial, for sharing and evaluating. */
    current() { return v.policy ? { policy: v.policy, start: v.start, trial: v.trial } : null; },
    /** The world of the shown predator's trial. */
    world() { return worldFor(v.trial); },
  };
}
