// share.js: links (#c=…, #seed=… and the page's own #workers=…), the clipboard, downloads (JSON, CSV, PNG) and
// opening a run file (read in a worker: open-file.js). (Saved runs, in IndexedDB, are saved-run.js's.)
import { paperNote } from './gallery-panel.js';
import { splitLessonLink, withLesson } from './lesson-link.js';
import { openBands } from './sweep-bands.js';
import { MODE } from './modes.js';
import { openFile } from './open-file.js';

const $ = (id) => document.getElementById(id);
const els = {
  share: $('share'), sharePredator: $('share-predator'), output: $('share-output'), status: $('share-status'),
  exportJson: $('export'), exportCsv: $('export-csv'), exportPng: $('export-png'), exportSvg: $('export-svg'), plot: $('plot'),
  importButton: $('import-run'), importFile: $('import-file'), importError: $('import-error'), files: $('files-panel'),
  copy: $('chromosome-copy'), load: $('chromosome-load'), input: $('chromosome-input'), inputError: $('chromosome-error'),
};

/** Offers a file for download. */
export function download(name, blob) {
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
 * Wires sharing, export and import to `store`; `ui` holds notify, announce, mayDiscard, forgetSaved (the saved run
 * goes with a run replaced by a link), setWorkers, the replay and the plot. Returns the link helpers and `say`.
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

  /**
   * The link (fragment) to `policy` (borrowed) from `start` in the world of `trial` of the current run; with
   * `generation`, the link says the predator is that generation's best in that trial, and keeps that name.
   */
  function linkTo(policy, trial, start, prey = null, generation = undefined) {
    const { run } = store.state;
    const params = run.params();
    params.set('seed', run.trial_seed(trial));
    const link = wasm.predator_link(policy, params, start.fixed, prey?.text(), generation, generation === undefined ? undefined : trial + 1);
    params.free();
    return link;
  }

  /** The link to the shown predator (from its start, in its trial's world), or null when there is none. */
  function predatorLink() {
    const { shown } = store.state;
    if (!shown.policy) return null;
    const best = shown.kind === 'best' || shown.kind === 'follow';
    return linkTo(shown.policy, shown.trial, shown.start, shown.prey, best ? shown.generation : undefined);
  }

  /** The link to the comparison shown: the predator of the table `vs` the other, from its start, in its trial's world. */
  function comparisonLink() {
    const { shown, compare, run } = store.state;
    const params = run.params();
    params.set('seed', run.trial_seed(shown.trial));
    const link = wasm.comparison_link(shown.policy, compare.policy, params, shown.start.fixed);
    params.free();
    return link;
  }

  /** Copies the link to the predator with `chromosome` (64 digits), the best of `generation` of `trial`, from `start`. */
  function copyPredator(chromosome, trial, start, generation) {
    const policy = wasm.Policy.parse(chromosome);
    const link = linkTo(policy, trial, start, null, generation);
    policy.free();
    copy(base() + link, 'Link to this predator');
  }

  /** The link that reproduces `run`: its seed, parameters and what it evolves. */
  const runLink = (run, params) => {
    const { mode, against } = run.status();
    return wasm.run_link(params, mode, against);
  };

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
      const name = `predator-cga-seed${params.seed()}-${run.status().fingerprint}.json`;
      params.free();
      download(name, new Blob([text], { type: 'application/json' }));
      say('The run was exported as JSON.');
    } catch (e) {
      ui.notify(e.message ?? String(e));
    }
  });
  els.exportCsv.addEventListener('click', () => {
    const { run } = store.state;
    download(`predator-cga-${run.status().fingerprint}.csv`, new Blob([run.export_csv()], { type: 'text/csv' }));
    say('The statistics were downloaded as CSV.');
  });
  els.exportPng.addEventListener('click', () => {
    ui.plot.draw();
    els.plot.toBlob((blob) => {
      if (blob) { download(`figure5-${store.state.run.status().fingerprint}.png`, blob); say('The plot was downloaded as PNG.'); }
      else ui.notify('The plot could not be turned into an image.');
    }, 'image/png');
  });

  els.exportSvg.addEventListener('click', () => {
    const { run } = store.state;
    try {
      const svg = wasm.figure5_svg(run, 900, 560);
      download(`figure5-${run.status().fingerprint}.svg`, new Blob([svg], { type: 'image/svg+xml' }));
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
      // Read, parsed and checked in a worker (open-file.js): the page stays free while it is.
      const opened = await openFile(wasm, file);
      if (opened.bands) { openBands(ui.plot, opened.bands, file.name, say); return; }
      run = opened.run;
    } catch (e) {
      els.importError.textContent = e.message ?? String(e);
      return;
    }
    if (!(await ui.mayDiscard('Opening a file replaces the run in progress.'))) { run.free(); return; }
    const fingerprint = run.status().fingerprint;
    actions.setRun(run);
    say(`Opened ${wasm.shown_within(file.name)}: fingerprint ${fingerprint}. Replay its predators; Reset runs it again from its seed.`);
  });

  /** Reads a link (`location.hash`); a bad one is explained and gives null. */
  function parseLink(hash) {
    // The tour's step (`lesson=N`) is the tour's (www/lesson.js), not the core's.
    hash = splitLessonLink(hash).hash;
    if (!hash || hash === '#') return null;
    try {
      return wasm.Link.parse(hash);
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return null;
    }
  }

  /** Applies a parsed link (owned): its page setting, run, predator and presentation mode; returns whether it replaced the run. */
  function applyLink(link) {
    const view = link.view();
    // A page setting, not the run's: it changes how fast the run goes, never what it gives.
    if (view.workers !== undefined) ui.setWorkers(view.workers);
    let replaced = false;
    if (view.names_run) {
      // What the run evolves: the link's `mode` (docs/url-format.md), else the paper's experiment.
      actions.setMode({ kind: view.mode ?? MODE.predator, against: view.against ?? null, from: 'the link' });
      actions.useParams(link.params());
      try {
        actions.newRun();
        replaced = true;
        say(`Link opened: ${store.state.params.summary()}. Press Start to run it; the fingerprint will match the shared run's.`);
      } catch (e) {
        ui.notify(e.message ?? String(e));
      }
    }
    link.free();
    if (view.predator) {
      const policy = wasm.Policy.parse(view.predator);
      const start = view.random_start ? { random: (Math.random() * 2 ** 32) >>> 0 } : { fixed: view.start ?? 1 };
      els.input.value = policy.text();
      // A run's best keeps the name the link gives it (generation=…&trial=…); one of the paper's predators keeps
      // its name (www/gallery-panel.js), as the comparison gives it.
      const named = view.origin;
      const note = named ? `${named[0].toUpperCase()}${named.slice(1)}, of the run that shared it` : paperNote(policy.text());
      const prey = view.prey ? wasm.Policy.parse(view.prey) : null;
      actions.showOwn('link', policy, ui.replay.validStart(start), note, prey);
      // `vs=…`: the predator it is compared with, side by side from the same start.
      if (view.versus) actions.compareWith(wasm.Policy.parse(view.versus));
    }
    if (view.present) actions.setPresent(true);
    return replaced;
  }

  /** Opens the page's own link at start-up (there is no run in progress yet); a bad one leaves the page as it opens. */
  function openLink(hash) {
    linkOpened = true;
    const link = parseLink(hash);
    if (link) applyLink(link);
    keepLinkCurrent();
  }

  /** Whether the question for a link opened in the address bar is open (it then answers for the newest address). */
  let linkAsking = false;
  /**
   * A link opened in the address bar of the open page (`hashchange`). One that names a run replaces the run in
   * progress only when the person agrees, as for Reset, and its saved copy then goes with it; declined, nothing
   * changes and the address names what is shown again. (A newer address typed while the question is open is the
   * one opened when the answer is yes.)
   */
  async function linkChanged() {
    if (linkAsking) return;
    const hash = location.hash;
    let link = parseLink(hash);
    if (link?.view().names_run) {
      linkAsking = true;
      const yes = await ui.mayDiscard('Opening this link replaces the run in progress with a new run.');
      linkAsking = false;
      if (!yes || location.hash !== hash) {
        link.free();
        link = yes ? parseLink(location.hash) : null;
      }
    }
    if (link && applyLink(link)) ui.forgetSaved();
    keepLinkCurrent();
  }
  window.addEventListener('hashchange', () => { linkChanged(); });

  /**
   * The link that says what the page shows now: the chosen predator (`#c=…&start=…` in its trial's world), or the
   * run (`#seed=…`, unless it is the paper's settings with the default seed, which need none); `&present` in
   * presentation mode; `&embed` in the view for a frame (www/embed.js), or when `embed` says so.
   */
  function currentLink(embed = ui.embedded) {
    const { following, shown, run, present, compare } = store.state;
    let hash = '';
    if (!following && shown.policy && compare) {
      hash = comparisonLink();
    } else if (!following && shown.policy) {
      hash = predatorLink();
    } else {
      const params = run.params();
      const plain = new wasm.Params();
      if (!params.equals(plain) || run.status().mode !== MODE.predator) hash = runLink(run, params);
      params.free();
      plain.free();
    }
    hash = withLesson(hash, store.state.lesson);
    if (present) hash = hash ? `${hash}&present` : '#present';
    if (embed) hash = hash ? `${hash}&embed` : '#embed';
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
  for (const topic of ['shown', 'present', 'run', 'params', 'compare', 'lesson']) store.on(topic, () => { if (linkOpened) keepLinkCurrent(); });

  return {
    openLink, say, copyPredator,
    /** Copies the link to what the page shows now (`what` names it in the message). */
    copyCurrent: (what) => copy(base() + currentLink(), what),
    /** Copies `text` (`what` names it in the message). */
    copyText: copy,
    /** The address of what the page shows now: in the full page, or (`embed`) in the view for a frame. */
    pageLink: (embed = false) => base() + currentLink(embed),
    /** The address of the shown predator (from its start, in its trial's world), or null when there is none. */
    predatorUrl: () => { const link = predatorLink(); return link ? base() + link : null; },
  };
}
