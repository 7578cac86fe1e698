// words.js: the paper's situation names (Table 2: `near_right`, `medium_front`, …) in words a student knows, for the
// policy table's headings and the replay's read-out. The core keeps the paper's names (the CLI and the files use
// them); the page says them plainly.

/** Table 2's names, plainly. */
const PLAIN = {
  none: 'nothing',
  near_right: 'near, on the right',
  far_right: 'far, on the right',
  near_left: 'near, on the left',
  far_left: 'far, on the left',
  near_front: 'near, in front',
  medium_front: 'medium distance, in front',
  far_ahead: 'far ahead',
};

/** The situation names `names` (the core's, in Table 2's order) in plain words; a name not known stays as it is. */
export const plainSituations = (names) => [...names].map((n) => PLAIN[n] ?? n.replaceAll('_', ' '));
