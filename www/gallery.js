// gallery.js: the paper's predators (the best of generations 1, 50, 130, 270 and 300 of seed 1, trial 1), one click
// each to watch. Their chromosomes come from www/gallery.json, which `cga gallery` writes (see README).

const $ = (id) => document.getElementById(id);

/**
 * Loads the gallery and wires its buttons to `store`; `ui` holds notify and the replay (for a valid start).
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
      const note = `The paper's generation ${p.generation}: the best predator of generation ${p.generation} of seed ${data.seed}, trial ${data.trial}`;
      store.actions.showOwn('gallery', policy, ui.replay.validStart({ fixed: 1 }), note);
    });
    return b;
  });
  $('gallery-buttons').replaceChildren(...buttons);
  box.hidden = false;
  return data;
}
