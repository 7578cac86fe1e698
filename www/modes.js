// modes.js: what a run can evolve, by the core's names for it (constants().modes: src/cga/coevolution.rs's Mode, the one
// spelling links' mode= and the CLI's --mode share), in the order the page offers them.
import init, { constants } from '../pkg/predator_cga.js';

await init();
const [predator, prey, coevolve] = constants().modes;

/** The modes: MODE.predator (the paper's experiment), MODE.prey (against a fixed predator), MODE.coevolve. */
export const MODE = Object.freeze({ predator, prey, coevolve });
/** Every mode's name, in the order of the page's "What evolves" choice. */
export const MODE_NAMES = Object.freeze([predator, prey, coevolve]);
