// player.js: plays one recorded episode in the arena: the canvas, the transport (play, previous/next step, the step
// slider, replay speed) and the read-out of what the predator senses and does at the step shown.
import { flashClock } from './motion.js';
import { GLYPHS } from './policy.js';
import { download } from './share.js';
import { setText } from './status.js';
import { textScale } from './text-scale.js';

const $ = (id) => document.getElementById(id);
const els = {
  canvas: $('arena'), predatorSensors: $('show-predator-sensors'), preySensors: $('show-prey-sensors'), zones: $('show-zones'),
  play: $('replay-play'), back: $('replay-back'), next: $('replay-next'), speed: $('replay-speed'), exportSvg: $('export-arena-svg'),
  scrub: $('replay-scrub'), scrubValue: $('replay-scrub-value'),
  stepText: $('replay-step-text'), obstacle: $('replay-obstacle'), target: $('replay-target'),
  state: $('replay-state'), action: $('replay-action'), preyAction: $('replay-prey-action'),
  distance: $('replay-distance'), score: $('replay-score'),
};

/**
 * Creates the arena's player. `names` holds the situation and action names; `onState(state)` is told the
 * predator's state at each step shown (-1 for none); `onHandled()` is told when a person uses the transport.
 */
export function createPlayer(wasm, names, { onState, onHandled, notify }) {
  const view = new wasm.ArenaView(els.canvas);
  const banner = document.createElement('p');
  banner.className = 'capture-banner';
  banner.setAttribute('aria-hidden', 'true');
  banner.hidden = true;
  els.canvas.after(banner);
  const p = {
    replay: null, still: false, frame: 0, clock: 0, playing: true, needsDraw: true, lastFrameShown: -1, flashAt: -1,
  };

  /** What the arena shows besides the robots, as the checkboxes say (the scene's options, src/scene/arena.rs). */
  const shownParts = () => ({
    zones: els.zones.checked, predator_sensors: els.predatorSensors.checked, prey_sensors: els.preySensors.checked,
  });

  /** Sizes the canvas to its CSS box (not for a printout: resized, it would print blank, before its next frame). */
  function resize() {
    if (window.matchMedia('print').matches) return;
    view.resize(els.canvas.clientWidth || 420, window.devicePixelRatio || 1);
    p.needsDraw = true;
  }
  new ResizeObserver(resize).observe(els.canvas);
  window.addEventListener('resize', resize);
  resize();

  const atEnd = () => !p.replay || p.frame >= p.replay.frames() - 1;

  /** Play or pause, in words; the transport is off while there is no episode to play. */
  function updateButtons() {
    els.play.textContent = p.playing && !atEnd() ? 'Pause replay' : 'Play';
    for (const el of [els.play, els.back, els.next, els.scrub]) el.disabled = !p.replay || p.still;
    els.exportSvg.disabled = !p.replay;
  }

  /** Moves to `frame` (clamped) and shows it. */
  function goTo(frame) {
    if (!p.replay) return;
    p.frame = Math.max(0, Math.min(frame, p.replay.frames() - 1));
    p.needsDraw = true;
    updateButtons();
  }

  /** Updates the read-out of what the predator senses and does at this frame. */
  function showSituation() {
    const r = p.replay;
    const f = p.frame;
    if (els.scrub.max !== String(r.frames() - 1)) els.scrub.max = String(r.frames() - 1);
    els.scrub.value = String(f);
    els.scrub.setAttribute('aria-valuetext', `step ${f} of ${r.frames() - 1}`);
    setText(els.scrubValue, `${f} / ${r.frames() - 1}`);
    if (p.still) {
      for (const el of [els.stepText, els.obstacle, els.target, els.state, els.action, els.preyAction, els.score]) setText(el, '–');
      setText(els.distance, r.frame(0).distance.toFixed(1));
      onState(-1);
      banner.hidden = true;
      return;
    }
    const { state, action, prey_action, last, distance, score } = r.frame(f);
    const captured = r.captured_at();
    setText(els.stepText, `${f} of ${r.frames() - 1}${captured !== undefined ? ` (captured at step ${captured})` : ''}`);
    // At the end of a capture, large on the arena (the read-out says it for screen readers).
    banner.hidden = !(captured !== undefined && last);
    if (!banner.hidden) setText(banner, `Captured at step ${captured}`);
    setText(els.obstacle, names.situations[state >> 3]);
    setText(els.target, names.situations[state & 7]);
    setText(els.state, `${state} of 64: the table's row ${(state >> 3) + 1}, column ${(state & 7) + 1}`);
    if (last) {
      setText(els.action, captured !== undefined ? 'nothing: it caught the prey' : 'nothing: the episode is over');
      setText(els.preyAction, captured !== undefined ? 'nothing: it was caught' : 'nothing: the episode is over');
    } else {
      setText(els.action, `${GLYPHS[action]} ${names.predatorActions[action]}`);
      setText(els.preyAction, names.preyActions[prey_action]);
    }
    setText(els.distance, distance.toFixed(1));
    setText(els.score, score.toFixed(1));
    onState(state);
  }

  /** A person uses the transport: it stops following the evolution. */
  const handled = () => onHandled();
  els.play.addEventListener('click', () => {
    if (!p.replay || p.still) return;
    handled();
    if (atEnd()) { p.frame = 0; p.playing = true; p.needsDraw = true; } else p.playing = !p.playing;
    updateButtons();
  });
  els.next.addEventListener('click', () => { handled(); p.playing = false; goTo(p.frame + 1); });
  els.back.addEventListener('click', () => { handled(); p.playing = false; goTo(p.frame - 1); });
  els.scrub.addEventListener('input', () => { handled(); p.playing = false; goTo(Number(els.scrub.value)); });
  for (const el of [els.predatorSensors, els.preySensors]) el.addEventListener('change', () => { p.needsDraw = true; });
  // The arena as the canvas shows it, as SVG: the same scene of the core, written out (as `cga replay --svg` does).
  els.exportSvg.addEventListener('click', () => {
    if (!p.replay) return;
    try {
      const svg = p.replay.arena_svg(p.frame, { ...shownParts(), side: els.canvas.clientWidth || 420, text_scale: 1 });
      download(`arena-step${p.frame}.svg`, new Blob([svg], { type: 'image/svg+xml' }));
    } catch (e) {
      notify(e.message ?? String(e));
    }
  });
  els.zones.addEventListener('change', () => { p.needsDraw = true; });

  return {
    /** Plays `replay` (owned) from its start, or from the same step (`keepFrame`); `still` shows the robots only. */
    load(replay, { still = false, playing = p.playing, keepFrame = false } = {}) {
      const frame = p.frame;
      p.replay?.free();
      p.replay = replay;
      p.still = still;
      p.frame = keepFrame ? Math.min(frame, replay.frames() - 1) : 0;
      p.clock = 0;
      p.playing = playing;
      p.lastFrameShown = -1;
      p.needsDraw = true;
      updateButtons();
    },
    /** Whether the episode has played to its end (or there is none). */
    atEnd,
    /** Whether it is playing, and whether it shows a still (nothing to play). */
    playing: () => p.playing,
    still: () => p.still,
    /** The episode shown (borrowed). */
    replay: () => p.replay,
    /** The state the predator is in at the step shown (-1 for none). */
    state: () => (p.replay && !p.still ? p.replay.frame(p.frame).state : -1),
    /** The state the prey is in at the step shown (-1 for none; docs/model.md section 10). */
    preyState: () => (p.replay && !p.still ? p.replay.frame(p.frame).prey_state : -1),
    /** Starts the episode again from its first step. */
    restart() { p.frame = 0; p.clock = 0; p.playing = true; p.needsDraw = true; updateButtons(); },
    /** One animation frame: moves on at the replay speed and draws when needed; returns true when it just ended. */
    tick(dt, now) {
      let ended = false;
      if (p.replay && p.playing && !atEnd()) {
        p.clock += (dt / 1000) * Number(els.speed.value);
        while (p.clock >= 1 && !atEnd()) { p.frame += 1; p.clock -= 1; p.needsDraw = true; }
        if (atEnd()) { ended = true; updateButtons(); }
      }
      // After a capture the flash animates, a step at a time (www/motion.js).
      const flashAt = flashClock(Boolean(p.replay) && atEnd() && p.replay.captured_at() !== undefined, now);
      if (p.replay && (p.needsDraw || flashAt !== p.flashAt)) {
        p.flashAt = flashAt;
        try {
          // In presentation mode the text grows with the view (www/text-scale.js).
          view.draw(p.replay, p.frame, { ...shownParts(), now_ms: flashAt, text_scale: textScale(1.85) });
        } catch (e) {
          notify(e.message ?? String(e));
        }
        if (p.frame !== p.lastFrameShown) { showSituation(); p.lastFrameShown = p.frame; }
        p.needsDraw = false;
      }
      return ended;
    },
    /** Stops at the end (a chosen predator's replay stays on its last step). */
    pause() { p.playing = false; updateButtons(); },
  };
}
