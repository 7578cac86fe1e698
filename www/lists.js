// lists.js: the replay's choices (trial, generation, start), kept up with the run and with what the arena shows;
// choosing from them asks the store to show that predator. A trial and a start are lists; a generation is a number,
// typed or set with a slider (a run may have 100,000 of them: a list of every one was a long task to build and to
// keep in step), with the paper's generations beside it as quick choices.

const $ = (id) => document.getElementById(id);
const els = {
  trial: $('replay-trial'), generation: $('replay-generation'), slider: $('replay-generation-slider'),
  range: $('replay-generation-range'), paper: $('replay-generation-paper'), paperGroup: $('replay-generation-paper-group'),
  start: $('replay-start'),
};

/**
 * Wires the choices to `store`; `worldFor(trial)` gives a trial's world (for its fixed starts) and `choose(trial,
 * generation, start)` shows a generation's best. Returns `{ refresh(force), sync(), chosenStart(trial) }`.
 */
export function createLists(wasm, store, { worldFor, choose, chooseStart }) {
  const paper = [...wasm.constants().paper_generations];
  /** What each choice was last built from, so it is rebuilt only when that changes. */
  const built = { trial: '', paper: '', generation: '', start: '' };
  /** Generations recorded in the chosen trial: the generation is one of 0 … count - 1. */
  let count = 0;

  /** Whether a person is choosing a trial or a generation (the choices do not change under them then). */
  const choosing = () => [els.trial, els.generation, els.slider].includes(document.activeElement);

  /**
   * Brings the choices up to date with the run. Each is rebuilt only when it changed; a running evolution only
   * moves the generation's upper end. The paper's generations the trial has are offered first, as buttons.
   */
  function refresh(force = false) {
    const { run, runId, shown } = store.state;
    const trials = run.status().trials_started;
    const trial = Math.min(Number(els.trial.value || shown.trial || 0), Math.max(trials - 1, 0));
    const n = run.history_len(trial);
    const fixed = worldFor(trial).fixed_count();
    if (force) for (const k of Object.keys(built)) built[k] = '';
    if (!force && choosing()) return;
    const keys = {
      trial: `${runId}/${trials}/${trial}`,
      paper: `${runId}/${trial}/${paper.filter((g) => g < n).length}`,
      generation: `${runId}/${trial}/${n}`,
      start: `${runId}/${trial}/${fixed}`,
    };
    if (keys.trial !== built.trial) {
      fill(els.trial, Array.from({ length: Math.max(trials, 1) }, (_, k) => [String(k), `${k + 1} (seed ${run.trial_seed(k)})`]), String(trial));
    }
    if (keys.paper !== built.paper) {
      els.paper.replaceChildren(...paper.filter((g) => g < n).map((g) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = String(g);
        b.dataset.generation = String(g);
        b.setAttribute('aria-pressed', 'false');
        return b;
      }));
      els.paperGroup.hidden = els.paper.children.length === 0;
    }
    if (keys.generation !== built.generation) {
      const selected = shown.generation >= 0 && shown.trial === trial ? shown.generation : Number(els.generation.value);
      setCount(n, selected);
    }
    if (keys.start !== built.start) {
      const starts = Array.from({ length: fixed }, (_, i) => [String(i + 1), `fixed ${i + 1}`]);
      starts.push(['random', 'random']);
      fill(els.start, starts, shown.start.fixed ? String(shown.start.fixed) : 'random');
    }
    Object.assign(built, keys);
  }

  /** The generation's range becomes 0 … n - 1, showing `selected` (or the nearest there is). */
  function setCount(n, selected) {
    count = n;
    const last = String(Math.max(n - 1, 0));
    for (const el of [els.generation, els.slider]) {
      el.max = last;
      el.disabled = n === 0;
    }
    els.range.textContent = n === 0 ? 'none recorded yet' : `0 to ${n - 1}`;
    if (n === 0) { els.generation.value = ''; els.slider.value = '0'; return; }
    show(Number.isFinite(selected) ? selected : 0);
  }

  /** Shows `generation` (clamped to the trial's) in the number, the slider and the paper's buttons. */
  function show(generation) {
    const g = String(Math.min(Math.max(Math.round(generation), 0), Math.max(count - 1, 0)));
    if (els.generation.value !== g) els.generation.value = g;
    if (els.slider.value !== g) els.slider.value = g;
    for (const b of els.paper.children) b.setAttribute('aria-pressed', String(b.dataset.generation === g));
  }

/** Replaces a select's options, keeping `selected` if present. */
  function fill(select, options, selected) {
    const current = select.value;
    select.replaceChildren(...options.map(([value, text]) => new Option(text, value)));
    const want = options.some(([value]) => value === selected) ? selected : current;
    if (options.some(([value]) => value === want) && select.value !== want) select.value = want;
  }

  /** Keeps the choices showing what the arena shows. */
  function sync() {
    const { shown } = store.state;
    if (choosing()) return;
    if ([...els.trial.options].some((o) => o.value === String(shown.trial))) els.trial.value = String(shown.trial);
    if (shown.generation >= 0 && shown.generation < count) show(shown.generation);
    if (shown.start.fixed && els.start.options.length > shown.start.fixed) els.start.value = String(shown.start.fixed);
  }

  /** The start chosen in the start list (a random one is drawn anew each time). */
  function chosenStart(trial) {
    const value = els.start.value;
    if (value === 'random' || worldFor(trial).fixed_count() === 0) return { random: (Math.random() * 2 ** 32) >>> 0 };
    return { fixed: Number(value) || 1 };
  }

  /** The generation and trial chosen (null while there is none); a number out of range is brought into it. */
  function chosen() {
    const trial = Number(els.trial.value || 0);
    const typed = els.generation.value.trim();
    if (count === 0 || typed === '' || !Number.isFinite(Number(typed))) return null;
    show(Number(typed));
    return { trial, generation: Number(els.generation.value) };
  }

  /** Shows the chosen generation's best. */
  function chooseGeneration() {
    const c = chosen();
    if (c) choose(c.trial, c.generation, chosenStart(c.trial));
    else if (count > 0) show(Math.max(store.state.shown.generation, 0));
  }

  els.trial.addEventListener('change', () => {
    refresh(true);
    const c = chosen();
    if (c) choose(c.trial, c.generation, chosenStart(c.trial));
  });
  // Enter chooses the generation typed even when it is the one shown (to stop following the evolution); the change
  // that Enter then fires, for the same number, is not a second choice.
  let entered = null;
  els.generation.addEventListener('input', () => { entered = null; });
  els.generation.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter') return;
    chooseGeneration();
    entered = els.generation.value;
  });
  els.generation.addEventListener('change', () => {
    const again = entered !== null && entered === els.generation.value;
    entered = null;
    if (!again) chooseGeneration();
  });
  // Dragged, the number follows the slider; the replay changes where it is let go (each key press is one change).
  els.slider.addEventListener('input', () => { els.generation.value = els.slider.value; });
  els.slider.addEventListener('change', chooseGeneration);
  els.paper.addEventListener('click', (e) => {
    const b = e.target.closest('button[data-generation]');
    if (!b) return;
    els.generation.value = b.dataset.generation;
    chooseGeneration();
  });
  els.start.addEventListener('change', () => {
    const c = chosen();
    chooseStart(c, chosenStart(store.state.shown.trial));
  });
  // Brought up to date as a person starts to choose (not while they do: it would change under them).
  for (const el of [els.generation, els.slider, els.trial]) el.addEventListener('focus', () => refresh(true));

  return { refresh, sync, chosenStart };
}
