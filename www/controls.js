// controls.js: the toolbar (Start/Pause, Step, Reset, speed), keyboard shortcuts, and the parameters form (validated in Rust).

const $ = (id) => document.getElementById(id);
const els = {
  start: $('start'), step: $('step'), reset: $('reset'), speed: $('speed'), present: $('present'),
  fields: $('params-fields'), form: $('params-form'), note: $('params-note'), paper: $('params-paper'),
  newSeed: $('params-new-seed'),
  tables: $('param-movement-tables'), tablesError: $('param-movement-tables-error'),
  dialog: $('confirm-reset'), discard: $('confirm-discard'), keep: $('confirm-keep'),
};

/** The parameters form's fields, as the core describes them (`Params.schema()`: name, label, tag, hint, kind, options). */
let fields = [];

/** Builds the form's fields from `schema`; `onChange(name, value)` returns an error message or ''. */
function buildFields(schema, onChange) {
  fields = schema;
  for (const { name, label: text, tag: source, hint, kind, options } of schema) {
    const id = `param-${name}`;
    const wrap = document.createElement('div');
    wrap.className = 'field';
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = `${text} `;
    if (source) {
      const tag = document.createElement('span');
      tag.className = source === 'chosen' ? 'tag chosen' : 'tag';
      tag.textContent = source;
      label.append(tag);
    }
    let input;
    if (kind === 'choice') {
      input = document.createElement('select');
      input.append(...options.map((word) => new Option(word, word)));
    } else {
      input = document.createElement('input');
      input.type = 'text';
      input.inputMode = kind === 'count' ? 'numeric' : 'decimal';
      input.autocomplete = 'off';
      input.spellcheck = false;
    }
    input.id = id;
    input.name = name;
    const help = document.createElement('p');
    help.className = 'hint';
    help.id = `${id}-hint`;
    help.textContent = hint;
    const error = document.createElement('p');
    error.className = 'error';
    error.id = `${id}-error`;
    error.setAttribute('aria-live', 'polite');
    input.setAttribute('aria-describedby', `${help.id} ${error.id}`);
    input.addEventListener('change', () => {
      const message = onChange(name, input.value);
      error.textContent = message;
      input.setAttribute('aria-invalid', message ? 'true' : 'false');
    });
    wrap.append(label, input, help, error);
    els.fields.append(wrap);
  }
}

/** Whether a key event comes from somewhere that types text or chooses (so shortcuts stay out of the way). */
function isTyping(target) {
  return target instanceof HTMLElement
    && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName));
}

/**
 * Wires the toolbar, the shortcuts, the parameters form and the reset question to `store`; `ui` holds notify, the
 * sharing helpers and the saved run. Returns `{ fillParams(), ready(), mayDiscard(why) }`.
 */
export function createControls(wasm, store, ui) {
  const { actions } = store;
  const { sharing, saved } = ui;
  let loaded = false;

  els.start.addEventListener('click', () => toggleRunning());
  els.step.addEventListener('click', () => requestStep());
  els.reset.addEventListener('click', () => requestReset());
  els.present.addEventListener('click', () => actions.setPresent(!store.state.present));
  els.speed.addEventListener('change', () => {
    actions.setSpeed(els.speed.value === 'max' ? Infinity : Number(els.speed.value));
  });

  /**
   * Whether the focus came with a click or tap (not the keyboard or a script): the element a pointer went down on
   * is remembered until the next focus change. (`:focus-visible` cannot tell: a key press makes it match.)
   */
  let pointerDownOn = null;
  let focusedByPointer = false;
  document.addEventListener('pointerdown', (e) => { pointerDownOn = e.target; }, true);
  document.addEventListener('focusin', (e) => {
    focusedByPointer = pointerDownOn instanceof Node && e.target instanceof Node && e.target.contains(pointerDownOn);
    pointerDownOn = null;
  });
  /** Whether the Space being held was taken from a focused button (its release must not press that button). */
  let spaceTaken = false;
  document.addEventListener('keyup', (e) => {
    if (e.key === ' ' && spaceTaken) { e.preventDefault(); spaceTaken = false; }
  });
  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || isTyping(e.target)) return;
    if (els.dialog.open || document.querySelector('dialog[open]')) return;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (key === ' ') {
      // Space on a button or link reached with the keyboard presses it; one that merely kept the focus after a
      // click (Step, a policy cell) does not take Space, which then starts or pauses as everywhere else.
      const control = e.target instanceof HTMLElement && e.target.closest('button, a, summary, [role="button"]');
      if (control && !focusedByPointer) return;
      e.preventDefault();
      spaceTaken = Boolean(control);
      if (!els.start.disabled) toggleRunning();
    } else if (key === 'n') {
      e.preventDefault();
      if (!els.step.disabled) requestStep(e.repeat);
    } else if (key === 'r' && !e.repeat) {
      e.preventDefault();
      if (!els.reset.disabled) requestReset();
    } else if (key === 'p' && !e.repeat) {
      e.preventDefault();
      actions.setPresent(!store.state.present);
    } else if (key === 'Escape' && store.state.present) {
      e.preventDefault();
      actions.setPresent(false);
    }
  });

  buildFields(store.state.params.schema(), (name, value) => {
    try {
      actions.setParam(name, value);
    } catch (e) {
      return e.message ?? String(e);
    }
    return '';
  });
  els.form.addEventListener('submit', (e) => e.preventDefault());
  els.tables.addEventListener('change', () => {
    let message = '';
    try {
      actions.setMovementTables(els.tables.value);
    } catch (e) {
      message = e.message ?? String(e);
    }
    els.tablesError.textContent = message;
    els.tables.setAttribute('aria-invalid', message ? 'true' : 'false');
  });
  els.paper.addEventListener('click', () => actions.usePaperParams());
  els.newSeed.addEventListener('click', () => {
    try {
      actions.setSeed(wasm.random_seed());
    } catch (e) {
      ui.notify(e.message ?? String(e));
    }
  });

  /** After a valid parameter change: apply at once if nothing has been evaluated, else wait for Reset. */
  store.on('params', ({ from }) => {
    if (from !== 'form') fillParams(store.state.params);
    if (from === 'run') { note(''); return; }
    const { run, params, running } = store.state;
    const current = run.params();
    const same = current.equals(params);
    current.free();
    if (same) { note(''); return; }
    if (from === 'link') return; // the link opens a run of its own
    const { has_progress, loaded } = run.status();
    if (!has_progress && !loaded && !running) {
      newRun('');
      note('Applied: nothing had been evaluated yet, so the run now uses these settings.');
    } else {
      note('Changed: press Reset to start a new run with these settings (the run in progress keeps its own).');
    }
  });

  /** A note under the parameters heading. */
  function note(text) { els.note.textContent = text; }

  /** Replaces the run with a new one of the form's parameters, saying `message`. */
  function newRun(message) {
    try {
      actions.newRun();
    } catch (e) {
      ui.notify(e.message ?? String(e));
      return;
    }
    note('');
    if (message) sharing.say(message);
  }

  /** Asks before discarding a run (`title`: the question); resolves to true when the person agrees. */
  function confirmDiscard(text, title = 'Discard this run?') {
    return new Promise((resolve) => {
      $('confirm-reset-title').textContent = title;
      $('confirm-reset-text').textContent = text;
      const done = (answer) => {
        els.discard.removeEventListener('click', yes);
        els.keep.removeEventListener('click', no);
        els.dialog.removeEventListener('cancel', no);
        els.dialog.close();
        resolve(answer);
      };
      const yes = () => done(true);
      const no = (e) => { e?.preventDefault?.(); done(false); };
      els.discard.addEventListener('click', yes);
      els.keep.addEventListener('click', no);
      els.dialog.addEventListener('cancel', no);
      els.dialog.showModal();
    });
  }

  /**
   * Start/Pause. (A saved run offered meanwhile stays offered: the new run is saved under an id of its own.)
   */
  function toggleRunning() {
    actions.setRunning(!store.state.running);
  }
  /** Step (as Start). */
  function requestStep(repeat = false) {
    actions.requestStep(repeat);
  }

  /** Resolves true when nothing would be lost or the person agrees to discard the run in progress. */
  async function mayDiscard(why) {
    const { run, running } = store.state;
    const st = run.status();
    if (!st.has_progress || st.loaded) return true;
    actions.setRunning(false);
    const yes = await confirmDiscard(`${why} The run in progress (trial ${st.trial_number}, generation ${st.latest_generation ?? 0}) will be lost; export it first if you want to keep it.`);
    if (!yes && running) actions.setRunning(true);
    return yes;
  }

  /** Starts a new run from the parameters form (asking before discarding one in progress). */
  async function requestReset() {
    if (!(await mayDiscard('Reset starts a new run with the parameters below.'))) return;
    actions.setRunning(false);
    newRun('A new run is ready: press Start.');
    saved.clear();
  }

  /** Shows the run state on the toolbar buttons. */
  function update() {
    const { run, running } = store.state;
    els.start.textContent = running ? 'Pause' : 'Start';
    els.start.disabled = !loaded || run.status().done;
    els.step.disabled = !loaded || run.status().done;
    els.reset.disabled = !loaded;
    els.start.title = run.status().loaded ? 'A run opened from a file cannot continue: press Reset to run it again from its seed.' : '';
  }
  for (const topic of ['running', 'run', 'finished']) store.on(topic, update);
  store.on('present', () => {
    const on = store.state.present;
    document.body.classList.toggle('presenting', on);
    els.present.textContent = on ? 'Leave presentation' : 'Present';
    els.present.setAttribute('aria-keyshortcuts', on ? 'P Escape' : 'P');
  });
  store.on('run', () => note(''));

  return {
    mayDiscard,
    fillParams: () => fillParams(store.state.params),
    /** The page has loaded: the toolbar comes alive. */
    ready() { loaded = true; update(); },
  };
}

/** Shows `params` in the form and clears its errors. */
function fillParams(params) {
  for (const { name } of fields) {
    const input = $(`param-${name}`);
    input.value = params.get(name);
    input.setAttribute('aria-invalid', 'false');
    $(`param-${name}-error`).textContent = '';
  }
  els.tables.value = params.movement_tables();
  els.tablesError.textContent = '';
  els.tables.setAttribute('aria-invalid', 'false');
}
