//! Whole trials off the page's thread. At "As fast as possible" each of the page's Web
//! Workers runs a whole trial in a [`TrialRunner`], made from the run's
//! [`ExperimentSpec`] (`Run.trial_spec_json()`) and either the trial's index (the
//! core's [`Experiment::new_trial`]) or the state of the trial in progress
//! (`Run.trial_state_json()`, [`Experiment::resume_trial`]). It sends its state back
//! as it goes (`TrialRunner.state_json()`), and the page's run takes it in with
//! `Run.adopt_trial_state`, which checks it as it checks any worker's reply: trials
//! are independent, so the run goes on exactly as if it had run them itself, one after
//! the other, as `cga experiment` hands its threads' trials back in order.

use super::batch::{decode_results, Batch};
use super::js_error;
use crate::cga::batch::{self, BatchKey};
use crate::cga::evaluation::Evaluation;
use crate::cga::experiment::{Experiment, ExperimentSpec};
use crate::cga::trial::TrialState;
use crate::Trial;
use wasm_bindgen::prelude::*;

/// One trial of a run, evolving in a Web Worker. When a worker has no trial of its
/// own left, it helps another's: the runner shares each phase out ([`TrialRunner::share`]),
/// evaluates the rest itself ([`TrialRunner::evaluate_rest`]) and takes both in, in
/// order ([`TrialRunner::complete_shared`]), with the same bits as evaluating it all.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct TrialRunner {
    index: u32,
    trial: Trial,
    /// The phase being shared: how many individuals went to the helper, and the
    /// results of the rest, evaluated here.
    shared: usize,
    own: Vec<Evaluation>,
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

impl TrialRunner {
    fn of(index: u32, trial: Trial) -> TrialRunner {
        TrialRunner {
            index,
            trial,
            shared: 0,
            own: Vec::new(),
        }
    }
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
        Ok(TrialRunner::of(k, trial))
    }

    /// Trial `k` (0-based) of the run `spec_json`, continuing from `state_json`.
    pub fn resume(spec_json: &str, k: u32, state_json: &str) -> Result<TrialRunner, JsError> {
        let exp = experiment(spec_json)?;
        let trial = exp
            .resume_trial(k, parse_trial_state(state_json)?)
            .map_err(|e| js_error(format!("The trial cannot continue: {e}.")))?;
        Ok(TrialRunner::of(k, trial))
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

    /// The configuration as JSON (for a helping worker's `BatchEvaluator`).
    pub fn config_json(&self) -> String {
        self.trial.config().to_json()
    }

    /// Individuals of the current phase not yet evaluated (0 once done).
    pub fn phase_left(&self) -> u32 {
        self.trial
            .pending(usize::MAX)
            .map_or(0, |p| p.individuals.len() as u32)
    }

    /// The first `count` individuals due in the current phase, for a helping worker
    /// (its `BatchEvaluator.evaluate`); undefined when done.
    pub fn share(&mut self, count: u32) -> Option<Batch> {
        let due = self.trial.pending(count as usize)?;
        self.shared = due.individuals.len();
        Some(Batch::of(&batch::Batch {
            key: BatchKey {
                trial: self.index,
                generation: self.trial.generation(),
                role: due.side.role(),
                fixed: due.fixed,
                first: due.first,
                len: due.individuals.len(),
            },
            side: due.side,
            individuals: due.individuals,
            starts: due.starts,
        }))
    }

    /// Evaluates here the rest of the current phase, past the `count` individuals
    /// shared (0: the whole phase), keeping the results for `complete_shared`.
    pub fn evaluate_rest(&mut self, count: u32) {
        self.shared = count as usize;
        self.own = self.trial.evaluate_after(self.shared).unwrap_or_default();
    }

    /// Takes in the helper's results for the individuals shared (`BatchEvaluator`'s
    /// numbers) and this runner's for the rest; returns the generations completed (0
    /// or 1). Results that are not those due are refused with the reason, changing
    /// nothing.
    pub fn complete_shared(&mut self, results: &[f64]) -> Result<u32, JsError> {
        let helper = decode_results(results)
            .map_err(|e| js_error(format!("The helper's results cannot be read: {e}.")))?;
        if helper.len() != self.shared {
            return Err(js_error(format!(
                "The helper sent {} results for {} individuals.",
                helper.len(),
                self.shared
            )));
        }
        let Some(due) = self.trial.pending(1) else {
            return Err(js_error("The trial has already finished."));
        };
        let (role, fixed, first) = (due.side.role(), due.fixed, due.first);
        let refused = |e: crate::cga::batch::BatchError| {
            js_error(format!("The shared phase was not taken: {e}."))
        };
        let mut done = false;
        if !helper.is_empty() {
            done = self
                .trial
                .deliver(role, fixed, first, &helper)
                .map_err(refused)?;
        }
        let own = std::mem::take(&mut self.own);
        if !own.is_empty() {
            done = self
                .trial
                .deliver(role, fixed, first + helper.len(), &own)
                .map_err(refused)?;
        }
        self.shared = 0;
        Ok(u32::from(done))
    }
}
