//! Evaluation off the page's thread. The page asks its [`Run`](super::Run) for a
//! [`Batch`] (a share of the current generation's evaluation), posts it to a Web
//! Worker as typed arrays, where a [`BatchEvaluator`] evaluates it, and hands the
//! results back with `Run::complete_batch`: the run then goes on exactly as if it had
//! evaluated the batch itself, so the page's thread only breeds and draws.
//!
//! The typed arrays carry exact bits: a chromosome is its 64 movement codes, a start
//! is [`START_FIELDS`] numbers (positions and heading vectors, no degrees to round),
//! a result is [`RESULT_FIELDS`] numbers.

use super::js_error;
use crate::cga::batch::{self, BatchKey};
use crate::cga::chromosome::{Chromosome, BLOCKS};
use crate::cga::evaluation::Evaluation;
use crate::cga::side::{Role, Side};
use crate::world::episode::{PreyController, Start};
use crate::world::geometry::{Pose, Vec2};
use crate::Config;
use wasm_bindgen::prelude::*;

/// Numbers per start: the predator's x, y, heading x, heading y, then the prey's.
pub const START_FIELDS: usize = 8;
/// Numbers per result: fitness, captures, the sum of the capture steps, episodes.
pub const RESULT_FIELDS: usize = 4;

/// A share of a generation's evaluation, ready to post to the worker.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Batch {
    key: BatchKey,
    chromosomes: Vec<u8>,
    starts: Vec<f64>,
    /// The opponent's 64 movement codes, empty for the rule prey.
    opponent: Vec<u8>,
}

impl Batch {
    pub(crate) fn of(batch: &batch::Batch<'_>) -> Batch {
        Batch {
            key: batch.key,
            chromosomes: batch
                .individuals
                .iter()
                .flat_map(|c| c.blocks().iter().copied())
                .collect(),
            starts: batch.starts.iter().flat_map(encode_start).collect(),
            opponent: match batch.side {
                Side::Predator {
                    against: PreyController::Rule,
                } => Vec::new(),
                Side::Predator {
                    against: PreyController::Evolved(c),
                }
                | Side::Prey { against: c } => c.blocks().to_vec(),
            },
        }
    }
}

#[wasm_bindgen]
impl Batch {
    /// The trial, 0-based.
    #[wasm_bindgen(getter)]
    pub fn trial(&self) -> u32 {
        self.key.trial
    }

    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.key.generation
    }

    /// Whether it runs from the trial's fixed positions (else the generation's own starts).
    #[wasm_bindgen(getter)]
    pub fn fixed(&self) -> bool {
        self.key.fixed
    }

    /// The first individual's index in the population.
    #[wasm_bindgen(getter)]
    pub fn first(&self) -> u32 {
        self.key.first as u32
    }

    /// How many individuals.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> u32 {
        self.key.len as u32
    }

    /// Whose population the individuals are: `predator` or `prey`.
    #[wasm_bindgen(getter)]
    pub fn role(&self) -> String {
        self.key.role.name().to_string()
    }

    /// The opponent every individual faces: its 64 movement codes (a `Uint8Array`),
    /// empty for the rule prey of the paper.
    pub fn opponent(&self) -> Vec<u8> {
        self.opponent.clone()
    }

    /// Their chromosomes, 64 movement codes each (a `Uint8Array`).
    pub fn chromosomes(&self) -> Vec<u8> {
        self.chromosomes.clone()
    }

    /// The starts, [`START_FIELDS`] numbers each (a `Float64Array`).
    pub fn starts(&self) -> Vec<f64> {
        self.starts.clone()
    }
}

fn encode_start(s: &Start) -> [f64; START_FIELDS] {
    let (a, b) = (&s.predator, &s.prey);
    [
        a.position.x,
        a.position.y,
        a.heading.x,
        a.heading.y,
        b.position.x,
        b.position.y,
        b.heading.x,
        b.heading.y,
    ]
}

fn decode_start(v: &[f64]) -> Start {
    let pose = |p: &[f64]| Pose {
        position: Vec2::new(p[0], p[1]),
        heading: Vec2::new(p[2], p[3]),
    };
    Start {
        predator: pose(&v[0..4]),
        prey: pose(&v[4..8]),
    }
}

/// A batch's results as [`RESULT_FIELDS`] numbers each.
fn encode_results(results: &[Evaluation]) -> Vec<f64> {
    results
        .iter()
        .flat_map(|e| {
            [
                e.fitness,
                f64::from(e.captures),
                e.capture_steps as f64,
                f64::from(e.episodes),
            ]
        })
        .collect()
}

/// Results read back from [`RESULT_FIELDS`] numbers each.
pub(crate) fn decode_results(v: &[f64]) -> Result<Vec<Evaluation>, String> {
    if v.len() % RESULT_FIELDS != 0 {
        return Err(format!(
            "{} numbers are not whole results of {RESULT_FIELDS}",
            v.len()
        ));
    }
    // Counts are whole numbers well inside the range where f64 is exact.
    let count = |x: f64| -> Result<u64, String> {
        if x >= 0.0 && x.fract() == 0.0 && x < 2f64.powi(53) {
            Ok(x as u64)
        } else {
            Err(format!("{x} is not a count"))
        }
    };
    let small = |x: f64| -> Result<u32, String> {
        u32::try_from(count(x)?).map_err(|_| format!("{x} is too large a count"))
    };
    v.chunks_exact(RESULT_FIELDS)
        .map(|r| {
            Ok(Evaluation {
                fitness: r[0],
                captures: small(r[1])?,
                capture_steps: count(r[2])?,
                episodes: small(r[3])?,
            })
        })
        .collect()
}

/// Evaluates batches in the Web Worker: the core's
/// [`BatchEvaluator`](batch::BatchEvaluator) behind typed arrays.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct BatchEvaluator {
    evaluator: batch::BatchEvaluator,
    individuals: Vec<Chromosome>,
    starts: Vec<Start>,
}

#[wasm_bindgen]
impl BatchEvaluator {
    /// An evaluator for runs of this configuration (`Run.config_json()`).
    #[wasm_bindgen(constructor)]
    pub fn new(config_json: &str) -> Result<BatchEvaluator, JsError> {
        let config = Config::from_json(config_json)
            .map_err(|e| js_error(format!("The evaluator cannot start: {e}")))?;
        let evaluator = batch::BatchEvaluator::new(&config)
            .map_err(|e| js_error(format!("The evaluator cannot start: {e}")))?;
        Ok(BatchEvaluator {
            evaluator,
            individuals: Vec::new(),
            starts: Vec::new(),
        })
    }

    /// Evaluates a batch (`Batch.fixed`, `Batch.chromosomes()`, `Batch.starts()`, and
    /// beyond the paper `Batch.role` and `Batch.opponent()`: left out, predators
    /// against the rule prey); returns [`RESULT_FIELDS`] numbers per individual (a
    /// `Float64Array`).
    pub fn evaluate(
        &mut self,
        fixed: bool,
        chromosomes: &[u8],
        starts: &[f64],
        role: Option<String>,
        opponent: Option<Vec<u8>>,
    ) -> Result<Vec<f64>, JsError> {
        let bad = |what: String| js_error(format!("The batch cannot be evaluated: {what}."));
        let opponent = match opponent.as_deref() {
            None | Some([]) => None,
            Some(blocks) => {
                let blocks: [u8; BLOCKS] = blocks.try_into().map_err(|_| {
                    bad(format!(
                        "the opponent has {} movement codes, not {BLOCKS}",
                        blocks.len()
                    ))
                })?;
                Some(Chromosome::from_blocks(blocks).map_err(|e| bad(e.to_string()))?)
            }
        };
        let side = match (super::run::parse_role(role.as_deref())?, opponent) {
            (Role::Predator, None) => Side::default(),
            (Role::Predator, Some(prey)) => Side::Predator {
                against: PreyController::Evolved(prey),
            },
            (Role::Prey, Some(predator)) => Side::Prey { against: predator },
            (Role::Prey, None) => return Err(bad("prey need a predator to face".into())),
        };
        if chromosomes.is_empty() || chromosomes.len() % BLOCKS != 0 {
            return Err(bad(format!(
                "{} movement codes are not whole chromosomes of {BLOCKS}",
                chromosomes.len()
            )));
        }
        if starts.is_empty()
            || starts.len() % START_FIELDS != 0
            || !starts.iter().all(|x| x.is_finite())
        {
            return Err(bad(format!(
                "{} numbers are not whole starts of {START_FIELDS}",
                starts.len()
            )));
        }
        self.individuals.clear();
        for blocks in chromosomes.chunks_exact(BLOCKS) {
            let blocks: [u8; BLOCKS] = blocks.try_into().expect("chunks of BLOCKS");
            let c = Chromosome::from_blocks(blocks).map_err(|e| bad(e.to_string()))?;
            self.individuals.push(c);
        }
        self.starts.clear();
        self.starts
            .extend(starts.chunks_exact(START_FIELDS).map(decode_start));
        let results = self
            .evaluator
            .evaluate_as(&side, fixed, &self.individuals, &self.starts);
        Ok(encode_results(results))
    }
}
