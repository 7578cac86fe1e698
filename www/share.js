// share.js: links (#c=…, #seed=… and the page's own #workers=…), the clipboard, downloads (JSON, CSV, PNG), opening a run file, and the saved run in localStorage.

const $ = (id) => document.getElementById(id);
const els = {
  share: $('share'), sharePredator: $('share-predator'), output: $('share-output'), status: $('share-status'),
  exportJson: $('export'), exportCsv: $('export-csv'), exportPng: $('export-png'), exportSvg: $('export-svg'), plot: $('plot'),
  importButton: $('import-run'), importFile: $('import-file'), importError: $('import-error'), files: $('files-panel'),
  copy: $('chromosome-copy'), load: $('chromosome-load'), input: $('chromosome-input'), inputError: $('chromosome-error'),
  resume: $('resume'), resumeText: $('resume-text'), resumeYes: $('resume-yes'), resumeNo: $('resume-no'),
};

/** The localStorage key of the run in progress. */
export const STORAGE_KEY = 'predator-cga.run.v1';

/** Saves at most this often (milliseconds) while running, and every this many generations. */
const SAVE_MS = 5000;
const SAVE_GENERATIONS = 10;

/** Offers a file for download. */
function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** The page's address without any fragment. */
const base = () => `${location.origin}${location.pathname}${location.search}`;

/**
 * Wires sharing, export and import to `store`; `ui` holds notify, announce, mayDiscard, the replay and the plot.
 * Returns the storage and link helpers.
 */
export function createSharing(wasm, store, ui) {
  const { actions } = store;
  let statusTimer = 0;
  /** Links are kept current once the page's own link has been read (start-up replaces the run first). */
  let linkOpened = false;

  /** A short message under the toolbar, cleared after a while. */
  function say(text) {
    els.status.textContent = text;
    els.status.hidden = false;
    clearTimeout(statusTimer);
    statusTimer = setTimeout(() => { els.status.hidden = true; }, 8000);
    ui.announce(text);
  }

  /** Copies `text` to the clipboard, or leaves it selected in the link box when that is not possible. */
  async function copy(text, what) {
    els.output.value = text;
    try {
      await navigator.clipboard.writeText(text);
      say(`${what} copied to the clipboard.`);
    } catch {
      els.files.open = true;
      els.output.focus();
      els.output.select();
      say(`The clipboard is not available here: the ${what.toLowerCase()} is selected in the box under "Save, open and share"; copy it from there.`);
    }
  }

  /** The link (fragment) to `policy` (borrowed) from `start` in the world of `trial` of the current run. */
  function linkTo(policy, trial, start, prey = null) {
    const { run } = store.state;
    const params = run.params();
    params.set('seed', run.trial_seed(trial));
    const link = wasm.predator_link(policy, params, start.fixed, prey?.text());
    params.free();
    return link;
  }

  /** The link to the shown predator (from its start, in its trial's world), or null when there is none. */
  function predatorLink() {
    const { shown } = store.state;
    return shown.policy ? linkTo(shown.policy, shown.trial, shown.start, shown.prey) : null;
  }

  /** Copies the link to the predator with `chromosome` (64 digits) of `trial`, from `start`. */
  function copyPredator(chromosome, trial, start) {
    const policy = wasm.Policy.parse(chromosome);
    const link = linkTo(policy, trial, start);
    policy.free();
    copy(base() + link, 'Link to this predator');
  }

  /** The link that reproduces `run`: its seed, parameters and what it evolves. */
  const runLink = (run, params) => wasm.run_link(params, run.mode(), run.against());

  els.share.addEventListener('click', () => {
    const params = store.state.run.params();
    const link = base() + runLink(store.state.run, params);
    params.free();
    copy(link, 'Link to this run');
  });

  els.sharePredator.addEventListener('click', () => {
    const link = predatorLink();
    if (!link) { ui.notify('There is no predator to share yet.'); return; }
    copy(base() + link, 'Link to this predator');
  });

  els.copy.addEventListener('click', () => {
    const { policy } = store.state.shown;
    if (!policy) { ui.notify('There is no predator to copy yet.'); return; }
    const text = policy.text();
    els.input.value = text;
    copy(text, 'Chromosome');
  });

  els.load.addEventListener('click', () => loadChromosome());
  els.input.addEventListener('keydown', (e) => { if (e.key === 'Enter') loadChromosome(); });

  /** Reads the pasted chromosome; a malformed one is explained next to the field. */
  function loadChromosome() {
    let policy;
    try {
      policy = wasm.Policy.parse(els.input.value);
    } catch (e) {
      els.inputError.textContent = e.message ?? String(e);
      els.input.setAttribute('aria-invalid', 'true');
      return;
    }
    els.inputError.textContent = '';
    els.input.setAttribute('aria-invalid', 'false');
    actions.showOwn('pasted', policy, ui.replay.validStart({ fixed: 1 }));
  }

  els.exportJson.addEventListener('click', () => {
    const { run } = store.state;
    try {
      const text = run.export_json();
      const params = run.params();
      const name = `predator-cga-seed${params.seed()}-${run.fingerprint()}.json`;
      params.free();
      download(name, new Blob([text], { type: 'application/json' }));
      say('The run was exported as JSON.');
    } catch (e) {
      ui.notify(e.message ?? String(e));
    }
  });
  els.exportCsv.addEventListener('click', () => {
    const { run } = store.state;
    download(`predator-cga-${run.fingerprint()}.csv`, new Blob([run.export_csv()], { type: 'text/csv' }));
    say('The statistics were downloaded as CSV.');
  });
  els.exportPng.addEventListener('click', () => {
    ui.plot.draw();
    els.plot.toBlob((blob) => {
      if (blob) { download(`figure5-${store.state.run.fingerprint()}.png`, blob); say('The plot was downloaded as PNG.'); }
      else ui.notify('The plot could not be turned into an image.');
    }, 'image/png');
  });

  els.exportSvg.addEventListener('click', () => {
    const { run } = store.state;
    try {
      const svg = wasm.figure5_svg(run, 900, 560);
      download(`figure5-${run.fingerprint()}.svg`, new Blob([svg], { type: 'image/svg+xml' }));
      say('The plot was downloaded as SVG.');
    } catch (e) {
      ui.notify(e.message ?? String(e));
    }
  });

  els.importButton.addEventListener('click', () => els.importFile.click());
  els.importFile.addEventListener('change', async () => {
    const file = els.importFile.files?.[0];
    els.importFile.value = '';
    if (!file) return;
    els.importError.textContent = '';
    let run;
    try {
      if (file.size > 50 * 1024 * 1024) throw new Error(`This file cannot be opened: it is ${Math.round(file.size / 1e6)} MB, more than a run file can be.`);
      run = wasm.Run.open(await file.text());
    } catch (e) {
      els.importError.textContent = e.message ?? String(e);
      return;
    }
    if (!(await ui.mayDiscard('Opening a file replaces the run in progress.'))) { run.free(); return; }
    const fingerprint = run.fingerprint();
    actions.setRun(run);
    say(`Opened ${file.name}: fingerprint ${fingerprint}. Replay its predators; Reset runs it again from its seed.`);
  });

  /** Applies a link (`location.hash`); a bad one is explained and the page opens normally. */
  function openLink(hash) {
    linkOpened = true;
    if (!hash || hash === '#') { keepLinkCurrent(); return; }
    let link;
    try {
      link = wasm.Link.parse(hash);
    } catch (e) {
      ui.notify(e.message ?? String(e));
      history.replaceState(null, '', base());
      return;
    }
    // A page setting, not the run's: it changes how fast the run goes, never what it gives.
    const workers = link.workers();
    if (workers !== undefined) ui.setWorkers(workers);
    if (link.names_run()) {
      // What the run evolves: the link's `mode` (docs/url-format.md), else the paper's experiment.
      const mode = link.mode() ?? 'predator';
      actions.setMode({ kind: mode, against: link.against() ?? null, from: 'the link' });
      actions.useParams(link.params());
      try {
        actions.newRun();
        say(`Link opened: ${store.state.params.summary()}. Press Start to run it; the fingerprint will match the shared run's.`);
      } catch (e) {
        ui.notify(e.message ?? String(e));
      }
    }
    const policy = link.policy();
    if (policy) {
      const start = link.random_start() ? { random: (Math.random() * 2 ** 32) >>> 0 } : { fixed: link.start() ?? 1 };
      els.input.value = policy.text();
      actions.showOwn('link', policy, ui.replay.validStart(start), '', link.prey_policy() ?? null);
    }
    if (link.present()) actions.setPresent(true);
    link.free();
    keepLinkCurrent();
  }
  window.addEventListener('hashchange', () => openLink(location.hash));

  /**
   * The link that says what the page shows now: the chosen predator (`#c=…&start=…` in its trial's world), or the
   * run (`#seed=…`, unless it is the paper's settings with the default seed, which need none); `&present` in
   * presentation mode.
   */
  function currentLink() {
    const { following, shown, run, present } = store.state;
    let hash = '';
    if (!following && shown.policy) {
      hash = predatorLink();
    } else {
      const params = run.params();
      const plain = new wasm.Params();
      if (!params.equals(plain) || run.mode() !== 'predator') hash = runLink(run, params);
      params.free();
      plain.free();
    }
    if (present) hash = hash ? `${hash}&present` : '#present';
    return hash;
  }

  /** The address bar keeps the link to what is shown (replaced, so the history does not fill with every change). */
  let shownLink = null;
  function keepLinkCurrent() {
    const hash = currentLink();
    if (hash === shownLink && (location.hash || '') === hash) return;
    shownLink = hash;
    history.replaceState(history.state, '', base() + hash);
  }
  for (const topic of ['shown', 'present', 'run', 'params']) store.on(topic, () => { if (linkOpened) keepLinkCurrent(); });

  let lastSave = 0;
  let generationsSinceSave = 0;
  let blocked = false;
  let savePending = false;
  let storageWarned = false;

  /** Saves the run in progress now (nothing for a file, an empty run, or while a resume question is open). */
  function save() {
    if (blocked) return;
    const { run } = store.state;
    lastSave = performance.now();
    generationsSinceSave = 0;
    try {
      if (run.is_loaded()) return;
      if (!run.has_progress()) { localStorage.removeItem(STORAGE_KEY); return; }
      localStorage.setItem(STORAGE_KEY, run.state_json());
    } catch (e) {
      if (!storageWarned) { storageWarned = true; ui.notify(`The run cannot be kept in this browser: ${e.message ?? e}`); }
    }
  }

  /** Offers to resume a saved run; saving waits until the question is answered. */
  function offerResume() {
    let text;
    try { text = localStorage.getItem(STORAGE_KEY); } catch { return; }
    if (!text) return;
    let saved;
    try {
      saved = wasm.Run.restore(text);
    } catch (e) {
      localStorage.removeItem(STORAGE_KEY);
      ui.notify(`A saved run was found but could not be restored, so it was removed: ${e.message ?? e}`);
      return;
    }
    const generation = saved.latest_generation() ?? 0;
    const params = saved.params();
    const evolves = { prey: 'the prey against a fixed predator, ', coevolve: 'predator and prey co-evolving, ' }[saved.mode()] ?? '';
    els.resumeText.textContent = `Resume run at trial ${saved.trial_number()}, generation ${generation}? (${evolves}${params.summary()}, fingerprint ${saved.fingerprint()})`;
    params.free();
    els.resume.hidden = false;
    blocked = true;
    const answer = async (yes) => {
      // A run started while the question was open is not replaced without asking.
      if (yes && !(await ui.mayDiscard('Resuming the saved run replaces the run in progress.'))) return;
      els.resume.hidden = true;
      blocked = false;
      els.resumeYes.onclick = els.resumeNo.onclick = null;
      if (yes) {
        const trial = saved.trial_number();
        const done = saved.is_done();
        actions.setRun(saved);
        say(done
          ? `Resumed the saved run: it is finished (trial ${trial}, generation ${generation}). Replay its predators; Reset starts a new run.`
          : `Resumed the saved run at trial ${trial}, generation ${generation}. Press Start to continue.`);
      } else {
        saved.free();
        localStorage.removeItem(STORAGE_KEY);
        save();
      }
      $('start').focus();
    };
    els.resumeYes.onclick = () => answer(true);
    els.resumeNo.onclick = () => answer(false);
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
    if (savePending || !(generationsSinceSave >= SAVE_GENERATIONS || performance.now() - lastSave > SAVE_MS)) return;
    savePending = true;
    setTimeout(() => { savePending = false; save(); }, 0);
  });

  return {
    openLink, offerResume, save, say, copyPredator,
    /** Forgets the saved run (after Reset). */
    clear() { if (!blocked) { try { localStorage.removeItem(STORAGE_KEY); } catch { /* storage unavailable */ } } },
  };
}
