//! Evaluation off the page's thread in the worker wire format ([`crate::formats::batch`]):
//! a [`Batch`]'s arrays go to a Web Worker's [`BatchEvaluator`], the results back to `Run`.

use super::js_error;
use crate::formats::batch::{self, WireBatch, WorkerEvaluator};
use crate::Config;
use wasm_bindgen::prelude::*;

/// A share of a generation's evaluation, ready to post to the worker.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Batch(pub(crate) WireBatch);

#[wasm_bindgen]
impl Batch {
    /// Which share of which generation it is, as a plain object ([`BatchKey`](crate::cga::batch::BatchKey)),
    /// which `Run.complete_batch` takes back with the results.
    pub fn key(&self) -> Result<JsValue, JsError> {
        super::plain(&self.0.key)
    }

    /// The opponent's 64 movement codes (a `Uint8Array`), empty for the rule prey.
    pub fn opponent(&self) -> Vec<u8> {
        self.0.opponent.clone()
    }

    /// Their chromosomes, 64 movement codes each (a `Uint8Array`).
    pub fn chromosomes(&self) -> Vec<u8> {
        self.0.chromosomes.clone()
    }

    /// The starts, `constants().start_fields` numbers each (a `Float64Array`).
    pub fn starts(&self) -> Vec<f64> {
        self.0.starts.clone()
    }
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

    /// Evaluates a batch's arrays (`role` and `opponent` left out: predators against the
    /// rule prey); returns `constants().result_fields` numbers per individual.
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
