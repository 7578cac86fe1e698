// run-store.js: the saved runs in IndexedDB, one per run id, each in the parts the core saves it in (src/run_view/
// saved.rs): its header, its records parts appended save by save, its trial in progress replaced by each save. The
// tab running a run holds its Web Lock for as long as it runs it; only the holder writes or deletes a run.

const DB_NAME = 'predator-cga';
const DB_VERSION = 1;
/** runs: id → { id, header, mark, seq, summary, savedAt }; current: id → text; records: [id, seq] → { run, seq, text }. */
const RUNS = 'runs';
const CURRENT = 'current';
const RECORDS = 'records';
const LOCK_PREFIX = 'predator-cga.run.';

/** The Web Lock of run `id`, held by the tab that runs it. */
const lockName = (id) => `${LOCK_PREFIX}${id}`;

/** A request's result, as a promise. */
const done = (request) => new Promise((resolve, reject) => {
  request.onsuccess = () => resolve(request.result);
  request.onerror = () => reject(request.error);
});

/** A transaction's end, as a promise (rejected with its error when it aborts). */
const completed = (tx) => new Promise((resolve, reject) => {
  tx.oncomplete = () => resolve();
  tx.onabort = () => reject(tx.error ?? new DOMException('The save was not written.', 'AbortError'));
});

/** Every records part of run `id`, in the order appended. */
const recordsOf = (id) => IDBKeyRange.bound([id, 0], [id, Infinity]);

/** Opens the store (null where IndexedDB is unavailable); `onBlocked` is told if an older page holds it open. */
export async function openRunStore() {
  if (!globalThis.indexedDB) return null;
  const request = indexedDB.open(DB_NAME, DB_VERSION);
  request.onupgradeneeded = () => {
    const db = request.result;
    db.createObjectStore(RUNS, { keyPath: 'id' });
    db.createObjectStore(CURRENT);
    db.createObjectStore(RECORDS, { keyPath: ['run', 'seq'] });
  };
  const db = await done(request);
  return createRunStore(db);
}

function createRunStore(db) {
  return {
    /** Every saved run's record (no parts). */
    async list() {
      return done(db.transaction(RUNS).objectStore(RUNS).getAll());
    },

    /** Run `id`'s record, or undefined. */
    async get(id) {
      return done(db.transaction(RUNS).objectStore(RUNS).get(id));
    },

    /** Run `id` in parts: { run (its record), records (texts in order), current (text or undefined) }, or null. */
    async read(id) {
      const tx = db.transaction([RUNS, CURRENT, RECORDS]);
      const [run, current, records] = await Promise.all([
        done(tx.objectStore(RUNS).get(id)),
        done(tx.objectStore(CURRENT).get(id)),
        done(tx.objectStore(RECORDS).getAll(recordsOf(id))),
      ]);
      // Only the parts its record counts (a part past them would be of no save that was written whole).
      return run ? { run, current, records: records.filter((r) => r.seq < run.seq).map((r) => r.text) } : null;
    },

    /**
     * Writes one save of run `id` in one transaction: puts `records` (texts) from sequence number `seq`, replaces its
     * trial in progress (`current`; undefined removes it) and its record ({ header, mark, summary, savedAt }), and
     * commits at once (so that a save made as the page goes away is written). Saves made while others are being
     * written start where those do (the same mark and `seq`): each writes over the parts of the one before it, the
     * same records and more. Resolves when written; rejects with the storage's error.
     */
    write({ id, seq, records, current, run }) {
      const tx = db.transaction([RUNS, CURRENT, RECORDS], 'readwrite');
      const end = completed(tx);
      try {
        const parts = tx.objectStore(RECORDS);
        records.forEach((text, i) => parts.put({ run: id, seq: seq + i, text }));
        if (current === undefined) tx.objectStore(CURRENT).delete(id);
        else tx.objectStore(CURRENT).put(current, id);
        tx.objectStore(RUNS).put({ ...run, id, seq: seq + records.length });
        tx.commit?.();
      } catch (e) {
        end.catch(() => {}); // the error told is this one
        try { tx.abort(); } catch { /* already ended */ }
        return Promise.reject(e);
      }
      return end;
    },

    /** Deletes run `id` and its parts. */
    remove(id) {
      const tx = db.transaction([RUNS, CURRENT, RECORDS], 'readwrite');
      tx.objectStore(RUNS).delete(id);
      tx.objectStore(CURRENT).delete(id);
      tx.objectStore(RECORDS).delete(recordsOf(id));
      return completed(tx);
    },
  };
}

/** A new run id. */
export const newRunId = () => crypto.randomUUID();

/**
 * Takes run `id`'s lock if no tab holds it: resolves to the function that lets it go, or null when another tab
 * holds it. (Without Web Locks every run is this tab's to take.)
 */
export function takeRun(id) {
  if (!navigator.locks) return Promise.resolve(() => {});
  return new Promise((resolve) => {
    navigator.locks.request(lockName(id), { ifAvailable: true }, (lock) => {
      if (!lock) { resolve(null); return undefined; }
      return new Promise((letGo) => resolve(letGo));
    });
  });
}

/** Calls `then` once no tab holds run `id` (it is let go at once). */
export function whenFree(id, then) {
  navigator.locks?.request(lockName(id), () => { then(); });
}

/** The ids of the runs some tab holds (this one's too). */
export async function heldRuns() {
  if (!navigator.locks) return new Set();
  const { held } = await navigator.locks.query();
  return new Set(held.map((l) => l.name).filter((n) => n.startsWith(LOCK_PREFIX)).map((n) => n.slice(LOCK_PREFIX.length)));
}
