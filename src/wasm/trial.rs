//! Whole trials off the page's thread. At "As fast as possible" each of the page's Web
//! Workers runs a whole trial in a [`TrialRunner`], made from the run's
//! [`ExperimentSpec`] (`Run.trial_spec_json()`) and either the trial's index (the
//! core's [`Experiment::new_trial`]) or the state of the trial in progress
//! (`Run.trial_state_json()`, [`Experiment::resume_trial`]). It sends its state back
//! as it goes (`TrialRunner.state_json()`), and the page's run takes it in with
//! `Run.adopt_trial_state`, which checks it as it checks any worker's reply: trials
//! are independent, so the run goes on exactly as if it had run them itself, one after
//! the other, as `cga experiment` hands its threads' trials back in order.

use super::js_error;
use crate::cga::experiment::{Experiment, ExperimentSpec};
use crate::cga::trial::TrialState;
use crate::Trial;
use wasm_bindgen::prelude::*;

/// One trial of a run, evolving in a Web Worker.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct TrialRunner {
    index: u32,
    trial: Trial,
}

/// The experiment a spec (`Run.trial_spec_json()`) describes.
fn experiment(spec_json: &str) -> Result<Experiment, JsError> {
    let spec: ExperimentSpec = serde_json::from_str(spec_json).map_err(|e| {
        let e = crate::quote::shown_within(&e.to_string(), 200);
        js_error(format!(
            "The trial cannot start: its run cannot be read: {e}"
        ))
    })?;
    Experiment::from_spec(spec).map_err(|e| js_error(format!("The trial cannot start: {e}")))
}

/// A trial state sent as JSON (`Run.trial_state_json()`, `TrialRunner.state_json()`).
pub(crate) fn parse_trial_state(state_json: &str) -> Result<TrialState, JsError> {
    serde_json::from_str(state_json).map_err(|e| {
        let e = crate::quote::shown_within(&e.to_string(), 200);
        js_error(format!("The trial state cannot be read: {e}"))
    })
}

#[wasm_bindgen]
impl TrialRunner {
    /// Trial `k` (0-based) of the run `spec_json`, at its beginning.
    pub fn start(spec_json: &str, k: u32) -> Result<TrialRunner, JsError> {
        let exp = experiment(spec_json)?;
        let trial = exp.new_trial(k).ok_or_else(|| {
            js_error(format!(
                "The trial cannot start: trial {} does not exist, the run has {}.",
                k + 1,
                exp.config().trials
            ))
        })?;
        Ok(TrialRunner { index: k, trial })
    }

    /// Trial `k` (0-based) of the run `spec_json`, continuing from `state_json`.
    pub fn resume(spec_json: &str, k: u32, state_json: &str) -> Result<TrialRunner, JsError> {
        let exp = experiment(spec_json)?;
        let trial = exp
            .resume_trial(k, parse_trial_state(state_json)?)
            .map_err(|e| js_error(format!("The trial cannot continue: {e}.")))?;
        Ok(TrialRunner { index: k, trial })
    }

    /// The trial, 0-based.
    #[wasm_bindgen(getter)]
    pub fn index(&self) -> u32 {
        self.index
    }

    /// The generation being evaluated (the last one when done).
    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.trial.generation()
    }

    pub fn is_done(&self) -> bool {
        self.trial.is_done()
    }

    /// Completes the generation under way (and breeds the next); returns the
    /// generations completed (0 once done).
    pub fn step_generation(&mut self) -> u32 {
        self.trial.step_generation().generations
    }

    /// The trial's state as JSON, for `Run.adopt_trial_state`.
    pub fn state_json(&self) -> Result<String, JsError> {
        serde_json::to_string(self.trial.state()).map_err(js_error)
    }
}
