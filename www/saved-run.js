// saved-run.js: the run in progress saved in this browser as it runs (www/run-store.js: IndexedDB, one saved run per
// run, each save appending the records since the last), the offer of every saved run on a new visit, and the note a
// run leaves of how far it went, so that nothing is lost without a question: a tab saves only the run it holds (its
// Web Lock), tells the other tabs what it saves (a BroadcastChannel), and the offer says when a save is older than
// its run was (a save that failed, or a tab closed or crashed before its next save).

import { is_fingerprint, shown_within } from '../pkg/predator_cga.js';
import { MODE } from './modes.js';
import { heldRuns, newRunId, openRunStore, takeRun, whenFree } from './run-store.js';

const $ = (id) => document.getElementById(id);
const els = { resume: $('resume'), resumeText: $('resume-text'), resumeList: $('resume-list') };

/** Where the page kept its one saved run before IndexedDB: offered once like the others, then removed. */
export const OLD_KEY = 'predator-cga.run.v1';
const OLD_NOTE_KEY = 'predator-cga.run.v1.unsaved';
/**
 * The note a run leaves as it goes, `{ reached, reason }` (how far it went; why its last save failed, if it did),
 * under this prefix and its id: in localStorage, or sessionStorage (kept over a reload) when even the note does not
 * fit. Small and synchronous, so it is written as the run goes, between saves.
 */
export const NOTE_PREFIX = 'predator-cga.reached.';
/** The channel on which tabs say which runs they save (`saved`), resume (`taken`) and discard (`gone`). */
const CHANNEL = 'predator-cga.runs';

/**
 * While running, saves every SAVE_GENERATIONS generations, but not twice within SAVE_MIN_MS, and at least every
 * SAVE_MS, and after every step made while paused; the note is written at most every NOTE_MS. The offer's ages are
 * refreshed every AGE_MS.
 */
const SAVE_MS = 5000;
const SAVE_MIN_MS = 1000;
const SAVE_GENERATIONS = 10;
const NOTE_MS = 250;
const AGE_MS = 30_000;
/** A failure's reason is quoted up to this many characters, a stored description up to TEXT_CHARS. */
const REASON_CHARS = 120;
const TEXT_CHARS = 300;

const EVOLVES = {
  [MODE.predator]: 'Predators evolving against the rule prey (the paper)',
  [MODE.prey]: 'Prey evolving against a fixed predator',
  [MODE.coevolve]: 'Predator and prey co-evolving',
};

/** Where a run is, from its status: { trial (1-based, in progress), generation (latest evaluated) }. */
const positionOf = (st) => ({ trial: st.trial_number, generation: st.latest_generation ?? 0 });
/** "trial T, generation G", as the reset question says it. */
const where = (p) => `trial ${p.trial}, generation ${p.generation}`;
/** Whether position `a` is further on than `b`. */
const beyond = (a, b) => a.trial > b.trial || (a.trial === b.trial && a.generation > b.generation);
const count = (n) => Number.isSafeInteger(n) && n >= 0;

/** A position read back from storage, or null when it is not one (the storage is outside input too). */
function readPosition(p) {
  return p && count(p.trial) && count(p.generation) ? { trial: p.trial, generation: p.generation } : null;
}

/** A stored run's description (see `describe`) read back, or null when it is not one. */
function readSummary(s) {
  const text = (t) => typeof t === 'string';
  if (!s || !readPosition(s) || !count(s.trials) || !count(s.generations) || !text(s.mode) || !text(s.seed)
    || !text(s.params) || !text(s.fingerprint) || !is_fingerprint(s.fingerprint)) return null;
  return {
    mode: s.mode, seed: shown_within(s.seed, 40), trial: s.trial, trials: s.trials, generation: s.generation,
    generations: s.generations, done: s.done === true, params: shown_within(s.params, TEXT_CHARS), fingerprint: s.fingerprint,
  };
}

/** What a saved run is, kept beside it so the offer can name it without restoring it. */
function describe(run, st) {
  const params = run.params();
  const summary = {
    ...positionOf(st), mode: st.mode, seed: params.seed(), trials: st.trials, generations: st.generations,
    done: st.done, params: params.summary(), fingerprint: st.fingerprint,
  };
  params.free();
  return summary;
}

/** Why a save failed, in words. */
function reasonOf(e) {
  if (e?.name === 'QuotaExceededError') return 'the browser\'s storage for this page is full';
  return shown_within(String(e?.message ?? e), REASON_CHARS);
}

/** How long ago `savedAt` (ms since 1970) was, in plain words. */
function ageOf(savedAt, now = Date.now()) {
  if (!Number.isFinite(savedAt)) return 'saved by an earlier version of this page';
  const minutes = Math.round((now - savedAt) / 60_000);
  if (minutes < 1) return 'saved less than a minute ago';
  const words = new Intl.RelativeTimeFormat('en', { numeric: 'auto' });
  if (minutes < 60) return `saved ${words.format(-minutes, 'minute')}`;
  const hours = Math.round(minutes / 60);
  if (hours < 24) return `saved ${words.format(-hours, 'hour')}`;
  return `saved ${words.format(-Math.round(hours / 24), 'day')}`;
}

const STORAGES = ['localStorage', 'sessionStorage'];

/** The note `key` holds ({ reached, reason }), or null. */
function readNote(key) {
  for (const storage of STORAGES) {
    let note;
    try { note = JSON.parse(globalThis[storage].getItem(key) ?? 'null'); } catch { continue; }
    const reached = readPosition(note?.reached);
    if (reached) return { reached, reason: typeof note.reason === 'string' ? shown_within(note.reason, REASON_CHARS) : '' };
  }
  return null;
}

/** Leaves a note where it fits. */
function writeNote(key, note) {
  const text = JSON.stringify(note);
  for (const storage of STORAGES) {
    try { globalThis[storage].setItem(key, text); return; } catch { /* try the next one */ }
  }
}

function dropNote(key) {
  for (const storage of STORAGES) {
    try { globalThis[storage].removeItem(key); } catch { /* storage unavailable */ }
  }
}

/** The ids of the runs that left a note. */
function notedIds() {
  const ids = new Set();
  for (const storage of STORAGES) {
    try {
      const s = globalThis[storage];
      for (let i = 0; i < s.length; i += 1) if (s.key(i)?.startsWith(NOTE_PREFIX)) ids.add(s.key(i).slice(NOTE_PREFIX.length));
    } catch { /* storage unavailable */ }
  }
  return ids;
}

const noteKey = (id) => `${NOTE_PREFIX}${id}`;

/**
 * Keeps `store`'s run saved in this browser (on pause, when finished, every few generations or seconds, and when the
 * page is hidden) and offers the saved runs; `ui` holds notify, say and mayDiscard. Returns { save, offerResume,
 * offered, clear }.
 */
export function createSavedRun(wasm, store, ui) {
  const { actions } = store;
  const channel = globalThis.BroadcastChannel ? new BroadcastChannel(CHANNEL) : null;
  /** The store, once open (null where IndexedDB is unavailable); `opened` resolves to it. */
  let db = null;
  const opened = openRunStore().catch(() => null).then((s) => { db = s; return s; });
  let lastSave = 0;
  let lastNote = 0;
  let generationsSinceSave = 0;
  let savePending = false;
  /**
   * The run this tab saves (the store's run): { id, runId, taken (its lock: a promise), letGo, base and baseSeq (the
   * mark and part number the next save starts from), committed and committedSeq (of the last save written), writing
   * (saves under way), again (a save waits for them), header, saved (the position written last), reached, reason,
   * gone }.
   */
  let mine = null;
  /** The run this tab saved until it was replaced: let go (and kept, offered to the next visit) unless `clear` deletes it. */
  let left = null;
  /** The saved run being resumed: it becomes `mine` as the store takes it. */
  let adopting = null;
  /** Whether the last save failed (the notice is shown once each time saving starts to fail). */
  let failing = false;
  /** The saved runs other than this tab's: id → { id, summary (or null), savedAt, free (no tab holds it) }. */
  const offers = new Map();
  /** Whether a Resume or Discard is under way. */
  let answering = false;

  /** The saved run of the run in progress, made (with a new id, its lock taken) when it first has something to save. */
  function ensureMine() {
    if (mine) return mine;
    const m = {
      id: newRunId(), runId: store.state.runId, letGo: null, base: null, baseSeq: 0, committed: null, committedSeq: 0,
      writing: 0, again: false, header: null, saved: null, reached: null, reason: '', gone: false,
    };
    m.taken = takeRun(m.id).then((letGo) => { if (!letGo) throw new Error('another tab holds this run'); m.letGo = letGo; });
    m.taken.catch(() => {});
    mine = m;
    return m;
  }

  /** Writes the note of how far the run went (and why its last save failed). */
  function note(m) {
    lastNote = performance.now();
    writeNote(noteKey(m.id), m.reason ? { reached: m.reached, reason: m.reason } : { reached: m.reached });
  }

  let noteTimer = 0;
  /** Notes how far the run in progress went, within NOTE_MS. */
  function noteSoon() {
    if (noteTimer) return;
    noteTimer = setTimeout(() => {
      noteTimer = 0;
      const st = store.state.run.status();
      if (st.loaded || !st.has_progress) return;
      const m = ensureMine();
      m.reached = positionOf(st);
      note(m);
    }, Math.max(0, NOTE_MS - (performance.now() - lastNote)));
  }

  /**
   * Saves the run in progress (nothing for a file or an empty run): what it adds since the save last written. A save
   * due while one is being written waits for it, unless `now` (the page is going away): then it is made at once, from
   * where the one being written starts, and writes over it (run-store.js).
   */
  function save(now = false) {
    const { run } = store.state;
    lastSave = performance.now();
    generationsSinceSave = 0;
    const st = run.status();
    if (st.loaded || !st.has_progress) return;
    const m = ensureMine();
    m.reached = positionOf(st);
    note(m);
    if (m.writing > 0 && !now) { m.again = true; return; }
    const t0 = performance.now();
    let parts;
    try {
      m.header ??= run.save_header();
      parts = run.save_delta(m.base ?? undefined);
    } catch (e) {
      failed(m, e);
      return;
    }
    const { records, current, mark } = parts;
    const write = {
      id: m.id, seq: m.baseSeq, records, current,
      run: { header: m.header, mark, summary: describe(run, st), savedAt: Date.now() },
    };
    const put = () => {
      if (m.gone) return undefined;
      if (!db) throw new Error('this browser keeps no storage for this page');
      return db.write(write);
    };
    m.writing += 1;
    const written = db && m.letGo ? new Promise((resolve) => { resolve(put()); }) : Promise.all([opened, m.taken]).then(put);
    const detail = { ...m.reached, bytes: records.reduce((n, t) => n + t.length, current?.length ?? 0) };
    performance.measure('run-save', { start: t0, detail });
    written.then(() => {
      performance.measure('run-save-written', { start: t0, detail });
      m.committed = mark;
      m.committedSeq = write.seq + records.length;
      m.saved = write.run.summary;
      if (m.reason) { m.reason = ''; note(m); }
      channel?.postMessage({ type: 'saved', id: m.id });
      if (failing && m === mine) { failing = false; ui.say(`The run is saved in this browser again (${where(m.saved)}).`); }
    }, (e) => failed(m, e)).finally(() => {
      m.writing -= 1;
      if (m.writing > 0) return;
      // Every save under way has ended: the next one adds to the last written.
      m.base = m.committed;
      m.baseSeq = m.committedSeq;
      if (m.again && m === mine) { m.again = false; save(); }
    });
  }

  /** A save failed: says so (once until saving works again) and notes why, for the next visit. */
  function failed(m, e) {
    m.reason = reasonOf(e);
    note(m);
    if (failing || m !== mine) return;
    failing = true;
    ui.notify(`This run could not be saved in this browser: ${m.reason}. ${m.saved
      ? `The copy kept here is older (${where(m.saved)}); a reload would offer that one.`
      : 'No copy of it is kept here.'} Press Export to keep it as a file.`);
  }

  /** Deletes saved run `m` (this tab holds it), its parts and its note, and lets it go. */
  function forget(m) {
    m.gone = true;
    dropNote(noteKey(m.id));
    Promise.all([opened, m.taken]).then(() => db?.remove(m.id)).catch(() => {}).finally(() => {
      m.letGo?.();
      channel?.postMessage({ type: 'gone', id: m.id });
    });
  }

  // A new run (reset, a link, an opened file, a resumed one) is saved under an id of its own; the one it replaced is
  // let go, kept for the next visit, unless `clear` (the person agreed to lose it) deletes it in the same task.
  store.on('run', () => {
    if (mine && mine.runId === store.state.runId) return;
    failing = false;
    if (mine) {
      const was = mine;
      left = was;
      setTimeout(() => {
        if (left !== was) return;
        left = null;
        was.taken.then(() => was.letGo?.(), () => {});
      }, 0);
    }
    mine = adopting;
    if (mine) mine.runId = store.state.runId;
    adopting = null;
  });

  /** A stored run's record as an offer. */
  const offerOf = (r, free) => ({ id: r.id, summary: readSummary(r.summary), savedAt: r.savedAt, free });

  /** Run `id` as the store has it now that no tab holds it: offered, or no longer (deleted, or this tab's). */
  async function refresh(id) {
    const r = await db?.get(id).catch(() => undefined);
    if (!r || id === mine?.id || id === left?.id) offers.delete(id);
    else offers.set(id, offerOf(r, true));
    render();
  }

  /** Another tab holds run `id`: it is offered once that tab lets it go. */
  function heldElsewhere(id) {
    const known = offers.get(id);
    if (known && !known.free) return;
    offers.set(id, { ...(known ?? { id, summary: null, savedAt: NaN }), free: false });
    whenFree(id, () => { refresh(id); });
    render();
  }

  if (channel) {
    channel.onmessage = ({ data }) => {
      if (typeof data?.id !== 'string' || data.id === mine?.id || data.id === left?.id) return;
      if (data.type === 'gone') { offers.delete(data.id); render(); }
      if (data.type === 'saved' || data.type === 'taken') heldElsewhere(data.id);
    };
  }

  /** Moves the one saved run of the localStorage of earlier versions into the store (once, for every tab), then removes it. */
  async function migrate() {
    const move = async () => {
      let text;
      try { text = localStorage.getItem(OLD_KEY); } catch { return; }
      if (!text) return;
      const oldNote = readNote(OLD_NOTE_KEY);
      const drop = () => { try { localStorage.removeItem(OLD_KEY); } catch { /* unavailable */ } dropNote(OLD_NOTE_KEY); };
      let run;
      try {
        run = wasm.Run.restore(text);
      } catch (e) {
        drop();
        ui.notify(`A saved run was found but could not be restored, so it was removed: ${e.message ?? e}`);
        return;
      }
      try {
        // Named by what it holds, so that a move made twice (a tab closed after writing it but before removing the
        // old save, and the next tab moving it again) writes the same run over itself, not a second copy.
        const id = `earlier-version-${run.status().fingerprint}`;
        const parts = run.save_delta(undefined);
        const write = {
          id, seq: 0, records: parts.records, current: parts.current,
          run: { header: run.save_header(), mark: parts.mark, summary: describe(run, run.status()), savedAt: null },
        };
        await db.write(write);
        if (oldNote) writeNote(noteKey(id), oldNote);
        drop();
      } catch (e) {
        ui.notify(`The run saved by an earlier version of this page could not be moved to this browser's storage: ${reasonOf(e)}.`);
      } finally {
        run.free();
      }
    };
    if (navigator.locks) await navigator.locks.request('predator-cga.migrate', move);
    else await move();
  }

  /** Offers every saved run no tab holds (and those held, once let go); says what ran but was never saved. */
  async function offerResume() {
    if (!(await opened)) return;
    try {
      await migrate();
      const [runs, held] = await Promise.all([db.list(), heldRuns()]);
      for (const r of runs) {
        if (r.id === mine?.id || r.id === left?.id || offers.has(r.id)) continue;
        if (held.has(r.id)) heldElsewhere(r.id);
        else offers.set(r.id, offerOf(r, true));
      }
      // A note whose run is neither stored nor held: a run that never got to its first save.
      const stored = new Set(runs.map((r) => r.id));
      const lost = [...notedIds()].filter((id) => !stored.has(id) && !held.has(id) && id !== mine?.id && id !== left?.id);
      const said = lost.map((id) => [id, readNote(noteKey(id))]).filter(([, n]) => n);
      for (const id of lost) dropNote(noteKey(id));
      if (said.length) {
        ui.notify(said.map(([, n]) => `The last run here went on to ${where(n.reached)}, but could not be saved (${n.reason || 'the page was closed before its first save'}).`).join(' '));
      }
    } catch (e) {
      ui.notify(`The runs saved in this browser could not be read: ${reasonOf(e)}.`);
    }
    render();
  }

  /** What the offer says of saved run `o`: what it is, where it stands, how old it is, and what it lost. */
  function textOf(o) {
    const s = o.summary;
    if (!s) return [`A saved run whose description cannot be read, ${ageOf(o.savedAt)}.`, ''];
    const at = `trial ${s.trial} of ${s.trials}, generation ${s.generation} of ${s.generations}`;
    const head = `${EVOLVES[s.mode] ?? 'A run'}, seed ${s.seed}: ${s.done ? `finished (${at})` : at}, ${ageOf(o.savedAt)}.`;
    const n = readNote(noteKey(o.id));
    const stale = n && beyond(n.reached, s)
      ? ` This save is older than the run was: it went on to ${where(n.reached)}, which ${n.reason
        ? `could not be saved (${n.reason})` : 'was not saved (the tab was closed or crashed before its next save)'}.`
      : '';
    return [head, `(${s.params}, fingerprint ${s.fingerprint}.)${stale}`];
  }

  /** The offer's list items by run id. */
  const items = new Map();
  let itemCount = 0;

  /** The list item of saved run `o`, made once. */
  function itemOf(o) {
    let li = items.get(o.id);
    if (li) return li;
    itemCount += 1;
    const textId = `resume-run-${itemCount}`;
    li = document.createElement('li');
    li.className = 'resume-run';
    const p = document.createElement('p');
    p.id = textId;
    const button = (label, act) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.setAttribute('aria-describedby', textId);
      b.addEventListener('click', () => act(o.id));
      return b;
    };
    li.append(p, button('Resume', resume), button('Discard', discard));
    items.set(o.id, li);
    return li;
  }

  /** Shows the offer: every run no tab holds, the latest saved first, and how many more other tabs hold. */
  function render() {
    const free = [...offers.values()].filter((o) => o.free).sort((a, b) => (b.savedAt || 0) - (a.savedAt || 0));
    const held = offers.size - free.length;
    for (const [id, li] of items) if (!offers.get(id)?.free) { li.remove(); items.delete(id); }
    els.resume.hidden = free.length === 0;
    if (free.length === 0) return;
    const heldText = held === 0 ? '' : ` ${held === 1 ? 'One more run is' : `${held} more runs are`} open in another tab, `
      + `and offered here once ${held === 1 ? 'it is' : 'they are'} closed.`;
    els.resumeText.textContent = `${free.length === 1 ? 'A run is saved in this browser: resume it, or discard it.'
      : `${free.length} runs are saved in this browser: resume one, or discard those you no longer need.`}${heldText}`;
    free.forEach((o, i) => {
      const li = itemOf(o);
      const [head, detail] = textOf(o);
      const p = li.querySelector('p');
      const text = `${head} ${detail}`;
      if (p.textContent !== text) p.textContent = text;
      if (els.resumeList.children[i] !== li) els.resumeList.insertBefore(li, els.resumeList.children[i] ?? null);
    });
  }
  setInterval(() => { if (!els.resume.hidden) render(); }, AGE_MS);

  /** Focus after an answer: the next offered run's Resume, else Start. */
  function focusNext() {
    (els.resumeList.querySelector('button') ?? $('start')).focus();
  }

  /** Takes saved run `id` for this tab, or says another tab has it; resolves to the function that lets it go, or null. */
  async function take(id) {
    const letGo = await takeRun(id);
    if (!letGo) {
      heldElsewhere(id);
      ui.notify('That run has just been taken by another tab, where it is open; it is offered here once that tab is closed.');
    }
    return letGo;
  }

  /** Removes saved run `id` from the store and the offer (this tab holds it). */
  async function removeOffer(id, letGo) {
    await db.remove(id).catch(() => {});
    letGo();
    dropNote(noteKey(id));
    offers.delete(id);
    channel?.postMessage({ type: 'gone', id });
    render();
  }

  /** Resumes saved run `id` (asking first if a run is in progress, which is then deleted with its saved copy). */
  async function resume(id) {
    if (answering) return;
    if (!(await ui.mayDiscard('Resuming the saved run replaces the run in progress.'))) return;
    answering = true;
    try {
      const letGo = await take(id);
      if (!letGo) return;
      let parts;
      let run;
      try {
        parts = await db.read(id);
        if (!parts) throw new Error('it is no longer in this browser\'s storage');
        run = wasm.Run.restore_parts(parts.run.header, parts.records, parts.current);
      } catch (e) {
        await removeOffer(id, letGo);
        ui.notify(`A saved run could not be restored, so it was removed: ${shown_within(String(e?.message ?? e), 2 * REASON_CHARS)}`);
        return;
      }
      offers.delete(id);
      channel?.postMessage({ type: 'taken', id });
      const st = run.status();
      const at = positionOf(st);
      const { mark, seq, header } = parts.run;
      adopting = {
        id, runId: null, taken: Promise.resolve(), letGo, base: mark, baseSeq: seq, committed: mark, committedSeq: seq,
        writing: 0, again: false, header, saved: at, reached: at, reason: '', gone: false,
      };
      const replaced = mine;
      actions.setRun(run);
      // The run it replaced had nothing to lose, or the person agreed to lose it.
      if (replaced) { forget(replaced); if (left === replaced) left = null; }
      note(mine);
      render();
      ui.say(st.done
        ? `Resumed the saved run: it is finished (${where(at)}). Replay its predators; Reset starts a new run.`
        : `Resumed the saved run at ${where(at)}. Press Start to continue.`);
      focusNext();
    } finally {
      answering = false;
    }
  }

  /** Discards saved run `id`, unless another tab has taken it meanwhile. */
  async function discard(id) {
    if (answering) return;
    answering = true;
    try {
      const letGo = await take(id);
      if (letGo) await removeOffer(id, letGo);
      focusNext();
    } finally {
      answering = false;
    }
  }

  // Pausing saves; a finished run is saved at once.
  let wasRunning = false;
  store.on('running', () => {
    const { running } = store.state;
    if (wasRunning && !running) save();
    wasRunning = running;
  });
  store.on('finished', () => save());
  /**
   * After generations complete: notes how far the run went, and saves every few generations or seconds, each in a
   * task of its own (not inside the frame that evolved).
   */
  store.on('generations', ({ n }) => {
    generationsSinceSave += n;
    noteSoon();
    const since = performance.now() - lastSave;
    // A step (a generation evolved while paused) is saved like a pause: a person who steps and then reloads or
    // closes the tab finds it, whether or not the save the page makes as it goes lands in time.
    const stepped = !store.state.running;
    if (savePending || !(stepped || (generationsSinceSave >= SAVE_GENERATIONS && since >= SAVE_MIN_MS) || since > SAVE_MS)) return;
    savePending = true;
    setTimeout(() => { savePending = false; save(); }, 0);
  });

  return {
    /** Saves the run in progress at once (the page is being hidden or left). */
    save: () => save(true),
    offerResume,
    /** The saved runs offered ("trial T, generation G" for one, "N saved runs"), or '' when none is. */
    offered() {
      const free = [...offers.values()].filter((o) => o.free);
      if (free.length === 0) return '';
      return free.length === 1 && free[0].summary ? where(free[0].summary) : `${free.length} saved runs`;
    },
    /** Deletes the saved copy of the run replaced (after Reset, or a link, or a new mode: the person agreed). */
    clear() {
      for (const m of [left, mine]) if (m) forget(m);
      left = null;
      mine = null;
      failing = false;
    },
  };
}
