// gallery-panel.js: the paper's predators (the best of generations 1, 50, 130, 270 and 300 of seed 1, trial 1), one click
// each to watch. Their chromosomes come from www/gallery.json, which `cga gallery` writes (see README). In the paper's
// mode they chase the rule prey, as in the paper; when the run evolves the prey or co-evolves (docs/model.md section
// 11) they face the prey the arena shows (the run's prey champion of the shown generation, a link's prey), in that
// prey's trial, and the caption says which.

import { MODE } from './modes.js';

const $ = (id) => document.getElementById(id);

/** The gallery once loaded (null until then, or without one). */
let loaded = null;
let settle;
/** Resolves once the gallery has loaded or failed to (for words that name its predators, see paperNote). */
export const gallerySettled = new Promise((resolve) => { settle = resolve; });

/**
 * Words for a predator of the gallery: "The paper's generation 130: the best predator of generation 130 of seed 1,
 * trial 1", or '' for any other chromosome `text` (or before the gallery has loaded). A link to one of the paper's
 * predators is captioned so, as the comparison names it.
 */
export function paperNote(text) {
  const p = loaded?.predators.find((q) => q.chromosome === text);
  return p ? `The paper's generation ${p.generation}: the best predator of generation ${p.generation} of seed ${loaded.seed}, trial ${loaded.trial}` : '';
}

/**
 * The prey a gallery predator faces now: in the paper's mode none (the rule prey); else the prey the arena shows, or
 * while it shows none the run's latest prey champion, or none yet. Returns `{ prey (owned, or null), trial, words }`,
 * `words` naming it for the caption ('' in the paper's mode).
 */
function preyToFace(store, preyFrom) {
  const { run, shown } = store.state;
  const { mode, latest_trial: trial, latest_generation: generation } = run.status();
  if (mode === MODE.predator) return { prey: null, trial: 0, words: '' };
  if (shown.prey) return { prey: shown.prey.clone(), trial: shown.trial, words: preyFrom(shown) };
  if (trial !== undefined) {
    try {
      const prey = run.prey_of(trial, generation);
      if (prey) {
        const what = mode === MODE.coevolve ? 'the prey champion' : 'the best prey';
        return { prey, trial, words: `${what} of generation ${generation} (trial ${trial + 1})` };
      }
    } catch {
      // no prey evaluated yet: the rule prey below
    }
  }
  return { prey: null, trial: 0, words: 'the rule prey (no prey has been evolved yet)' };
}

/**
 * Loads the gallery and wires its buttons to `store`; `ui` holds notify, the replay (for a valid start) and the prey
 * table (whose `preyFrom` names the prey shown).
 * Resolves to the gallery's data ({ seed, trial, predators }), or null when there is none.
 */
export async function createGallery(wasm, store, ui) {
  const box = $('gallery');
  let data;
  try {
    const response = await fetch(new URL('./gallery.json', import.meta.url));
    if (!response.ok) throw new Error(`${response.status} ${response.statusText}`);
    data = await response.json();
  } catch {
    settle();
    return null; // no gallery: the rest of the page works without it
  }
  const buttons = data.predators.map((p) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = `Generation ${p.generation}`;
    b.title = `Fitness ${p.fitness.toFixed(1)} and capture rate ${(100 * p.capture_rate).toFixed(0)}% on its trial's fixed starts`;
    b.addEventListener('click', () => {
      let policy;
      try {
        policy = wasm.Policy.parse(p.chromosome);
      } catch (e) {
        ui.notify(e.message ?? String(e));
        return;
      }
      const { prey, trial, words } = preyToFace(store, ui.preyTable.preyFrom);
      const against = words ? `, against ${words}` : '';
      const note = `${paperNote(p.chromosome)}${against}`;
      store.actions.showOwn('gallery', policy, ui.replay.validStart({ fixed: 1 }, trial), note, prey, trial, words);
    });
    return b;
  });
  $('gallery-buttons').replaceChildren(...buttons);
  loaded = data;
  settle();
  // A link opened before the gallery had loaded (the page's own, at start-up) gets its name now.
  const { shown } = store.state;
  const note = shown.kind === 'link' && !shown.note && shown.policy ? paperNote(shown.policy.text()) : '';
  if (note) {
    store.actions.showOwn('link', shown.policy.clone(), shown.start, note, shown.prey?.clone() ?? null, shown.trial, shown.preyNote ?? '');
  }
  // Beyond the paper the title says whom they face.
  const title = $('gallery-title');
  const paper = `The paper's predators (seed ${data.seed}, trial ${data.trial})`;
  const retitle = () => {
    title.textContent = store.state.run.status().mode === MODE.predator ? `${paper}:` : `${paper}, against the prey shown:`;
  };
  store.on('run', retitle);
  retitle();
  box.hidden = false;
  return data;
}
