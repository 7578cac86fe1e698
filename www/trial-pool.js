// trial-pool.js: "As fast as possible" with Web Workers: every worker evolves a whole trial (a TrialRunner in its
// wasm, src/wasm/trial.rs), as `cga experiment` runs its trials side by side on threads. The trial the page's run
// is on (the one it shows) goes to one worker, the trials after it to the others, one each; a worker whose trial
// ends gets the next one not yet handed out. A worker sends its trial's state after a generation, at most every
// SHOWN_MS for the shown trial (every BACKGROUND_MS for the others; less often where writing it would cost more
// than a twentieth of the worker's time) and always at the trial's end; the page keeps only the latest state of
// each trial. Every animation frame the run takes in (`Run.adopt_trial_state`, which checks it as it checks any
// reply) the latest state of its trial in progress; when that state is the trial's end, the run moves on to the
// next trial, whose latest state is taken in the next frame (one state a frame keeps the frame short). So the run
// is always at a real, saveable state, and the bits are those of the run evolved in one piece, with any number of
// workers.
// A worker left with no trial to run (the last trials are out) helps one still running: the page gives the two a
// MessageChannel, and the trial's worker shares each phase with it directly (evaluation-worker.js), with the same
// bits, so the last trial does not leave a core idle.
// Pause, a slower speed, Step, Reset and a new run drop every worker's trial (`stop`): nothing evaluated after it
// is taken in, and the run stays at the last state it took. The workers themselves (starting them, their failure
// and their notice) are evolver.js's; this module only hands out trials and takes their states back.

/** The shown trial's worker sends its state at most this often (ms): about once a frame. */
export const SHOWN_MS = 15;
/** The other workers send theirs this rarely (each costs the worker a copy of its state as JSON). */
export const BACKGROUND_MS = 250;

/**
 * Creates the trial pool of `host`: { app (the evolver's app: `run`, `runId`), slots() (the live workers:
 * { worker, busyMs }), fail(slot, what) (drops a worker with the evolver's notice), completed(n) }.
 */
export function createTrialPool(host) {
  /** Counts the hand-outs: a state whose epoch is not this one's was made for a run or a pause since replaced. */
  let epoch = 0;
  /** Whether trials are out in this epoch. */
  let active = false;
  /** The trial (0-based) each worker evolves in this epoch. */
  const assigned = new Map();
  /** The latest state of each trial not yet taken in: k → { state (JSON), done, slot }. */
  const latest = new Map();
  /** The worker helping each worker's trial in this epoch: owner → helper. */
  const helpers = new Map();
  /** The generation each trial evolved by a worker has reached, as its latest state says: k → { generation, done }. */
  const reached = new Map();
  /** The next trial to hand out. */
  let next = 0;
  /** The run's spec for the workers (`Run.trial_spec_json()`), read once per run: [runId, JSON]. */
  let spec = [-1, ''];
  /** Totals since the page opened, for the benchmark. */
  const totals = {
    handedOut: 0, states: 0, adopted: 0, adoptMs: 0, adoptMaxMs: 0, dropped: 0, postMs: 0, waitedMs: 0, helpers: 0, sharedPhases: 0,
  };

  /** The trial the run is on, 0-based (undefined when it is done). */
  const current = () => {
    const st = host.app.run.status();
    return st.done ? undefined : st.trial_number - 1;
  };

  /** Gives `slot` trial `k`, from the latest state known of it (or the run's own, for the trial it is on). */
  function assign(slot, k) {
    const run = host.app.run;
    let state = latest.get(k)?.state;
    const st = run.status();
    if (state === undefined && k === current() && (st.current_generation > 0 || st.progress > 0)) {
      state = run.trial_state_json();
    }
    assigned.set(slot, k);
    slot.heard = performance.now(); // the evolver's watchdog counts its silence from now
    totals.handedOut += 1;
    slot.worker.postMessage({ trial: { epoch, k, spec: spec[1], state, every: k === current() ? SHOWN_MS : BACKGROUND_MS } });
  }

  /** The next trial that is neither handed out nor finished in a state not yet taken in, or undefined. */
  function nextTrial() {
    const trials = host.app.run.status().trials;
    while (next < trials && latest.get(next)?.done) next += 1;
    return next < trials ? next++ : undefined;
  }

  /** Gives `slot`, which has no trial, to the first trial still running that has no helper, to help it. */
  function offerHelp(slot) {
    const owner = [...assigned].filter(([o]) => o !== slot && !helpers.has(o)).sort((a, b) => a[1] - b[1])[0];
    if (!owner) return;
    const [ownerSlot, k] = owner;
    const channel = new MessageChannel();
    helpers.set(ownerSlot, slot);
    totals.helpers += 1;
    ownerSlot.worker.postMessage({ help: { epoch, k }, port: channel.port1 }, [channel.port1]);
    slot.worker.postMessage({ helping: { epoch }, port: channel.port2 }, [channel.port2]);
  }

  /** Hands the trial the run is on and the ones after it to the workers, one each. */
  function start() {
    const k = current();
    if (k === undefined) return;
    epoch += 1;
    active = true;
    assigned.clear();
    if (spec[0] !== host.app.runId) spec = [host.app.runId, host.app.run.trial_spec_json()];
    next = k;
    helpers.clear();
    for (const slot of host.slots()) {
      const t = nextTrial();
      if (t === undefined) offerHelp(slot);
      else assign(slot, t);
    }
  }

  /** The worker that evolves trial `k` in this epoch, if any. */
  const holder = (k) => [...assigned].find(([, t]) => t === k)?.[0];

  /** Takes in the latest state of the run's trial in progress, and of the next ones while each ends. */
  function adopt() {
    const run = host.app.run;
    let n = 0;
    for (let k = current(); k !== undefined && latest.has(k); k = current()) {
      const got = latest.get(k);
      latest.delete(k);
      const t0 = performance.now();
      try {
        n += run.adopt_trial_state(got.state);
      } catch (e) {
        refuse(got.slot, `sent a trial state the run refused (${e.message ?? e})`);
        break;
      } finally {
        const ms = performance.now() - t0;
        totals.adoptMs += ms;
        totals.adoptMaxMs = Math.max(totals.adoptMaxMs, ms);
      }
      totals.adopted += 1;
      if (!got.done) break;
      if (current() === k) { // it said the trial ended, and its state says otherwise
        refuse(got.slot, `said trial ${k + 1} had ended, but its state does not`);
        break;
      }
      // The next trial is the one shown now: its worker sends its state as often as the shown trial's. Its
      // latest state is taken in next frame: one state a frame (a trial's end is ~200 KB of JSON to read).
      const shown = current();
      holder(shown)?.worker.postMessage({ every: SHOWN_MS, epoch, k: shown });
      break;
    }
    host.completed(n);
  }

  /** A worker sent what the run cannot take: it is dropped (with the notice), and what it sent is forgotten. */
  function refuse(slot, what) {
    for (const [k, got] of latest) if (got.slot === slot) latest.delete(k);
    host.fail(slot, what);
  }

  return {
    /** Whether trials are out (the run at full speed, evolved by the workers). */
    active: () => active,
    /** Whether `slot` evolves a trial now (for the evolver's watchdog). */
    holds: (slot) => active && assigned.has(slot),
    /** The worker helping `slot`'s trial, if any. */
    helperOf: (slot) => (active ? helpers.get(slot) : undefined),
    /** Called every animation frame at full speed: takes in the latest states and hands the trials out. */
    frame() {
      adopt();
      if (!active) start();
    },
    /** A worker's trial message: { epoch, k, state, done, ms, waited, postMs } or { epoch, k, error }. */
    received(slot, m) {
      if (m?.epoch !== epoch || !active) {
        totals.dropped += 1;
        return;
      }
      if (Number.isFinite(m.ms)) slot.busyMs += m.ms;
      const helper = helpers.get(slot);
      if (helper && Number.isFinite(m.helperMs)) helper.busyMs += m.helperMs;
      if (Number.isFinite(m.shared)) totals.sharedPhases += m.shared;
      if (Number.isFinite(m.postMs)) totals.postMs += m.postMs;
      if (Number.isFinite(m.waited)) totals.waitedMs += m.waited;
      if (m.error !== undefined) {
        host.fail(slot, `stopped: ${m.error}`);
        return;
      }
      if (assigned.get(slot) !== m.k) {
        refuse(slot, `sent the state of trial ${Number(m.k) + 1}, which it was not given`);
        return;
      }
      totals.states += 1;
      latest.set(m.k, { state: m.state, done: m.done === true, slot });
      if (Number.isFinite(m.generation)) reached.set(m.k, { generation: m.generation, done: m.done === true });
      if (m.done === true) {
        assigned.delete(slot);
        helpers.delete(slot);
        const t = nextTrial();
        if (t !== undefined) assign(slot, t);
        else offerHelp(slot);
        // Its helper (if it had one) is free too.
        if (helper) offerHelp(helper);
      }
    },
    /**
     * Drops every worker's trial (their states that come later are dropped too). With `keep`, the latest states
     * already here stay, to be taken in or resumed from (a worker failed, or the pool changed); else they go too
     * (Pause, a slower speed, Step, a new run): the run stays at the last state it took in.
     */
    stop(keep = false) {
      if (!keep) { latest.clear(); reached.clear(); }
      if (!active) return;
      active = false;
      epoch += 1;
      assigned.clear();
      helpers.clear();
      for (const slot of host.slots()) slot.worker.postMessage({ stopTrials: epoch });
    },
    /**
     * Totals since the page opened: trials handed out, states received, taken in and dropped; the page's ms taking
     * them in (in all, and the longest), the workers' ms writing them, and the ms the workers waited between
     * generations (for a trial); helpers given to a trial, and the phases they shared.
     */
    stats: () => ({ ...totals }),
    /**
     * The work (episodes, as `Run.status().work_done` counts them) of the trials after the run's current one that
     * workers have evolved and the run has not taken in yet: counted as it is done, so the progress bar moves with
     * every worker's work, not in jumps as their trials are taken in.
     */
    workElsewhere() {
      const k0 = current();
      if (k0 === undefined) return 0;
      const { run } = host.app;
      let work = 0;
      for (const [k, r] of reached) {
        if (k > k0) work += run.trial_work(r.generation, r.done);
        else if (k < k0) reached.delete(k);
        // The trial the run has just moved on to: its worker is ahead until its latest state is taken in.
        else work += Math.max(0, run.trial_work(r.generation, r.done) - run.trial_work(run.status().current_generation, false));
      }
      return work;
    },
    /**
     * What is left of the experiment, trial by trial, for the time left (status.js): { running (the work left of
     * each trial a worker evolves now), queued (that of each trial not handed out yet), workers }, or null when no
     * trials are out. `st` is the run's `status()`.
     */
    schedule(st) {
      const k0 = current();
      if (!active || k0 === undefined) return null;
      const { run } = host.app;
      const whole = run.trial_work(st.generations, true);
      const running = [];
      const queued = [];
      for (let k = k0; k < st.trials; k++) {
        const r = reached.get(k);
        if (r?.done) continue;
        let done = r ? run.trial_work(r.generation, false) : 0;
        if (k === k0) done = Math.max(done, run.trial_work(st.current_generation, false));
        (holder(k) === undefined ? queued : running).push(Math.max(0, whole - done));
      }
      return { running, queued, workers: host.slots().length };
    },
  };
}
