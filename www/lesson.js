// lesson.js: the guided tour of the paper (the Lesson button, `&lesson=N` in a link). Its texts are www/lesson.json,
// one file a teacher can read as a script; each step sets the page up (the predator shown and its start, the one
// compared with it, the panels open, Step or Start pressed) and points at the part it is about. Next/Back by button
// or the arrow keys, Esc leaves; the step is a labelled region that takes the focus, so a screen reader reads it.
import { el } from './dom.js';
import { paperNote } from './gallery-panel.js';
import { splitLessonLink } from './lesson-link.js';

const $ = (id) => document.getElementById(id);

/** Builds the tour's panel and its Lesson button (beside Present); returns their elements. */
function build() {
  const open = el('button', { type: 'button', id: 'lesson-open', 'aria-describedby': 'lesson-open-help' }, 'Lesson');
  const help = el('span', { id: 'lesson-open-help', className: 'visually-hidden' }, 'A guided tour of the paper, step by step');
  $('present').before(open, help);

  const count = el('p', { id: 'lesson-count', className: 'lesson-count' });
  const title = el('h2', { id: 'lesson-title' });
  const text = el('div', { id: 'lesson-text', className: 'lesson-text' });
  const said = el('blockquote');
  const source = el('figcaption');
  const button = (id, label, keys) => el('button', { type: 'button', id, 'aria-keyshortcuts': keys }, label);
  const back = button('lesson-back', 'Back', 'ArrowLeft');
  const next = button('lesson-next', 'Next', 'ArrowRight');
  next.classList.add('primary');
  const close = button('lesson-close', 'Leave the lesson', 'Escape');
  const panel = el('section', { id: 'lesson', className: 'lesson', tabIndex: -1, 'aria-labelledby': 'lesson-count lesson-title', hidden: true },
    count, title, text,
    el('figure', { className: 'lesson-quote' }, said, source),
    el('div', { className: 'buttons lesson-buttons' }, back, next, close));
  $('main').before(panel);
  return { open, panel, count, title, text, said, source, back, next, close };
}

/** Whether a key pressed on `target` belongs to it (typing, choosing, a slider, the policy table's arrows). */
function ownsArrows(target) {
  return target instanceof HTMLElement
    && Boolean(target.closest('input, select, textarea, table, [role="grid"], [role="slider"], dialog, [contenteditable="true"]'));
}

/**
 * Wires the tour to `store`; `ui` holds notify, announce, the replay (valid starts, following), the saved run (a
 * resume offer waiting means no run is started) and `gallery` (a promise of the paper's predators, or null).
 * Returns `{ open(step) }`.
 */
export async function createLesson(wasm, store, ui) {
  const { actions } = store;
  const els = build();
  let script = null;
  try {
    const response = await fetch(new URL('./lesson.json', import.meta.url));
    if (!response.ok) throw new Error(`${response.status} ${response.statusText}`);
    script = await response.json();
  } catch (e) {
    els.open.disabled = true;
    els.open.title = `The lesson could not be loaded (${e.message ?? e}).`;
  }
  const gallery = await ui.gallery;
  const steps = script?.steps ?? [];
  /** The element pointed at now. */
  let pointed = null;

  /** The paper's predator of `generation` (owned), or null without the gallery. */
  function paperPredator(generation) {
    const p = gallery?.predators.find((q) => q.generation === generation);
    return p ? { policy: wasm.Policy.parse(p.chromosome), p } : null;
  }

  /** Shows the paper's predator of `generation` from fixed start `start`; false when there is no gallery. */
  function showPaper(generation, start) {
    const found = paperPredator(generation);
    if (!found) return false;
    const note = paperNote(found.p.chromosome);
    actions.showOwn('gallery', found.policy, ui.replay.validStart({ fixed: start }), note);
    return true;
  }

  /** Follows the evolution (the latest generation's best). */
  function follow() {
    actions.endCompare();
    if (!store.state.following) {
      actions.setFollowing(true);
      ui.replay.followNext();
    }
  }

  /** Does what step `s` sets up. */
  function setUp(s) {
    const setup = s.setup ?? {};
    const { predator, versus, start = 1 } = setup;
    if (!versus) actions.endCompare();
    if (predator === 'follow' || !(predator?.gallery !== undefined && showPaper(predator.gallery, start))) follow();
    if (versus?.gallery !== undefined) {
      const other = paperPredator(versus.gallery);
      if (other && store.state.shown.policy) actions.compareWith(other.policy, '');
    }
    if (setup.zones !== undefined) {
      const zones = $('show-zones');
      if (zones.checked !== setup.zones) { zones.checked = setup.zones; zones.dispatchEvent(new Event('change')); }
    }
    for (const id of setup.open ?? []) { const d = $(id); if (d) d.open = true; }
    const { run, running } = store.state;
    const offered = ui.saved?.offered?.();
    const st = run.status();
    if (setup.run === 'step' && !offered && !running && !st.done && st.latest_generation === undefined) actions.requestStep();
    if (setup.run === 'start' && !offered && !running && !st.done && !st.loaded) actions.setRunning(true);
  }

  /** Points at the first of `selectors` that is on the page (not hidden), scrolling it into view. */
  function point(selectors) {
    pointed?.classList.remove('lesson-point');
    pointed = null;
    for (const sel of selectors ?? []) {
      const found = document.querySelector(sel);
      if (found && found.getClientRects().length > 0) { pointed = found; break; }
    }
    if (!pointed) return;
    pointed.classList.add('lesson-point');
    // In presentation mode everything is on screen already.
    // At once (a smooth scroll would still be moving as the step is read); the margins keep it clear of the sticky
    // toolbar and, on a narrow screen, of the tour's sheet (style.css).
    if (!store.state.present) pointed.scrollIntoView({ block: 'nearest' });
  }

  /** Shows step `n` (1-based) of the open tour. */
  function render() {
    const n = store.state.lesson;
    document.body.classList.toggle('in-lesson', n > 0);
    els.panel.hidden = n === 0;
    els.open.setAttribute('aria-pressed', String(n > 0));
    if (n === 0) {
      pointed?.classList.remove('lesson-point');
      pointed = null;
      return;
    }
    const s = steps[n - 1];
    els.count.textContent = `Lesson, step ${n} of ${steps.length}:`;
    els.title.textContent = s.title;
    els.text.replaceChildren(...s.text.map((t) => el('p', {}, t)));
    els.said.textContent = `“${s.quote}”`;
    els.source.textContent = `The paper, ${s.section}`;
    els.back.disabled = n === 1;
    els.next.disabled = n === steps.length;
    try {
      setUp(s);
    } catch (e) {
      ui.notify(`This step of the lesson could not set the page up: ${e.message ?? e}`);
    }
    // After the page has laid out what the step set up.
    requestAnimationFrame(() => {
      if (store.state.lesson !== n) return;
      point(s.point);
      els.panel.focus({ preventScroll: true });
    });
  }

  /** Opens step `n` (clamped to the tour; a step past its end is said). */
  function open(n) {
    if (!steps.length) return;
    if (n > steps.length) ui.notify(`The lesson has ${steps.length} steps: step ${n} does not exist, so it opens at step ${steps.length}.`);
    actions.setLesson(Math.min(Math.max(1, n), steps.length));
  }
  const go = (delta) => {
    const n = store.state.lesson + delta;
    if (n >= 1 && n <= steps.length) actions.setLesson(n);
  };
  function leave() {
    actions.setLesson(0);
    els.open.focus();
  }

  els.open.addEventListener('click', () => (store.state.lesson ? leave() : open(1)));
  els.back.addEventListener('click', () => go(-1));
  els.next.addEventListener('click', () => go(1));
  els.close.addEventListener('click', leave);
  // Before the page's own shortcuts (www/controls.js), which leave a key another listener took alone: Esc leaves the
  // lesson first (then, pressed again, presentation mode).
  window.addEventListener('keydown', (e) => {
    if (!store.state.lesson || e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    if (document.querySelector('dialog[open]')) return;
    if (e.key === 'Escape') { e.preventDefault(); leave(); return; }
    if ((e.key === 'ArrowRight' || e.key === 'ArrowLeft') && !ownsArrows(e.target)) {
      e.preventDefault();
      go(e.key === 'ArrowRight' ? 1 : -1);
    }
  }, true);
  store.on('lesson', render);

  /** A link opened in the address bar of the open page may name a step too. */
  window.addEventListener('hashchange', () => {
    const { step, error } = splitLessonLink(location.hash);
    if (error) ui.notify(error);
    if (step) open(step);
  });

  return { open, steps: () => steps.length };
}
