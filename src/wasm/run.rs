//! [`Run`]: the core's [`RunView`], evaluated in Web Workers batch by batch
//! ([`super::batch`]) or a trial each ([`super::trial`]), or here within a time budget a
//! frame ([`Run::advance`]) where no worker can start.

use super::batch::Batch;
use super::{js_error, now_ms, plain, setup, Params, Policy, SweepBands, World};
use crate::cga::batch::BatchKey;
use crate::formats::batch::{decode_results, trial_state_from_json, WireBatch};
use crate::formats::run_size::start_run;
use crate::opened::{self, Opened};
use crate::run_view::RunView;
use wasm_bindgen::prelude::*;

/// A live or loaded run.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Run(pub(crate) RunView);

/// A run file's or a sweep's bands file's text, parsed and checked in the worker that
/// reads it, as the bytes a [`FileBuilder`] takes in (the page never parses its JSON).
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

#[wasm_bindgen]
impl Run {
    /// A new run of these parameters evolving `mode` (`predator` when left out; `prey`
    /// against the fixed predator `against`, 64 digits; `coevolve`), not yet evaluated.
    #[wasm_bindgen(constructor)]
    pub fn new(
        params: &Params,
        mode: Option<String>,
        against: Option<String>,
    ) -> Result<Run, JsError> {
        let (config, seed) = (params.0.config.clone(), params.0.seed);
        start_run(config, seed, setup(mode, against)?)
            .map(|e| Run(RunView::live(e)))
            .map_err(|e| js_error(format!("Cannot start a run: {e}")))
    }

    /// A run saved by `state_json`, continuing exactly where it stopped.
    pub fn restore(state_json: &str) -> Result<Run, JsError> {
        RunView::restore(state_json).map(Run).map_err(js_error)
    }

    /// The whole state of a live run as JSON (the page saves in parts: `save_delta`).
    pub fn state_json(&self) -> Result<String, JsError> {
        self.0.state_json().map_err(js_error)
    }

    /// What fixes the run (configuration, seed, setup): the store's header, as JSON.
    pub fn save_header(&self) -> Result<String, JsError> {
        self.0.save_header().map_err(js_error)
    }

    /// What a save adds to a store at the mark `since` (undefined: an empty store), as a
    /// plain object ([`SavedParts`](crate::run_view::SavedParts)).
    pub fn save_delta(&self, since: Option<String>) -> Result<JsValue, JsError> {
        let parts = self.0.save_delta(since.as_deref()).map_err(js_error)?;
        plain(&parts)
    }

    /// A run saved in parts (header, records parts in order, trial in progress),
    /// continuing exactly where it stopped.
    pub fn restore_parts(
        header: &str,
        records: Vec<String>,
        current: Option<String>,
    ) -> Result<Run, JsError> {
        RunView::restore_parts(header, &records, current.as_deref())
            .map(Run)
            .map_err(js_error)
    }

    /// The run file (as `cga experiment --out` writes it).
    pub fn export_json(&self) -> String {
        self.0.export().to_json()
    }

    /// The per-generation statistics as CSV.
    pub fn export_csv(&self) -> String {
        self.0.export().csv()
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
        let exp = self.0.experiment_mut();
        exp.map_or(0, |e| e.step_generation().generations)
    }

    /// The next share of evaluation for a Web Worker (undefined when done or loaded).
    pub fn next_batch(&mut self, max_individuals: u32) -> Option<Batch> {
        let exp = self.0.experiment_mut().ok()?;
        let batch = exp.next_batch(max_individuals as usize)?;
        Some(Batch(WireBatch::of(&batch)))
    }

    /// Takes back a worker's results for the batch of this key (`Batch.key()`); returns
    /// the generations completed. Results not due are refused.
    pub fn complete_batch(&mut self, key: JsValue, results: &[f64]) -> Result<u32, JsError> {
        let key: BatchKey = serde_wasm_bindgen::from_value(key)
            .map_err(|e| js_error(format!("Unreadable batch key: {e}.")))?;
        let exp = self.0.experiment_mut().map_err(js_error)?;
        let results =
            decode_results(results).map_err(|e| js_error(format!("Unreadable results: {e}.")))?;
        exp.complete_batch(&key, &results)
            .map(|p| p.generations)
            .map_err(|e| js_error(format!("The results were not taken: {e}.")))
    }

    /// What a Web Worker needs to run any of this run's trials (`TrialRunner.start`), as JSON.
    pub fn trial_spec_json(&self) -> Result<String, JsError> {
        let spec = self.0.trial_spec().map_err(js_error)?;
        serde_json::to_string(&spec).map_err(js_error)
    }

    /// The state of the trial in progress as JSON, for `TrialRunner.resume`.
    pub fn trial_state_json(&self) -> Result<Option<String>, JsError> {
        let state = self.0.trial_state().map(serde_json::to_string);
        state.transpose().map_err(js_error)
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

    /// The work (`status().work_done`'s episodes) of a worker's trial at `generation`, or
    /// done (see [`RunView::trial_work`]).
    pub fn trial_work(&self, generation: u32, done: bool) -> f64 {
        self.0.trial_work(generation, done) as f64
    }

    /// Where the run stands, as one plain object (see [`crate::run_view::RunStatus`]).
    pub fn status(&self) -> Result<JsValue, JsError> {
        plain(&self.0.status())
    }

    /// What the finished trials `trials` (all when empty) show ([`crate::summary`]).
    pub fn summary(&self, trials: Vec<u32>, find_best: bool) -> Result<JsValue, JsError> {
        plain(&self.0.summary(&trials, find_best))
    }

    /// The configuration as JSON (for the worker's `BatchEvaluator`).
    pub fn config_json(&self) -> String {
        self.0.config().to_json()
    }

    /// Generations recorded in `trial` (0-based).
    pub fn history_len(&self, trial: u32) -> u32 {
        self.0.history_len(trial)
    }

    /// The best individual of `generation` in `trial` (0-based).
    pub fn best_policy(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        let r = self.0.record(trial, generation).map_err(js_error)?;
        Ok(Policy(r.best_chromosome))
    }

    /// The predator the arena replays for `generation` of `trial` (0-based).
    pub fn predator_of(&self, trial: u32, generation: u32) -> Result<Policy, JsError> {
        let predator = self.0.predator_of(trial, generation).map_err(js_error)?;
        Ok(Policy(predator))
    }

    /// The prey the arena replays for `generation` of `trial`: undefined for the rule prey.
    pub fn prey_of(&self, trial: u32, generation: u32) -> Result<Option<Policy>, JsError> {
        let prey = self.0.prey_of(trial, generation).map_err(js_error)?;
        Ok(prey.map(Policy))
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
        self.0.world(trial).map(World).map_err(js_error)
    }
}
