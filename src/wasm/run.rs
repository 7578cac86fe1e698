//! A run as the page sees it: the paper's experiment evolving live, advanced within a
//! time budget per animation frame, or a run opened from an exported file.
//!
//! [`Run::advance`] evaluates one individual at a time until the frame's budget is
//! spent, so the generations that also run the fixed evaluation (ten times the work at
//! the paper's settings) spread over several frames and no task blocks the page. The
//! split does not change a single bit of the results. The page normally evaluates in a
//! Web Worker instead ([`Run::next_batch`], [`Run::complete_batch`], see
//! [`super::batch`]), and uses `advance` only where no worker can start.

use super::batch::{decode_results, Batch};
use super::{js_error, now_ms, Params, Policy, World};
use crate::cga::batch::BatchKey;
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::experiment::{trial_seed, Experiment, ExperimentState, PAPER_GENERATIONS};
use crate::cga::fingerprint::hex;
use crate::cga::record::GenerationRecord;
use crate::cga::side::{Role, Side};
use crate::formats::{self, RunFile};
use crate::summary::{self, Work};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The generations whose best individuals the paper's section 5 describes.
#[wasm_bindgen]
pub fn paper_generations() -> Vec<u32> {
    PAPER_GENERATIONS.to_vec()
}

/// Where a run stands, read by the page once per refresh ([`Run::status`]): one object
/// instead of a call per number. Optional fields are `undefined` before anything has
/// been evaluated.
#[derive(Clone, Debug, Serialize)]
pub struct RunStatus {
    pub trials: u32,
    pub generations: u32,
    /// The trial in progress, 1-based (the last one when done).
    pub trial_number: u32,
    pub trials_started: u32,
    /// The generation being evaluated in the trial in progress, and how much of it is done (0..1).
    pub current_generation: u32,
    pub progress: f64,
    /// The latest evaluated generation and its trial (0-based), with its statistics on
    /// its own starts.
    pub latest_trial: Option<u32>,
    pub latest_generation: Option<u32>,
    pub best: Option<f64>,
    pub mean: Option<f64>,
    pub capture_rate: Option<f64>,
    pub best_capture_rate: Option<f64>,
    pub starts_per_generation: u32,
    pub fixed_positions: u32,
    /// Episodes of the whole experiment done and in all (fixed evaluations included).
    pub work_done: f64,
    pub work_total: f64,
    /// Trials finished (all of them for an opened file).
    pub trials_finished: u32,
    pub done: bool,
    pub loaded: bool,
    pub has_progress: bool,
    pub fingerprint: String,
    /// What the run evolves: `predator` (the paper's), `prey` (against a fixed
    /// predator) or `coevolve` (see [`Run::mode`]).
    pub mode: &'static str,
    /// In a co-evolution, the latest prey record's best and mean fitness and capture
    /// rate (the predators' are `best`, `mean` and `capture_rate`).
    pub prey_best: Option<f64>,
    pub prey_mean: Option<f64>,
    pub prey_capture_rate: Option<f64>,
    /// In a co-evolution, the capture rate of the latest prey champion (one minus its
    /// escape rate).
    pub prey_best_capture_rate: Option<f64>,
}

#[derive(Clone, Debug)]
enum Source {
    Live(Box<Experiment>),
    Loaded(Box<RunFile>),
}

/// A live or loaded run.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Run {
    source: Source,
}

impl Run {
    fn live(exp: Experiment) -> Run {
        Run {
            source: Source::Live(Box::new(exp)),
        }
    }

    pub(crate) fn config(&self) -> &crate::Config {
        match &self.source {
            Source::Live(e) => e.config(),
            Source::Loaded(f) => &f.config,
        }
    }

    fn seed_value(&self) -> u64 {
        match &self.source {
            Source::Live(e) => e.seed(),
            Source::Loaded(f) => f.seed,
        }
    }

    /// What the run evolves.
    pub(crate) fn setup(&self) -> Setup {
        match &self.source {
            Source::Live(e) => *e.setup(),
            Source::Loaded(f) => f.setup,
        }
    }

    /// Every trial's generation records so far, in trial order (the trial in progress
    /// last, possibly empty): of its one population, or of a co-evolution's predators.
    pub(crate) fn histories(&self) -> Vec<&[GenerationRecord]> {
        match &self.source {
            Source::Live(e) => e
                .finished()
                .iter()
                .map(|t| t.history.as_slice())
                .chain(e.current().map(|t| t.history()))
                .collect(),
            Source::Loaded(f) => f.trials.iter().map(|t| t.history.as_slice()).collect(),
        }
    }

    /// Like [`Run::histories`], of the population of `role` (none if the run has none).
    pub(crate) fn histories_of(&self, role: Role) -> Vec<&[GenerationRecord]> {
        let setup = self.setup();
        match setup.population_of(role) {
            None => Vec::new(),
            Some(0) => self.histories(),
            Some(_) => match &self.source {
                Source::Live(e) => e
                    .finished()
                    .iter()
                    .map(|t| t.prey_history.as_slice())
                    .chain(e.current().and_then(|t| t.history_of(role)))
                    .collect(),
                Source::Loaded(f) => f.trials.iter().map(|t| t.prey_history.as_slice()).collect(),
            },
        }
    }

    /// The most recent generation record and its trial (0-based).
    pub(crate) fn latest(&self) -> Option<(usize, &GenerationRecord)> {
        self.histories()
            .into_iter()
            .enumerate()
            .rev()
            .find_map(|(k, h)| h.last().map(|r| (k, r)))
    }

    fn record(&self, trial: u32, generation: u32) -> Result<&GenerationRecord, JsError> {
        self.record_of(self.first_role(), trial, generation)
    }

    /// The role of the run's first population (the one [`Run::histories`] holds).
    fn first_role(&self) -> Role {
        self.setup().roles()[0]
    }

    fn record_of(
        &self,
        role: Role,
        trial: u32,
        generation: u32,
    ) -> Result<&GenerationRecord, JsError> {
        let h = self.histories_of(role);
        if self.setup().population_of(role).is_none() {
            return Err(js_error(format!("This run evolves no {}.", role.name())));
        }
        let started = h.len();
        let history = h.get(trial as usize).copied().ok_or_else(|| {
            js_error(format!(
                "Trial {} has not started yet ({} so far).",
                trial + 1,
                started
            ))
        })?;
        history.get(generation as usize).ok_or_else(|| {
            js_error(format!(
                "Generation {generation} of trial {} has not been evaluated yet.",
                trial + 1
            ))
        })
    }
}

#[wasm_bindgen]
impl Run {
    /// A new run of these parameters, not yet evaluated.
    #[wasm_bindgen(constructor)]
    pub fn new(params: &Params) -> Result<Run, JsError> {
        Experiment::new(params.0.config.clone(), params.0.seed)
            .map(Run::live)
            .map_err(|e| js_error(format!("Cannot start a run: {e}")))
    }

    /// A new run of prey evolving against the fixed predator `predator` (64 octal
    /// digits), not yet evaluated (docs/model.md section 11).
    pub fn prey(params: &Params, predator: &str) -> Result<Run, JsError> {
        let predator = Chromosome::parse(predator).map_err(|e| {
            js_error(format!(
                "The predator to evolve against is not a chromosome: {e}."
            ))
        })?;
        Experiment::with_setup(
            params.0.config.clone(),
            params.0.seed,
            Setup::prey_against(predator),
        )
        .map(Run::live)
        .map_err(|e| js_error(format!("Cannot start a run: {e}")))
    }

    /// A new co-evolution of predators and prey, not yet evaluated (docs/model.md
    /// section 11).
    pub fn coevolution(params: &Params) -> Result<Run, JsError> {
        Experiment::with_setup(params.0.config.clone(), params.0.seed, Setup::Coevolution)
            .map(Run::live)
            .map_err(|e| js_error(format!("Cannot start a run: {e}")))
    }

    /// What the run evolves: `predator` (the paper's predators against the rule
    /// prey), `prey` (prey against the fixed predator [`Run::against`]) or `coevolve`.
    pub fn mode(&self) -> String {
        mode_name(&self.setup()).to_string()
    }

    /// The fixed predator a prey run evolves against (64 octal digits), if it is one.
    pub fn against(&self) -> Option<String> {
        match self.setup() {
            Setup::One(Side::Prey { against }) => Some(against.to_string()),
            _ => None,
        }
    }

    /// A run saved by `state_json`, continuing exactly where it stopped.
    pub fn restore(state_json: &str) -> Result<Run, JsError> {
        let state: ExperimentState = serde_json::from_str(state_json).map_err(|e| {
            // The parser's message may quote the saved text (an unknown variant).
            let e = crate::quote::shown_within(&e.to_string(), 200);
            js_error(format!("The saved run cannot be read: {e}"))
        })?;
        Experiment::from_state(state)
            .map(Run::live)
            .map_err(|e| js_error(format!("The saved run cannot be restored: {e}")))
    }

    /// A run exported with `export_json` (read-only: it can be replayed and plotted).
    pub fn open(file_json: &str) -> Result<Run, JsError> {
        RunFile::parse(file_json)
            .map(|f| Run {
                source: Source::Loaded(Box::new(f)),
            })
            .map_err(|e| js_error(format!("This file cannot be opened: {e}.")))
    }

    /// The whole state of a live run as JSON (for localStorage).
    pub fn state_json(&self) -> Result<String, JsError> {
        match &self.source {
            Source::Live(e) => serde_json::to_string(&e.state()).map_err(js_error),
            Source::Loaded(_) => Err(js_error(
                "A run opened from a file cannot be continued, so it is not saved.",
            )),
        }
    }

    /// The run file: configuration, seed, per-generation statistics, best chromosome
    /// per generation and fingerprints.
    pub fn export_json(&self) -> Result<String, JsError> {
        let file = match &self.source {
            Source::Live(e) => RunFile::of(e),
            Source::Loaded(f) => (**f).clone(),
        };
        Ok(file.to_json())
    }

    /// The per-generation statistics as CSV.
    pub fn export_csv(&self) -> String {
        match &self.source {
            Source::Live(e) => RunFile::of(e).csv(),
            Source::Loaded(f) => f.csv(),
        }
    }

    /// This run's configuration and seed.
    pub fn params(&self) -> Params {
        Params(formats::Params {
            config: self.config().clone(),
            seed: self.seed_value(),
        })
    }

    /// Whether this run was opened from a file.
    pub fn is_loaded(&self) -> bool {
        matches!(self.source, Source::Loaded(_))
    }

    /// Whether every trial has finished (always true for an opened file).
    pub fn is_done(&self) -> bool {
        match &self.source {
            Source::Live(e) => e.is_done(),
            Source::Loaded(_) => true,
        }
    }

    /// Whether any evaluation has been done (there is something to lose).
    pub fn has_progress(&self) -> bool {
        match &self.source {
            Source::Live(e) => {
                self.latest().is_some()
                    || e.current().is_some_and(|t| t.generation_progress() > 0.0)
            }
            Source::Loaded(_) => false,
        }
    }

    /// Evaluates for about `budget_ms` milliseconds, or until `max_generations`
    /// generations have completed; returns how many completed. Work goes one
    /// individual at a time (10 episodes, or 100 in a fixed evaluation, well under a
    /// millisecond), with the clock read after each, so a frame overruns its budget by
    /// at most one individual however uneven the cost of episodes is (remembered
    /// episodes cost nothing, a chase costs the most).
    pub fn advance(&mut self, budget_ms: f64, max_generations: u32) -> u32 {
        let Source::Live(exp) = &mut self.source else {
            return 0;
        };
        let t0 = now_ms();
        let mut generations = 0u32;
        while generations < max_generations && !exp.is_done() {
            generations += exp.advance(1).generations;
            if t0 == 0.0 || now_ms() - t0 >= budget_ms {
                break;
            }
        }
        generations
    }

    /// Completes the generation being evaluated in one go (for tests and scripts; the
    /// page paces it with `advance`).
    pub fn step_generation(&mut self) -> u32 {
        let Source::Live(exp) = &mut self.source else {
            return 0;
        };
        exp.step_generation().generations
    }

    /// The next share of evaluation for the Web Worker: at most `max_individuals`
    /// individuals of the current phase (undefined when done, or for an opened file).
    pub fn next_batch(&mut self, max_individuals: u32) -> Option<Batch> {
        let Source::Live(exp) = &mut self.source else {
            return None;
        };
        exp.next_batch(max_individuals as usize)
            .map(|b| Batch::of(&b))
    }

    /// Takes back the worker's results for the batch with these key fields (as read
    /// from the `Batch`; `role` is its population's, `predator` when left out); returns the generations completed (0 or 1). Results for any
    /// other batch than the one `next_batch` last handed out, more or fewer results
    /// than it had individuals, or results no evaluation could give are refused with
    /// the reason, changing nothing.
    pub fn complete_batch(
        &mut self,
        trial: u32,
        generation: u32,
        fixed: bool,
        first: u32,
        results: &[f64],
        role: Option<String>,
    ) -> Result<u32, JsError> {
        let role = parse_role(role.as_deref())?;
        let Source::Live(exp) = &mut self.source else {
            return Err(js_error("A run opened from a file is not evaluated."));
        };
        let results =
            decode_results(results).map_err(|e| js_error(format!("Unreadable results: {e}.")))?;
        let key = BatchKey {
            trial,
            generation,
            role,
            fixed,
            first: first as usize,
            len: results.len(),
        };
        exp.complete_batch(&key, &results)
            .map(|p| p.generations)
            .map_err(|e| js_error(format!("The results were not taken: {e}.")))
    }

    /// What a Web Worker needs to run any of this run's trials (`TrialRunner.start`,
    /// `TrialRunner.resume`): its configuration, seed and setup, as JSON.
    pub fn trial_spec_json(&self) -> Result<String, JsError> {
        match &self.source {
            Source::Live(e) => serde_json::to_string(&e.spec()).map_err(js_error),
            Source::Loaded(_) => Err(js_error("A run opened from a file is not evaluated.")),
        }
    }

    /// The state of the trial in progress as JSON, for `TrialRunner.resume` (undefined
    /// when every trial has finished, or for an opened file).
    pub fn trial_state_json(&self) -> Result<Option<String>, JsError> {
        let Source::Live(e) = &self.source else {
            return Ok(None);
        };
        e.current()
            .map(|t| serde_json::to_string(t.state()).map_err(js_error))
            .transpose()
    }

    /// Takes in the trial in progress as a worker ran it further (its
    /// `TrialRunner.state_json()`): the run replaces its trial in progress with it and,
    /// when it has finished, moves on to the next trial; returns the generations this
    /// completed. A state that cannot be read, is not of the trial in progress, goes
    /// back, rewrites records already taken or does not hold together is refused with
    /// the reason, changing nothing.
    pub fn adopt_trial_state(&mut self, state_json: &str) -> Result<u32, JsError> {
        let Source::Live(exp) = &mut self.source else {
            return Err(js_error("A run opened from a file is not evaluated."));
        };
        let state = super::trial::parse_trial_state(state_json)?;
        exp.adopt_trial(state)
            .map_err(|e| js_error(format!("The trial state was not taken: {e}.")))
    }

    /// Where the run stands, as one plain object (see [`RunStatus`]).
    pub fn status(&self) -> Result<JsValue, JsError> {
        let c = self.config();
        let latest = self.latest();
        let prey_histories = match self.setup() {
            Setup::Coevolution => self.histories_of(Role::Prey),
            Setup::One(_) => Vec::new(),
        };
        let prey = prey_histories.iter().rev().find_map(|h| h.last());
        let (work, finished) = match &self.source {
            Source::Live(e) => (Work::of(e), e.finished().len() as u32),
            Source::Loaded(f) => {
                let total = summary::trial_episodes(c) as f64 * f64::from(c.trials);
                (Work { done: total, total }, f.trials.len() as u32)
            }
        };
        let status = RunStatus {
            trials: c.trials,
            generations: c.generations,
            trial_number: self.trial_number(),
            trials_started: self.trials_started(),
            current_generation: self.current_generation(),
            progress: self.progress(),
            latest_trial: latest.map(|(k, _)| k as u32),
            latest_generation: latest.map(|(_, r)| r.generation),
            best: latest.map(|(_, r)| r.stats.best),
            mean: latest.map(|(_, r)| r.stats.mean),
            capture_rate: latest.map(|(_, r)| r.stats.capture_rate),
            best_capture_rate: latest.map(|(_, r)| r.stats.best_capture_rate),
            starts_per_generation: c.starts_per_generation as u32,
            fixed_positions: c.fixed_positions as u32,
            work_done: work.done,
            work_total: work.total,
            trials_finished: finished,
            done: self.is_done(),
            loaded: self.is_loaded(),
            has_progress: self.has_progress(),
            fingerprint: self.fingerprint(),
            mode: mode_name(&self.setup()),
            prey_best: prey.map(|r| r.stats.best),
            prey_mean: prey.map(|r| r.stats.mean),
            prey_capture_rate: prey.map(|r| r.stats.capture_rate),
            prey_best_capture_rate: prey.map(|r| r.stats.best_capture_rate),
        };
        serde_wasm_bindgen::to_value(&status).map_err(js_error)
    }

    /// What the finished trials `trials` (0-based; all finished ones when empty) show:
    /// generation 0 and 50 on the fixed positions, the change from 170 to the last
    /// generation, the best capture rate and, with `find_best`, the best predator (see
    /// [`crate::summary`]).
    pub fn summary(&self, trials: Vec<u32>, find_best: bool) -> Result<JsValue, JsError> {
        let histories = self.histories();
        let finished = match &self.source {
            Source::Live(e) => e.finished().len() as u32,
            Source::Loaded(f) => f.trials.len() as u32,
        };
        let trials: Vec<u32> = if trials.is_empty() {
            (0..finished).collect()
        } else {
            trials.into_iter().filter(|&k| k < finished).collect()
        };
        let s = summary::summarize(
            self.config(),
            self.seed_value(),
            &histories,
            &trials,
            find_best,
        );
        serde_wasm_bindgen::to_value(&s).map_err(js_error)
    }

    /// The configuration as JSON (for the worker's `BatchEvaluator`).
    pub fn config_json(&self) -> String {
        self.config().to_json()
    }

    /// Trials in the configuration.
    pub fn trials(&self) -> u32 {
        self.config().trials
    }

    /// Generations per trial after generation 0.
    pub fn generations(&self) -> u32 {
        self.config().generations
    }

    /// Trials with records so far (including the one in progress).
    pub fn trials_started(&self) -> u32 {
        self.histories().len() as u32
    }

    /// The trial in progress, 1-based (the last one when done).
    pub fn trial_number(&self) -> u32 {
        match &self.source {
            Source::Live(e) => (e.trial_index() + 1).min(e.config().trials),
            Source::Loaded(f) => f.trials.len() as u32,
        }
    }

    /// The generation being evaluated in the trial in progress.
    pub fn current_generation(&self) -> u32 {
        match &self.source {
            Source::Live(e) => e
                .current()
                .map_or(e.config().generations, |t| t.generation()),
            Source::Loaded(f) => f
                .trials
                .last()
                .map_or(0, |t| t.history.len().saturating_sub(1) as u32),
        }
    }

    /// How much of the current generation's evaluation is done, 0..1.
    pub fn progress(&self) -> f64 {
        match &self.source {
            Source::Live(e) => e.current().map_or(1.0, |t| t.generation_progress()),
            Source::Loaded(_) => 1.0,
        }
    }

    /// The latest evaluated generation (undefined before the first).
    pub fn latest_generation(&self) -> Option<u32> {
        self.latest().map(|(_, r)| r.generation)
    }

    /// The trial (0-based) of the latest evaluated generation.
    pub fn latest_trial(&self) -> Option<u32> {
        self.latest().map(|(k, _)| k as u32)
    }

    /// The latest generation's best fitness on its own starts.
    pub fn latest_best(&self) -> Option<f64> {
        self.latest().map(|(_, r)| r.stats.best)
    }

    /// The latest generation's mean fitness on its own starts.
    pub fn latest_mean(&self) -> Option<f64> {
        self.latest().map(|(_, r)| r.stats.mean)
    }

    /// The latest generation's capture rate over all its episodes, 0..1.
    pub fn latest_capture_rate(&self) -> Option<f64> {
        self.latest().map(|(_, r)| r.stats.capture_rate)
    }

    /// The capture rate of the latest generation's best individual, 0..1.
    pub fn latest_best_capture_rate(&self) -> Option<f64> {
        self.latest().map(|(_, r)| r.stats.best_capture_rate)
    }

    /// The latest fixed-position evaluation: `[generation, mean, best, capture rate]`
    /// (empty before the first).
    pub fn latest_fixed(&self) -> Vec<f64> {
        let h = self.histories();
        h.iter()
            .rev()
            .find_map(|h| {
                h.iter()
                    .rev()
                    .find_map(|r| r.fixed.map(|f| (r.generation, f)))
            })
            .map_or(Vec::new(), |(g, f)| {
                vec![f64::from(g), f.mean, f.best, f.capture_rate]
            })
    }

    /// The latest generation's best individual.
    pub fn latest_policy(&self) -> Option<Policy> {
        self.latest().map(|(_, r)| Policy::of(r.best_chromosome))
    }

    /// The run fingerprint, 16 hex digits: the same as `cga experiment` prints for the
    /// same seed and settings at the same point.
    pub fn fingerprint(&self) -> String {
        match &self.source {
            Source::Live(e) => hex(e.fingerprint()),
            Source::Loaded(f) => f.fingerprint.clone(),
        }
    }

    /// Generations recorded in `trial` (0-based).
    pub fn history_len(&self, trial: u32) -> u32 {
        self.histories()
            .get(trial as usize)
            .map_or(0, |h| h.len() as u32)
    }

    /// The best individual of `generation` in `trial` (0-based).
    pub fn best_policy(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        self.record(trial, generation)
            .map(|r| Policy::of(r.best_chromosome))
    }

    /// The best individual of `generation` in `trial` (0-based) of the population of
    /// `role` (`predator` or `prey`): in a co-evolution, that generation's champion.
    pub fn champion(&self, role: &str, trial: u32, generation: u32) -> Result<Policy, JsError> {
        let role = parse_role(Some(role))?;
        self.record_of(role, trial, generation)
            .map(|r| Policy::of(r.best_chromosome))
    }

    /// The predator the arena replays for `generation` of `trial` (0-based): the best
    /// of that generation in a predator run or a co-evolution (its predator champion),
    /// the fixed predator in a prey run.
    pub fn predator_of(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        match self.setup() {
            Setup::One(Side::Prey { against }) => {
                self.record(trial, generation)?;
                Ok(Policy::of(against))
            }
            _ => self.champion("predator", trial, generation),
        }
    }

    /// The prey the arena replays for `generation` of `trial` (0-based): undefined in
    /// a predator run (the rule prey), the best of that generation in a prey run, and
    /// in a co-evolution its prey champion (while the prey of the generation in
    /// progress are not evaluated yet, the previous generation's, which the
    /// predators of this one face).
    pub fn prey_of(&self, trial: u32, generation: u32) -> Result<Option<Policy>, JsError> {
        match self.setup() {
            Setup::One(Side::Predator { .. }) => Ok(None),
            Setup::One(Side::Prey { .. }) => self.best_policy(trial, generation).map(Some),
            Setup::Coevolution => {
                let n = self.history_len_of("prey", trial)?;
                let g = generation.min(n.saturating_sub(1));
                if n == 0 {
                    return Err(js_error(format!(
                        "The prey of trial {} have not been evaluated yet.",
                        trial + 1
                    )));
                }
                self.champion("prey", trial, g).map(Some)
            }
        }
    }

    /// Generations recorded in `trial` (0-based) for the population of `role` (0 if
    /// the run has none).
    pub fn history_len_of(&self, role: &str, trial: u32) -> Result<u32, JsError> {
        let role = parse_role(Some(role))?;
        Ok(self
            .histories_of(role)
            .get(trial as usize)
            .map_or(0, |h| h.len() as u32))
    }

    /// `[best, mean, capture rate]` of `generation` in `trial` on its own starts.
    pub fn generation_stats(&self, trial: u32, generation: u32) -> Result<Vec<f64>, JsError> {
        self.record(trial, generation)
            .map(|r| vec![r.stats.best, r.stats.mean, r.stats.capture_rate])
    }

    /// The generations of `trial` to offer for replay: the paper's 1, 50, 130 and 270
    /// first (those that exist), then every other one in order (a `Uint32Array`).
    pub fn replay_generations(&self, trial: u32) -> Vec<u32> {
        let n = self.history_len(trial);
        let mut out: Vec<u32> = PAPER_GENERATIONS
            .iter()
            .copied()
            .filter(|&g| g < n)
            .collect();
        out.extend((0..n).filter(|g| !PAPER_GENERATIONS.contains(g)));
        out
    }

    /// The seed of `trial` (0-based), as decimal text.
    pub fn trial_seed(&self, trial: u32) -> String {
        trial_seed(self.seed_value(), trial).to_string()
    }

    /// The world (fixed start positions) of `trial` (0-based).
    pub fn world(&self, trial: u32) -> Result<World, JsError> {
        let seed = trial_seed(self.seed_value(), trial);
        if trial >= self.config().trials {
            return Err(js_error(format!(
                "Trial {} does not exist: this run has {}.",
                trial + 1,
                self.config().trials
            )));
        }
        let fixed = match &self.source {
            Source::Live(e) => e
                .current()
                .filter(|_| e.trial_index() == trial)
                .map(|t| t.fixed_starts()),
            Source::Loaded(_) => None,
        };
        World::for_trial(self.config(), seed, fixed).map_err(js_error)
    }
}

/// The page's name of what a run evolves.
pub(crate) fn mode_name(setup: &Setup) -> &'static str {
    match setup {
        Setup::One(side) if side.role() == Role::Predator => "predator",
        Setup::One(_) => "prey",
        Setup::Coevolution => "coevolve",
    }
}

/// A population's role as the page names it (`predator` when left out).
pub(crate) fn parse_role(role: Option<&str>) -> Result<Role, JsError> {
    match role {
        None | Some("predator") => Ok(Role::Predator),
        Some("prey") => Ok(Role::Prey),
        Some(other) => Err(js_error(format!(
            "{} is not a side: it is predator or prey.",
            crate::quote::quoted(other)
        ))),
    }
}
