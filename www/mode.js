// mode.js: beyond the paper (docs/model.md section 10): what a run evolves, chosen in the page: the predator (the
// paper's experiment, the default), the prey against a chosen predator (one of the paper's from the gallery, a link's,
// or the current run's best), or predator and prey together. Changing it starts a new run (asking before one in
// progress is lost). Also the evolved prey's policy table: rows its sectors, columns its distance bands, the states
// that never occur greyed and explained, editable like the predator's.
import { MODE, MODE_NAMES } from './modes.js';
import { gallerySettled, paperNote } from './gallery-panel.js';
import { createPolicyTable } from './policy.js';

const $ = (id) => document.getElementById(id);

/** The prey's movements (Table 1, prey column: 001 is Wait): arrow glyphs, short words, colour kinds. */
const PREY_GLYPHS = ['↑', '•', '↗', '↖', '↻', '↺', '↘', '↙'];
const PREY_SHORT = ['Fwd', 'Wait', 'R-Fwd', 'L-Fwd', 'Rot R', 'Rot L', 'Bk R', 'Bk L'];
const PREY_KINDS = ['fwd', 'wait', 'fwd', 'fwd', 'rot', 'rot', 'back', 'back'];

/** Why a prey state never occurs ('' when it does): see src/world/prey_perception.rs. */
function unreachable(state) {
  if (state >= 1 && state <= 7) return 'sector "nothing" means nothing is sensed, so it has no distance band';
  if (state >= 57) return 'an antenna only touches what is nearer than 10, so it is never in a farther band';
  return '';
}

/** What each mode is called, for notes and messages. */
const MODE_WORDS = {
  [MODE.predator]: 'the predator evolves against the rule prey (the paper)',
  [MODE.prey]: 'the prey evolves against a fixed predator',
  [MODE.coevolve]: 'predator and prey evolve together',
};

/**
 * Wires the mode choice and the prey's table to `store`; `ui` holds notify, announce, names, mayDiscard (asks before a
 * run in progress is lost), say and clear (the saved run). Returns the prey table (for the replay).
 */
export function createMode(wasm, store, ui) {
  const { actions } = store;
  const els = {
    mode: $('mode'), details: $('mode-details'), against: $('mode-against'), note: $('mode-note'),
    panel: $('prey-panel'), origin: $('prey-origin'), table: $('prey-table'), visitsSource: $('visits-source'),
  };
  /** The predators to evolve the prey against: value → { label, digits() }. */
  const choices = new Map();
  /** The latest predator a link opened, as 64 digits. */
  let linkPredator = null;

  function option(value, label, digits) {
    choices.set(value, { label, digits });
    let o = [...els.against.options].find((x) => x.value === value);
    if (!o) { o = new Option(label, value); els.against.append(o); }
    o.textContent = label;
  }

  /** The latest best of the last predator run (kept when a prey run replaces it), as 64 digits. */
  let predatorBest = null;
  function keepPredatorBest() {
    const { run } = store.state;
    const st = run.status();
    if (st.mode !== MODE.predator || st.latest_trial === undefined) return;
    const p = run.predator_of(st.latest_trial, st.latest_generation);
    predatorBest = p.text();
    p.free();
  }
  store.on('generations', keepPredatorBest);
  store.on('run', keepPredatorBest);
  option('best', "The predator run's best so far", () => predatorBest);

  // The paper's predators (www/gallery.json), the default: the best of generation 300.
  (async () => {
    let data;
    try {
      const response = await fetch(new URL('./gallery.json', import.meta.url));
      if (!response.ok) return;
      data = await response.json();
    } catch {
      return; // no gallery: the other choices remain
    }
    // In a group of their own, so each option is short enough to read whole in the list ("Generation 300").
    const group = document.createElement('optgroup');
    group.label = `The paper's predators (seed ${data.seed}, trial ${data.trial})`;
    for (const p of [...data.predators].reverse()) {
      const value = `gallery-${p.generation}`;
      choices.set(value, { label: `The paper's generation ${p.generation} (seed ${data.seed}, trial ${data.trial})`, digits: () => p.chromosome });
      group.append(new Option(`Generation ${p.generation}`, value));
    }
    els.against.prepend(group);
    els.against.value = `gallery-${data.predators[data.predators.length - 1].generation}`;
    render();
  })();

  /** Remembers a link's predator as a choice. */
  store.on('shown', () => {
    const { shown } = store.state;
    if (shown.kind === 'link' && shown.policy) {
      linkPredator = shown.policy.text();
      option('link', 'The predator of the link', () => linkPredator);
    }
  });


  /** Starts a new run of `kind` (against the chosen predator for prey), asking first if a run would be lost. */
  async function choose(kind) {
    let against = null;
    let from = '';
    if (kind === MODE.prey) {
      const choice = choices.get(els.against.value);
      against = choice?.digits() ?? null;
      if (!against) {
        ui.notify('There is no such predator yet: evolve the predator first (or choose one of the paper\'s).');
        render();
        return;
      }
      from = choice.label.replace(/^The /, 'the ');
    }
    const { mode } = store.state;
    if (kind === mode.kind && against === mode.against) return;
    if (!(await ui.mayDiscard('Changing what evolves starts a new run.'))) { render(); return; }
    actions.setMode({ kind, against, from });
    try {
      actions.newRun();
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return;
    }
    ui.clear();
    ui.say(`A new run is ready: ${MODE_WORDS[kind]}. Press Start.`);
  }

  // The choices are in the core's order of the modes, and take its names.
  [...els.mode.options].forEach((option, i) => { option.value = MODE_NAMES[i]; });
  els.mode.addEventListener('change', () => choose(els.mode.value));
  els.against.addEventListener('change', () => { if (els.mode.value === MODE.prey) choose(MODE.prey); });

  /** Shows the store's mode in the controls. */
  function render() {
    const { mode } = store.state;
    els.mode.value = mode.kind;
    // Beyond the paper the line under the toolbar says what runs (the paper's view keeps its layout).
    els.details.hidden = mode.kind === MODE.predator;
    if (mode.kind === MODE.prey) {
      // The run's predator may be none of the listed ones (a link's, a resumed run's): it is listed as its own.
      const listed = [...choices.entries()].find(([value, c]) => value !== 'best' && c.digits() === mode.against);
      if (listed) els.against.value = listed[0];
      else {
        option('run', `This run's predator (from ${mode.from || 'the run'})`, () => mode.against);
        els.against.value = 'run';
      }
      // Named, not spelled out: its 64 digits are in the predator's table and behind Copy chromosome.
      const named = paperNote(mode.against);
      els.note.textContent = `The prey evolve against ${named ? named.replace(/^The/, 'the') : mode.from || 'this predator'}.`;
    } else {
      els.note.textContent = mode.kind === MODE.coevolve
        ? 'Two populations of the same size: each generation the predators face the prey\'s last champion and the prey face the predators\' last; Figure 5 shows both populations, and the matrix beside it (under it on a narrow screen) pits every 10th generation\'s champions against each other.'
        : 'The paper\'s experiment: predators evolve against the rule prey.';
    }
    document.body.dataset.mode = mode.kind;
    els.against.closest('.mode-against').hidden = mode.kind !== MODE.prey;
  }
  store.on('mode', render);
  store.on('run', render);
  // The note names the paper's predators once the gallery has loaded.
  gallerySettled.then(render);
  render();

  // The evolved prey's table.
  const { prey_sectors: sectors, prey_bands: bands } = wasm.constants();
  const names = { sectors, bands };
  const table = createPolicyTable(els.table, names.sectors, ui.names.preyActions, (state, step, code) => {
    try {
      actions.edit(state, step, code, 'prey');
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return;
    }
    ui.announce(`Prey state ${state} now does ${ui.names.preyActions[store.state.shown.prey.action(state)]}.`);
  }, {
    columns: names.bands, rowWord: 'nearest in', columnWord: 'at distance', corner: 'nearest ↓ distance →',
    glyphs: PREY_GLYPHS, short: PREY_SHORT, kinds: PREY_KINDS, idPrefix: 'prey-cell-', unreachable, what: 'evolved prey',
  });

  /** Where the shown pair's prey (which it must have) comes from, in words: "the prey champion of generation 5 (trial 1)". */
  function preyFrom(shown) {
    if (shown.preyNote) return shown.preyNote;
    switch (shown.kind) {
      case 'follow': case 'best':
        return `${store.state.run.status().mode === MODE.coevolve ? 'the prey champion' : 'the best prey'} of generation ${shown.generation} (trial ${shown.trial + 1})`;
      case 'edited': return 'the prey, edited by hand';
      case 'link': return 'the prey shared by the link';
      default: return 'the prey of the pair chosen';
    }
  }

  return {
    /** Shows the prey of the shown pair (borrowed from the store) with its visits in `player`'s episode or over `world`'s fixed starts. */
    show(shown, player, world) {
      els.panel.hidden = !shown.prey;
      if (!shown.prey) return;
      const replay = player.replay();
      let visits = new Uint32Array(64);
      if (replay && !player.still()) {
        visits = els.visitsSource.value === 'fixed' && world.fixed_count() > 0
          ? world.fixed_visits(shown.policy, shown.prey.text(), true) : replay.visits(true);
      }
      table.show(shown.prey.blocks(), visits, store.editedCells('prey'));
      table.light(player.preyState());
      const where = preyFrom(shown);
      els.origin.textContent = `${where[0].toUpperCase()}${where.slice(1)}: ${shown.prey.text()}.`;
    },
    light: (state) => table.light(state),
    preyFrom,
  };
}
