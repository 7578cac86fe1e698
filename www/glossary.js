// glossary.js: the words the page cannot avoid (generation, trial, fixed start positions, champion, fingerprint,
// CIAO, cyclic genetic algorithm, state, fitness, capture rate, the fittest), each defined once in the panel "Words used on this
// page", and reached from where the word first appears: that word becomes a link to its definition, which opens the
// panel and takes the focus (a definition a keyboard, a screen reader and a touch screen all reach; no hover tooltip).

import { el } from './dom.js';

/** [id, term, definition, where it first appears (a CSS selector whose text holds the word), the word there]. */
export const TERMS = [
  ['cyclic', 'Cyclic genetic algorithm (CGA)',
    'A way for a computer to breed better control programs, as living things evolve: the fitter programs of a population are more often chosen as parents, their chromosomes are mixed (crossover) and a few bits flipped (mutation). Cyclic: each block of the chromosome is a move the robot repeats as long as its situation stays the same, a loop in the program.',
    '.subtitle', 'cyclic genetic algorithm'],
  ['generation', 'Generation',
    'One round of evolution: all 256 predators chase the prey, then their children make the next generation. Generation 0 is the random start; a run has 300 more.',
    '#replay-help', 'generation'],
  ['trial', 'Trial',
    'One whole run of evolution, from random predators to generation 300. The paper repeated it 5 times, each from its own random numbers, to see that the result is not luck.',
    '#plot-note', 'trial'],
  ['fixed', 'Fixed start positions',
    'Every generation meets 10 new random starting places, so its scores jump around. To compare generations fairly, 100 starting places are drawn once per trial, and every 10th generation all predators also chase from those same places. Figure 5 plots those results.',
    '#plot-note', 'fixed start positions'],
  ['fitness', 'Fitness',
    'How good a predator is: its average score over its chases. A chase scores how much closer than 424 units (the pen\'s diagonal) the predator got to the prey; a capture triples it.',
    '#plot-note', 'fitness'],
  ['capture', 'Capture rate',
    'The share of chases that end with the predator catching the prey (closer than about 19 units): 30% means 3 chases in 10.',
    '#plot-note', 'capture rate'],
  ['fittest', 'Fittest (in the status line)',
    'The one predator (or prey) of the latest generation with the best fitness, on its own 10 starts. The rate before the brackets is the whole population\'s; the one in brackets is the fittest one\'s alone. Fitness also counts how close a predator gets (how far a prey keeps away), so the fittest need not catch (or escape) the most: its rate can be below the population\'s, on only 10 chases.',
    '.status', 'fittest'],
  ['state', 'State (situation)',
    'What the predator knows at one moment: where the nearest obstacle is (8 possibilities) and where the prey is (8). 8 × 8 = 64 states, one row and column of the policy table each.',
    '#policy-help', 'states'],
  ['champion', 'Champion',
    'The best predator (or the best prey) of a generation. In a co-evolution each generation\'s champions are kept, to be pitted against the other side\'s.',
    '#ciao-note', 'champion'],
  ['ciao', 'CIAO matrix',
    'Current Individual against Ancestral Opponents: a chart of how often the champion predator of each generation catches the champion prey of every generation. It shows whether the two sides keep getting better against each other (an arms race).',
    '#ciao-title', 'CIAO matrix'],
  ['fingerprint', 'Fingerprint',
    'A 16-character code made from every result of the run. The same seed and settings always give the same fingerprint, here and in the command-line program, so two people can check they ran exactly the same experiment.',
    '.status .detail', 'fingerprint'],
];

const $ = (id) => document.getElementById(id);

/** Wraps the first `word` in the text of `root` (not inside a link or a control) in a link to `#term-id`; returns it. */
function linkWord(root, word, id) {
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT, {
    acceptNode: (n) => (n.parentElement.closest('a, button, select, code, label, summary') ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT),
  });
  const lower = word.toLowerCase();
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const at = n.textContent.toLowerCase().indexOf(lower);
    if (at < 0) continue;
    const rest = n.splitText(at);
    rest.splitText(word.length);
    const a = el('a', { className: 'term', href: `#term-${id}`, 'aria-describedby': 'glossary-hint' });
    rest.replaceWith(a);
    a.append(rest);
    return a;
  }
  return null;
}

/** Builds the glossary panel (after "About this experiment") and links each term where it first appears. */
export function createGlossary() {
  const panel = el('details', { id: 'glossary', className: 'panel glossary' },
    el('summary', {}, 'Words used on this page'),
    el('p', { id: 'glossary-hint', className: 'visually-hidden' }, 'Opens its meaning in "Words used on this page".'),
    el('dl', { className: 'glossary-list' }, ...TERMS.flatMap(([id, term, definition]) => [
      el('dt', {}, el('dfn', { id: `term-${id}`, tabIndex: -1 }, term)),
      el('dd', {}, definition),
    ])));
  $('about').after(panel);

  /** Opens the glossary at term `id` and gives its definition the focus. */
  function show(id) {
    const dfn = $(`term-${id}`);
    if (!dfn) return;
    panel.open = true;
    dfn.focus({ preventScroll: true });
    dfn.scrollIntoView({ block: 'center' });
  }

  for (const [id, , , where, word] of TERMS) {
    const root = document.querySelector(where);
    const a = root && linkWord(root, word, id);
    // A link, so it works as one (a new tab, a copied address); a click stays on the page without changing its address.
    a?.addEventListener('click', (e) => { e.preventDefault(); show(id); });
  }
  return { show };
}
