//! Evaluation off the page's thread: the worker wire format of
//! [`crate::formats::batch`] for JavaScript. The page asks its [`Run`](super::Run) for a
//! [`Batch`], posts its typed arrays to a Web Worker, where a [`BatchEvaluator`]
//! evaluates them, and hands the results back with `Run::complete_batch`.

use super::js_error;
use crate::formats::batch::{self, WireBatch, WorkerEvaluator, RESULT_FIELDS, START_FIELDS};
use crate::Config;
use wasm_bindgen::prelude::*;

/// A share of a generation's evaluation, ready to post to the worker.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Batch(pub(crate) WireBatch);

#[wasm_bindgen]
impl Batch {
    /// The trial, 0-based.
    #[wasm_bindgen(getter)]
    pub fn trial(&self) -> u32 {
        self.0.key.trial
    }

    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.0.key.generation
    }

    /// Whether it runs from the trial's fixed positions (else the generation's own starts).
    #[wasm_bindgen(getter)]
    pub fn fixed(&self) -> bool {
        self.0.key.fixed
    }

    /// The first individual's index in the population.
    #[wasm_bindgen(getter)]
    pub fn first(&self) -> u32 {
        self.0.key.first as u32
    }

    /// How many individuals.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> u32 {
        self.0.key.len as u32
    }

    /// Whose population the individuals are: `predator` or `prey`.
    #[wasm_bindgen(getter)]
    pub fn role(&self) -> String {
        self.0.key.role.name().to_string()
    }

    /// The opponent's 64 movement codes (a `Uint8Array`), empty for the rule prey.
    pub fn opponent(&self) -> Vec<u8> {
        self.0.opponent.clone()
    }

    /// Their chromosomes, 64 movement codes each (a `Uint8Array`).
    pub fn chromosomes(&self) -> Vec<u8> {
        self.0.chromosomes.clone()
    }

    /// The starts, `start_fields()` numbers each (a `Float64Array`).
    pub fn starts(&self) -> Vec<f64> {
        self.0.starts.clone()
    }
}

/// Numbers per start in `Batch.starts()`.
#[wasm_bindgen]
pub fn start_fields() -> u32 {
    START_FIELDS as u32
}

/// Numbers per individual in `BatchEvaluator.evaluate`'s results.
#[wasm_bindgen]
pub fn result_fields() -> u32 {
    RESULT_FIELDS as u32
}

/// Evaluates batches in the Web Worker: the core's [`WorkerEvaluator`].
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct BatchEvaluator(WorkerEvaluator);

#[wasm_bindgen]
impl BatchEvaluator {
    /// An evaluator for runs of this configuration (`Run.config_json()`).
    #[wasm_bindgen(constructor)]
    pub fn new(config_json: &str) -> Result<BatchEvaluator, JsError> {
        let refused = |e| js_error(format!("The evaluator cannot start: {e}"));
        let config = Config::from_json(config_json).map_err(refused)?;
        WorkerEvaluator::new(&config)
            .map(BatchEvaluator)
            .map_err(refused)
    }

    /// Evaluates a batch (`Batch.fixed`, `Batch.chromosomes()`, `Batch.starts()`, and
    /// beyond the paper `Batch.role` and `Batch.opponent()`: left out, predators
    /// against the rule prey); returns `result_fields()` numbers per individual.
    pub fn evaluate(
        &mut self,
        fixed: bool,
        chromosomes: &[u8],
        starts: &[f64],
        role: Option<String>,
        opponent: Option<Vec<u8>>,
    ) -> Result<Vec<f64>, JsError> {
        let bad = |e| js_error(format!("The batch cannot be evaluated: {e}."));
        let side =
            batch::side_of(super::role(role.as_deref())?, opponent.as_deref()).map_err(bad)?;
        self.0
            .evaluate(&side, fixed, chromosomes, starts)
            .map_err(bad)
    }
}
