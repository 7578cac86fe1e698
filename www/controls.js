// controls.js: the toolbar (Start/Pause, Step, Reset, speed), keyboard shortcuts, and the parameters form (validated in Rust).

const $ = (id) => document.getElementById(id);
const els = {
  start: $('start'), step: $('step'), reset: $('reset'), speed: $('speed'),
  fields: $('params-fields'), form: $('params-form'), note: $('params-note'), paper: $('params-paper'),
  tables: $('param-movement-tables'), tablesError: $('param-movement-tables-error'),
  dialog: $('confirm-reset'), discard: $('confirm-discard'), keep: $('confirm-keep'),
};

/** The parameters form: [name, label, source, hint]; the names are Config's (and `seed`). */
const FIELDS = [
  ['population', 'Population', 'paper', 'Individuals per generation.'],
  ['generations', 'Generations', 'paper', 'Rounds of breeding after the random generation 0.'],
  ['starts_per_generation', 'Starts per generation', 'paper', 'Random start positions every individual runs from.'],
  ['steps', 'Steps per episode', 'paper', 'How long each chase lasts.'],
  ['mutation_rate', 'Mutation rate', 'paper', 'Chance that each bit of a child flips (a fraction like 1/300 is fine).'],
  ['fixed_positions', 'Fixed start positions', 'paper', 'Drawn once per trial, for the comparable evaluation of Figure 5.'],
  ['fixed_interval', 'Fixed evaluation every', 'paper', 'Generations between fixed evaluations.'],
  ['trials', 'Trials', 'paper', 'Independent runs with seeds seed, seed + 1, …'],
  ['fitness', 'Fitness variant', 'chosen', 'paper: best step score, a capture scores 3s + 3s/t²; literal: Eq. 2 taken literally.'],
  ['elitism', 'Elitism', 'chosen', 'Fittest individuals copied unchanged into the next generation.'],
  ['seed', 'Seed', '', 'One seed fixes a whole run, bit for bit.'],
  ['capture_score', 'Capture score', 'paper', 'A step score above this is a capture (405: closer than 19.26).'],
  ['capture_multiplier', 'Capture reward (×)', 'paper', 'A capturing score is multiplied by this.'],
  ['robot_radius', 'Robot radius', 'chosen', 'Each robot is a disc this wide for the wall check.'],
  ['start_min_sep', 'Start separation', 'chosen', 'Start positions closer than this are drawn again.'],
  ['obstacle_near', 'Obstacle near below', 'chosen', 'An infra-red or SONAR wall closer than this is near.'],
  ['obstacle_medium', 'Obstacle medium below', 'chosen', 'A SONAR wall closer than this (not near) is medium_front.'],
  ['target_near', 'Target near below', 'chosen', 'A prey seen by the light sensors closer than this is near.'],
  ['prey_hazard', 'Prey hazard distance', 'chosen', 'The prey flees from anything closer than this; otherwise it waits.'],
];

/** Builds the form's fields; `onChange(name, value)` returns an error message or ''. */
function buildFields(onChange) {
  for (const [name, text, source, hint] of FIELDS) {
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
    if (name === 'fitness') {
      input = document.createElement('select');
      input.append(new Option('paper', 'paper'), new Option('literal', 'literal'));
    } else {
      input = document.createElement('input');
      input.type = 'text';
      input.inputMode = name === 'seed' || !/rate|score|multiplier|radius|sep|near|medium|hazard/.test(name) ? 'numeric' : 'decimal';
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

/** Wires the toolbar, the shortcuts and the parameters form to `app`. */
export function createControls(app) {
  els.start.addEventListener('click', () => app.setRunning(!app.running));
  els.step.addEventListener('click', () => app.requestStep());
  els.reset.addEventListener('click', () => app.requestReset());
  els.speed.addEventListener('change', () => {
    app.speed = els.speed.value === 'max' ? Infinity : Number(els.speed.value);
  });

  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || isTyping(e.target)) return;
    if (els.dialog.open || document.querySelector('dialog[open]')) return;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (key === ' ') {
      // Space on a focused button or link activates that control instead.
      if (e.target instanceof HTMLElement && e.target.closest('button, a, summary, [role="button"]')) return;
      e.preventDefault();
      if (!els.start.disabled) app.setRunning(!app.running);
    } else if (key === 'n') {
      e.preventDefault();
      if (!els.step.disabled) app.requestStep(e.repeat);
    } else if (key === 'r' && !e.repeat) {
      e.preventDefault();
      if (!els.reset.disabled) app.requestReset();
    }
  });

  buildFields((name, value) => {
    try {
      app.params.set(name, value);
    } catch (e) {
      return e.message ?? String(e);
    }
    app.paramsChanged();
    return '';
  });
  els.form.addEventListener('submit', (e) => e.preventDefault());
  els.tables.addEventListener('change', () => {
    let message = '';
    try {
      app.params.set_movement_tables(els.tables.value);
      app.paramsChanged();
    } catch (e) {
      message = e.message ?? String(e);
    }
    els.tablesError.textContent = message;
    els.tables.setAttribute('aria-invalid', message ? 'true' : 'false');
  });
  els.paper.addEventListener('click', () => {
    const seed = app.params.seed();
    app.params.free();
    app.params = app.wasm.Params.paper();
    app.params.set('seed', seed);
    fillParams(app);
    app.paramsChanged();
  });

  /** Asks before discarding a run in progress; resolves to true when the person agrees. */
  function confirmDiscard(text) {
    return new Promise((resolve) => {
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

  return {
    confirmDiscard,
    /** Shows the run state on the toolbar buttons. */
    update() {
      const run = app.run;
      els.start.textContent = app.running ? 'Pause' : 'Start';
      els.start.disabled = run.is_done();
      els.step.disabled = run.is_done();
      els.reset.disabled = false;
      els.start.title = run.is_loaded() ? 'A run opened from a file cannot continue: press Reset to run it again from its seed.' : '';
    },
    fillParams: () => fillParams(app),
    /** A note under the parameters heading. */
    note(text) { els.note.textContent = text; },
  };
}

/** Shows `app.params` in the form and clears its errors. */
export function fillParams(app) {
  for (const [name] of FIELDS) {
    const input = $(`param-${name}`);
    input.value = app.params.get(name);
    input.setAttribute('aria-invalid', 'false');
    $(`param-${name}-error`).textContent = '';
  }
  els.tables.value = app.params.movement_tables();
  els.tablesError.textContent = '';
  els.tables.setAttribute('aria-invalid', 'false');
}
