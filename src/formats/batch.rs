//! The worker wire format: a [batch](crate::cga::batch) of a generation's evaluation as
//! flat arrays of numbers, the way the page posts it to a Web Worker, and the results
//! it posts back.
//!
//! The arrays carry exact bits: a chromosome is its 64 movement codes, a start is
//! [`START_FIELDS`] numbers (positions and heading vectors, no degrees to round), a
//! result is [`RESULT_FIELDS`] numbers. Either direction is untrusted once it has
//! crossed a thread: [`WorkerEvaluator::evaluate`] refuses arrays that are not whole
//! chromosomes, whole starts the arena could give (both robots inside it, headings
//! of length 1) or an opponent the role can face, and
//! [`decode_results`] refuses counts that are not whole numbers, each with a sentence;
//! the run then checks that the results are the ones due
//! ([`Experiment::complete_batch`](crate::cga::experiment::Experiment::complete_batch)).

use crate::cga::batch::{Batch, BatchEvaluator, BatchKey};
use crate::cga::chromosome::{Chromosome, BLOCKS};
use crate::cga::evaluation::Evaluation;
use crate::cga::experiment::{Experiment, ExperimentSpec};
use crate::cga::side::{Role, Side};
use crate::cga::trial::{SharedTrial, TrialState};
use crate::config::{Config, ConfigError};
use crate::quote::shown_within;
use crate::world::episode::{Model, PreyController, Start};
use crate::world::geometry::{Pose, Vec2};
use std::fmt;

/// Numbers per start: the predator's x, y, heading x, heading y, then the prey's.
pub const START_FIELDS: usize = 8;
/// Numbers per result: fitness, captures, the sum of the capture steps, episodes.
pub const RESULT_FIELDS: usize = 4;

/// Why a batch or its results, as arrays, were refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WireError(String);

impl fmt::Display for WireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for WireError {}

/// What a worker needs to run any trial of a run (`ExperimentSpec` as JSON), read;
/// the error is the parser's message, cut and escaped as quoted text.
pub fn spec_from_json(text: &str) -> Result<ExperimentSpec, WireError> {
    serde_json::from_str(text).map_err(|e| WireError(shown_within(&e.to_string(), 200)))
}

/// A trial's state as a worker and the page send it to each other, read.
pub fn trial_state_from_json(text: &str) -> Result<TrialState, WireError> {
    serde_json::from_str(text).map_err(|e| WireError(shown_within(&e.to_string(), 200)))
}

/// Trial `k` (0-based) of the run `spec_json` describes (`Run.trial_spec_json()`), at
/// its beginning or continuing from `state_json` (`Run.trial_state_json()`): what a Web
/// Worker evolves, phase by phase. A refusal is a sentence saying what was wrong.
pub fn worker_trial(
    spec_json: &str,
    k: u32,
    state_json: Option<&str>,
) -> Result<SharedTrial, String> {
    let spec = spec_from_json(spec_json)
        .map_err(|e| format!("The trial cannot start: its run cannot be read: {e}"))?;
    let exp = Experiment::from_spec(spec).map_err(|e| format!("The trial cannot start: {e}"))?;
    let trial = match state_json {
        None => exp.new_trial(k).ok_or_else(|| {
            let n = exp.config().trials;
            format!(
                "The trial cannot start: trial {} does not exist, the run has {n}.",
                k + 1
            )
        })?,
        Some(json) => {
            let state = trial_state_from_json(json)
                .map_err(|e| format!("The trial state cannot be read: {e}"))?;
            exp.resume_trial(k, state)
                .map_err(|e| format!("The trial cannot continue: {e}."))?
        }
    };
    Ok(SharedTrial::new(k, trial))
}

/// A batch as posted to a worker: its key and three flat arrays.
#[derive(Clone, Debug, PartialEq)]
pub struct WireBatch {
    pub key: BatchKey,
    /// 64 movement codes per individual.
    pub chromosomes: Vec<u8>,
    /// [`START_FIELDS`] numbers per start.
    pub starts: Vec<f64>,
    /// The opponent's 64 movement codes, empty for the rule prey.
    pub opponent: Vec<u8>,
}

impl WireBatch {
    /// The arrays of `batch`.
    pub fn of(batch: &Batch<'_>) -> WireBatch {
        WireBatch {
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
pub fn encode_results(results: &[Evaluation]) -> Vec<f64> {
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

/// Results read back from [`RESULT_FIELDS`] numbers each: counts must be whole numbers
/// (whether they are possible is the run's to check).
pub fn decode_results(v: &[f64]) -> Result<Vec<Evaluation>, WireError> {
    if v.len() % RESULT_FIELDS != 0 {
        return Err(WireError(format!(
            "{} numbers are not whole results of {RESULT_FIELDS}",
            v.len()
        )));
    }
    // Counts are whole numbers well inside the range where f64 is exact.
    let count = |x: f64| -> Result<u64, WireError> {
        if x >= 0.0 && x.fract() == 0.0 && x < 2f64.powi(53) {
            Ok(x as u64)
        } else {
            Err(WireError(format!("{x} is not a count")))
        }
    };
    let small = |x: f64| -> Result<u32, WireError> {
        u32::try_from(count(x)?).map_err(|_| WireError(format!("{x} is too large a count")))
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

/// The chromosome of 64 movement codes.
fn chromosome(blocks: &[u8], what: &str) -> Result<Chromosome, WireError> {
    let blocks: [u8; BLOCKS] = blocks.try_into().map_err(|_| {
        WireError(format!(
            "{what} has {} movement codes, not {BLOCKS}",
            blocks.len()
        ))
    })?;
    Chromosome::from_blocks(blocks).map_err(|e| WireError(e.to_string()))
}

/// The side a batch's individuals are on: `role`'s, facing `opponent` (64 movement
/// codes; none or empty: the rule prey, which only predators can face).
pub fn side_of(role: Role, opponent: Option<&[u8]>) -> Result<Side, WireError> {
    let opponent = match opponent {
        None | Some([]) => None,
        Some(blocks) => Some(chromosome(blocks, "the opponent")?),
    };
    match (role, opponent) {
        (Role::Predator, None) => Ok(Side::default()),
        (Role::Predator, Some(prey)) => Ok(Side::Predator {
            against: PreyController::Evolved(prey),
        }),
        (Role::Prey, Some(predator)) => Ok(Side::Prey { against: predator }),
        (Role::Prey, None) => Err(WireError("prey need a predator to face".into())),
    }
}

/// Evaluates batches posted as arrays (the page's Web Worker): the core's
/// [`BatchEvaluator`] behind the wire format, its buffers reused from batch to batch.
#[derive(Clone, Debug)]
pub struct WorkerEvaluator {
    model: Model,
    evaluator: BatchEvaluator,
    individuals: Vec<Chromosome>,
    starts: Vec<Start>,
}

impl WorkerEvaluator {
    /// An evaluator for runs of this configuration.
    pub fn new(config: &Config) -> Result<WorkerEvaluator, ConfigError> {
        Ok(WorkerEvaluator {
            evaluator: BatchEvaluator::new(config)?,
            model: Model::new(config),
            individuals: Vec::new(),
            starts: Vec::new(),
        })
    }

    /// Evaluates `chromosomes` (64 movement codes each) on `side` from `starts`
    /// ([`START_FIELDS`] numbers each, from the fixed positions when `fixed`); returns
    /// [`RESULT_FIELDS`] numbers per individual. Arrays that are not whole chromosomes
    /// or whole finite starts are refused, evaluating nothing.
    pub fn evaluate(
        &mut self,
        side: &Side,
        fixed: bool,
        chromosomes: &[u8],
        starts: &[f64],
    ) -> Result<Vec<f64>, WireError> {
        if chromosomes.is_empty() || chromosomes.len() % BLOCKS != 0 {
            return Err(WireError(format!(
                "{} movement codes are not whole chromosomes of {BLOCKS}",
                chromosomes.len()
            )));
        }
        if starts.is_empty()
            || starts.len() % START_FIELDS != 0
            || !starts.iter().all(|x| x.is_finite())
        {
            return Err(WireError(format!(
                "{} numbers are not whole starts of {START_FIELDS}",
                starts.len()
            )));
        }
        self.individuals.clear();
        for blocks in chromosomes.chunks_exact(BLOCKS) {
            let c = chromosome(blocks, "a chromosome")?;
            self.individuals.push(c);
        }
        self.starts.clear();
        self.starts
            .extend(starts.chunks_exact(START_FIELDS).map(decode_start));
        // Only a start the arena could give: both robots inside, headings of length 1.
        let unit = |h: Vec2| (h.x * h.x + h.y * h.y - 1.0).abs() <= 1e-9;
        let possible = |s: &Start| {
            self.model.start_is_legal(s) && unit(s.predator.heading) && unit(s.prey.heading)
        };
        if let Some(k) = self.starts.iter().position(|s| !possible(s)) {
            return Err(WireError(format!(
                "start {} has a robot outside the arena or a heading that is not a unit vector",
                k + 1
            )));
        }
        let results = self
            .evaluator
            .evaluate_as(side, fixed, &self.individuals, &self.starts);
        Ok(encode_results(results))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Config {
        Config {
            population: 6,
            starts_per_generation: 2,
            steps: 20,
            fixed_positions: 3,
            ..Config::default()
        }
    }

    /// A batch through the arrays evaluates to the bits of the batch itself, and its
    /// results read back as they were.
    #[test]
    fn a_batch_crosses_the_wire_with_its_bits() {
        let mut exp = Experiment::new(small(), 3).unwrap();
        let b = exp.next_batch(4).expect("a batch");
        let wire = WireBatch::of(&b);
        assert_eq!(wire.chromosomes.len(), 4 * BLOCKS);
        assert_eq!(wire.starts.len(), b.starts.len() * START_FIELDS);
        assert!(wire.opponent.is_empty());
        let mut direct = BatchEvaluator::new(&small()).unwrap();
        let expected = direct.evaluate_batch(&b).to_vec();
        let mut worker = WorkerEvaluator::new(&small()).unwrap();
        let side = side_of(b.key.role, Some(&wire.opponent)).unwrap();
        let numbers = worker
            .evaluate(&side, b.key.fixed, &wire.chromosomes, &wire.starts)
            .unwrap();
        assert_eq!(numbers.len(), 4 * RESULT_FIELDS);
        assert_eq!(decode_results(&numbers).unwrap(), expected);
    }

    /// A worker's trial from the run's spec: at its beginning, or continuing a state;
    /// whatever does not describe one is refused with what was wrong.
    #[test]
    fn a_worker_trial_starts_or_continues_from_the_run_spec() {
        let config = Config {
            trials: 2,
            generations: 3,
            ..small()
        };
        let exp = Experiment::new(config.clone(), 4).unwrap();
        let spec = serde_json::to_string(&exp.spec()).unwrap();
        let mut first = worker_trial(&spec, 1, None).unwrap();
        assert_eq!((first.index(), first.trial().generation()), (1, 0));
        first.trial_mut().step_generation();
        let state = serde_json::to_string(first.trial().state()).unwrap();
        let resumed = worker_trial(&spec, 1, Some(&state)).unwrap();
        let again = serde_json::to_string(resumed.trial().state()).unwrap();
        assert_eq!((again, resumed.trial().generation()), (state.clone(), 1));
        let refusals = [
            (worker_trial("{", 0, None), "its run cannot be read"),
            (
                worker_trial(&spec, 2, None),
                "trial 3 does not exist, the run has 2",
            ),
            (
                worker_trial(&spec, 1, Some("[]")),
                "The trial state cannot be read",
            ),
            (
                worker_trial(&spec, 0, Some(&state)),
                "The trial cannot continue",
            ),
        ];
        for (refused, says) in refusals {
            let e = refused.expect_err("refused");
            assert!(e.contains(says), "{e}");
        }
    }

    #[test]
    fn arrays_that_are_not_whole_or_possible_are_refused_with_a_sentence() {
        let mut worker = WorkerEvaluator::new(&small()).unwrap();
        let side = Side::default();
        let starts = [50.0, 50.0, 1.0, 0.0, 200.0, 200.0, 0.0, 1.0];
        let refused = |w: &mut WorkerEvaluator, c: &[u8], s: &[f64]| {
            w.evaluate(&side, false, c, s).unwrap_err().to_string()
        };
        assert_eq!(
            refused(&mut worker, &[0; 63], &starts),
            "63 movement codes are not whole chromosomes of 64"
        );
        assert_eq!(
            refused(&mut worker, &[0; 64], &starts[..7]),
            "7 numbers are not whole starts of 8"
        );
        let mut nan = starts;
        nan[3] = f64::NAN;
        assert!(refused(&mut worker, &[0; 64], &nan).contains("not whole starts"));
        assert!(refused(&mut worker, &[9; 64], &starts).contains('9'));
        let mut outside = starts;
        outside[4] = 299.0;
        let mut still = starts;
        still[2] = 0.0;
        for s in [outside, still] {
            assert_eq!(
                refused(&mut worker, &[0; 64], &[starts, s].concat()),
                "start 2 has a robot outside the arena or a heading that is not a unit vector"
            );
        }
        assert_eq!(
            worker
                .evaluate(&side, false, &[0; 128], &starts)
                .unwrap()
                .len(),
            8
        );

        assert_eq!(
            side_of(Role::Prey, None).unwrap_err().to_string(),
            "prey need a predator to face"
        );
        assert_eq!(
            side_of(Role::Predator, Some(&[0; 3]))
                .unwrap_err()
                .to_string(),
            "the opponent has 3 movement codes, not 64"
        );
        assert_eq!(
            side_of(Role::Prey, Some(&[1; 64])),
            Ok(Side::Prey {
                against: Chromosome::uniform(1)
            })
        );

        assert_eq!(
            decode_results(&[1.0; 5]).unwrap_err().to_string(),
            "5 numbers are not whole results of 4"
        );
        assert_eq!(
            decode_results(&[1.0, 0.5, 0.0, 1.0])
                .unwrap_err()
                .to_string(),
            "0.5 is not a count"
        );
        assert_eq!(
            decode_results(&[1.0, 1.0, 0.0, 5e9])
                .unwrap_err()
                .to_string(),
            "5000000000 is too large a count"
        );
        assert!(decode_results(&[1.0, -1.0, 0.0, 1.0]).is_err());
        assert!(decode_results(&[1.0, f64::NAN, 0.0, 1.0]).is_err());
    }
}
