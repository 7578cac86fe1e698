// saved-run.js: the run in progress kept in localStorage, the offer to resume it after a reload, and the note left
// when a save fails, so that nothing is lost without a question: a reload says when the save it offers is older
// than the run was.

import { is_fingerprint, shown_within } from '../pkg/predator_cga.js';

const $ = (id) => document.getElementById(id);
const els = { resume: $('resume'), resumeText: $('resume-text'), resumeYes: $('resume-yes'), resumeNo: $('resume-no') };

/** The localStorage key of the run in progress. */
export const STORAGE_KEY = 'predator-cga.run.v1';
/**
 * The key of the note a failed save leaves: how far the run went and which copy is kept. It goes to localStorage,
 * or to sessionStorage (its own quota, kept over a reload of the tab) when even the note does not fit.
 */
export const UNSAVED_KEY = 'predator-cga.run.v1.unsaved';

/**
 * While running, saves every SAVE_GENERATIONS generations, but not twice within SAVE_MIN_MS (at full speed a save,
 * the whole run as JSON into localStorage, is tens of milliseconds of the page's thread: at most one a second), and
 * at least every SAVE_MS.
 */
const SAVE_MS = 5000;
const SAVE_MIN_MS = 1000;
const SAVE_GENERATIONS = 10;
/** A failure's reason is quoted up to this many characters. */
const REASON_CHARS = 120;

/** Where a run is: { trial (1-based, in progress), generation (latest evaluated), fingerprint }. */
function positionOf(run) {
  const st = run.status();
  return { trial: st.trial_number, generation: st.latest_generation ?? 0, fingerprint: st.fingerprint };
}
/** "trial T, generation G", as the reset question says it. */
const where = (p) => `trial ${p.trial}, generation ${p.generation}`;
const samePosition = (a, b) => a.trial === b.trial && a.generation === b.generation && a.fingerprint === b.fingerprint;

/** A position read back from storage, or null when it is not one (the storage is outside input too). */
function readPosition(p) {
  const count = (n) => Number.isSafeInteger(n) && n >= 0;
  return p && count(p.trial) && count(p.generation) && typeof p.fingerprint === 'string' && is_fingerprint(p.fingerprint)
    ? { trial: p.trial, generation: p.generation, fingerprint: p.fingerprint } : null;
}

/** Why a save failed, in words. */
function reasonOf(e) {
  if (e?.name === 'QuotaExceededError') return 'the browser\'s storage for this page is full';
  return shown_within(String(e?.message ?? e), REASON_CHARS);
}

/** The note of a failed save ({ saved: position or null, reached: position, reason }), or null. */
function readNote() {
  for (const storage of ['localStorage', 'sessionStorage']) {
    let note;
    try { note = JSON.parse(globalThis[storage].getItem(UNSAVED_KEY) ?? 'null'); } catch { continue; }
    if (note === null) continue;
    const reached = readPosition(note.reached);
    const saved = note.saved === null ? null : readPosition(note.saved);
    if (reached && (saved || note.saved === null)) {
      return { saved, reached, reason: reasonOf({ message: typeof note.reason === 'string' ? note.reason : 'unknown' }) };
    }
  }
  return null;
}

/** Leaves the note of a failed save where it fits. */
function writeNote(note) {
  const text = JSON.stringify(note);
  for (const storage of ['localStorage', 'sessionStorage']) {
    try { globalThis[storage].setItem(UNSAVED_KEY, text); return; } catch { /* try the next one */ }
  }
}

/** Removes the note of a failed save. */
function dropNote() {
  for (const storage of ['localStorage', 'sessionStorage']) {
    try { globalThis[storage].removeItem(UNSAVED_KEY); } catch { /* storage unavailable */ }
  }
}

/**
 * Keeps `store`'s run in localStorage (on pause, when finished, every few generations or seconds, and when the page
 * is hidden); `ui` holds notify, say and mayDiscard. Returns { save, offerResume, offered, discardOffer, clear }.
 */
export function createSavedRun(wasm, store, ui) {
  const { actions } = store;
  let lastSave = 0;
  let generationsSinceSave = 0;
  let savePending = false;
  /** The open resume offer: { saved (a Run, owned), at (its position) }, or null. Saving waits for its answer. */
  let offer = null;
  /** Where the copy in storage is, when it is of the run in progress (null: none is). */
  let copy = null;
  /** Whether the last save failed (the notice is shown once each time saving starts to fail). */
  let failing = false;

  /** Removes the saved run and any note about it. */
  function forget() {
    copy = null;
    failing = false;
    try { localStorage.removeItem(STORAGE_KEY); } catch { /* storage unavailable */ }
    dropNote();
  }

  /** Saves the run in progress now (nothing for a file, an empty run, or while the resume offer is open). */
  function save() {
    if (offer) return;
    const { run } = store.state;
    lastSave = performance.now();
    generationsSinceSave = 0;
    if (run.status().loaded) return;
    if (!run.status().has_progress) { forget(); return; }
    try {
      localStorage.setItem(STORAGE_KEY, run.state_json());
    } catch (e) {
      failed(run, e);
      return;
    }
    copy = positionOf(run);
    if (failing) { failing = false; ui.say(`The run is saved in this browser again (${where(copy)}).`); }
    dropNote();
  }

  /** A save failed: says so (once until saving works again) and leaves a note for the next visit. */
  function failed(run, e) {
    const reached = positionOf(run);
    const reason = reasonOf(e);
    writeNote({ saved: copy, reached, reason });
    if (failing) return;
    failing = true;
    ui.notify(`This run could not be saved in this browser: ${reason}. ${copy
      ? `The copy kept here is older (${where(copy)}); a reload would offer that one.`
      : 'No copy of it is kept here.'} Press Export to keep it as a file.`);
  }

  /** Offers to resume a saved run, saying when it is older than the run was. */
  function offerResume() {
    let text;
    try { text = localStorage.getItem(STORAGE_KEY); } catch { return; }
    const note = readNote();
    if (!text) {
      dropNote();
      if (note) ui.notify(`The last run here went on to ${where(note.reached)}, but could not be saved (${note.reason}).`);
      return;
    }
    let saved;
    try {
      saved = wasm.Run.restore(text);
    } catch (e) {
      forget();
      ui.notify(`A saved run was found but could not be restored, so it was removed: ${e.message ?? e}`);
      return;
    }
    const at = positionOf(saved);
    const stale = note?.saved && samePosition(note.saved, at)
      ? ` This save is older than the run was: the run went on to ${where(note.reached)}, but that could not be saved (${note.reason}).`
      : '';
    if (!stale) dropNote();
    const params = saved.params();
    const evolves = { prey: 'the prey against a fixed predator, ', coevolve: 'predator and prey co-evolving, ' }[saved.status().mode] ?? '';
    els.resumeText.textContent = `Resume run at ${where(at)}? (${evolves}${params.summary()}, fingerprint ${at.fingerprint})${stale}`;
    params.free();
    els.resume.hidden = false;
    offer = { saved, at };
    els.resumeYes.onclick = () => answer(true);
    els.resumeNo.onclick = () => answer(false);
  }

  /** Answers the resume offer: resume the saved run (asking first if a run is in progress) or discard it. */
  async function answer(yes) {
    // A run in progress is not replaced without asking.
    if (yes && !(await ui.mayDiscard('Resuming the saved run replaces the run in progress.'))) return;
    if (!offer) return;
    const { saved, at } = offer;
    offer = null;
    els.resume.hidden = true;
    els.resumeYes.onclick = els.resumeNo.onclick = null;
    if (yes) {
      dropNote();
      copy = at;
      const done = saved.status().done;
      actions.setRun(saved);
      ui.say(done
        ? `Resumed the saved run: it is finished (${where(at)}). Replay its predators; Reset starts a new run.`
        : `Resumed the saved run at ${where(at)}. Press Start to continue.`);
    } else {
      saved.free();
      forget();
      save();
    }
    $('start').focus();
  }

  // Pausing saves; a finished run is saved at once.
  let wasRunning = false;
  store.on('running', () => {
    const { running } = store.state;
    if (wasRunning && !running) save();
    wasRunning = running;
  });
  store.on('finished', () => save());
  /** After generations complete: saves every few generations or seconds, in a task of its own (not inside the frame that evolved). */
  store.on('generations', ({ n }) => {
    generationsSinceSave += n;
    const since = performance.now() - lastSave;
    if (savePending || !((generationsSinceSave >= SAVE_GENERATIONS && since >= SAVE_MIN_MS) || since > SAVE_MS)) return;
    savePending = true;
    setTimeout(() => { savePending = false; save(); }, 0);
  });

  return {
    save,
    offerResume,
    /** The saved run waiting for an answer to the resume offer ("trial T, generation G"), or '' when none is. */
    offered: () => (offer ? where(offer.at) : ''),
    /** Discards the offered saved run (the person agreed): from now on the run in progress is the one saved. */
    discardOffer: () => { if (offer) answer(false); },
    /** Forgets the saved run (after Reset, or a link that replaced the run); not the one the offer waits on. */
    clear() { if (!offer) forget(); },
  };
}
