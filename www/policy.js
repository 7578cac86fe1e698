// policy.js: the 8×8 policy table: obstacle situations (rows) × target situations (columns), each cell a button with its movement
// (or blank and disabled while there is no predator to show).

/** Arrow glyphs and short words for the predator's movements, by code (Table 1). */
export const GLYPHS = ['↑', '↓', '↗', '↖', '↻', '↺', '↘', '↙'];
export const SHORT = ['Fwd', 'Back', 'R-Fwd', 'L-Fwd', 'Rot R', 'Rot L', 'Bk R', 'Bk L'];
const KIND = ['fwd', 'back', 'fwd', 'fwd', 'rot', 'rot', 'back', 'back'];

/** A situation name with break opportunities after its underscores (it stays the paper's word). */
const breakable = (name) => name.replaceAll('_', '_\u200b');

/**
 * Builds the table in `table`; `onEdit(state, step, code)` changes a cell (step ±1, or code 0-7). The predator's
 * table by default; `options` make another robot's (the evolved prey's, www/mode.js): `columns` (names, the rows'
 * by default), `rowWord`/`columnWord` (for cell names), `corner`, `glyphs`/`short` (by code), `idPrefix` (cell ids),
 * `unreachable(state)` (a reason the state never occurs, or '': its cell is greyed and says why) and `what` (the
 * robot, for names).
 */
export function createPolicyTable(table, situations, actions, onEdit, options = {}) {
  const {
    columns = situations, rowWord = 'obstacle', columnWord = 'target', corner: cornerText = 'obstacle ↓ prey →',
    glyphs = GLYPHS, short = SHORT, kinds = KIND, idPrefix = 'cell-', unreachable = () => '', what = 'predator',
  } = options;
  const head = table.createTHead().insertRow();
  /** The column headings (target situations) and row headings (obstacle situations), lit with the current state. */
  const columnHeads = [];
  const rowHeads = [];
  const corner = document.createElement('th');
  corner.className = 'corner';
  corner.textContent = cornerText;
  head.append(corner);
  for (const name of columns) {
    const th = document.createElement('th');
    th.scope = 'col';
    // In a span so narrow screens can turn it upright (see style.css).
    const text = document.createElement('span');
    text.textContent = breakable(name);
    th.append(text);
    head.append(th);
    columnHeads.push(th);
  }
  const body = table.createTBody();
  const cells = [];
  for (let o = 0; o < 8; o++) {
    const row = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = breakable(situations[o]);
    row.append(th);
    rowHeads.push(th);
    for (let t = 0; t < 8; t++) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'cell';
      button.id = `${idPrefix}${8 * o + t}`;
      if (unreachable(8 * o + t)) button.classList.add('unreachable');
      button.dataset.state = String(8 * o + t);
      button.tabIndex = o === 0 && t === 0 ? 0 : -1;
      const glyph = document.createElement('span');
      glyph.className = 'glyph';
      glyph.setAttribute('aria-hidden', 'true');
      const word = document.createElement('span');
      word.className = 'word';
      word.setAttribute('aria-hidden', 'true');
      button.append(glyph, word);
      row.insertCell().append(button);
      cells.push({ button, glyph, word, code: -2, visits: -1 }); // -2: not drawn yet (-1 is blank)
    }
  }
  // A key to the arrows, for narrow screens where the cells show the arrow only (the cells' names say it in full).
  const key = document.createElement('p');
  key.className = 'glyph-key';
  key.setAttribute('aria-hidden', 'true');
  key.append(...glyphs.map((g, code) => {
    const item = document.createElement('span');
    item.className = `key-item ${kinds[code]}`;
    const glyph = document.createElement('b');
    glyph.textContent = g;
    item.append(glyph, ` ${actions[code]}`);
    return item;
  }));
  (table.closest('.table-scroll') ?? table).after(key);

  let current = -1;
  /** The shown chromosome's 64 codes, or null while there is no predator. */
  let blocks = null;
  let visits = new Uint32Array(64);
  let edited = new Uint8Array(64);

  /**
   * The accessible name of cell `s`. It begins with the cell's visible word ("Fwd: Forwards, …"), so the name a
   * person sees is the name a speech-input user says (WCAG 2.5.3, label in name).
   */
  function label(s) {
    const where = `${rowWord} ${situations[s >> 3]}, ${columnWord} ${columns[s & 7]} (state ${s})`;
    if (!blocks) return `No ${what} yet: ${where}`;
    const never = unreachable(s);
    const seen = never ? `never occurs: ${never}` : visits[s] === 1 ? 'visited once' : `visited ${visits[s]} times`;
    return `${short[blocks[s]]}: ${actions[blocks[s]]}, ${where}; ${seen}${s === current ? '; current state' : ''}${edited[s] ? '; changed by hand' : ''}`;
  }

  /** Lights the row of the current obstacle situation and the column of the current target situation. */
  function lightHeadings() {
    rowHeads.forEach((th, o) => th.classList.toggle('current', current >= 0 && o === current >> 3));
    columnHeads.forEach((th, t) => th.classList.toggle('current', current >= 0 && t === (current & 7)));
  }

  /** Redraws every cell whose movement, visits or marks changed. */
  function render() {
    let max = 0;
    for (const v of visits) max = Math.max(max, v);
    const scale = max > 0 ? Math.log1p(max) : 1;
    cells.forEach((c, s) => {
      const code = blocks ? blocks[s] : -1;
      if (c.code !== code) {
        c.glyph.textContent = code < 0 ? '' : glyphs[code];
        c.word.textContent = code < 0 ? '' : short[code];
        c.button.classList.remove('fwd', 'back', 'rot', 'wait');
        if (code >= 0) c.button.classList.add(kinds[code]);
        // Cells are too narrow for the short word on a phone: the full name shows on hover.
        if (code < 0) c.button.removeAttribute('title'); else c.button.title = actions[code];
        c.button.disabled = code < 0;
        c.code = code;
      }
      const alpha = visits[s] > 0 ? 0.12 + 0.5 * (Math.log1p(visits[s]) / scale) : 0;
      c.button.style.backgroundColor = alpha > 0 ? `rgba(var(--amber), ${alpha.toFixed(3)})` : '';
      c.button.classList.toggle('current', s === current);
      c.button.classList.toggle('edited', edited[s] === 1);
      c.button.setAttribute('aria-label', label(s));
    });
    lightHeadings();
  }

  /** Moves keyboard focus (and the single tab stop) to cell `s`. */
  function focusCell(s) {
    cells.forEach((c, i) => { c.button.tabIndex = i === s ? 0 : -1; });
    cells[s].button.focus();
  }

  table.addEventListener('click', (e) => {
    const b = e.target.closest('button.cell');
    if (b) onEdit(Number(b.dataset.state), e.shiftKey ? -1 : 1, null);
  });
  table.addEventListener('keydown', (e) => {
    const b = e.target.closest('button.cell');
    if (!b || e.altKey || e.ctrlKey || e.metaKey) return;
    const s = Number(b.dataset.state);
    const moves = { ArrowLeft: -1, ArrowRight: 1, ArrowUp: -8, ArrowDown: 8 };
    if (e.key in moves) {
      const next = s + moves[e.key];
      const sameRow = Math.abs(moves[e.key]) !== 1 || (next >> 3) === (s >> 3);
      if (next >= 0 && next < 64 && sameRow) focusCell(next);
      e.preventDefault();
    } else if (e.key === 'Home') {
      focusCell(e.shiftKey ? 0 : s & ~7); e.preventDefault();
    } else if (e.key === 'End') {
      focusCell(e.shiftKey ? 63 : s | 7); e.preventDefault();
    } else if (/^[0-7]$/.test(e.key)) {
      onEdit(s, 0, Number(e.key)); e.preventDefault();
    }
  });

  return {
    /**
     * Shows a chromosome's 64 codes (Uint8Array) with visit counts (Uint32Array) and hand-edit marks;
     * `null` codes show blank, disabled cells (there is no predator yet).
     */
    show(newBlocks, newVisits, newEdited) {
      blocks = newBlocks ?? null;
      if (!blocks) current = -1;
      visits = newVisits ?? new Uint32Array(64);
      edited = newEdited ?? new Uint8Array(64);
      render();
    },
    /** Replaces the visit counts only. */
    setVisits(newVisits) {
      visits = newVisits;
      render();
    },
    /** Lights the predator's current state (-1 for none). */
    light(state) {
      if (state === current) return;
      const old = current;
      current = state;
      for (const s of [old, state]) {
        if (s < 0) continue;
        cells[s].button.classList.toggle('current', s === current);
        cells[s].button.setAttribute('aria-label', label(s));
      }
      lightHeadings();
    },
  };
}
