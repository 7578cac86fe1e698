//! Whole trials off the page's thread: at "As fast as possible" each Web Worker runs a
//! trial in a [`TrialRunner`], the core's [`SharedTrial`], and sends its state back as
//! it goes for `Run.adopt_trial_state`; a worker with no trial left helps another's,
//! phase by phase.

use super::batch::Batch;
use super::js_error;
use crate::cga::trial::SharedTrial;
use crate::formats::batch::{decode_results, worker_trial, WireBatch};
use wasm_bindgen::prelude::*;

/// One trial of a run, evolving in a Web Worker.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct TrialRunner(SharedTrial);

#[wasm_bindgen]
impl TrialRunner {
    /// Trial `k` (0-based) of the run `spec_json`, at its beginning.
    pub fn start(spec_json: &str, k: u32) -> Result<TrialRunner, JsError> {
        worker_trial(spec_json, k, None)
            .map(TrialRunner)
            .map_err(js_error)
    }

    /// Trial `k` (0-based) of the run `spec_json`, continuing from `state_json`.
    pub fn resume(spec_json: &str, k: u32, state_json: &str) -> Result<TrialRunner, JsError> {
        let trial = worker_trial(spec_json, k, Some(state_json));
        trial.map(TrialRunner).map_err(js_error)
    }

    /// The generation being evaluated (the last one when done).
    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.0.trial().generation()
    }

    pub fn is_done(&self) -> bool {
        self.0.trial().is_done()
    }

    /// Completes the generation under way (and breeds the next); returns the
    /// generations completed (0 once done).
    pub fn step_generation(&mut self) -> u32 {
        self.0.trial_mut().step_generation().generations
    }

    /// The trial's state as JSON, for `Run.adopt_trial_state`.
    pub fn state_json(&self) -> Result<String, JsError> {
        serde_json::to_string(self.0.trial().state()).map_err(js_error)
    }

    /// The configuration as JSON (for a helping worker's `BatchEvaluator`).
    pub fn config_json(&self) -> String {
        self.0.trial().config().to_json()
    }

    /// Individuals of the current phase not yet evaluated (0 once done).
    pub fn phase_left(&self) -> u32 {
        self.0.phase_left() as u32
    }

    /// The first `count` individuals due in the current phase, for a helping worker;
    /// undefined when done.
    pub fn share(&mut self, count: u32) -> Option<Batch> {
        self.0
            .share(count as usize)
            .map(|b| Batch(WireBatch::of(&b)))
    }

    /// Evaluates here the rest of the current phase, past the `count` individuals
    /// shared (0: the whole phase), keeping the results for `complete_shared`.
    pub fn evaluate_rest(&mut self, count: u32) {
        self.0.evaluate_rest(count as usize);
    }

    /// Takes in the helper's results for the individuals shared and this runner's for
    /// the rest; returns the generations completed (0 or 1). Results not due are refused.
    pub fn complete_shared(&mut self, results: &[f64]) -> Result<u32, JsError> {
        let helper = decode_results(results)
            .map_err(|e| js_error(format!("The helper's results cannot be read: {e}.")))?;
        self.0
            .complete_shared(&helper)
            .map(u32::from)
            .map_err(js_error)
    }
}
