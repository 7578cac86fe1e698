//! Evaluation handed out in batches: how the page's Web Worker evaluates a run while
//! the page's thread only breeds and draws (docs/model.md section 8, "Randomness and
//! reproducibility").
//!
//! [`Experiment::next_batch`](crate::cga::experiment::Experiment::next_batch) describes
//! a share of the current phase (individuals and starts), a [`BatchEvaluator`] anywhere
//! else evaluates it, and
//! [`Experiment::complete_batch`](crate::cga::experiment::Experiment::complete_batch)
//! takes the results back. Evaluation draws nothing from the generator, so the run
//! goes on exactly as if it had evaluated in place. A reply is untrusted: results that
//! are not exactly those of the batch last handed out (trial, generation, phase, first
//! individual, as many results as it had individuals) or that no evaluation of it could
//! give (episodes, captures, capture steps, a fitness out of its range:
//! [`bounds::check_evaluation`](crate::cga::bounds::check_evaluation)) are refused as
//! a whole and change nothing.
//!
//! Beyond the paper (docs/model.md section 10) a batch may be of prey, or of either
//! population of a co-evolution: its key names the population's [`Role`], and the
//! batch carries the [`Side`] (the opponent) its individuals are evaluated on.

use crate::cga::chromosome::Chromosome;
use crate::cga::evaluation::{Evaluation, Evaluators};
use crate::cga::side::{Role, Side};
use crate::config::{Config, ConfigError};
use crate::world::episode::{Model, Start};
use serde::{Deserialize, Serialize};

/// Which share of which generation a batch is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BatchKey {
    /// The trial, 0-based.
    pub trial: u32,
    pub generation: u32,
    /// Whose population: the predators' (the paper's, and the default of a key read
    /// without it) or the prey's.
    #[serde(default)]
    pub role: Role,
    /// From the trial's fixed positions (else from the generation's own starts).
    pub fixed: bool,
    /// The first individual's index in the population.
    pub first: usize,
    /// How many individuals, in population order.
    pub len: usize,
}

/// A share of a generation's evaluation, to be evaluated elsewhere.
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    pub key: BatchKey,
    /// The side the individuals are on: who they face.
    pub side: Side,
    pub individuals: &'a [Chromosome],
    pub starts: &'a [Start],
}

/// Why results handed back to
/// [`Experiment::complete_batch`](crate::cga::experiment::Experiment::complete_batch)
/// were refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BatchError(String);

impl BatchError {
    pub(crate) fn new(message: impl Into<String>) -> Self {
        BatchError(message.into())
    }
}

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "these results are not the ones due: {}", self.0)
    }
}

impl std::error::Error for BatchError {}

/// Evaluates batches away from their experiment (the page's Web Worker),
/// remembering episodes ([`EpisodeMemo`](crate::cga::memo::EpisodeMemo)) as a trial
/// does: those from the fixed positions across batches and generations, those from a
/// generation's own starts across its batches. What it remembers changes its speed,
/// never its results.
#[derive(Clone, Debug)]
pub struct BatchEvaluator {
    model: Model,
    evaluators: Evaluators,
}

impl BatchEvaluator {
    /// An evaluator for experiments of `config`.
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(BatchEvaluator {
            model: Model::new(config),
            evaluators: Evaluators::default(),
        })
    }

    /// Evaluates `individuals` on `starts` (a batch's) against the rule prey, one
    /// result per individual: a batch of the paper's experiment.
    pub fn evaluate(
        &mut self,
        fixed: bool,
        individuals: &[Chromosome],
        starts: &[Start],
    ) -> &[Evaluation] {
        self.evaluate_as(&Side::default(), fixed, individuals, starts)
    }

    /// Evaluates `individuals` on `side` (a batch's) from `starts`, one result per
    /// individual.
    pub fn evaluate_as(
        &mut self,
        side: &Side,
        fixed: bool,
        individuals: &[Chromosome],
        starts: &[Start],
    ) -> &[Evaluation] {
        self.evaluators
            .evaluate(&self.model, side, fixed, individuals, starts)
    }

    /// Evaluates `batch`, one result per individual.
    pub fn evaluate_batch(&mut self, batch: &Batch<'_>) -> &[Evaluation] {
        self.evaluate_as(
            &batch.side,
            batch.key.fixed,
            batch.individuals,
            batch.starts,
        )
    }
}
