//! [`Run`]: the core's [`RunView`] (a live experiment or an opened run file) for the
//! page. Evaluation goes in a Web Worker ([`Run::next_batch`], [`Run::complete_batch`],
//! see [`super::batch`]), a whole trial per worker ([`super::trial`]), or here within a
//! time budget per animation frame ([`Run::advance`]) where no worker can start.

use super::batch::Batch;
use super::{js_error, now_ms, Params, Policy, SweepBands, World};
use crate::cga::batch::BatchKey;
use crate::cga::chromosome::Chromosome;
use crate::cga::coevolution::Setup;
use crate::cga::experiment::PAPER_GENERATIONS;
use crate::formats::batch::{decode_results, trial_state_from_json, WireBatch};
use crate::formats::run_size::start_run;
use crate::formats::{RunFile, RunFileError};
use crate::opened::{self, Opened};
use crate::run_view::RunView;
use wasm_bindgen::prelude::*;

/// The generations whose best individuals the paper's section 5 describes.
#[wasm_bindgen]
pub fn paper_generations() -> Vec<u32> {
    PAPER_GENERATIONS.to_vec()
}

/// A live or loaded run.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Run(pub(crate) RunView);

impl std::ops::Deref for Run {
    type Target = RunView;
    fn deref(&self) -> &RunView {
        &self.0
    }
}

fn not_opened(e: RunFileError) -> JsError {
    js_error(format!("This file cannot be opened: {e}."))
}

/// A file's text (a run file or a sweep's bands file), parsed and checked, as the bytes a
/// [`FileBuilder`] takes in (in the worker that reads the file, so the page never parses
/// its JSON).
#[wasm_bindgen]
pub fn file_bytes(file_json: &str) -> Result<Vec<u8>, JsError> {
    opened::to_bytes(file_json).map_err(js_error)
}

/// Takes in the bytes of [`file_bytes`] a chunk at a time, then gives the run or the bands.
#[wasm_bindgen]
#[derive(Default)]
pub struct FileBuilder(opened::Builder);

#[wasm_bindgen]
impl FileBuilder {
    #[wasm_bindgen(constructor)]
    pub fn new() -> FileBuilder {
        FileBuilder::default()
    }

    /// Takes in the next bytes (cut anywhere).
    pub fn push(&mut self, bytes: &[u8]) -> Result<(), JsError> {
        self.0.push(bytes).map_err(js_error)
    }

    /// The [`Run`] or the [`SweepBands`], checked as an opened file is.
    pub fn finish(self) -> Result<JsValue, JsError> {
        Ok(match self.0.finish().map_err(js_error)? {
            Opened::Run(f) => Run(RunView::loaded(*f)).into(),
            Opened::Bands(bands) => SweepBands::from(bands).into(),
        })
    }
}

/// A new live run of `params` evolving `setup`.
fn start(params: &Params, setup: Setup) -> Result<Run, JsError> {
    start_run(params.0.config.clone(), params.0.seed, setup)
        .map(|e| Run(RunView::live(e)))
        .map_err(|e| js_error(format!("Cannot start a run: {e}")))
}

/// The fixed predator of a prey run, from 64 octal digits.
pub(crate) fn against(digits: &str) -> Result<Chromosome, JsError> {
    Chromosome::parse(digits).map_err(|e| {
        js_error(format!(
            "The predator to evolve against is not a chromosome: {e}."
        ))
    })
}

#[wasm_bindgen]
impl Run {
    /// A new run of these parameters, not yet evaluated.
    #[wasm_bindgen(constructor)]
    pub fn new(params: &Params) -> Result<Run, JsError> {
        start(params, Setup::default())
    }

    /// A new run of prey against the fixed predator `predator` (64 octal digits).
    pub fn prey(params: &Params, predator: &str) -> Result<Run, JsError> {
        start(params, Setup::prey_against(against(predator)?))
    }

    /// A new co-evolution of predators and prey (docs/model.md section 10).
    pub fn coevolution(params: &Params) -> Result<Run, JsError> {
        start(params, Setup::Coevolution)
    }

    /// The fixed predator a prey run evolves against (64 octal digits), if it is one.
    pub fn against(&self) -> Option<String> {
        self.setup().against().map(|c| c.to_string())
    }

    /// A run saved by `state_json`, continuing exactly where it stopped.
    pub fn restore(state_json: &str) -> Result<Run, JsError> {
        RunView::restore(state_json).map(Run).map_err(js_error)
    }

    /// A run exported with `export_json` (read-only: it can be replayed and plotted).
    pub fn open(file_json: &str) -> Result<Run, JsError> {
        RunFile::parse(file_json)
            .map(|f| Run(RunView::loaded(f)))
            .map_err(not_opened)
    }

    /// The whole state of a live run as JSON (the page saves in parts: `save_delta`).
    pub fn state_json(&self) -> Result<String, JsError> {
        self.0.state_json().map_err(js_error)
    }

    /// The run file (as `cga experiment --out` writes it).
    pub fn export_json(&self) -> String {
        self.export().to_json()
    }

    /// The per-generation statistics as CSV.
    pub fn export_csv(&self) -> String {
        self.export().csv()
    }

    /// This run's configuration and seed.
    pub fn params(&self) -> Params {
        Params(self.0.params())
    }

    /// Evaluates one individual at a time for about `budget_ms` milliseconds, or until
    /// `max_generations` generations have completed; returns how many completed.
    pub fn advance(&mut self, budget_ms: f64, max_generations: u32) -> u32 {
        self.0.advance_within(budget_ms, max_generations, now_ms)
    }

    /// Completes the generation being evaluated in one go (for tests and scripts).
    pub fn step_generation(&mut self) -> u32 {
        self.0
            .experiment_mut()
            .map_or(0, |e| e.step_generation().generations)
    }

    /// The next share of evaluation for a Web Worker (undefined when done or loaded).
    pub fn next_batch(&mut self, max_individuals: u32) -> Option<Batch> {
        let exp = self.0.experiment_mut().ok()?;
        let batch = exp.next_batch(max_individuals as usize)?;
        Some(Batch(WireBatch::of(&batch)))
    }

    /// Takes back a worker's results for the batch of this key (`role` left out: the
    /// predators); returns the generations completed. Results not due are refused.
    pub fn complete_batch(
        &mut self,
        trial: u32,
        generation: u32,
        fixed: bool,
        first: u32,
        results: &[f64],
        role: Option<String>,
    ) -> Result<u32, JsError> {
        let role = super::role(role.as_deref())?;
        let exp = self.0.experiment_mut().map_err(js_error)?;
        let results =
            decode_results(results).map_err(|e| js_error(format!("Unreadable results: {e}.")))?;
        let first = first as usize;
        let len = results.len();
        let key = BatchKey {
            trial,
            generation,
            role,
            fixed,
            first,
            len,
        };
        exp.complete_batch(&key, &results)
            .map(|p| p.generations)
            .map_err(|e| js_error(format!("The results were not taken: {e}.")))
    }

    /// What a Web Worker needs to run any of this run's trials (`TrialRunner.start`), as JSON.
    pub fn trial_spec_json(&self) -> Result<String, JsError> {
        let spec = self.trial_spec().map_err(js_error)?;
        serde_json::to_string(&spec).map_err(js_error)
    }

    /// The state of the trial in progress as JSON, for `TrialRunner.resume`.
    pub fn trial_state_json(&self) -> Result<Option<String>, JsError> {
        self.trial_state()
            .map(|s| serde_json::to_string(s).map_err(js_error))
            .transpose()
    }

    /// Takes in the trial in progress as a worker ran it further; returns the
    /// generations this completed. A state that does not continue it is refused.
    pub fn adopt_trial_state(&mut self, state_json: &str) -> Result<u32, JsError> {
        let exp = self.0.experiment_mut().map_err(js_error)?;
        let state = trial_state_from_json(state_json)
            .map_err(|e| js_error(format!("The trial state cannot be read: {e}")))?;
        exp.adopt_trial(state)
            .map_err(|e| js_error(format!("The trial state was not taken: {e}.")))
    }

    /// Where the run stands, as one plain object (see [`crate::run_view::RunStatus`]).
    pub fn status(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.0.status()).map_err(js_error)
    }

    /// What the finished trials `trials` (all when empty) show ([`crate::summary`]).
    pub fn summary(&self, trials: Vec<u32>, find_best: bool) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.0.summary(&trials, find_best)).map_err(js_error)
    }

    /// The configuration as JSON (for the worker's `BatchEvaluator`).
    pub fn config_json(&self) -> String {
        self.config().to_json()
    }

    /// Generations recorded in `trial` (0-based).
    pub fn history_len(&self, trial: u32) -> u32 {
        self.0.history_len(trial)
    }

    /// The best individual of `generation` in `trial` (0-based).
    pub fn best_policy(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        let r = self.record(trial, generation).map_err(js_error)?;
        Ok(Policy::of(r.best_chromosome))
    }

    /// The predator the arena replays for `generation` of `trial` (0-based).
    pub fn predator_of(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        self.0
            .predator_of(trial, generation)
            .map(Policy::of)
            .map_err(js_error)
    }

    /// The prey the arena replays for `generation` of `trial`: undefined for the rule prey.
    pub fn prey_of(&self, trial: u32, generation: u32) -> Result<Option<Policy>, JsError> {
        let prey = self.0.prey_of(trial, generation).map_err(js_error)?;
        Ok(prey.map(Policy::of))
    }

    /// The generations of `trial` to offer for replay, the paper's first.
    pub fn replay_generations(&self, trial: u32) -> Vec<u32> {
        self.0.replay_generations(trial)
    }

    /// The seed of `trial` (0-based), as decimal text.
    pub fn trial_seed(&self, trial: u32) -> String {
        self.0.trial_seed(trial).to_string()
    }

    /// The world (fixed start positions) of `trial` (0-based).
    pub fn world(&self, trial: u32) -> Result<World, JsError> {
        let fixed = self.trial_starts(trial).map_err(js_error)?;
        World::for_trial(self.config(), self.0.trial_seed(trial), fixed).map_err(js_error)
    }
}
