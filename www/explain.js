// explain.js: what the states mean, on demand: the key to the perception zones (drawn by the arena views when
// "Show perception zones" is ticked) and the prey's rule in plain words, with the hazard distance of the run shown.

const $ = (id) => document.getElementById(id);
const els = { zones: $('show-zones'), key: $('zones-key'), rule: $('prey-rule-text') };

/** Wires the zones' key and the prey's rule to `store`; `ui.names.preyActions` are the prey's movement names. */
export function createExplain(store, ui) {
  const moves = ui.names.preyActions.filter((_, code) => code !== 1); // every movement but Wait (001)

  /** The prey's rule (docs/model.md section 5) for the run's `prey_hazard`. */
  function rule() {
    const params = store.state.run.params();
    const hazard = params.get('prey_hazard');
    params.free();
    els.rule.textContent = `The prey is not evolved: it follows a fixed rule. Each step it takes the nearest of its eight
      readings (six SONARs and two antennas), a wall or the predator alike, since it cannot tell them apart. If that is
      ${hazard} units away or more (the prey hazard distance of this run), it waits where it is. If it is nearer, it
      flees: it guesses that the hazard is at that distance along the sensor that fired (the × in the arena), and of its
      seven movements other than waiting that stay inside the walls it makes the one that ends farthest from that guess.
      When two end equally far (within a billionth of a unit, as a left and a right move often do when the hazard is
      beside it), it makes the one that leaves it facing most directly away from the hazard, and if they are still
      equal, the first in this order: ${moves.join(', ')}. A fleeing prey never waits, so a cornered prey turns away
      instead of freezing.`.replace(/\s+/g, ' ');
  }

  els.zones.addEventListener('change', () => { els.key.hidden = !els.zones.checked; });
  els.key.hidden = !els.zones.checked;
  store.on('run', rule);
  rule();
}
