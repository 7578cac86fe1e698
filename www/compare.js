// compare.js: two predators side by side, replayed from the same start and stepped together: the predator of the
// policy table against the one the store compares it with (another generation, one of the paper's, or an
// unedited copy of itself). The core records both episodes (World.replay) and draws them (ArenaView); this
// module only steps one shared frame counter and writes the captions.
import { flashClock } from './motion.js';
import { GLYPHS } from './policy.js';
import { textScale } from './text-scale.js';

const $ = (id) => document.getElementById(id);
const els = {
  panel: $('compare-panel'), start: $('compare-start'), share: $('compare-share'), close: $('compare-close'),
  canvases: [$('compare-arena-0'), $('compare-arena-1')], labels: [$('compare-label-0'), $('compare-label-1')],
  readouts: [$('compare-readout-0'), $('compare-readout-1')],
  play: $('compare-play'), back: $('compare-back'), next: $('compare-next'), scrub: $('compare-scrub'),
  scrubValue: $('compare-scrub-value'), speed: $('compare-speed'), outcome: $('compare-outcome'),
  open: $('compare-open'), dialog: $('compare-dialog'), dialogShown: $('compare-dialog-shown'),
  galleryBox: $('compare-gallery'), galleryButtons: $('compare-gallery-buttons'),
  generation: $('compare-generation'), generationGo: $('compare-generation-go'), copy: $('compare-copy'),
  cancel: $('compare-cancel'), predatorSensors: $('show-predator-sensors'), preySensors: $('show-prey-sensors'),
  zones: $('show-zones'),
  policyPanel: $('policy-panel'),
};

/** How long a finished comparison stays in view before it starts again (presentation mode loops it). */
const HOLD_MS = 900;

/**
 * Sets up the comparison for `store`; `ui` holds names, notify, announce, the replay (for the shown predator's
 * world), the sharing helpers and `gallery` (a promise of www/gallery.json's data, or null). Returns `{ tick }`.
 */
export function createCompare(wasm, store, ui) {
  const { names, notify, announce, replay, sharing } = ui;
  const { actions } = store;
  const views = els.canvases.map((canvas) => new wasm.ArenaView(canvas));
  const c = { replays: [null, null], frame: 0, clock: 0, playing: true, needsDraw: true, holdUntil: 0, flashAt: -1 };
  let gallery = null;
  ui.gallery.then((data) => { gallery = data; fillGallery(); relabel(); });

  for (const [i, canvas] of els.canvases.entries()) {
    new ResizeObserver(() => {
      views[i].resize(canvas.clientWidth || 300, window.devicePixelRatio || 1);
      c.needsDraw = true;
    })
      .observe(canvas);
  }

  const frames = () => Math.max(...c.replays.map((r) => (r ? r.frames() : 1)));
  const atEnd = () => c.frame >= frames() - 1;

  /** The two sides, left to right: the compared predator first when it is the original of the edited one. */
  function sides() {
    const { shown, compare } = store.state;
    const table = { policy: shown.policy, label: shownLabel(), table: true };
    const other = { policy: compare.policy, label: otherLabel(), table: false };
    return compare.role === 'original' ? [other, table] : [table, other];
  }

  /** The paper's generation whose gallery predator has this chromosome text, if any. */
  function galleryName(text) {
    const p = gallery?.predators.find((q) => q.chromosome === text);
    return p ? `the paper's generation ${p.generation}` : '';
  }

  /** Names the predator of the policy table. */
  function shownLabel() {
    const { shown, compare } = store.state;
    const of = (s) => {
      if (s.kind === 'best' || s.kind === 'follow') return `generation ${s.generation} (trial ${s.trial + 1})`;
      return galleryName(shown.kind === 'edited' ? shown.base : shown.policy.text())
        || { link: 'the shared predator', pasted: 'the pasted predator' }[s.kind] || 'this predator';
    };
    if (shown.kind !== 'edited') return of(shown);
    return compare?.role === 'original' && compare.policy.text() === shown.base ? 'edited copy' : `${of(shown.from)}, edited`;
  }

  /** Names the predator it is compared with. */
  function otherLabel() {
    const { compare } = store.state;
    if (compare.role === 'original') return 'original';
    return compare.label || galleryName(compare.policy.text()) || 'the predator compared with';
  }

  /** Records both episodes from the shown predator's start (keeping the step shown when only a cell changed). */
  function record(keepFrame = false) {
    const { shown, compare } = store.state;
    const on = Boolean(compare && shown.policy);
    els.panel.hidden = !on;
    document.body.classList.toggle('comparing', on);
    placeTable(on && compare.role === 'original');
    if (!on) {
      for (const r of c.replays) r?.free();
      c.replays = [null, null];
      return;
    }
    let next;
    try {
      const world = replay.world();
      const { start } = shown;
      const rec = (policy) => (start.random !== undefined ? world.replay_random(policy, start.random) : world.replay(policy, start.fixed));
      next = sides().map((side) => rec(side.policy));
      els.start.textContent = start.random !== undefined
        ? 'Both from the same random start.'
        : `Both from fixed start ${start.fixed} of ${world.fixed_count()} of trial ${shown.trial + 1}.`;
    } catch (e) {
      notify(e.message ?? String(e));
      return;
    }
    for (const r of c.replays) r?.free();
    c.replays = next;
    if (!keepFrame) { c.frame = 0; c.clock = 0; c.playing = true; }
    c.frame = Math.min(c.frame, frames() - 1);
    c.holdUntil = 0;
    c.needsDraw = true;
    relabel();
    update();
  }

  /**
   * Compared with an edited copy, the policy table (where the copy is edited) comes right under the comparison, so
   * an edit and the replay it changes are in view together; it goes back to its place after. It moves only when it
   * must (a move would take the focus from a cell being edited).
   */
  const tableHome = document.createComment(' the policy table\'s place ');
  els.policyPanel.before(tableHome);
  function placeTable(underComparison) {
    const there = els.panel.nextElementSibling === els.policyPanel;
    if (underComparison && !there) els.panel.after(els.policyPanel);
    else if (!underComparison && there) tableHome.after(els.policyPanel);
    document.body.classList.toggle('comparing-copy', underComparison);
  }

  /** Whether the policy table is on the page now (presentation mode may hide it). */
  const tableShown = () => els.policyPanel.getClientRects().length > 0;

  /** The captions over the two arenas ("· in the policy table" beside the one the table shows, while it shows). */
  function relabel() {
    if (!store.state.compare || !store.state.shown.policy) return;
    sides().forEach((side, i) => {
      const mark = document.createElement('span');
      mark.className = 'in-table';
      mark.textContent = side.table && tableShown() ? ' · in the policy table' : '';
      els.labels[i].replaceChildren(side.label, mark);
      els.canvases[i].setAttribute('aria-label', `Arena of ${side.label}: its episode from the shared start`);
    });
    if (c.replays[0]) outcome();
  }

  /** How each episode ended, in one sentence. */
  function outcome() {
    const said = sides().map((side, i) => {
      const r = c.replays[i];
      const t = r.captured_at();
      return `${side.label} ${t === undefined ? `does not catch the prey in ${r.frames() - 1} steps` : `catches the prey at step ${t}`}`;
    });
    els.outcome.textContent = `${said[0][0].toUpperCase()}${said[0].slice(1)}; ${said[1]}.`;
  }

  /** What each predator senses and does at the step shown, under its arena. */
  function readouts() {
    c.replays.forEach((r, i) => {
      const f = Math.min(c.frame, r.frames() - 1);
      const t = r.captured_at();
      const { state, action: a, distance, last } = r.frame(f);
      const parts = [`step ${f} of ${r.frames() - 1}`, `distance ${distance.toFixed(1)}`];
      if (last) parts.push(t !== undefined ? `captured at step ${t}` : 'the episode is over');
      else {
        parts.push(`obstacle ${names.situations[state >> 3]}, target ${names.situations[state & 7]}`, `does ${GLYPHS[a]} ${names.predatorActions[a]}`);
      }
      els.readouts[i].textContent = parts.join(' · ');
    });
    const last = frames() - 1;
    els.scrub.max = String(last);
    els.scrub.value = String(c.frame);
    els.scrub.setAttribute('aria-valuetext', `step ${c.frame} of ${last}`);
    els.scrubValue.textContent = `${c.frame} / ${last}`;
  }

  /** The transport's words and whether it can be used. */
  function update() {
    els.play.textContent = c.playing && !atEnd() ? 'Pause both' : 'Play both';
    els.back.disabled = c.frame <= 0;
    els.next.disabled = atEnd();
  }

  /** Shows step `frame` of both (clamped); the read-outs follow at once, the pictures at the next frame. */
  function goTo(frame) {
    c.frame = Math.max(0, Math.min(frame, frames() - 1));
    c.needsDraw = true;
    readouts();
    update();
  }

  els.play.addEventListener('click', () => {
    if (atEnd()) { c.frame = 0; c.clock = 0; c.playing = true; c.needsDraw = true; } else c.playing = !c.playing;
    update();
  });
  els.next.addEventListener('click', () => { c.playing = false; goTo(c.frame + 1); });
  els.back.addEventListener('click', () => { c.playing = false; goTo(c.frame - 1); });
  els.scrub.addEventListener('input', () => { c.playing = false; goTo(Number(els.scrub.value)); });
  for (const el of [els.predatorSensors, els.preySensors]) el.addEventListener('change', () => { c.needsDraw = true; });
  els.zones.addEventListener('change', () => { c.needsDraw = true; });
  els.close.addEventListener('click', () => { actions.endCompare(); els.open.focus(); });
  els.share.addEventListener('click', () => sharing.copyCurrent('Link to this comparison'));

  // The choice of what to compare with.
  function fillGallery() {
    if (!gallery) { els.galleryBox.hidden = true; return; }
    els.galleryButtons.replaceChildren(...gallery.predators.map((p) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = `Generation ${p.generation}`;
      b.addEventListener('click', () => choose(() => wasm.Policy.parse(p.chromosome), ''));
      return b;
    }));
  }

  /** Fills the generation list with this run's recorded generations (of the shown predator's trial). */
  function fillGenerations() {
    const { run, shown } = store.state;
    const trial = Math.min(shown.trial, Math.max(run.status().trials_started - 1, 0));
    // Not the predator shown itself, however it came (its generation, a link, the gallery, a paste): it would be its
    // own opponent.
    const text = shown.policy.text();
    const same = (g) => {
      const best = run.best_policy(trial, g);
      try { return best.text() === text; } finally { best.free(); }
    };
    const gens = [...run.replay_generations(trial)].filter((g) => !same(g));
    els.generation.replaceChildren(...gens.map((g) => new Option(`${g} (trial ${trial + 1})`, `${trial}/${g}`)));
    if (!gens.length) els.generation.replaceChildren(new Option('none recorded yet', ''));
    els.generation.disabled = els.generationGo.disabled = !gens.length;
    const other = gens.find((g) => g !== shown.generation);
    if (other !== undefined) els.generation.value = `${trial}/${other}`;
  }

  /** Compares the shown predator with the one `make()` gives (owned), closing the dialog. */
  function choose(make, label, role = '') {
    try {
      actions.compareWith(make(), label, role);
    } catch (e) {
      notify(e.message ?? String(e));
      return;
    }
    els.dialog.close();
    announce(`Comparing ${els.labels[0].textContent} with ${els.labels[1].textContent}.`);
    els.panel.scrollIntoView({ block: 'start' });
    els.play.focus({ preventScroll: true });
  }

  els.open.addEventListener('click', () => {
    if (!store.state.shown.policy) { notify('There is no predator to compare yet: press Step to evaluate generation 0, or choose one to replay.'); return; }
    els.dialogShown.textContent = `The predator shown now: ${store.state.compare ? shownLabel() : shownLabelAlone()}. Both replay from its start.`;
    fillGenerations();
    // The paper's predator shown now is not offered as its own opponent.
    const text = store.state.shown.policy.text();
    [...els.galleryButtons.children].forEach((b, i) => {
      const same = gallery?.predators[i]?.chromosome === text;
      b.disabled = same;
      b.title = same ? 'This is the predator shown now' : '';
    });
    els.dialog.showModal();
  });
  els.generationGo.addEventListener('click', () => {
    const [trial, generation] = els.generation.value.split('/').map(Number);
    choose(() => store.state.run.best_policy(trial, generation), `generation ${generation} (trial ${trial + 1})`);
  });
  els.copy.addEventListener('click', () => choose(() => store.state.shown.policy.clone(), 'original', 'original'));
  els.cancel.addEventListener('click', () => els.dialog.close());

  /** The shown predator's name before any comparison exists. */
  function shownLabelAlone() {
    const { shown } = store.state;
    if (shown.kind === 'best' || shown.kind === 'follow') return `generation ${shown.generation} (trial ${shown.trial + 1})`;
    if (shown.kind === 'edited') return 'an edited predator';
    return galleryName(shown.policy.text()) || { link: 'the shared predator', pasted: 'the pasted predator' }[shown.kind] || 'this predator';
  }

  const refreshOpen = () => { els.open.disabled = !store.state.shown.policy; };
  store.on('shown', (detail) => { refreshOpen(); if (!detail.following) record(Boolean(detail.keepFrame)); });
  store.on('compare', () => record());
  store.on('present', () => requestAnimationFrame(relabel));
  store.on('run', () => record(true));
  refreshOpen();

  return {
    /** One animation frame: both episodes move on together; in presentation mode they loop. */
    tick(dt, now) {
      if (!c.replays[0]) return;
      if (c.playing && !atEnd()) {
        c.clock += (dt / 1000) * Number(els.speed.value);
        while (c.clock >= 1 && !atEnd()) { c.frame += 1; c.clock -= 1; c.needsDraw = true; }
        if (atEnd()) update();
      } else if (c.playing && store.state.present) {
        if (!c.holdUntil) c.holdUntil = now + HOLD_MS;
        else if (now >= c.holdUntil) { c.holdUntil = 0; c.frame = 0; c.clock = 0; c.needsDraw = true; update(); }
      }
      // After a capture the flash animates, a step at a time (www/motion.js).
      const flashAt = flashClock(c.replays.some((r) => r.captured_at() !== undefined && r.frame(c.frame).last), now);
      if (!c.needsDraw && flashAt === c.flashAt) return;
      c.flashAt = flashAt;
      try {
        const options = {
          zones: els.zones.checked, predator_sensors: els.predatorSensors.checked, prey_sensors: els.preySensors.checked,
          now_ms: flashAt, text_scale: textScale(1.85),
        };
        c.replays.forEach((r, i) => views[i].draw(r, c.frame, options));
      } catch (e) {
        notify(e.message ?? String(e));
      }
      if (c.needsDraw) readouts();
      c.needsDraw = false;
    },
  };
}
