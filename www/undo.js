// undo.js: Undo and Revert for the policy table's edits (the buttons under the table, and Ctrl+Z or Cmd+Z): the
// store keeps what the predator was before each edit; this module only asks it to go back.

const $ = (id) => document.getElementById(id);
const els = { undo: $('policy-undo'), revert: $('policy-revert') };

/** Whether a key event comes from a field that has an undo of its own. */
const typing = (target) => target instanceof HTMLElement
  && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName));

/** Wires Undo and Revert to `store`; `ui` holds announce. */
export function createUndo(store, ui) {
  const { actions } = store;

  /** Says what the table shows after going back. */
  function said(what) {
    const { shown } = store.state;
    const left = shown.kind === 'edited' ? `${shown.history.length} edit${shown.history.length === 1 ? '' : 's'} left to undo` : 'the predator is as it was before any edit';
    ui.announce(`${what}: ${left}.`);
  }

  function undo() { if (actions.undoEdit()) said('Edit undone'); }
  function revert() { if (actions.revertEdit()) said('Reverted to the original'); }

  els.undo.addEventListener('click', undo);
  els.revert.addEventListener('click', revert);
  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.altKey || e.shiftKey || !(e.ctrlKey || e.metaKey) || e.key.toLowerCase() !== 'z') return;
    if (typing(e.target) || document.querySelector('dialog[open]')) return;
    if (store.state.shown.kind !== 'edited') return;
    e.preventDefault();
    undo();
  });

  store.on('shown', () => {
    const { shown } = store.state;
    const edited = shown.kind === 'edited';
    els.undo.disabled = !edited;
    els.revert.disabled = !edited;
    els.undo.title = edited ? `Undo the last of ${shown.history.length} edit${shown.history.length === 1 ? '' : 's'} (Ctrl+Z)` : 'Nothing to undo: no cell was changed';
  });
}
