// lists.js: the replay's three lists (trial, generation, start), kept up with the run and with what the arena shows;
// choosing from them asks the store to show that predator.

const $ = (id) => document.getElementById(id);
const els = { trial: $('replay-trial'), generation: $('replay-generation'), start: $('replay-start') };

/**
 * Wires the lists to `store`; `worldFor(trial)` gives a trial's world (for its fixed starts) and `choose(trial,
 * generation, start)` shows a generation's best. Returns `{ refresh(force), sync(), chosenStart(trial) }`.
 */
export function createLists(wasm, store, { worldFor, choose, chooseStart }) {
  const paper = [...wasm.paper_generations()];
  /** What each list was last built from, so it is rebuilt only when that changes. */
  const built = { trial: '', paper: '', generation: '', start: '' };

  /**
   * Brings the lists up to date with the run. Each is rebuilt only when it changed, and the list of every
   * generation only grows as the run goes on (new generations are appended), so a running evolution costs a few
   * new options a second, not hundreds. The paper's four generations come first, in a group of their own.
   */
  function refresh(force = false) {
    const { run, runId, shown } = store.state;
    const trials = run.status().trials_started;
    const trial = Math.min(Number(els.trial.value || shown.trial || 0), Math.max(trials - 1, 0));
    const n = run.history_len(trial);
    const fixed = worldFor(trial).fixed_count();
    if (force) for (const k of Object.keys(built)) built[k] = '';
    // Not while a person is choosing from a list: it would change under them.
    if (!force && (document.activeElement === els.generation || document.activeElement === els.trial)) return;
    const keys = {
      trial: `${runId}/${trials}/${trial}`,
      paper: `${runId}/${trial}/${paper.filter((g) => g < n).length}`,
      generation: `${runId}/${trial}/${n}`,
      start: `${runId}/${trial}/${fixed}`,
    };
    if (keys.trial !== built.trial) {
      fill(els.trial, Array.from({ length: Math.max(trials, 1) }, (_, k) => [String(k), `${k + 1} (seed ${run.trial_seed(k)})`]), String(trial));
    }
    if (keys.generation !== built.generation || keys.paper !== built.paper) {
      const selected = shown.generation >= 0 && shown.trial === trial ? String(shown.generation) : els.generation.value;
      fillGenerations(n, keys.paper === built.paper && built.generation.startsWith(`${runId}/${trial}/`), selected);
      els.generation.disabled = n === 0;
    }
    if (keys.start !== built.start) {
      const starts = Array.from({ length: fixed }, (_, i) => [String(i + 1), `fixed ${i + 1}`]);
      starts.push(['random', 'random']);
      fill(els.start, starts, shown.start.fixed ? String(shown.start.fixed) : 'random');
    }
    Object.assign(built, keys);
  }

  /** The generation list: the paper's generations in one group, every generation in order in another. */
  function fillGenerations(n, grow, selected) {
    const select = els.generation;
    if (n === 0) { select.replaceChildren(new Option('none yet', '')); return; }
    let all = select.querySelector('optgroup[data-group="all"]');
    if (!grow || !all) {
      const groups = [];
      const ours = paper.filter((g) => g < n);
      if (ours.length) {
        const group = document.createElement('optgroup');
        group.label = 'Described in the paper';
        group.dataset.group = 'paper';
        group.append(...ours.map((g) => new Option(`${g} (paper)`, String(g))));
        groups.push(group);
      }
      all = document.createElement('optgroup');
      all.label = 'Every generation';
      all.dataset.group = 'all';
      groups.push(all);
      select.replaceChildren(...groups);
    }
    const have = all.children.length;
    all.append(...Array.from({ length: Math.max(0, n - have) }, (_, i) => new Option(String(have + i), String(have + i))));
    if ([...select.options].some((o) => o.value === selected) && select.value !== selected) select.value = selected;
  }

  /** Replaces a select's options, keeping `selected` if present. */
  function fill(select, options, selected) {
    const current = select.value;
    select.replaceChildren(...options.map(([value, text]) => new Option(text, value)));
    const want = options.some(([value]) => value === selected) ? selected : current;
    if (options.some(([value]) => value === want) && select.value !== want) select.value = want;
  }

  /** Keeps the lists showing what the arena shows. */
  function sync() {
    const { shown } = store.state;
    if (document.activeElement === els.trial || document.activeElement === els.generation) return;
    if ([...els.trial.options].some((o) => o.value === String(shown.trial))) els.trial.value = String(shown.trial);
    if (shown.generation >= 0 && [...els.generation.options].some((o) => o.value === String(shown.generation))) {
      els.generation.value = String(shown.generation);
    }
    if (shown.start.fixed && els.start.options.length > shown.start.fixed) els.start.value = String(shown.start.fixed);
  }

  /** The start chosen in the start list (a random one is drawn anew each time). */
  function chosenStart(trial) {
    const value = els.start.value;
    if (value === 'random' || worldFor(trial).fixed_count() === 0) return { random: (Math.random() * 2 ** 32) >>> 0 };
    return { fixed: Number(value) || 1 };
  }

  /** The generation and trial chosen in the lists (null while there is none). */
  function chosen() {
    const trial = Number(els.trial.value || 0);
    if (els.generation.value === '') return null;
    const generation = Number(els.generation.value);
    return Number.isFinite(generation) ? { trial, generation } : null;
  }

  els.trial.addEventListener('change', () => {
    refresh(true);
    const c = chosen();
    if (c) choose(c.trial, c.generation, chosenStart(c.trial));
  });
  els.generation.addEventListener('change', () => {
    const c = chosen();
    if (c) choose(c.trial, c.generation, chosenStart(c.trial));
  });
  els.start.addEventListener('change', () => {
    const c = chosen();
    chooseStart(c, chosenStart(store.state.shown.trial));
  });
  for (const el of [els.generation, els.trial]) el.addEventListener('focus', () => refresh());

  return { refresh, sync, chosenStart };
}
